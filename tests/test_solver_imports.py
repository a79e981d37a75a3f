"""The bundled solver imports nothing else from tonguepipe (checked in a fresh interpreter)."""

import json
import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_solver_imports_no_other_tonguepipe_module(tmp_path):
    deck = tmp_path / "one.feb"
    deck.write_text(textwrap.dedent("""\
        <?xml version="1.0"?>
        <febio_spec version="4.0"><Module type="solid"/>
        <Control><analysis>STATIC</analysis><time_steps>2</time_steps><step_size>0.5</step_size></Control>
        <Material><material id="1" name="m" type="Mooney-Rivlin"><c1>1</c1><c2>0</c2><k>100</k></material></Material>
        <Mesh><Nodes name="all"><node id="1">0,0,0</node><node id="2">1,0,0</node><node id="3">0,1,0</node>
        <node id="4">0,0,1</node></Nodes><Elements type="tet4" name="p"><elem id="1">1,2,3,4</elem></Elements>
        <NodeSet name="b">1,2,3</NodeSet><NodeSet name="t">4</NodeSet></Mesh>
        <MeshDomains><SolidDomain name="p" mat="m"/></MeshDomains>
        <Boundary><bc name="f" node_set="b" type="zero displacement"><x_dof>1</x_dof><y_dof>1</y_dof><z_dof>1</z_dof></bc>
        <bc name="p" node_set="t" type="prescribed displacement"><dof>z</dof><value lc="1">0.1</value></bc></Boundary>
        <LoadData><load_controller id="1" type="loadcurve"><points><pt>0,0</pt><pt>1,1</pt></points></load_controller></LoadData>
        <Output><logfile><node_data data="ux;uy;uz"/></logfile></Output></febio_spec>
        """))
    code = textwrap.dedent(f"""
        import json, sys
        import tonguepipe.solver
        from tonguepipe.solver import api, cli
        r = api.solve({str(deck)!r}, log={str(tmp_path / 'one.log')!r})
        mods = sorted(m for m in sys.modules if m.startswith("tonguepipe"))
        print(json.dumps({{"ok": r.ok, "mods": mods}}))
        """)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    assert out["ok"]
    foreign = [m for m in out["mods"] if m != "tonguepipe" and not m.startswith("tonguepipe.solver")]
    assert foreign == [], f"the solver imported {foreign}"
