"""gaitcont.sensitivity, lyapunov, orbit, floor_steps: the numbers of the command line's
--json, and bad input as ValueError."""

import json
import math
import os
import subprocess
import tempfile

import numpy as np
import pytest

import gaitcont

CLI = os.environ["GAITCONT_CLI"]
DATA = os.environ["GAITCONT_DATA_DIR"]
COMPASS = os.path.join(DATA, "params", "compass_gait.yaml")
# The compass gait's fixed point at 4 deg (data/benchmarks/compass_gait.yaml, converted to the
# seed model's section): a start inside its basin over the cascade.
COMPASS_START = [-0.2989, 1.1399, 0.2164]


def run_json(args):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "out.json")
        subprocess.run([CLI, *args, "--json", out], check=True, capture_output=True)
        with open(out) as f:
            return json.load(f)


def test_sensitivity_equals_the_command_line():
    s = gaitcont.sensitivity(disturbances=["floor", "push:thetadot1"])
    assert s.ok and s.indicators == ["step_time", "step_length", "speed"]
    j = run_json(["sensitivity", "--disturbances", "floor,push:thetadot1"])["sensitivity"]
    assert [r["norm"] for r in j["responses"]] == [s.norms["floor"], s.norms["push:thetadot1"]]
    e = s.e["floor"]
    assert e.shape[1] == 3 and e.shape[0] == j["responses"][0]["steps"]
    assert e[:50].tolist() == j["responses"][0]["e"]
    # The norm is the root of the sum of the squared responses.
    assert math.isclose(s.norms["floor"], float(np.sqrt((e ** 2).sum())), rel_tol=1e-12)


def test_lyapunov_is_log_of_the_largest_multiplier_on_table_one():
    g = gaitcont.gait()
    ly = gaitcont.lyapunov(transient=150, steps=100)
    assert ly.ok and ly.exponents.shape == (3,)
    # Tolerance as in tests/analysis/lyapunov_test.cc: the walk sits on z* after 150 steps.
    assert abs(ly.largest - math.log(g.max_multiplier_abs)) < 1e-6
    j = run_json(["lyapunov", "--transient", "150", "--steps", "100"])["lyapunov"]
    assert j["exponents"] == ly.exponents.tolist()


def test_orbit_diagram_sees_the_compass_gaits_period_doubling():
    d = gaitcont.orbit(COMPASS, param="gamma", from_=0.075, to=0.078, points=4, transient=1500,
                       keep=8, start=COMPASS_START)
    assert d.values.tolist() == [0.075, 0.076, 0.077, 0.078]
    assert d.periods.tolist() == [1, 1, 2, 2]
    assert d.states.shape == (4, 8, 3)
    assert d.first_period_doubling == 0.077


def test_floor_steps_and_bad_input():
    f = gaitcont.floor_steps(max_height=0.05, tolerance=1e-3, recovery_steps=100)
    assert f.step_down["bracketed"] and f.step_up["bracketed"]
    assert 0 < f.step_down["height"] < f.step_down["failed_height"] <= 0.05
    with pytest.raises(ValueError, match="disturbances"):
        gaitcont.sensitivity(disturbances=["wind"])
    with pytest.raises(ValueError, match="floor"):
        gaitcont.sensitivity(model="simplest_walker", disturbances=["floor"])
    with pytest.raises(ValueError, match="steps"):
        gaitcont.lyapunov(steps=0)
    with pytest.raises(ValueError, match="points"):
        gaitcont.orbit(COMPASS, param="gamma", from_=0.07, to=0.08, points=1)
    with pytest.raises(ValueError, match="max_height"):
        gaitcont.floor_steps(max_height=-1.0)


@pytest.mark.parametrize("call, keyword", [
    (lambda: gaitcont.optimize(max_evaluations=0), "max_evaluations: "),
    (lambda: gaitcont.floor_steps(tolerance=0), "tolerance: "),
    (lambda: gaitcont.gait(integrator="rk4"), "integrator: "),
])
def test_messages_name_the_keyword_argument(call, keyword):
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value).startswith(keyword), str(e.value)


def test_name_lists_as_the_command_lines_strings_and_one_family_value():
    # A comma-separated str is the command line's form of a list of names.
    a = gaitcont.sensitivity(disturbances="floor,push:thetadot1", indicators="speed")
    b = gaitcont.sensitivity(disturbances=["floor", "push:thetadot1"], indicators=["speed"])
    assert a.norms == b.norms and list(a.norms) == ["floor", "push:thetadot1"]
    with pytest.raises(ValueError, match="disturbances: a list of names"):
        gaitcont.sensitivity(disturbances=5)
    # One value of the family parameter is a family of one branch.
    c = gaitcont.continue_(param="psi", from_=0.0, to=0.01, for_={"R": 0.3})
    assert len(c.branches) == 1 and c.branches[0].settings == {"R": 0.3}
    with pytest.raises(ValueError, match="for_: the values of R must be a number or a sequence"):
        gaitcont.continue_(param="psi", from_=0.0, to=0.01, for_={"R": "0.3"})
