"""One synthetic study for every viewer test module, built once per test session (no solver).

{0, 0.175, 0.35}⁴ (80 runs) on the hand-made box mesh (238 surface nodes), displacements a mildly
non-linear function of the activations (_fixtures.make_study), networks trained briefly by `analyse nets`.
"""

from __future__ import annotations

import atexit
import functools
import shutil
import tempfile
from pathlib import Path

from _fixtures import box_mesh, factorial, make_study, mode_fields


@functools.cache
def viewer_study() -> Path:
    from tonguepipe.analysis import commands

    root = Path(tempfile.mkdtemp(prefix="tonguepipe-viewer-tests-"))
    atexit.register(shutil.rmtree, root, ignore_errors=True)
    points, tets = box_mesh()
    folder = make_study(root / "D2", factorial([0, 0.175, 0.35], 4), points, tets, mode_fields(points, 8, seed=4),
                        quad=1.5)
    commands.nets(folder, restarts=1, max_iter=150, figures=False)
    return Path(folder)


@functools.cache
def viewer_model():
    from tonguepipe.export.viewer_model import load_viewer_model

    return load_viewer_model(viewer_study())
