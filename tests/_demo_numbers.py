"""The demo's numbers that README.md and docs/ quote, and where a fresh demo's output files hold each one.

Every entry (:class:`Quote`) names a document, a regular expression whose groups are the quoted numbers
(each must match exactly once in that document), and a function of the demo's output folder that gives the
same numbers fresh. A quoted number agrees when it is the fresh one rounded as the document rounds it
(half a unit of its last digit), plus the entry's tolerance where runs vary. The tests:
``tests/test_demo_numbers.py`` (fast: every quote is found in its document; the comparison rule) and
``tests/test_demo.py`` (slow: a fresh demo, then every quote against it).

By hand, after `make demo` (or on any demo folder), to see what the documents should say::

    .venv/bin/python tests/_demo_numbers.py runs/demo
"""

from __future__ import annotations

import json
import re
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
#: A number as the documents write it: 3,094 · 48.70 · −0.005 · .35 (the groups of a Quote's pattern).
NUM = r"([−-]?(?:(?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d+)?|\.\d+))"


def parse(text: str) -> tuple[float, int]:
    """A quoted number and its count of decimals: '3,094' -> (3094.0, 0), '−0.005' -> (-0.005, 3)."""
    t = text.replace("−", "-").replace(",", "")
    return float(t), len(t.partition(".")[2])


def agrees(quoted: str, fresh: float, tol: float = 0.0, rel: float = 0.0) -> bool:
    """Is ``quoted`` the fresh value as the document rounds it, within tol (absolute) + rel (of |fresh|)?"""
    q, decimals = parse(quoted)
    return abs(q - fresh) <= 0.5 * 10.0**-decimals + tol + rel * abs(fresh) + 1e-12


class Demo:
    """A finished demo's output folder (``tonguepipe demo --out FOLDER``), read lazily."""

    def __init__(self, folder: str | Path):
        self.folder = Path(folder)
        self.study = self.folder / "d1"
        self.analysis = self.study / "analysis"

    def _json(self, path: Path) -> dict:
        return json.loads(path.read_text())

    @cached_property
    def model(self) -> dict:
        return self._json(self.folder / "model" / "model.json")

    @cached_property
    def pca(self) -> dict:
        return self._json(self.analysis / "pca.json")

    @cached_property
    def regress(self) -> dict:
        return self._json(self.analysis / "regress.json")

    @property
    def explained(self) -> np.ndarray:
        return 100 * np.asarray(self.pca["explained"])

    @property
    def cumulative(self) -> np.ndarray:
        return 100 * np.asarray(self.pca["cumulative"])

    def n_for(self, percent: float) -> int:
        return int(np.argmax(self.cumulative >= percent - 1e-9)) + 1

    @property
    def forward(self) -> np.ndarray:
        return np.asarray(self.regress["forward"]["d1"])

    @property
    def backward(self) -> np.ndarray:
        return np.asarray(self.regress["backward"]["d1"])

    @cached_property
    def runs(self) -> tuple[int, int]:
        """(runs, ok runs) of the store."""
        from tonguepipe.store import open_results

        with open_results(self.study) as r:
            return int(r.n_runs), int(r.ok.sum())

    @cached_property
    def tips(self) -> dict[str, tuple[float, np.ndarray]]:
        """{muscle: (|u|, u)} of the tongue tip in each single-muscle run, as the demo prints them."""
        from tonguepipe.demo import single_muscle_tips

        tips, _ = single_muscle_tips(self.study, int(self.model["tip_node"]))
        return {m: (n, u) for m, n, u in tips}

    def tip(self, muscle: str) -> list[float]:
        n, u = self.tips[muscle]
        return [n, *u]

    @cached_property
    def scores(self) -> np.ndarray:
        """The study's PCA parameters p1..p7 of its ok runs (analysis/pca_scores.csv)."""
        return np.loadtxt(self.analysis / "pca_scores.csv", delimiter=",", skiprows=1,
                          usecols=range(1, 1 + int(self.pca["n_components"])))

    @cached_property
    def hull_facets(self) -> int:
        """Facets of the convex hull of the runs' parameters (the viewer ships it with the rest posture added)."""
        from tonguepipe.analysis.hull import hull_facets

        return int(hull_facets(self.scores).viewer_rows().shape[0])

    @cached_property
    def extremes(self) -> dict:
        """`analyse extremes` of the study (Table 5.7, the single-muscle ranges)."""
        import tempfile

        from tonguepipe.analysis.commands import extremes

        with tempfile.TemporaryDirectory() as tmp:     # its tables go to a folder of its own, then away
            return extremes(self.study, out=tmp, figures=False)

    def pattern(self, param: str, end: str) -> list[float]:
        for p, side, act in self.extremes["patterns"]:
            if p == param and side == end:
                return list(act)
        raise KeyError((param, end))

    @property
    def single_range_percent(self) -> np.ndarray:
        (frac,) = self.extremes["single"].values()
        return 100 * np.asarray(frac)

    @cached_property
    def sl_von_mises_max(self) -> float:
        """The largest von Mises stress (MPa) in the SL run's VTU of the demo's ParaView export (read with meshio)."""
        import meshio

        from tonguepipe.demo import single_muscle_tips

        tips, run_ids = single_muscle_tips(self.study, int(self.model["tip_node"]))
        (rid,) = [r for (m, _n, _u), r in zip(tips, run_ids, strict=True) if m == "SL"]
        vtu = meshio.read(self.study / "export" / "vtu" / f"{rid}.vtu")
        return float(max(np.max(v) for v in vtu.cell_data["von_mises"]))

    @cached_property
    def plot_files(self) -> list[int]:
        """Sizes (bytes) of the runs' run.xplt."""
        return [p.stat().st_size for p in (self.study / "runs").glob("*/run.xplt")]


