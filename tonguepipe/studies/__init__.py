"""Studies: designs (SPEC §6) -> a study folder of content-addressed runs (see :mod:`.study`)."""

from .designs import DESIGNS, Design, d3_from_patterns, factorial, make_design, read_csv_design, validate
from .study import (
    DONE_FILE,
    FALLBACK_DIR,
    MAX_RUNS,
    Plan,
    Study,
    atomic_write_text,
    check_model_expresses,
    create_study,
    estimate,
    load_study,
    read_done,
    read_feb_mesh,
)

__all__ = [
    "DESIGNS", "DONE_FILE", "Design", "FALLBACK_DIR", "MAX_RUNS", "Plan", "Study", "atomic_write_text",
    "check_model_expresses", "create_study", "d3_from_patterns", "estimate", "factorial", "load_study", "make_design",
    "read_csv_design", "read_done", "read_feb_mesh", "validate",
]
