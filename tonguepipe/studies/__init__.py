"""Studies: designs (docs/design/pipeline.md §4) -> a study folder of content-addressed runs.

:mod:`.designs` (the named designs), :mod:`.create` (``create_study``), :mod:`.study` (a study read back),
:mod:`.status` (what its run folders say). File names: :mod:`tonguepipe.layout.study`.
"""

from tonguepipe.layout.study import read_done

from .create import MAX_RUNS, Plan, check_model_expresses, create_study, estimate
from .designs import DESIGNS, Design, d3_from_patterns, factorial, make_design, read_csv_design, validate
from .settings import CreateSettings, DesignChoice, ModelSource
from .study import Study, load_study

__all__ = [
    "DESIGNS", "CreateSettings", "Design", "DesignChoice", "MAX_RUNS", "ModelSource", "Plan", "Study",
    "check_model_expresses", "create_study", "d3_from_patterns", "estimate",
    "factorial", "load_study", "make_design", "read_csv_design", "read_done", "validate",
]
