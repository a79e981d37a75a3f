"""The report a researcher reads: one self-contained HTML file (figures inlined) and the same as Markdown.

``build_report(study)`` writes ``<study>/analysis/report.md`` and ``report.html`` from the study's store,
its model and whatever the analyses left in the analysis folder:

1. provenance: tonguepipe's version, the date, the study (design, scheme, runs used), the mesh (nodes,
   elements, hash, source), the model file's hash and the solver(s) that ran the runs;
2. postures of the principal components: the mid-sagittal and coronal outlines of the rest shape and of
   the mean −2σ and +2σ along each kept component, coloured by the distance from rest (needs `analyse pca`);
3. the single-muscle runs: each deformed tongue beside the rest shape, coloured by |u|;
4. the analyses' tables and figures in the dissertation's order (variance and Pareto diagram, ranges,
   projection, regressions, networks, range of the sample, extremes), then, for a study whose model has a
   palate, which runs touch it and where (the palatograms of ``analyse contact``, made here when the store
   holds contact results); a section whose files are absent is skipped.

The HTML holds its images as base64 ``data:`` URIs and links to nothing outside itself. The Markdown
written by the analyses is headings, tables, paragraphs and images only, which :func:`markdown_to_html`
converts without a Markdown package.
"""

from __future__ import annotations

import base64
import datetime as dt
import html
import re
from pathlib import Path

import numpy as np

from tonguepipe.errors import AnalysisError
from tonguepipe.layout.model import ModelDir
from tonguepipe.layout.study import StudyDir

from .tables import atomic_write_text, markdown_table

POSTURES_PNG = "report_postures.png"
_NUMBER = re.compile(r"^[-+−]?(\d[\d,]*\.?\d*|\.\d+)([eE][-+]?\d+)?$|^nan$")
SINGLE_PNG = "report_single_muscle.png"

#: (section title, Markdown tables, figures) in report order.
SECTIONS = [
    ("Variance explained by the principal components (§5.2)", ["pca_variance", "pca_ranges"],
     ["pca_pareto.png", "pca_ranges.png"]),
    ("Projection onto the basis (§5.2.5)", ["pca_projection"], ["pca_projection_pareto.png"]),
    ("Linear regressions (§5.3, Tables 5.1-5.5)", ["regress_forward", "regress_backward", "regress_coefficients"],
     ["regress_coef_p1.png", "regress_coef_p2.png", "regress_coef_p3.png"]),
    ("Neural networks (§5.3, Tables 5.3, 5.6)", ["nets_forward", "nets_backward"], ["nets_forward.png", "nets_backward.png"]),
    ("Range of the sample (§5.4)", ["hull_box", "hull_membership"], ["hull_p1p2.png"]),
    ("Extremes and range comparisons (Table 5.7, Figs. 6.35, 6.61)", ["extremes", "extremes_ranges"],
     ["extremes_ranges.png"]),
    ("Contact with the palate: palatograms", ["contact_zones", "contact_runs"], ["palatograms.png"]),
]


