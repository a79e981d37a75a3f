"""What the wheel must hold, and a check of a built wheel against it (`.ci/wheel-test`, tests/test_packaging.py).

The rule: every file git sees (tracked, or new and not ignored) in a package folder of pyproject.toml's
``[tool.setuptools] packages`` ships in the wheel at that package's path (the top-level ``templates/`` as
``tonguepipe/templates/``, by ``package-dir``), and every folder under ``tonguepipe/`` and ``templates/`` that
holds such a file is one of those packages. So a data file the code reads (a scheme, a deck template, a
viewer asset) that the package-data globs miss, or a folder left out of the package list, is a failure here,
not a user's ``unknown scheme``.

    python tests/_wheel.py WHEEL      # exit 0: every file is in the wheel; 1: one line per missing file
"""

from __future__ import annotations

import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path, PurePosixPath

REPO = Path(__file__).resolve().parents[1]
#: The source folders whose files make up the package.
ROOTS = ("tonguepipe", "templates")


def package_folders(pyproject: Path) -> dict[str, str]:
    """Source folder (posix, relative to the repository) -> package name, for every package of pyproject.toml."""
    cfg = tomllib.loads(pyproject.read_text())["tool"]["setuptools"]
    mapped = cfg.get("package-dir", {})
    out = {}
    for pkg in cfg["packages"]:
        parts = pkg.split(".")
        folder = PurePosixPath(*parts)
        for i in range(len(parts), 0, -1):  # the longest mapped prefix wins, as in setuptools
            prefix = ".".join(parts[:i])
            if prefix in mapped:
                folder = PurePosixPath(mapped[prefix], *parts[i:])
                break
        out[str(folder)] = pkg
    return out


def source_files(repo: Path) -> list[str]:
    """The files under ROOTS that a build of this working tree sees: tracked or new, not ignored, present."""
    listed = subprocess.run(["git", "-C", str(repo), "ls-files", "-co", "--exclude-standard", "-z", "--", *ROOTS],
                            check=True, capture_output=True, text=True).stdout.split("\0")
    return sorted(f for f in set(listed) if f and (repo / f).is_file() and "__pycache__" not in f)


def expected(repo: Path = REPO) -> tuple[set[str], list[str]]:
    """(the paths the wheel must hold, problems of the package list: a folder with files that is no package)."""
    folders = package_folders(repo / "pyproject.toml")
    want, problems = set(), []
    for f in source_files(repo):
        p = PurePosixPath(f)
        pkg = folders.get(str(p.parent))
        if pkg is None:
            problems.append(f"{f}: its folder {p.parent}/ is not a package in pyproject.toml's [tool.setuptools] packages")
            continue
        want.add(str(PurePosixPath(*pkg.split("."), p.name)))
    return want, problems


def missing(wheel: Path, repo: Path = REPO) -> list[str]:
    """One line for each file the wheel lacks and for each problem of the package list; [] when complete."""
    want, problems = expected(repo)
    with zipfile.ZipFile(wheel) as z:
        have = set(z.namelist())
    return problems + [f"{w}: missing from {wheel.name} (add it to pyproject.toml's package-data)"
                       for w in sorted(want - have)]


def main(argv: list[str]) -> int:
    if len(argv) != 1 or not Path(argv[0]).is_file():
        print("usage: python tests/_wheel.py WHEEL (an existing .whl file)", file=sys.stderr)
        return 2
    wheel = Path(argv[0])
    try:
        lines = missing(wheel)
    except zipfile.BadZipFile:
        print(f"error: {wheel}: not a wheel (not a zip file)", file=sys.stderr)
        return 1
    for line in lines:
        print(f"error: {line}", file=sys.stderr)
    if lines:
        return 1
    print(f"{wheel.name}: all {len(expected()[0])} files of the package are in the wheel")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
