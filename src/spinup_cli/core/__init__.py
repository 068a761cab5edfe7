"""The compiled core: the landing's right-hand side and its integrators.

Unit-free numba kernels (hapsira's ``core`` layout) that know nothing of TOML,
pandas or click. :mod:`.types` holds the plain data they take and
:mod:`.outputs` the table of their output columns, both importable without
numba; :mod:`.rhs` and the Dormand-Prince modules compile on import:
:mod:`.tableau`, :mod:`.layout`, :mod:`.stages`, :mod:`.control`,
:mod:`.dense`, :mod:`.events`, and the step loops :mod:`.dopri` (one landing)
and :mod:`.batch` (lanes of landings).

May import: :mod:`spinup_cli.physics`, :mod:`spinup_cli.settings`, numpy,
numba and llvmlite. Nothing above it: a config, a table or a file never
reaches a kernel, only numbers (``make lint`` checks it).
"""
