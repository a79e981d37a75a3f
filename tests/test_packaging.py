"""The wheel holds every file the code reads at run time, and the code finds them through importlib.resources.

`.ci/wheel-test` builds the real wheel, checks it with tests/_wheel.py and runs a chain from a fresh virtual
environment; these fast tests check the rule itself (on this repository and on a small one made here) and that
the checker fails a wheel missing one data file.
"""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

from _wheel import REPO, expected, missing, package_folders

from tonguepipe.assign.schemes import builtin_schemes, load_scheme
from tonguepipe.config import builtin_scheme_files, templates
from tonguepipe.deck.templates import template
from tonguepipe.viewer.site import STATIC, STATIC_FILES

RUNTIME_DATA = ["tonguepipe/templates/control.xml", "tonguepipe/templates/material_muscle.xml",
                "tonguepipe/templates/schemes/symmetric.toml", "tonguepipe/viewer/static/viewer.js",
                "tonguepipe/viewer/static/index.html", "tonguepipe/py.typed"]


def _wheel(path: Path, names) -> Path:
    with zipfile.ZipFile(path, "w") as z:
        for n in names:
            z.writestr(n, "")
    return path


def test_every_file_of_the_package_folders_is_expected_in_the_wheel():
    want, problems = expected(REPO)
    assert problems == []
    assert set(RUNTIME_DATA) <= want
    # the templates folder is mapped into the package: every file of it, none left at the top level
    for f in (REPO / "templates").rglob("*"):
        if f.is_file() and "__pycache__" not in f.parts:
            assert "tonguepipe/templates/" + f.relative_to(REPO / "templates").as_posix() in want
    assert not any(w.startswith("templates/") for w in want)


def test_a_wheel_missing_one_data_file_fails_the_check(tmp_path):
    want, _ = expected(REPO)
    assert missing(_wheel(tmp_path / "full.whl", want)) == []
    lacking = _wheel(tmp_path / "lacking.whl", want - {"tonguepipe/templates/schemes/symmetric.toml"})
    assert missing(lacking) == ["tonguepipe/templates/schemes/symmetric.toml: missing from lacking.whl "
                                "(add it to pyproject.toml's package-data)"]
    r = subprocess.run([sys.executable, str(REPO / "tests" / "_wheel.py"), str(lacking)], capture_output=True, text=True)
    assert r.returncode == 1 and r.stderr.count("\n") == 1 and "symmetric.toml" in r.stderr


def test_a_folder_left_out_of_the_package_list_is_a_problem(tmp_path):
    """The rule on a small repository: package-dir maps templates/ into the package; a data folder that is no
    package is named, not silently left out of the wheel."""
    (tmp_path / "pyproject.toml").write_text('[tool.setuptools]\npackages = ["tonguepipe", "tonguepipe.templates"]\n'
                                             'package-dir = { "tonguepipe.templates" = "templates" }\n')
    for f in ("tonguepipe/__init__.py", "tonguepipe/extra/data.txt", "templates/a.xml", "templates/__init__.py"):
        (tmp_path / f).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / f).write_text("")
    subprocess.run(["git", "init", "-q", str(tmp_path)], check=True)
    assert package_folders(tmp_path / "pyproject.toml") == {"tonguepipe": "tonguepipe", "templates": "tonguepipe.templates"}
    want, problems = expected(tmp_path)
    assert want == {"tonguepipe/__init__.py", "tonguepipe/templates/a.xml", "tonguepipe/templates/__init__.py"}
    assert problems == ["tonguepipe/extra/data.txt: its folder tonguepipe/extra/ is not a package in "
                        "pyproject.toml's [tool.setuptools] packages"]


def test_the_checker_says_what_is_wrong_with_its_argument(tmp_path):
    script = str(REPO / "tests" / "_wheel.py")
    r = subprocess.run([sys.executable, script, str(tmp_path / "none.whl")], capture_output=True, text=True)
    assert r.returncode == 2 and "usage" in r.stderr
    (tmp_path / "bad.whl").write_text("not a zip")
    r = subprocess.run([sys.executable, script, str(tmp_path / "bad.whl")], capture_output=True, text=True)
    assert r.returncode == 1 and r.stderr.strip() == f"error: {tmp_path / 'bad.whl'}: not a wheel (not a zip file)"


def test_the_code_finds_its_data_through_the_package():
    # importlib.resources finds the checkout's top-level templates/ in the editable install
    assert Path(str(templates())).resolve() == REPO / "templates"
    assert builtin_schemes() == sorted(p.stem for p in (REPO / "templates" / "schemes").glob("*.toml"))
    assert set(builtin_scheme_files()) >= {"symmetric", "antisymmetric", "halle", "testing"}
    assert load_scheme("symmetric").control_names == ["GG", "HG", "SG", "TV", "VR", "SL", "IL"]
    assert template("control.xml").tag == "Control"
    assert all((STATIC / f).is_file() for f in STATIC_FILES)


def test_ci_runs_the_wheel_test():
    run = (REPO / ".ci" / "run").read_text().splitlines()
    assert ".ci/wheel-test" in [line.strip() for line in run]
    assert (REPO / ".ci" / "wheel-test").stat().st_mode & 0o111
