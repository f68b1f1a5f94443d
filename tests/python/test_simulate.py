"""gaitcont.simulate equals `gaitcont simulate --json --csv` to the last digit."""

import csv
import io
import math

import numpy as np
import pytest

import gaitcont
from conftest import json_of, same

STEP_KEYS = ["period", "step_length", "contact_step_length", "speed", "input_work",
             "specific_resistance", "energy_before_impact", "energy_after_impact", "alpha",
             "strike_rate", "invariant_drift", "thetaH_dot_min", "rhs_evaluations", "failure_time"]


def assert_walk_equals_json(w, j):
    assert w.params == j["params"] and w.section == j["section"]
    assert w.initial.tolist() == j["initial"]
    assert w.completed == j["completed"] and w.total_time == j["total_time"]
    assert len(w.steps) == len(j["steps"]) == len(w.outcomes) == w.z_before.shape[0]
    for k, s in enumerate(j["steps"]):
        assert w.outcomes[k] == s["outcome"]
        assert w.z_before[k].tolist() == s["z_before"]
        if s["z_after"] is None:
            assert np.all(np.isnan(w.z_after[k]))
        else:
            assert w.z_after[k].tolist() == s["z_after"]
        for key in STEP_KEYS:
            assert same(float(w.steps[key][k]), s.get(key)), (k, key)
        if "energy_before_impact" in s:
            assert w.steps["impact_energy_loss"][k] == (s["energy_before_impact"]
                                                       - s["energy_after_impact"])


def test_walk_equals_the_command_line(run_cli, table1):
    code, out = run_cli("simulate", "--params", table1, "--steps", "4", "--sample-dt", "0.02",
                        outputs=("--json", "--csv"))
    assert code == 0
    w = gaitcont.simulate(table1, steps=4, sample_dt=0.02)
    assert_walk_equals_json(w, json_of(out["--json"]))
    rows = list(csv.reader(io.StringIO(out["--csv"])))
    assert tuple(rows[0]) == w.trajectory.columns
    expected = np.array([[float(x) for x in r] for r in rows[1:]])
    assert np.array_equal(w.trajectory.data, expected)
    # Shapes: (s, dim) section states, (s, 15) step table, (n, 12) trajectory.
    assert w.z_before.shape == (4, 3) and w.z_after.shape == (4, 3)
    assert w.steps.shape == (4, 15)
    assert w.trajectory.shape[1] == 12 and len(w.trajectory) > 100
    assert np.all(np.diff(w.trajectory["t"]) > 0)
    assert "All 4 steps completed" in w.report


def test_walk_without_trajectory_equals_the_command_line_without_csv(run_cli):
    code, out = run_cli("simulate", "--steps", "3", "--set", "psi=0.02")
    assert code == 0
    w = gaitcont.simulate(steps=3, set={"psi": 0.02}, trajectory=False)
    assert_walk_equals_json(w, json_of(out["--json"]))
    assert w.trajectory is None


def test_a_failing_walker_is_reported_not_raised(run_cli):
    initial = [-0.2, 0.3, -0.5]
    code, out = run_cli("simulate", "--initial", "-0.2,0.3,-0.5", "--steps", "3",
                        outputs=("--json", "--csv"))
    assert code == 3
    w = gaitcont.simulate(initial=initial, steps=3)
    assert_walk_equals_json(w, json_of(out["--json"]))
    assert not w.completed and w.outcomes[-1] != "heel_strike" and w.messages[-1]
    assert math.isnan(w.steps["speed"][-1]) and np.all(np.isnan(w.z_after[-1]))
    # A failed step has no period; the time of its failure is its own column.
    assert math.isnan(w.steps["period"][-1]) and w.steps["failure_time"][-1] > 0
    assert np.all(np.isnan(w.steps["failure_time"][:-1]))
    assert "FAILED" in w.report


def test_anticipation_switched_off_equals_the_command_line(run_cli):
    # A collapse towards the controller singularity: ended early by default, integrated on to
    # the zero with anticipate_failures=False, as --no-anticipation.
    args = ("simulate", "--initial", "-0.2,0.1,-0.1", "--steps", "1")
    code, out = run_cli(*args, "--no-anticipation", outputs=("--json", "--csv"))
    assert code == 3
    w = gaitcont.simulate(initial=[-0.2, 0.1, -0.1], steps=1, anticipate_failures=False)
    assert_walk_equals_json(w, json_of(out["--json"]))
    assert "anticipated" not in w.messages[-1]
    early = gaitcont.simulate(initial=[-0.2, 0.1, -0.1], steps=1)
    assert early.outcomes[-1] == w.outcomes[-1] == "singularity"
    assert "anticipated" in early.messages[-1]


def test_stiff_switching_off_equals_the_command_line(run_cli):
    # The stiff gait next to the branch's end (psi = -0.2, R = 0.4): DOP853 alone with
    # stiff_switching=False, as --no-stiff-switching; switched (the default), the same step to
    # the integration's accuracy (9e-14 in the state, 9e-12 s in the time against a reference
    # at rtol 1e-13: tests/sim/stiff_stance_test.cc).
    z = "-0.320915264693212,0.895404418344830,0.627151090824913"
    args = ("simulate", "--set", "psi=-0.2,R=0.4", "--initial", z, "--steps", "1")
    code, out = run_cli(*args, "--no-stiff-switching", outputs=("--json", "--csv"))
    assert code == 0
    kw = dict(set={"psi": -0.2, "R": 0.4}, initial=[float(v) for v in z.split(",")], steps=1)
    alone = gaitcont.simulate(stiff_switching=False, **kw)
    assert_walk_equals_json(alone, json_of(out["--json"]))
    switched = gaitcont.simulate(**kw)
    assert switched.outcomes[-1] == alone.outcomes[-1] == "heel_strike"
    assert np.abs(switched.z_after - alone.z_after).max() < 1e-11
    assert abs(switched.total_time - alone.total_time) < 1e-10


@pytest.mark.parametrize("kwargs, field", [
    ({"steps": 0}, "steps"),
    ({"sample_dt": -1.0}, "sample_dt"),
    ({"initial": [0.1, 0.2]}, "initial"),
    ({"initial": "0.1,0.2,0.3"}, "initial"),
    ({"atol": 0.0}, "atol"),
])
def test_bad_options_raise_value_error(kwargs, field):
    with pytest.raises(ValueError, match=field):
        gaitcont.simulate(**kwargs)


def test_a_trajectory_beyond_the_command_lines_row_limit_is_refused_before_the_walk():
    # 40 steps of about 0.77 s sampled every 1 us: 3e7 rows (the limit is 1e7, as --csv's).
    with pytest.raises(ValueError, match="sample_dt: 1e-06 with steps 40 gives .* trajectory rows"):
        gaitcont.simulate(steps=40, sample_dt=1e-6)
    assert gaitcont.simulate(steps=40, sample_dt=1e-6, trajectory=False).completed
