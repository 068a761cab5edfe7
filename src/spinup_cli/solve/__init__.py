"""Solving: a config's parameters as kernel data, points through the kernels, one landing.

:mod:`.model` turns parameter values into the unit-free models of
:mod:`spinup_cli.core.types`; :mod:`.points` solves any set of points and
returns the output columns; :mod:`.kernels` names the six compiled kernels
and loads them; :mod:`.build` builds them once (``spinup compile``);
:mod:`.landing` runs one landing of a config (``run_landing``);
:mod:`.validity` says where a config takes the model past its validity.

May import: :mod:`spinup_cli.core`, :mod:`spinup_cli.physics`,
:mod:`spinup_cli.axes`, :mod:`spinup_cli.columns`, :mod:`spinup_cli.cancel`;
:mod:`spinup_cli.config` only in :mod:`.landing`, :mod:`.build` and
:mod:`.validity`, which read a config or its check table (a config is
otherwise read by attribute, never imported).
"""
