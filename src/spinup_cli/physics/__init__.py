"""The landing model of docs/model.md as plain, unit-free scalar formulas.

One module per physics area (pvlib's layout). The functions use only the
``math`` module and scalar arithmetic, so that the same source serves twice:
called directly from Python for derived values at the boundary (``spinup
check`` does not import numba), and compiled by :mod:`spinup_cli.core` into the
integrator's right-hand side. Every parameter is an argument: nothing is read
from module globals, which numba would freeze into its cache. A division by
a parameter is written as a product with its reciprocal (``x * (1.0 / m)``):
compiled loops over lanes then compute the reciprocal once, outside the loop.
"""
