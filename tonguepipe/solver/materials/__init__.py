"""Material laws of the bundled solver, one module per law (docs/design/febio-reference.md §1, §2).

Each module holds the law's numpy reference (batched over points, 4th-order tensors: what the tests verify
by finite differences and objectivity) and, for the laws of the tongue model, the same law at one point as
a numba kernel (``point_*``) beside it. ``point.material`` dispatches the numba laws; their parameters are
one float64 vector with the named slots of ``layout``. ``response`` dispatches the numpy laws.
"""
