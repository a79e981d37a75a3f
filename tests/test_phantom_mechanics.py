"""The calibrated phantom moves as the dissertation's model does, muscle by muscle (§6.1), on a coarse mesh.

Slow (about 2 min on 2 cores): the full-resolution phantom, a ~1,000-node mesh, the seven symmetric
single-muscle runs at 0.35 MPa with the bundled solver. The checks are the qualitative statements of §6.1
that the calibration of issue 12 aimed at (docs/anatomy.md lists them with the measured values).
"""

from __future__ import annotations

import numpy as np
import pytest

from tonguepipe.dispatch import RunSettings


@pytest.mark.slow
def test_single_muscles_move_the_tongue_as_in_section_6_1(tmp_path):
    from tonguepipe.anatomy.formats import write_anatomy
    from tonguepipe.anatomy.phantom import make_phantom
    from tonguepipe.dispatch import run_study
    from tonguepipe.harvest import harvest_study
    from tonguepipe.mesh.build import BuildOptions, build
    from tonguepipe.mesh.series import write_folder
    from tonguepipe.store import open_results
    from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study

    anatomy = make_phantom()
    write_anatomy(anatomy, tmp_path / "phantom")
    write_folder(build(anatomy, BuildOptions(target_nodes=1000)), tmp_path / "mesh")
    source = ModelSource(mesh=tmp_path / "mesh", anatomy=tmp_path / "phantom")
    create_study(str(tmp_path / "single"), CreateSettings(DesignChoice("single"), source))
    st = load_study(tmp_path / "single")
    run_study(st, RunSettings(jobs=2))
    harvest_study(st.folder)
    with open_results(st.folder) as r:
        assert r.ok.all()
        tip = r.displacements(nodes=[int(st.model.tip_node)])[:, 0, :]
    u = dict(zip(st.labels, tip, strict=True))  # muscle -> (ux, uy, uz) of the front-most node, mm
    size = {m: float(np.linalg.norm(v)) for m, v in u.items()}
    assert u["GG"][1] > 1 and u["GG"][2] < -1  # forward and downward
    assert u["HG"][1] < 0 and u["HG"][2] > 0 and size["HG"] < 0.3 * size["SL"]  # tip back, raised slightly
    assert size["SG"] < 0.2 * size["SL"]  # "practically no effect on the tongue tip"
    assert u["TV"][1] > 0.5  # slight protrusion
    assert u["VR"][2] < -1  # "depresses the tongue tip quite a bit"
    assert u["SL"][2] > 1  # raises the tip
    assert u["IL"][1] < -0.5 and abs(u["IL"][2]) < 0.5 * abs(u["IL"][1])  # pulled back, not raised like SL
