"""The compiled core: the landing's right-hand side and its integrators.

Unit-free numba kernels (hapsira's ``core`` layout) that know nothing of TOML,
pandas or click. :mod:`.types` holds the plain data they take and is importable
without numba; :mod:`.rhs` and :mod:`.dopri` compile on import.
"""
