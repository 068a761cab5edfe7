"""The one table of checks across keys (config.cross): its keys are the
config's, and each end it records is the side on which its check fails."""

from types import SimpleNamespace

import pytest

from spinup_cli.axes import AXES
from spinup_cli.config import Config
from spinup_cli.config.cross import CROSS_CHECKS, WARNING, WHOLE_CONFIG

#: The tables of the paper's baseline that checks read (campaign and sensitivity are None).
TABLES = [
    name for name in Config.model_fields if hasattr(type(getattr(Config(), name)), "model_fields")
]


def _known(name):
    table, _, key = name.partition(".")
    if not key:
        return name in AXES
    model = getattr(Config(), table, None)
    return model is not None and key in type(model).model_fields


@pytest.mark.parametrize("check", CROSS_CHECKS, ids=lambda c: c.key)
def test_every_key_a_check_reads_is_a_config_key_or_a_landing_axis(check):
    assert all(_known(name) for name in check.ends), check.ends
    assert check.scope in (WHOLE_CONFIG, WARNING) or check.scope in TABLES
    # A check that refuses has a test; a warning's test is the landing itself.
    assert (check.test is None) == (check.scope is WARNING)


def _baseline():
    """The paper's baseline as plain tables, unvalidated: a check takes any value."""
    base = Config()
    return SimpleNamespace(**{t: SimpleNamespace(**dict(getattr(base, t))) for t in TABLES})


def _allows_zero(name):
    table, _, key = name.partition(".")
    field = type(getattr(Config(), table)).model_fields[key]
    return any(getattr(m, "ge", None) == 0 for m in field.metadata)


def _sweep(name, end):
    """Values of ``name`` from 2^10 times away from ``end`` to 2^10 toward it
    (and 0, where the key allows it, at a min end), in that order."""
    table, _, key = name.partition(".")
    start = getattr(getattr(Config(), table), key)
    sign = -1 if end is min else 1
    values = [start * 2.0 ** (sign * k / 2) for k in range(-20, 21)]
    if isinstance(start, int):
        values = list(dict.fromkeys(max(1, round(v)) for v in values))
    elif end is min and _allows_zero(name):
        values.append(0.0)
    return values


def _fails(check, values):
    tables = _baseline()
    for name, value in values.items():
        table, _, key = name.partition(".")
        setattr(getattr(tables, table), key, value)
    return check.test(tables) is not None


REFUSING = [c for c in CROSS_CHECKS if c.scope == WHOLE_CONFIG]


@pytest.mark.parametrize("check", REFUSING, ids=lambda c: c.key)
def test_a_check_is_monotonic_in_each_key_and_fails_at_its_recorded_ends(check):
    ranked = {n: end for n, end in check.ends.items() if end is not None}
    corner = {n: _sweep(n, end)[-1] for n, end in ranked.items()}
    assert _fails(check, corner), f"{check.key} passes with every key at its recorded end"
    assert not _fails(check, {n: _sweep(n, end)[0] for n, end in ranked.items()})
    # Toward its end, each key alone, the others at the baseline or at their
    # ends: once the check fails it keeps failing.
    for name, end in ranked.items():
        for others in ({}, {n: v for n, v in corner.items() if n != name}):
            verdicts = [_fails(check, {**others, name: v}) for v in _sweep(name, end)]
            assert verdicts == sorted(verdicts), (name, others, verdicts)
