"""Figures of the analyses, as PNG files (matplotlib, Agg backend; nothing is shown on screen).

Each function takes arrays and a path, writes the PNG atomically and returns the path.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from tonguepipe.atomic import atomic_path

#: View directions (elev, azim) in the mesh frame (x left-right, y anterior +, z superior +).
VIEWS = {"right": (0.0, 0.0), "front": (0.0, 90.0), "top": (90.0, -90.0)}


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: str | os.PathLike) -> Path:
    """Write a figure to ``path`` through a temp file in the same folder, then close it."""
    path = Path(path)
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=110, bbox_inches="tight", format="png")
    finally:
        _plt().close(fig)
    return path


def pareto(explained: np.ndarray, path, *, title: str, n_show: int = 20, threshold: float = 0.99) -> Path:
    """Pareto diagram (Figs. 5.5, 5.20): bars = % variance per component, line = cumulative %."""
    plt = _plt()
    e = 100.0 * np.asarray(explained, float)[:n_show]
    cum = 100.0 * np.cumsum(np.asarray(explained, float))[:n_show]
    k = np.arange(1, e.size + 1)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.bar(k, e, color="tab:blue", label="per component")
    ax.plot(k, cum, "o-", color="tab:red", label="cumulative")
    ax.axhline(100 * threshold, color="grey", ls=":", lw=1, label=f"{100 * threshold:g} %")
    ax.set_xlabel("component")
    ax.set_ylabel("variance explained (%)")
    ax.set_ylim(0, 102)
    ax.set_xticks(k)
    ax.set_title(title)
    ax.legend(loc="center right")
    return _save(fig, path)


def ranges(named_ranges: dict[str, np.ndarray], path, *, title: str, normalise_by: str | None = None) -> Path:
    """Parameter ranges side by side (Figs. 5.36, 6.35, 6.61). Each value: (2, k) minima and maxima.

    normalise_by: name of the set whose range maps to [−1, 1] (others shown relative to it).
    """
    plt = _plt()
    names = list(named_ranges)
    k = next(iter(named_ranges.values())).shape[1]
    fig, ax = plt.subplots(figsize=(max(6, 1.1 * k), 4))
    ref = named_ranges.get(normalise_by) if normalise_by else None
    width = 0.7 / max(1, len(names))
    for i, name in enumerate(names):
        r = np.asarray(named_ranges[name], float)
        if ref is not None:
            c, h = ref.mean(axis=0), np.where(np.ptp(ref, axis=0) > 0, np.ptp(ref, axis=0) / 2, 1.0)
            r = (r - c) / h
        x = np.arange(1, k + 1) + (i - (len(names) - 1) / 2) * width
        ax.vlines(x, r[0], r[1], lw=4, color=f"C{i}", label=name)
        ax.plot(x, r[0], "_", color=f"C{i}", ms=10)
        ax.plot(x, r[1], "_", color=f"C{i}", ms=10)
    ax.set_xticks(np.arange(1, k + 1), [f"p{j}" for j in range(1, k + 1)])
    ax.set_ylabel("parameter value" + (f" (scaled to {normalise_by})" if ref is not None else " (mm)"))
    ax.axhline(0, color="grey", lw=0.5)
    ax.set_title(title)
    ax.legend()
    return _save(fig, path)


def postures(coords: list[np.ndarray], faces: np.ndarray, labels: list[str], path, *, title: str) -> Path:
    """Surface postures rendered from the right, front and top: one row per posture.

    coords: list of (n_sub, 3) mm; faces: (n_faces, 3) local indices into each.
    """
    plt = _plt()
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    allp = np.vstack(coords)
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    light = np.array([0.3, 0.5, 0.8]) / np.linalg.norm([0.3, 0.5, 0.8])
    fig = plt.figure(figsize=(9, 3 * len(coords)))
    for r, (P, lab) in enumerate(zip(coords, labels, strict=True)):
        tri = P[faces]
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
        shade = 0.35 + 0.65 * np.abs(n @ light)
        colours = np.column_stack([0.85 * shade, 0.45 * shade, 0.45 * shade, np.ones_like(shade)])
        for c, (view, (elev, azim)) in enumerate(VIEWS.items()):
            ax = fig.add_subplot(len(coords), 3, 3 * r + c + 1, projection="3d")
            ax.add_collection3d(Poly3DCollection(tri, facecolors=colours, edgecolors="none"))
            ax.set_xlim(lo[0], hi[0])
            ax.set_ylim(lo[1], hi[1])
            ax.set_zlim(lo[2], hi[2])
            ax.set_box_aspect(np.maximum(hi - lo, 1e-9))
            ax.view_init(elev=elev, azim=azim)
            ax.set_axis_off()
            ax.set_title(f"{lab}: {view}", fontsize=9)
    fig.suptitle(title)
    return _save(fig, path)


def hull2d(P: np.ndarray, path, *, title: str, others: dict[str, np.ndarray] | None = None) -> Path:
    """Fig. 5.39: p1 against p2 of a sample, its min/max box (dashed blue) and convex hull (red);
    ``others`` adds further samples' hulls (the first in green)."""
    from scipy.spatial import ConvexHull

    plt = _plt()
    P = np.asarray(P, float)[:, :2]
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.plot(P[:, 0], P[:, 1], ".", color="k", ms=3, label="sample")
    lo, hi = P.min(axis=0), P.max(axis=0)
    ax.plot([lo[0], hi[0], hi[0], lo[0], lo[0]], [lo[1], lo[1], hi[1], hi[1], lo[1]], "--", color="tab:blue",
            label="min/max box")
    colours = ["tab:green", "tab:purple", "tab:orange"]
    for i, (name, Q) in enumerate({"hull": P, **{k: np.asarray(v, float)[:, :2] for k, v in (others or {}).items()}}.items()):
        if Q.shape[0] < 3:
            continue
        h = ConvexHull(Q)
        cyc = np.r_[h.vertices, h.vertices[0]]
        ax.plot(Q[cyc, 0], Q[cyc, 1], "-", color="tab:red" if i == 0 else colours[(i - 1) % 3],
                label="convex hull" if i == 0 else f"hull of {name}")
    ax.set_xlabel("p1 (mm)")
    ax.set_ylabel("p2 (mm)")
    ax.set_title(title)
    ax.legend(fontsize=8)
    return _save(fig, path)


