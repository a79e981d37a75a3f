"""Where the project's shared material lives, for tests that compare with FEBio's reference results.

The shared folder sits beside the checkout (``<repo>/../shared``) on developers' machines and in CI;
``TONGUEPIPE_SHARED`` overrides it.
"""

import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _shared() -> Path:
    candidates = [os.environ.get("TONGUEPIPE_SHARED"), REPO.parent / "shared", "/work/shared"]
    for c in candidates:
        if c and (Path(c) / "reference" / "febio").is_dir():
            return Path(c)
    return REPO.parent / "shared"


SHARED = _shared()
REFERENCE_FEBIO = SHARED / "reference" / "febio"


def logged_febio_run(summary: dict) -> dict:
    """The FEBio run of a reference folder's summary.json whose log the folder holds.

    The small decks were run with two FEBio builds (``skyline`` wrote the log); the large deck with Pardiso only.
    """
    return summary["runs"][summary.get("log_build", "skyline")]