@dataclass(frozen=True)
class Quote:
    """Numbers quoted in ``doc`` (the groups of ``pattern``) and the fresh ones (``fresh(demo)``)."""

    doc: str
    what: str
    pattern: str
    fresh: Callable[[Demo], Sequence[float]]
    tol: float | Sequence[float] = 0.0     # absolute, in the quoted unit, where runs vary (one, or one per number)
    rel: float | Sequence[float] = 0.0     # relative, where runs vary (one, or one per number)

    def tolerance(self, i: int) -> tuple[float, float]:
        """(tol, rel) of the i-th quoted number."""
        def pick(x):
            return float(x) if isinstance(x, int | float) else float(x[i])

        return pick(self.tol), pick(self.rel)

    def regex(self) -> re.Pattern:
        return re.compile(self.pattern.replace("{n}", NUM), re.S)

    def find(self, root: Path = REPO) -> list[str]:
        """The quoted numbers (exactly one match in the document, or AssertionError naming the quote)."""
        text = (root / self.doc).read_text()
        hits = list(self.regex().finditer(text))
        if len(hits) != 1:
            raise AssertionError(f"{self.doc}: {self.what}: {len(hits)} matches of {self.pattern!r}, expected 1")
        return list(hits[0].groups())

    def compare(self, demo: Demo, root: Path = REPO) -> list[str]:
        """'doc: what: quoted X, fresh Y' for each quoted number that does not agree; [] if all do."""
        quoted = self.find(root)
        fresh = [float(v) for v in self.fresh(demo)]
        if len(fresh) != len(quoted):
            return [f"{self.doc}: {self.what}: {len(quoted)} numbers quoted, {len(fresh)} fresh"]
        return [f"{self.doc}: {self.what}: quoted {q}, fresh {f:.6g}"
                for i, (q, f) in enumerate(zip(quoted, fresh, strict=True)) if not agrees(q, f, *self.tolerance(i))]


def _ranged(values: np.ndarray) -> list[float]:
    return [float(np.min(values)), float(np.max(values))]


TIP_MUSCLES = ("GG", "HG", "SG", "TV", "VR", "SL", "IL")