def predicted_vs_target(sets: dict[str, tuple[np.ndarray, np.ndarray]], names: list[str], path, *, title: str) -> Path:
    """Figs. 5.37-5.38: predicted (ordinate) against target (abscissa), one panel per output."""
    plt = _plt()
    q = len(names)
    cols = min(4, q)
    rows = int(np.ceil(q / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 3 * rows), squeeze=False)
    for j, name in enumerate(names):
        ax = axes[j // cols][j % cols]
        lo, hi = np.inf, -np.inf
        for i, (set_name, (T, Y)) in enumerate(sets.items()):
            ax.plot(T[:, j], Y[:, j], ".", ms=3, color=f"C{i}", label=set_name)
            lo, hi = min(lo, T[:, j].min(), Y[:, j].min()), max(hi, T[:, j].max(), Y[:, j].max())
        ax.plot([lo, hi], [lo, hi], "-", color="grey", lw=0.8)
        ax.set_title(name, fontsize=9)
        if j == 0:
            ax.legend(fontsize=7)
    for j in range(q, rows * cols):
        axes[j // cols][j % cols].set_axis_off()
    fig.supxlabel("target")
    fig.supylabel("predicted")
    fig.suptitle(title)
    return _save(fig, path)


def coefficients(named_coefs: dict[str, np.ndarray], controls: list[str], param: str, path, *, title: str) -> Path:
    """Figs. 6.149-6.151: regression coefficient of each control on one scaled parameter, per study."""
    plt = _plt()
    names = list(named_coefs)
    x = np.arange(len(controls))
    w = 0.8 / max(1, len(names))
    fig, ax = plt.subplots(figsize=(max(6, 0.8 * len(controls)), 4))
    for i, name in enumerate(names):
        ax.bar(x + (i - (len(names) - 1) / 2) * w, named_coefs[name], width=w, label=name, color=f"C{i}")
    ax.axhline(0, color="grey", lw=0.6)
    ax.set_xticks(x, controls, rotation=45 if len(controls) > 8 else 0)
    ax.set_ylabel(f"coefficient on {param} (per MPa, {param} scaled to [-1, 1])")
    ax.set_title(title)
    ax.legend()
    return _save(fig, path)


#: Cutting planes of the posture outlines: (title, plane normal axis, screen axes, screen labels).
SECTIONS = (("mid-sagittal", 0, (1, 2), ("y anterior (mm)", "z superior (mm)")),
            ("coronal", 1, (0, 2), ("x (mm)", "z superior (mm)")))


def posture_sections(rest: np.ndarray, modes: list[tuple[str, np.ndarray, np.ndarray]], faces: np.ndarray, path,
                     *, planes: tuple[float, float], title: str) -> Path:
    """Overlaid outlines of postures cut by the mid-sagittal plane x = planes[0] and the coronal plane
    y = planes[1]: per row the rest shape (black) and a component's −2σ (thin) and +2σ (thick) postures,
    coloured by the displacement from rest |u| (mm) with one colour bar.

    rest: (n, 3) mm; modes: [(label, minus (n, 3), plus (n, 3))]; faces: (m, 3) surface triangles.
    """
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D

    from .sections import plane_section

    plt = _plt()
    mags = [np.linalg.norm(P - rest, axis=1) for _, lo, hi in modes for P in (lo, hi)]
    vmax = max(float(max((m.max() for m in mags), default=0.0)), 1e-9)
    norm = plt.Normalize(0.0, vmax)
    cmap = plt.get_cmap("viridis")
    allp = np.vstack([rest] + [P for _, lo, hi in modes for P in (lo, hi)])
    fig, axes = plt.subplots(len(modes), 2, figsize=(9.5, 2.7 * len(modes) + 0.6), squeeze=False,
                             gridspec_kw={"width_ratios": [np.ptp(allp[:, 1]), np.ptp(allp[:, 0])]})
    for r, (label, lo, hi) in enumerate(modes):
        for c, (name, axis, (sx, sy), (xl, yl)) in enumerate(SECTIONS):
            ax = axes[r][c]
            seg, _ = plane_section(rest, faces, axis, planes[c])
            ax.add_collection(LineCollection(seg[:, :, [sx, sy]], colors="k", linewidths=0.9))
            for P, width in ((lo, 1.0), (hi, 2.4)):   # per-segment dashes would not show: width tells them apart
                seg, val = plane_section(P, faces, axis, planes[c], np.linalg.norm(P - rest, axis=1))
                lc = LineCollection(seg[:, :, [sx, sy]], cmap=cmap, norm=norm, linewidths=width)
                lc.set_array(val.mean(axis=1))
                ax.add_collection(lc)
            ax.set_xlim(allp[:, sx].min() - 2, allp[:, sx].max() + 2)
            ax.set_ylim(allp[:, sy].min() - 2, allp[:, sy].max() + 2)
            ax.set_aspect("equal")
            ax.tick_params(labelsize=7)
            ax.grid(True, lw=0.3, alpha=0.5)
            if r == len(modes) - 1:
                ax.set_xlabel(xl, fontsize=8)
            ax.set_ylabel(yl, fontsize=8)
            ax.set_title(f"{label}: {name} (at {'xy'[c]} = {planes[c]:.1f} mm)", fontsize=9)
    handles = [Line2D([], [], color="k", lw=0.9, label="rest"),
               Line2D([], [], color="grey", lw=1.0, label="−2σ"),
               Line2D([], [], color="grey", lw=2.4, label="+2σ")]
    fig.legend(handles=handles, loc="upper right", ncol=3, fontsize=8)
    fig.suptitle(title, x=0.02, ha="left")
    fig.tight_layout(rect=(0, 0, 0.9, 0.985))
    cax = fig.add_axes((0.92, 0.15, 0.018, 0.7))
    fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), cax=cax, label="|u| from rest (mm)")
    return _save(fig, path)


