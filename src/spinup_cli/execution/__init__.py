"""Execution: chunks of points solved over local worker processes or a Dask cluster.

:mod:`.chunks` cuts a design into chunks; :mod:`.local` runs them on local
processes; :mod:`.cluster` runs the same chunks on Dask; :mod:`.progress` is the meter
a sweep is handed; :mod:`.interface` the two interfaces a sweep takes,
:class:`~.interface.Backend` and :class:`~.interface.ProgressMeter`. Chunk
boundaries depend on the design alone, so results are the same to the bit
for any number of workers.

May import: :mod:`spinup_cli.solve` (points and kernels),
:mod:`spinup_cli.core`, :mod:`spinup_cli.cancel`, numpy, and Dask where a
cluster is used. Never the config, pydantic, pandas or pyarrow: a worker
stays small (``make lint`` checks it).
"""