QUOTES: list[Quote] = [
    # ------------------------------------------------------------------------------------------ README.md
    Quote("README.md", "make demo: runs ok, components for 99 %",
          r"{n} of {n} runs ok, {n} components for 99 %",
          lambda d: [d.runs[1], d.runs[0], d.n_for(99)]),
    Quote("README.md", "make demo: the mesh's size", r"a ~{n}-node mesh",
          lambda d: [d.model["n_nodes"]], rel=0.1),
    # ------------------------------------------------------------------------------------- docs/studies.md
    Quote("docs/studies.md", "the main job: mesh size", r"coarse mesh of ~{n} nodes",
          lambda d: [d.model["n_nodes"]], rel=0.1),
    Quote("docs/studies.md", "the summary: runs", r"demo runs/demo/d1: {n} runs, {n} ok, {n} failed",
          lambda d: [d.runs[0], d.runs[1], d.runs[0] - d.runs[1]]),
    *[Quote("docs/studies.md", f"the summary: {m} tip", rf"  {m}  \|u\| = +{{n}}   u = \(\+?{{n}}, \+?{{n}}, \+?{{n}}\)",
            lambda d, m=m: d.tip(m), tol=0.01) for m in TIP_MUSCLES],
    Quote("docs/studies.md", "the summary: PCA runs, subset", r"d1: {n} runs, {n} surface nodes",
          lambda d: [d.pca["n_used"], d.pca["n_surface_nodes"]]),
    Quote("docs/studies.md", "the summary: % variance p1..p7",
          r"% variance p1\.\.p7: {n} {n} {n} {n} {n} {n} {n}\n", lambda d: d.explained[:7], tol=0.01),
    Quote("docs/studies.md", "the summary: cumulative, components for 99 %",
          r"cumulative at 7: {n} %; components for 99 %: {n}\n", lambda d: [d.cumulative[6], d.n_for(99)], tol=0.01),
    Quote("docs/studies.md", "the summary: adj. r² forward",
          r"activations -> parameters:\n  d1: {n} {n} {n} {n} {n} {n} {n}\n", lambda d: d.forward, tol=0.002),
    Quote("docs/studies.md", "the summary: adj. r² backward",
          r"parameters -> activations:\n  d1: {n} {n} {n} {n} {n} {n} {n}\n", lambda d: d.backward, tol=0.002),
    # ------------------------------------------------------------------------------------ docs/analysis.md
    Quote("docs/analysis.md", "demo D1: mesh, runs ok",
          r"phantom anatomy, {n}-node mesh, bundled solver, {n}/{n} runs ok",
          lambda d: [d.model["n_nodes"], d.runs[1], d.runs[0]]),
    Quote("docs/analysis.md", "demo D1: subset nodes", r"\| subset nodes \| {n} \(of {n}\) \|",
          lambda d: [d.pca["n_surface_nodes"], d.model["n_nodes"]]),
    Quote("docs/analysis.md", "demo D1: p1, first 3, first 7", r"\| p1 / first 3 / first 7 \| {n} % / {n} % / {n} % \|",
          lambda d: [d.explained[0], d.cumulative[2], d.cumulative[6]], tol=0.01),
    Quote("docs/analysis.md", "demo D1: components for 99 %, 99.9 %",
          r"\| components for 99 % \| \*\*{n}\*\* \({n} %\); {n} for 99\.9 % \|",
          lambda d: [d.n_for(99), d.cumulative[d.n_for(99) - 1], d.n_for(99.9)], tol=0.01),
    Quote("docs/analysis.md", "demo D1: non-null components", r"\| non-null components \| {n} \|",
          lambda d: [len(d.pca["explained"])]),
    Quote("docs/analysis.md", "demo D1: adj. r² forward", r"\| adj\. r², activations → p1\.\.p7 \| {n}-{n} for p1-p6, p7 {n} \|",
          lambda d: [*_ranged(d.forward[:6]), d.forward[6]], tol=0.002),
    Quote("docs/analysis.md", "demo D1: adj. r² backward", r"\| adj\. r², parameters → activations \| {n}-{n}, IL {n} \|",
          lambda d: [*_ranged(d.backward[:6]), d.backward[6]], tol=0.002),
    Quote("docs/analysis.md", "demo D1: Table 5.7 p1 min / max",
          r"\| Table 5\.7, p1 min / max pattern \| " + " ".join(["{n}"] * 7) + " / " + " ".join(["{n}"] * 7) + r" \|",
          lambda d: [*d.pattern("p1", "min"), *d.pattern("p1", "max")]),
    Quote("docs/analysis.md", "demo D1: single-muscle range / full range",
          r"\| single-muscle range / full range \| {n}-{n} % \|", lambda d: _ranged(d.single_range_percent), tol=0.5),
    # ---------------------------------------------------------------------------------- docs/validation.md
    Quote("docs/validation.md", "the demo's mesh and its components for 99 %",
          r"The demo's {n}-node mesh gave {n} as well", lambda d: [d.model["n_nodes"], d.n_for(99)]),
    # ------------------------------------------------------------------------------------- docs/export.md
    Quote("docs/export.md", "the demo's plot files", r"{n} MB for the demo's\s+{n}-node mesh \({n} MB for its {n} runs\)",
          lambda d: [np.mean(d.plot_files) / 1e6, d.model["n_nodes"], np.sum(d.plot_files) / 1e6, len(d.plot_files)],
          rel=(0.02, 0, 0.02, 0)),   # plot files: sizes vary a little with the solution's last digits
    Quote("docs/export.md", "the demo's SL tip", r"the tip moves {n} mm", lambda d: [d.tips["SL"][0]], tol=0.01),
    Quote("docs/export.md", "the demo's SL run: largest von Mises stress", r"a few elements reach {n} MPa",
          lambda d: [d.sl_von_mises_max], tol=0.01),
    # ------------------------------------------------------------------------------------- docs/viewer.md
    Quote("docs/viewer.md", "the demo's hull facets", r"the demo's D1 runs alone has {n}\)", lambda d: [d.hull_facets]),
]


def main(argv: list[str]) -> int:
    """Print each quote beside the fresh value of the demo folder argv[0]; exit 1 if any disagrees."""
    demo = Demo(argv[0] if argv else REPO / "runs" / "demo")
    bad = 0
    for q in QUOTES:
        quoted, fresh = q.find(), [float(v) for v in q.fresh(demo)]
        for i, (a, b) in enumerate(zip(quoted, fresh, strict=False)):
            ok = agrees(a, b, *q.tolerance(i))
            bad += not ok
            print(f"{'ok ' if ok else 'BAD'} {q.doc}: {q.what}: quoted {a}, fresh {b:.6g}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.path.insert(0, str(REPO / "tests"))
    sys.exit(main(sys.argv[1:]))
