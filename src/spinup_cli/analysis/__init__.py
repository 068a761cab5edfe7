"""Analysis of finished files: a summary's statistics and sensitivity indices.

:mod:`.summary` (what ``spinup summarize`` computes), :mod:`.indices`
(Sobol' and Morris from an analysis's rows) and :mod:`.select` (rows by
their axes' values, ``--where``). They read files through
:mod:`spinup_cli.output` and render nothing: :mod:`spinup_cli.markdown` does.

May import: :mod:`spinup_cli.output`, :mod:`spinup_cli.design` (an
analysis's sample), :mod:`spinup_cli.columns`, :mod:`spinup_cli.axes`,
pandas, numpy, scipy and SALib.
"""
