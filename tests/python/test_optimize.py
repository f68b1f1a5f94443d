"""gaitcont.optimize equals `gaitcont optimize --json` to the last digit (a short local run)."""

import numpy as np
import pytest

import gaitcont
from conftest import json_of, same

NUMBERS = ["speed", "max_multiplier_abs", "thetaH_dot_min", "period", "step_length",
           "specific_resistance", "start_speed", "start_max_multiplier_abs", "gain", "margin",
           "min_thetaH_dot"]
COUNTS = ["evaluations", "feasible_evaluations", "undefined_evaluations", "gait_solves",
          "warm_starts", "warm_start_failures", "cold_starts", "inadmissible_points",
          "map_evaluations", "seed"]


def test_cobyla_equals_the_command_line(run_cli, table1):
    code, out = run_cli("optimize", "--params", table1, "--algorithm", "cobyla",
                        "--max-local-evaluations", "25", "--bounds", "psi=-0.1:0.1,R=0.2:0.4",
                        "--quiet")
    assert code == 0
    j = json_of(out["--json"])
    o = gaitcont.optimize(table1, algorithm="cobyla", max_local_evaluations=25,
                          bounds={"psi": (-0.1, 0.1), "R": (0.2, 0.4)})
    assert o.vars == j["vars"] == ["psi", "R"]
    assert {k: list(v) for k, v in o.bounds.items()} == j["bounds"]
    for key in ("algorithm", "usable", "termination", "message", "stable", "start_clamped",
                "start_converged", "start_feasible", "notes", "params"):
        assert getattr(o, key) == j[key], key
    for key in NUMBERS:
        assert same(getattr(o, key), j[key]), key
    for key in COUNTS:
        assert getattr(o, key) == j[key], key
    assert o.optimum == j["optimum"] and o.start == j["start"]
    assert o.x.tolist() == [j["optimum"]["psi"], j["optimum"]["R"]]
    assert o.fixed_point.tolist() == j["fixed_point"]
    assert [(m.real, m.imag) for m in o.multipliers] == [
        (m["re"], m["im"]) for m in j["multipliers"]]
    assert o.multipliers_abs.tolist() == [m["abs"] for m in j["multipliers"]]
    assert [(p["name"], p["nlopt_result"], p["evaluations"]) for p in o.phases] == [
        (p["name"], p["nlopt_result"], p["evaluations"]) for p in j["phases"]]
    # The optimum's gait as a gaitcont.Gait, at the optimum's parameters.
    assert o.gait.speed == o.speed and o.gait.params["psi"] == o.optimum["psi"]
    assert o.gait.fixed_point.shape == (3,) and o.start_gait.speed == o.start_speed
    assert o.speed > o.start_speed and "cobyla" in o.report


@pytest.mark.parametrize("kwargs, field", [
    ({"vars": "psi,bogus"}, "bogus"),
    ({"vars": ["psi", "psi"]}, "psi"),
    ({"vars": "l_T"}, "bounds"),                 # no default bounds for l_T
    ({"bounds": {"R": (0.0, 2.0)}}, "R"),        # R < a + b
    ({"bounds": {"psi": (0.1,)}}, "psi"),
    ({"algorithm": "newton"}, "newton"),
    ({"margin": 1.5}, "margin"),
    ({"max_local_evaluations": 0}, "max_local_evaluations"),
])
def test_bad_options_raise_value_error(kwargs, field):
    with pytest.raises(ValueError, match=field):
        gaitcont.optimize(**kwargs)
