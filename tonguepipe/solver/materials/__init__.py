"""Material laws of the bundled solver, one module per law (FEBIO.md §3a, §3b).

Reference numpy path (batched, 4th-order tensors): mooney_rivlin, trans_iso, active, neo_hookean, uncoupled,
dispatched by ``response``. The fast path is the numba kernels in ``tonguepipe.solver.kernels``; tests check
one against the other.
"""
