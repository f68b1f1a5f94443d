"""The toolkit's seed walker against an independent implementation (independent_biped.py):
the same step from the same section state, the Table I gait a fixed point of the other map,
the same multipliers, and the specific resistance tan(phi) on both sides."""

import math

import numpy as np
import pytest

import gaitcont
from independent_biped import Biped, step_map

# The independent map at rtol 1e-13 reproduces its own step to about 4e-13 (tightening to
# 1e-14 moves the step time by 4e-13); the toolkit at rtol 1e-13 likewise, and its fixed point
# is solved to a residual of 1e-12. Measured agreement: section states 3e-13, step times
# 2e-13, step lengths 9e-14, the fixed point mapped to itself 3e-14.
AGREE = 2e-12
TIGHT = dict(rtol=1e-13, atol=1e-14)


@pytest.fixture(scope="module")
def table1_gait():
    return gaitcont.gait(rtol=1e-13, atol=1e-14, floquet="exact", trajectory=False)


def toolkit_step(z):
    w = gaitcont.simulate(initial=list(z), steps=1, rtol=1e-13, atol=1e-14, trajectory=False)
    assert w.completed, w.messages
    return w


@pytest.mark.parametrize("start", ["fixed_point", (-0.24, 0.80, 0.75), (-0.28, 0.95, 0.60)])
def test_one_step_agrees(table1_gait, start):
    z = np.array(table1_gait.fixed_point if start == "fixed_point" else start)
    mine = step_map(Biped(), z, **TIGHT)
    w = toolkit_step(z)
    assert np.max(np.abs(mine["z"] - w.z_after[0])) < AGREE
    assert abs(mine["T"] - w.steps["period"][0]) < AGREE
    assert abs(mine["dXg"] - w.steps["step_length"][0]) < AGREE
    assert abs(mine["work"] - w.steps["input_work"][0]) < AGREE
    # The invariant of Eq. 41 along the independent stance: its integration's accuracy.
    assert mine["inv_drift"] < 1e-11


def test_the_table1_gait_is_a_fixed_point_of_the_independent_map(table1_gait):
    bp = Biped()
    z = np.array(table1_gait.fixed_point)
    r = step_map(bp, z, **TIGHT)
    assert np.max(np.abs(r["z"] - z)) < AGREE
    # Specific resistance = tan(phi) (Eq. 24 with the UVPDW energy balance): on both sides.
    sr = r["work"] / (bp.M * bp.g * r["dXg"])
    assert abs(sr - math.tan(bp.phi)) < 1e-12
    assert abs(table1_gait.specific_resistance - math.tan(bp.phi)) < 1e-12
    # The multipliers from fourth-order central differences of the independent map (step
    # 3e-5, truncation about h^4 f^(5) / 30) against the toolkit's exact ones (variational
    # equations and saltation). Measured: 2.4e-11. The integrations' errors are smooth in z
    # here (the neighbouring starts take the same step sequences), else they could reach
    # 1e-13 / h = 3e-9; second-order differences with step 1e-5 are off by 1e-8.
    h = 3e-5
    F = lambda x: step_map(bp, x, **TIGHT)["z"]  # noqa: E731
    J = np.zeros((3, 3))
    for i in range(3):
        e = np.zeros(3)
        e[i] = h
        J[:, i] = (-F(z + 2 * e) + 8 * F(z + e) - 8 * F(z - e) + F(z - 2 * e)) / (12 * h)
    mine = np.sort_complex(np.linalg.eigvals(J))
    theirs = np.sort_complex(np.asarray(table1_gait.multipliers))
    assert np.max(np.abs(mine - theirs)) < 2e-10, (mine, theirs)
