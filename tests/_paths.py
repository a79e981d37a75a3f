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