# ----------------------------------------------------------------------------------------------- what we know
def provenance(study_folder: Path, res) -> list[list[str]]:
    """(item, value) rows: software, date, study, mesh, model and solver of a study (the store's attributes
    where the study folder has no study.json)."""
    from importlib.metadata import PackageNotFoundError, version

    from tonguepipe.errors import TonguepipeError
    from tonguepipe.studies import load_study, read_done

    try:
        tp = version("tonguepipe")
    except PackageNotFoundError:
        tp = "unknown"
    try:
        st = load_study(study_folder)
        model = st.model.info
    except TonguepipeError:
        st, model = None, {}
    ok = int(np.count_nonzero(res.ok))
    backends: dict[str, int] = {}
    for rid in dict.fromkeys(st.run_ids if st else []):
        done = read_done(st.run_dir(rid))
        if done is not None:
            b = str(done.get("backend", "?"))
            backends[b] = backends.get(b, 0) + 1
    names = {"bundled": f"bundled solver (tonguepipe-solve {tp}, FEBio 4.11 definitions)", "febio": "FEBio"}
    solver = "; ".join(f"{names.get(b, b)}: {n} runs" for b, n in sorted(backends.items())) or "not recorded"
    rows = [
        ["software", f"tonguepipe {tp}"],
        ["written", dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M UTC")],
        ["study", f"{res.study}: design {res.design}, scheme {res.scheme}, {res.n_runs} runs, {ok} ok"],
        ["mesh", f"{len(res.points):,} nodes, {len(res.tets):,} tetrahedra, sha256 {str(res.mesh_hash)[:16]}…"
                 + (f", from {model['mesh']}" if model.get("mesh") else "")],
    ]
    if st is not None:
        rows.append(["model", f"model.feb sha256 {st.model_hash[:16]}…, {len(model.get('domains', []))} domains"])
    rows.append(["solver", solver])
    return rows


def _single_muscle_runs(res) -> list[tuple[str, int]]:
    """(control, row) of the strongest single-control run of each control, in the scheme's order."""
    A = np.asarray(res.activations, float)
    active = np.abs(A) > 1e-12
    single = np.flatnonzero(res.ok & (active.sum(axis=1) == 1))
    out = []
    for j, c in enumerate(res.controls):
        rows = single[active[single, j]]
        if rows.size:
            out.append((c, int(rows[np.argmax(A[rows, j])])))
    return out


# ----------------------------------------------------------------------------------------------- figures
def posture_figure(folder: Path, res, model: dict) -> Path | None:
    """report_postures.png from pca_basis.npz: rest and mean ± 2σ of each component, two sections."""
    from . import plots

    basis = folder / "pca_basis.npz"
    if not basis.is_file():
        return None
    with np.load(basis) as z:
        mean, comps, var = z["mean"], z["components"], z["variances"]
        nodes, faces, name, total = z["node_ids"], z["faces"], str(z["study"]), float(z["total_variance"])
    rest = np.asarray(res.points, float)[nodes]
    n = len(nodes)
    modes = []
    for j in range(comps.shape[0]):
        s = float(np.sqrt(var[j]))
        modes.append((f"p{j + 1} ({100 * var[j] / total:.1f} %)", (mean - 2 * s * comps[j]).reshape(n, 3),
                      (mean + 2 * s * comps[j]).reshape(n, 3)))
    x_mid = float(model.get("midsagittal_x_mm", np.median(rest[:, 0])))
    y_cor = float(rest[:, 1].mean())
    return plots.posture_sections(rest, modes, faces, folder / POSTURES_PNG, planes=(x_mid, y_cor),
                                  title=f"{name}: rest (black), mean −2σ (thin) and +2σ (thick) along each principal component")


def single_muscle_figure(folder: Path, res) -> Path | None:
    """report_single_muscle.png: the rest shape and each single-muscle run's deformed tongue."""
    from tonguepipe.mesh.surface import boundary_faces

    from . import plots

    runs = _single_muscle_runs(res)
    if not runs:
        return None
    u = np.asarray(res.displacements(runs=[r for _, r in runs]), float)
    A = np.asarray(res.activations, float)
    labels = ["rest"] + [f"{c} {A[r, res.controls.index(c)]:.2f} MPa" for c, r in runs]
    return plots.deformed_surfaces(res.points, boundary_faces(np.asarray(res.tets)), [None, *u], labels,
                                   folder / SINGLE_PNG, title=f"{res.study}: one muscle at a time, seen from the right")


# ----------------------------------------------------------------------------------------------- assembly
def assemble_markdown(folder: Path, study: str, provenance_rows: list[list[str]] | None = None) -> str:
    """The report's Markdown from whatever is in ``folder``."""
    parts = [f"# tonguepipe report: {study}\n"]
    if provenance_rows:
        parts += ["## Provenance\n", markdown_table(["item", "value"], provenance_rows)]
    if (folder / POSTURES_PNG).is_file():
        parts += ["## Postures of the principal components (§5.2.3)\n",
                  "Each row: the rest shape (black) and the mean posture moved by −2σ (thin) and +2σ (thick) "
                  "along one principal component (σ: the standard deviation of its parameter; in brackets its "
                  "share of the variance), cut by the mid-sagittal and a coronal plane; colour is the distance "
                  "from rest.\n", f"![postures]({POSTURES_PNG})\n"]
    if (folder / SINGLE_PNG).is_file():
        parts += ["## One muscle at a time\n", "The rest shape and the final posture of each single-muscle run.\n",
                  f"![single-muscle runs]({SINGLE_PNG})\n"]
    for title, tables, figures in SECTIONS:
        body = [(folder / f"{t}.md").read_text(encoding="utf-8") for t in tables if (folder / f"{t}.md").is_file()]
        body += [f"![{f[:-4]}]({f})\n" for f in figures if (folder / f).is_file()]
        if body:
            parts.append(f"## {title}\n")
            parts.extend(body)
    return "\n".join(parts)


def _inline(text: str) -> str:
    return html.escape(text)


def _data_uri(path: Path) -> str:
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def markdown_to_html(md: str, title: str = "tonguepipe report", images: Path | None = None) -> str:
    """Headings, pipe tables, images and paragraphs -> one HTML page; images are read from ``images`` and
    inlined (an image that is not there is left out, its alt text kept)."""
    out = [f"<!doctype html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>",
           "<style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:0 1em}"
           "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 6px;"
           "text-align:left}td.n{text-align:right}img{max-width:100%}"
           "h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;margin-top:1.6em}</style></head><body>"]
    lines = md.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if m := re.match(r"^(#{1,6})\s+(.*)", line):
            n = len(m.group(1))
            out.append(f"<h{n}>{_inline(m.group(2))}</h{n}>")
        elif m := re.match(r"^!\[(.*?)\]\((.*?)\)", line):
            src = (images / m.group(2)) if images is not None else None
            if src is not None and src.is_file():
                out.append(f"<p><img alt='{html.escape(m.group(1))}' src='{_data_uri(src)}'></p>")
            else:
                out.append(f"<p><em>[{html.escape(m.group(1))}: figure not available]</em></p>")
        elif line.startswith("|"):
            rows = []
            while i < len(lines) and lines[i].startswith("|"):
                rows.append([c.strip() for c in lines[i].strip().strip("|").split("|")])
                i += 1
            out.append("<table>")
            out.append("<tr>" + "".join(f"<th>{_inline(c)}</th>" for c in rows[0]) + "</tr>")
            for r in rows[2:]:
                out.append("<tr>" + "".join(f"<td class='n'>{_inline(c)}</td>" if _NUMBER.match(c)
                                            else f"<td>{_inline(c)}</td>" for c in r) + "</tr>")
            out.append("</table>")
            continue
        elif line.strip():
            out.append(f"<p>{_inline(line)}</p>")
        i += 1
    out.append("</body></html>")
    return "\n".join(out) + "\n"


def build_report(study, *, out=None, figures: bool = True) -> tuple[Path, Path]:
    """Write ``report.md`` and ``report.html`` into the study's analysis folder (or ``out``)."""
    from tonguepipe.config import study_path
    from tonguepipe.store import open_results

    study_folder = study_path(study)
    folder = Path(out) if out is not None else study_folder / "analysis"
    if not folder.is_dir():
        raise AnalysisError(f"{study}: no analysis folder at {folder}; run `tonguepipe analyse pca {study}` first")
    if not any((folder / f"{t}.md").is_file() for _, tables, _ in SECTIONS for t in tables):
        raise AnalysisError(f"{folder}: no analysis tables to report; run the analyses first")
    name = study_folder.name
    rows = None
    files = StudyDir(study_folder)
    if files.store.is_file():
        with open_results(study_folder) as res:
            rows = provenance(study_folder, res)
            if figures:
                model = ModelDir.read(files.model.folder).info if files.model.model_json.is_file() else {}
                posture_figure(folder, res, model)
                single_muscle_figure(folder, res)
            has_contact = res.has_contact
        if has_contact:
            from .contact import contact

            contact(study_folder, out=folder, figures=figures)
    md = assemble_markdown(folder, name, rows)
    md_path = atomic_write_text(folder / "report.md", md)
    html_path = atomic_write_text(folder / "report.html", markdown_to_html(md, f"tonguepipe report: {name}", folder))
    return md_path, html_path
