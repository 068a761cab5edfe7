"""The right-hand side's cost per evaluation, read from the compiled loop over lanes."""

import platform
import re

import numpy as np
import pytest

from spinup_cli.config import parse_config
from spinup_cli.core._jit import jit
from spinup_cli.core.dopri import evaluate_lanes
from spinup_cli.core.rhs import ONE_MASS, STATE_SIZE
from spinup_cli.landing import Problem


@jit
def evaluate(S, speeds, p, out, obs):
    evaluate_lanes(S, speeds, p, out, False, obs, 0, S.shape[1], ONE_MASS)


@pytest.mark.skipif(
    not platform.machine().lower().startswith(("x86", "amd64")), reason="x86 instruction names"
)
def test_the_vectorised_evaluation_divides_once_and_takes_one_square_root():
    # The divider is the slowest unit of a vector core, and with AVX-512 it
    # bounds the evaluation: eq. 14's division by the Stribeck curve absorbs
    # the exponential's (friction.stribeck_fraction), and the slip ratio
    # multiplies by the speed's reciprocal, taken once a landing. Eq. 13's
    # square root is the one other operation of the divider.
    p = Problem.from_config(parse_config("")).model
    lanes = 64
    S = np.ones((STATE_SIZE, lanes))
    speeds = np.vstack([np.full(lanes, 75.6), np.full(lanes, 1.0 / 75.6)])
    out, obs = np.empty((STATE_SIZE, lanes)), np.empty((3, lanes))
    evaluate(S, speeds, p, out, obs)
    assembly = "\n".join(evaluate.inspect_asm().values())
    packed = r"\s(v?{}pd)\s+%[yz]mm"  # a vector instruction on 4 or 8 lanes
    divisions = len(re.findall(packed.format("div"), assembly))
    roots = len(re.findall(packed.format("sqrt"), assembly))
    assert roots > 0, "the loop over lanes did not vectorise"
    assert divisions == roots
