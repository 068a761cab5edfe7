"""spinup: an airliner's main-gear wheel at touchdown and the wear of its spin-up skid.

The Python API beside the command line; the heavy modules load on first use so
that ``import spinup_cli`` (and ``spinup --help``) stays cheap.
"""

# The one place the version is written: pyproject.toml reads it from here.
# (importlib.metadata would cost every process, each worker included, 20 ms.)
__version__ = "0.1.0"

__all__ = ["__version__", "load_config", "run_landing", "sweep"]


def __getattr__(name):
    if name == "load_config":
        from .config import load_config

        return load_config
    if name == "run_landing":
        from .landing import run_landing

        return run_landing
    if name == "sweep":
        from .sweep import sweep

        return sweep
    raise AttributeError(name)
