"""A picture of a model folder: muscle map and fibre directions on a sagittal cut (matplotlib Agg).

Elements whose centre lies within ``half_thickness_mm`` of the midsagittal plane are drawn as points at
(y, z), coloured by tissue, with their fibre's (y, z) projection as short segments (passive mucosa has
none); a second panel colours the same cut by control; a model whose fibres came partly from a fibre image
(``anatomy import --fibres``) gets a third panel coloured by where each element's fibre came from.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_path
from tonguepipe.errors import InputFileError
from tonguepipe.layout.model import ModelDir

from .properties import TISSUES

COLOURS = {"GG": "#1f77b4", "HG": "#2ca02c", "SG": "#9467bd", "TV": "#17becf", "VR": "#d62728",
           "SL": "#ff7f0e", "IL": "#8c564b", "mucosa": "#c7c7c7"}


def render_model(model_dir: str | Path, out: str | Path, *, half_thickness_mm: float = 1.5, offset_mm: float = 0.0,
                 max_fibres: int = 2500) -> Path:
    """Write the PNG ``out`` for the model folder ``model_dir``; returns its path.

    offset_mm moves the sagittal cut off the midline (e.g. 10 mm to see the TV/VR laminae, Fig. 4.7).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    md = ModelDir.read(model_dir)
    model = md.info
    npz = md.files.assignment
    if not npz.is_file():
        raise InputFileError(f"{npz}: the model folder has no per-element assignment file")
    a = np.load(npz)
    c, tissue, fibre, control = a["centres"], a["tissue"], a["fibre"], a["control"]
    x_mid = float(model.get("midsagittal_x_mm", np.median(c[:, 0]))) + offset_mm
    cut = np.abs(c[:, 0] - x_mid) <= half_thickness_mm
    if not cut.any():
        raise InputFileError(f"{model_dir}: no element centre within {half_thickness_mm} mm of x = {x_mid:.2f} mm")
    source = a["fibre_source"] if "fibre_source" in a.files else None
    from_image = source is not None and bool((source == 1).any())  # 1: "fibre image" (core.FIBRE_SOURCES)
    fig, axes = plt.subplots(1, 3 if from_image else 2, figsize=(19.5 if from_image else 13, 5.6), dpi=110)
    ax = axes[0]
    for t, name in enumerate(TISSUES):
        sel = cut & (tissue == t)
        if sel.any():
            ax.scatter(c[sel, 1], c[sel, 2], s=5, c=COLOURS[name], label=f"{name} ({int((tissue == t).sum())})", linewidths=0)
    muscle = np.flatnonzero(cut & (tissue != TISSUES.index("mucosa")))
    if muscle.size > max_fibres:
        muscle = muscle[np.linspace(0, muscle.size - 1, max_fibres).astype(int)]
    seg = 0.9 * fibre[muscle][:, 1:]
    ax.quiver(c[muscle, 1], c[muscle, 2], seg[:, 0], seg[:, 1], angles="xy", scale_units="xy", scale=1.0,
              headwidth=0, headlength=0, headaxislength=0, pivot="middle", width=0.0016, color="k", alpha=0.7)
    ax.set_title(f"tissue and fibres (y-z projection), |x - {x_mid:.2f}| <= {half_thickness_mm} mm")
    ax.legend(fontsize=7, markerscale=2.5, loc="lower left")
    ax2 = axes[1]
    names = model["controls"]
    cmap = plt.get_cmap("tab20", max(len(names), 1))
    for k, name in enumerate(names):
        sel = cut & (control == k)
        if sel.any():
            ax2.scatter(c[sel, 1], c[sel, 2], s=5, color=cmap(k), label=name, linewidths=0)
    sel = cut & (control < 0)
    ax2.scatter(c[sel, 1], c[sel, 2], s=5, c=COLOURS["mucosa"], label="mucosa", linewidths=0)
    ax2.set_title(f"controls of scheme {model['scheme']}")
    ax2.legend(fontsize=7, markerscale=2.5, loc="lower left", ncol=2)
    if from_image:
        from .core import FIBRE_SOURCES

        ax3 = axes[2]
        for k, name in enumerate(FIBRE_SOURCES):
            sel = cut & (source == k)
            if sel.any():
                ax3.scatter(c[sel, 1], c[sel, 2], s=5, color=plt.get_cmap("Set1")(k), linewidths=0,
                            label=f"{name} ({int((source == k).sum())})")
        ax3.set_title("where each element's fibre came from")
        ax3.legend(fontsize=7, markerscale=2.5, loc="lower left")
    for a_ in axes:
        a_.set_aspect("equal")
        a_.set_xlabel("y (mm, anterior +)")
        a_.set_ylabel("z (mm, superior +)")
    fig.suptitle(f"{model['n_el']} elements, {model['n_nodes']} nodes; sagittal cut at x = {x_mid:.2f} mm"
                 + (" (midline)" if offset_mm == 0 else f" (midline {offset_mm:+g} mm)"))
    fig.tight_layout()
    out = Path(out)
    with atomic_path(out) as tmp:
        fig.savefig(tmp, format="png", bbox_inches="tight")
    plt.close(fig)
    return out