def deformed_surfaces(points: np.ndarray, faces: np.ndarray, displacements: list[np.ndarray | None],
                      labels: list[str], path, *, title: str, cols: int = 4) -> Path:
    """Tongues seen from the right (anterior to the right), one panel each, coloured by |u| (mm) with one
    colour bar; a None displacement draws the rest shape in grey. faces: outward boundary triangles."""
    from tonguepipe.mesh.render import draw_surface

    plt = _plt()
    P0 = np.asarray(points, float)
    mags = [np.linalg.norm(u, axis=1) for u in displacements if u is not None]
    vmax = max(float(max((m.max() for m in mags), default=0.0)), 1e-9)
    norm = plt.Normalize(0.0, vmax)
    cmap = plt.get_cmap("viridis")
    shapes = [P0 if u is None else P0 + u for u in displacements]
    allp = np.vstack(shapes)
    rows = int(np.ceil(len(shapes) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(3.3 * cols, 2.9 * rows + 0.5), squeeze=False)
    for k, ax in enumerate(axes.ravel()):
        ax.set_axis_off()
        if k >= len(shapes):
            continue
        u = displacements[k]
        rgb = (np.full((len(faces), 3), 0.8) if u is None
               else cmap(norm(np.linalg.norm(u, axis=1)[faces].mean(axis=1)))[:, :3])
        ax.set_xlim(allp[:, 1].min() - 2, allp[:, 1].max() + 2)
        ax.set_ylim(allp[:, 2].min() - 2, allp[:, 2].max() + 2)
        draw_surface(ax, shapes[k], faces, "right", rgb)
        peak = "" if u is None else f", peak |u| {np.linalg.norm(u, axis=1).max():.1f} mm"
        ax.set_title(labels[k] + peak, fontsize=9)
    fig.suptitle(title, x=0.02, ha="left")
    fig.tight_layout(rect=(0, 0, 0.91, 0.97))
    cax = fig.add_axes((0.93, 0.15, 0.015, 0.7))
    fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), cax=cax, label="|u| (mm)")
    return _save(fig, path)
