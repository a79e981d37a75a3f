"""Analyses of tongue postures (dissertation §5.2-5.5, §6; docs/design/pipeline.md §5): pure functions on arrays from the store.

Modules: ``subset`` (the decimated surface subset of real mesh nodes), ``pca`` (bases, projections,
ranges), ``regression`` (linear models both ways, adjusted r²), ``nets`` (tanh networks), ``hull`` (box and
convex hull of a sample), ``extremes`` (Table 5.7, range comparisons), ``plots`` (PNG figures), ``tables``
(CSV + Markdown), ``report`` (one page), ``postures`` (a study's ok runs read from its ``results.h5``) and
``commands``: the thin I/O layer over them that writes ``<study>/analysis/``. Heavy libraries are
imported on use.
"""
