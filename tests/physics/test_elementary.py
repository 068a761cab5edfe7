"""physics.elementary.exp against libm, in Python and in compiled code."""

import math

import numba
import numpy as np
import pytest

import spinup_cli.core._jit  # noqa: F401 - registers the compiled power of two
from spinup_cli.physics import elementary


@numba.njit(error_model="numpy")
def compiled_exp(x, out):
    for i in range(x.shape[0]):
        out[i] = elementary.exp(x[i])


def libm_exp(x):
    with np.errstate(over="ignore"):
        return np.array([math.exp(v) if v < 709.79 else np.exp(v) for v in x])


def ulps(a, b):
    return np.abs(a - b) / np.spacing(np.abs(b))


@pytest.fixture(scope="module")
def samples():
    rng = np.random.default_rng(7)
    return np.concatenate(
        [
            rng.uniform(-708.0, 709.0, 100_000),  # every normal result
            rng.uniform(-5.0, 0.0, 100_000),  # what eq. 13 asks: -sqrt(|v_r| / v_s)
            np.linspace(-2.0, 2.0, 4001),
        ]
    )


def test_within_one_ulp_of_libm(samples):
    reference = libm_exp(samples)
    out = np.empty_like(samples)
    compiled_exp(samples, out)
    python = np.array([elementary.exp(float(v)) for v in samples])
    assert ulps(out, reference).max() <= 1.0
    assert ulps(python, reference).max() <= 1.0
    # The same arithmetic in both: Python and compiled agree to the bit.
    assert np.array_equal(out, python)


SPECIAL = [0.0, -0.0, 1.0, 709.78, 709.79, 710.0, 1e6, -745.13, -745.14, -746.0, -1e6]


def test_limits_and_special_values():
    x = np.array(SPECIAL + [np.inf, -np.inf, np.nan, 5e-324, -5e-324])
    out = np.empty_like(x)
    compiled_exp(x, out)
    for value, got in zip(x, out, strict=True):
        with np.errstate(over="ignore"):
            expected = np.exp(value)
        py = elementary.exp(float(value))
        for result in (got, py):
            if np.isfinite(expected) and expected > 0.0:
                assert ulps(np.array([result]), np.array([expected]))[0] <= 1.0, value
            else:  # inf, 0 and NaN exactly
                assert result == expected or (np.isnan(result) and np.isnan(expected)), value
    assert out[0] == 1.0 and elementary.exp(0.0) == 1.0  # exactly


def test_subnormal_results_within_one_subnormal_step():
    x = np.linspace(-745.0, -708.5, 2001)
    out = np.empty_like(x)
    compiled_exp(x, out)
    assert np.abs(out - np.exp(x)).max() <= 2 * 5e-324 + 1e-16 * np.exp(x).max()


def test_overflow_and_underflow_thresholds_as_libm():
    """No select guards the limits: the clamp to [-746, 710] must get them right."""
    x = np.concatenate([np.linspace(709.0, 712.0, 30001), np.linspace(-747.0, -744.0, 30001)])
    out = np.empty_like(x)
    compiled_exp(x, out)
    with np.errstate(over="ignore"):
        expected = np.exp(x)
    assert np.array_equal(np.isinf(out), np.isinf(expected))
    assert np.array_equal(out == 0.0, expected == 0.0)
    normal = np.isfinite(expected) & (expected > 1e-300)
    assert ulps(out[normal], expected[normal]).max() <= 1.0


@pytest.mark.skipif(
    not __import__("platform").machine().lower().startswith(("x86", "amd64")),
    reason="x86 instruction names",
)
def test_the_compiled_loop_converts_no_float_to_an_integer(samples):
    # Without AVX-512 such a conversion has no vector instruction: LLVM then
    # takes the loop's lanes one at a time (70 % of the right-hand side's cost
    # on an AVX2 CPU), so exp keeps its exponent a float.
    compiled_exp(samples, np.empty_like(samples))
    assembly = "\n".join(compiled_exp.inspect_asm().values())
    for conversion in ("cvttsd2si", "cvtsd2si", "cvttpd2dq", "cvtpd2dq", "cvttpd2qq"):
        assert conversion not in assembly, conversion
    assert "vroundpd" in assembly or "vrndscalepd" in assembly  # the floor, vectorised
