"""Which library reads and writes the label maps of `anatomy import/export` (issue 29): a measurement.

For each candidate that is importable (nibabel for NIfTI, pynrrd for NRRD, SimpleITK for both, when
installed: it is not a dependency), on the phantom's full-resolution label map (434 x 339 x 277 uint8, App.
B's ROI) and its fibre vector image (float32 x 3): the time to import the module (a fresh interpreter), to
write and read the label map gzip-compressed, to read the 3-component float image, and the installed size of
the package folder. Also the whole `anatomy import` of the exported phantom, NIfTI and NRRD.

Run: .venv/bin/python benchmarks/bench_anatomy_io.py [--spacing 0.33]  -> benchmarks/results/anatomy_io.txt
(to include SimpleITK without making it a dependency: pip install --target DIR simpleitk, then
PYTHONPATH=DIR .venv/bin/python benchmarks/bench_anatomy_io.py)
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def folder_size(module: str) -> float:
    spec = importlib.util.find_spec(module)
    if spec is None or spec.origin is None:
        return float("nan")
    root = Path(spec.origin).parent
    return sum(p.stat().st_size for p in root.rglob("*") if p.is_file()) / 2**20


def import_time(module: str) -> float:
    code = f"import time; t = time.perf_counter(); import {module}; print(time.perf_counter() - t)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return float(out.stdout.strip())


def timed(fn):
    t = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--spacing", type=float, default=0.33)
    args = ap.parse_args()
    from tonguepipe.anatomy import image as img
    from tonguepipe.anatomy.exporting import export_anatomy
    from tonguepipe.anatomy.importing import import_anatomy
    from tonguepipe.anatomy.phantom import make_phantom

    anatomy = make_phantom(spacing=args.spacing)
    lines = [f"# benchmarks/bench_anatomy_io.py --spacing {args.spacing}; {platform.processor() or platform.machine()}, "
             f"{os.cpu_count()} cores; load {os.getloadavg()[0]:.2f} at start",
             f"# label map {' x '.join(map(str, anatomy.shape))} uint8; fibre image float32 x 3"]
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        (files, t_export) = timed(lambda: export_anatomy(anatomy, tmp / "nii", "nifti"))
        lines.append(f"anatomy export --format nifti: {t_export:.2f} s")
        (_, t) = timed(lambda: export_anatomy(anatomy, tmp / "nrrd", "nrrd"))
        lines.append(f"anatomy export --format nrrd: {t:.2f} s")
        labels = img.read_image(tmp / "nii" / "labels.nii.gz")
        lines.append("")
        lines.append(f"{'library':10s} {'format':6s} {'import s':>9s} {'size MB':>8s} {'write labels s':>15s} "
                     f"{'read labels s':>14s} {'read fibres s':>14s}")
        # tonguepipe's two readers/writers, each timed where its library is installed
        for module, io_name, library, fmt, ext, folder in (("nibabel", "nifti_io", "nibabel", "NIfTI", ".nii.gz", "nii"),
                                                          ("nrrd", "nrrd_io", "pynrrd", "NRRD", ".nrrd", "nrrd")):
            if not importlib.util.find_spec(module):
                continue
            io = importlib.import_module(f"tonguepipe.anatomy.{io_name}")
            _, tw = timed(lambda io=io, ext=ext: io.write(tmp / f"a{ext}", labels.data, labels.affine))
            _, tr = timed(lambda io=io, ext=ext: io.read(tmp / f"a{ext}"))
            _, tf = timed(lambda io=io, ext=ext, folder=folder: io.read(tmp / folder / f"fibres{ext}"))
            lines.append(f"{library:10s} {fmt:6s} {import_time(module):9.3f} {folder_size(module):8.1f} "
                         f"{tw:15.2f} {tr:14.2f} {tf:14.2f}")
        if importlib.util.find_spec("SimpleITK"):
            import SimpleITK as sitk

            for ext, name in ((".nii.gz", "NIfTI"), (".nrrd", "NRRD")):
                image = sitk.GetImageFromArray(np.ascontiguousarray(labels.data.transpose(2, 1, 0)))
                _, tw = timed(lambda image=image, ext=ext: sitk.WriteImage(image, str(tmp / f"s{ext}"), True))
                _, tr = timed(lambda ext=ext: sitk.GetArrayFromImage(sitk.ReadImage(str(tmp / f"s{ext}"))))
                src = tmp / ("nii" if ext == ".nii.gz" else "nrrd") / f"fibres{ext}"
                _, tf = timed(lambda src=src: sitk.GetArrayFromImage(sitk.ReadImage(str(src))))
                lines.append(f"{'SimpleITK':10s} {name:6s} {import_time('SimpleITK'):9.3f} "
                             f"{folder_size('SimpleITK'):8.1f} {tw:15.2f} {tr:14.2f} {tf:14.2f}")
        else:
            lines.append("SimpleITK  (not installed: see the docstring to include it)")
        lines.append("")
        for fmt, ext in (("nifti", ".nii.gz"), ("nrrd", ".nrrd")):
            d = tmp / ("nii" if fmt == "nifti" else "nrrd")
            _, t = timed(lambda d=d, ext=ext: import_anatomy(d / f"labels{ext}", d / "mapping.toml",
                                                           fibres_path=d / f"fibres{ext}"))
            lines.append(f"anatomy import ({fmt}, with the fibre image): {t:.2f} s")
    lines.append(f"# load {os.getloadavg()[0]:.2f} at the end")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    out = Path(__file__).parent / "results" / "anatomy_io.txt"
    out.write_text(text)


if __name__ == "__main__":
    main()
