"""One Markdown and one HTML page from the tables and figures under ``<study>/analysis/``.

Sections appear in the dissertation's order (PCA, projection, regressions, networks, range, extremes);
a section whose files are absent is skipped. The HTML is self-contained apart from the PNGs next to it
and needs no Markdown package: the only Markdown written by the analyses is headings, tables,
paragraphs and images, which :func:`markdown_to_html` converts.
"""

from __future__ import annotations

import html
import re
from pathlib import Path

from tonguepipe.errors import AnalysisError

from .tables import atomic_write_text

#: (section title, Markdown tables, figures) in report order.
SECTIONS = [
    ("Principal components (§5.2)", ["pca_variance", "pca_ranges"],
     ["pca_pareto.png", "pca_ranges.png"] + [f"pca_postures_p{i}.png" for i in range(1, 21)]),
    ("Projection onto the basis (§5.2.5)", ["pca_projection"], ["pca_projection_pareto.png"]),
    ("Linear regressions (§5.3, Tables 5.1-5.5)", ["regress_forward", "regress_backward", "regress_coefficients"],
     ["regress_coef_p1.png", "regress_coef_p2.png", "regress_coef_p3.png"]),
    ("Neural networks (§5.3, Tables 5.3, 5.6)", ["nets_forward", "nets_backward"], ["nets_forward.png", "nets_backward.png"]),
    ("Range of the sample (§5.4)", ["hull_box", "hull_membership"], ["hull_p1p2.png"]),
    ("Extremes and range comparisons (Table 5.7, Figs. 6.35, 6.61)", ["extremes", "extremes_ranges"],
     ["extremes_ranges.png"]),
]


def assemble_markdown(folder: Path, study: str) -> str:
    """The report's Markdown from whatever the analyses left in ``folder``."""
    parts = [f"# Analyses of {study}\n"]
    for title, tables, figures in SECTIONS:
        body = [(folder / f"{t}.md").read_text(encoding="utf-8") for t in tables if (folder / f"{t}.md").is_file()]
        body += [f"![{f[:-4]}]({f})\n" for f in figures if (folder / f).is_file()]
        if body:
            parts.append(f"## {title}\n")
            parts.extend(body)
    return "\n".join(parts)


def _inline(text: str) -> str:
    return html.escape(text)


def markdown_to_html(md: str, title: str = "tonguepipe report") -> str:
    """Headings, pipe tables, images and paragraphs -> an HTML page."""
    out = [f"<!doctype html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>",
           "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}"
           "td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}img{max-width:100%}</style></head><body>"]
    lines = md.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if m := re.match(r"^(#{1,6})\s+(.*)", line):
            n = len(m.group(1))
            out.append(f"<h{n}>{_inline(m.group(2))}</h{n}>")
        elif m := re.match(r"^!\[(.*?)\]\((.*?)\)", line):
            out.append(f"<p><img alt='{html.escape(m.group(1))}' src='{html.escape(m.group(2))}'></p>")
        elif line.startswith("|"):
            rows = []
            while i < len(lines) and lines[i].startswith("|"):
                rows.append([c.strip() for c in lines[i].strip().strip("|").split("|")])
                i += 1
            out.append("<table>")
            out.append("<tr>" + "".join(f"<th>{_inline(c)}</th>" for c in rows[0]) + "</tr>")
            for r in rows[2:]:
                out.append("<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>")
            out.append("</table>")
            continue
        elif line.strip():
            out.append(f"<p>{_inline(line)}</p>")
        i += 1
    out.append("</body></html>")
    return "\n".join(out) + "\n"


def build_report(study, *, out=None) -> tuple[Path, Path]:
    """Write ``report.md`` and ``report.html`` into the study's analysis folder (or ``out``)."""
    from tonguepipe.config import study_path

    folder = Path(out) if out is not None else study_path(study) / "analysis"
    if not folder.is_dir():
        raise AnalysisError(f"{study}: no analysis folder at {folder}; run `tonguepipe analyse pca {study}` first")
    name = Path(str(study)).name
    md = assemble_markdown(folder, name)
    if md.count("\n## ") == 0:
        raise AnalysisError(f"{folder}: no analysis tables to report; run the analyses first")
    md_path = atomic_write_text(folder / "report.md", md)
    html_path = atomic_write_text(folder / "report.html", markdown_to_html(md, f"Analyses of {name}"))
    return md_path, html_path
