"""The figures of the mesh validation, one PNG per criterion, against node count (log axis), as Figs. 4.10,
4.11, 4.13 and 4.14 of the dissertation; the selected mesh is marked, and Fig. 4.11's panel shades the
§4.8 tolerance band around the finest mesh. matplotlib with the Agg backend.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_path

from .criteria import TOLERANCES

FIGURES = {
    "sl_volume": "meshval-sl-volume.png",
    "tip": "meshval-tip-displacement.png",
    "stress": "meshval-tip-stress.png",
    "box": "meshval-box-volume.png",
}
LEVEL_STYLE = {"full": ("0.350 MPa", "-o"), "half": ("0.175 MPa", "--s")}


def _save(fig, path: Path) -> Path:
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120, format="png")
    import matplotlib.pyplot as plt

    plt.close(fig)
    return path


def _finished(result: dict) -> list[dict]:
    return sorted((r for r in result["rows"] if "nodes" in r), key=lambda r: r["nodes"])


def _mark_selected(ax, rows: list[dict]) -> None:
    for r in rows:
        if r.get("selected"):
            ax.axvline(r["nodes"], color="0.6", lw=1, ls=":")
            ax.annotate("selected", (r["nodes"], 1.0), xycoords=("data", "axes fraction"), xytext=(3, -12),
                        textcoords="offset points", fontsize=8, color="0.4")


def plot_mesh_validation(result: dict, out: str | Path) -> dict[str, Path]:
    """Write the four figures into ``out``; returns {name: path}."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out)
    rows = _finished(result)
    n = np.array([r["nodes"] for r in rows], dtype=float)
    paths: dict[str, Path] = {}

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(n, [r["sl_volume_mm3"] / 1000.0 for r in rows], "-o")
    ax.set(xscale="log", xlabel="nodes", ylabel="SL volume (cm³)", title="Volume of superior longitudinalis (Fig. 4.10)")
    _mark_selected(ax, rows)
    fig.tight_layout()
    paths["sl_volume"] = _save(fig, out / FIGURES["sl_volume"])

    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    for level, (label, style) in LEVEL_STYLE.items():
        have = [(r["nodes"], r[level]["tip_u"]) for r in rows if "tip_u" in r.get(level, {})]
        if not have:
            continue
        nn = np.array([h[0] for h in have], float)
        u = np.array([h[1] for h in have])
        for k, ax in enumerate(axes):
            line = ax.plot(nn, u[:, k], style, label=label)[0]
            ref, tol = u[np.argmax(nn), k], TOLERANCES[level][k]
            ax.axhspan(ref - tol, ref + tol, color=line.get_color(), alpha=0.12)
    for k, ax in enumerate(axes):
        ax.set(xscale="log", xlabel="nodes", ylabel=f"u{'xyz'[k]} (mm)", title=f"front-most node, {'xyz'[k]}")
        _mark_selected(ax, rows)
    axes[0].legend(fontsize=8)
    fig.suptitle("Displacement of the front-most node under SL (Fig. 4.11); bands: §4.8 tolerance about the finest mesh")
    fig.tight_layout()
    paths["tip"] = _save(fig, out / FIGURES["tip"])

    fig, ax = plt.subplots(figsize=(6, 4))
    for level, (label, style) in LEVEL_STYLE.items():
        have = [(r["nodes"], r[level].get("box_vm_mean", np.nan)) for r in rows if level in r]
        if have:
            ax.plot([h[0] for h in have], [h[1] for h in have], style, label=label)
    ax.set(xscale="log", xlabel="nodes", ylabel="mean von Mises (MPa)", title="Stress in the tip region (Fig. 4.13)")
    ax.legend(fontsize=8)
    _mark_selected(ax, rows)
    fig.tight_layout()
    paths["stress"] = _save(fig, out / FIGURES["stress"])

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(n, [r["box_volume_mm3"] for r in rows], "-o")
    ax.set(xscale="log", xlabel="nodes", ylabel="volume (mm³)", title="Volume of the tip region (Fig. 4.14)")
    _mark_selected(ax, rows)
    fig.tight_layout()
    paths["box"] = _save(fig, out / FIGURES["box"])
    return paths
