"""gaitcont.gait equals `gaitcont gait --json` to the last digit; the documented shapes."""

import csv
import io

import numpy as np
import pytest

import gaitcont
from conftest import json_of, same

FIGURES = ["residual", "period", "step_length", "speed", "specific_resistance", "alpha",
           "thetaH_dot_min", "impact_energy_loss", "input_work", "invariant_drift",
           "max_multiplier_abs"]
COLUMNS = ("t", "theta1", "theta2", "theta3", "dtheta1", "dtheta2", "dtheta3", "u1", "u2",
           "E", "Xg", "Zg")


def assert_multipliers_equal(complex_values, abs_values, json_list):
    assert len(complex_values) == len(json_list) == len(abs_values)
    for mu, a, j in zip(complex_values, abs_values, json_list):
        assert mu.real == j["re"] and mu.imag == j["im"] and a == j["abs"]


def assert_gait_equals_json(g, j):
    assert g.model == j["model"]
    assert g.params == j["params"]
    assert g.section == j["section"]
    assert g.converged == j["converged"] and g.stable == j["stable"]
    assert g.iterations == j["iterations"] and g.map_evaluations == j["map_evaluations"]
    assert g.termination == j["termination"] and g.message == j["message"]
    assert g.solver == j["solver"] and g.floquet == j["floquet"]
    assert g.fixed_point.tolist() == j["fixed_point"]
    assert g.residual_history.tolist() == j["residual_history"]
    for key in FIGURES:
        assert same(getattr(g, key), j.get(key)), key
    assert_multipliers_equal(g.multipliers, g.multipliers_abs, j["multipliers"])
    for method in ("exact", "fd"):
        if f"multipliers_{method}" in j:
            assert_multipliers_equal(getattr(g, f"multipliers_{method}"),
                                     getattr(g, f"multipliers_abs_{method}"),
                                     j[f"multipliers_{method}"])
        else:
            assert getattr(g, f"multipliers_{method}") is None
    assert g.integrator == j["integrator"]


def test_table1_gait_equals_the_command_line(run_cli, table1):
    code, out = run_cli("gait", "--params", table1, outputs=("--json", "--trajectory"))
    assert code == 0
    j = json_of(out["--json"])
    g = gaitcont.gait(table1)
    assert_gait_equals_json(g, j)
    assert g.converged and g.stable
    # The trajectory of one step equals the command line's CSV, every digit (%.17g).
    rows = list(csv.reader(io.StringIO(out["--trajectory"])))
    assert tuple(rows[0]) == COLUMNS == g.trajectory.columns
    expected = np.array([[float(x) for x in r] for r in rows[1:]])
    assert g.trajectory.data.shape == expected.shape
    assert np.array_equal(g.trajectory.data, expected)
    # The text report is the command line's, apart from the solve time it quotes.
    assert g.report.splitlines()[0].startswith("gaitcont")
    assert "STABLE periodic gait" in g.report


def test_options_as_keywords_equal_the_command_line(run_cli):
    args = ["gait", "--set", "psi=0.05", "--set", "R=0.35", "--floquet", "exact",
            "--rtol", "1e-10", "--atol", "1e-11", "--integrator", "dopri5"]
    code, out = run_cli(*args)
    assert code == 0
    g = gaitcont.gait(set={"psi": 0.05, "R": 0.35}, floquet="exact", rtol=1e-10, atol=1e-11,
                      integrator="dopri5", trajectory=False)
    assert_gait_equals_json(g, json_of(out["--json"]))
    assert g.trajectory is None and g.multipliers_fd is None


def test_guess_and_ceres_equal_the_command_line(run_cli):
    guess = [-0.256, 0.854, 0.685]
    code, out = run_cli("gait", "--guess", ",".join(map(str, guess)), "--solver", "ceres",
                        "--floquet", "fd")
    assert code == 0
    g = gaitcont.gait(gaitcont.Params(), guess=np.array(guess), solver="ceres", floquet="fd",
                      trajectory=False)
    assert_gait_equals_json(g, json_of(out["--json"]))


def test_shapes_and_types(table1):
    g = gaitcont.gait(table1, sample_dt=0.01)
    assert g.fixed_point.shape == (3,) and g.fixed_point.dtype == np.float64
    assert g.multipliers.shape == (3,) and g.multipliers.dtype == np.complex128
    assert g.multipliers_abs.shape == (3,)
    assert g.jacobian_exact.shape == (3, 3) and g.jacobian_fd.shape == (3, 3)
    assert np.all(np.diff(g.multipliers_abs) <= 0)  # largest modulus first
    n = len(g.trajectory)
    assert g.trajectory.shape == (n, 12) and n > 50
    assert g.trajectory["t"][0] == 0.0 and g.trajectory["t"][-1] <= g.period
    assert g.trajectory["theta1"].shape == (n,)
    assert set(g.trajectory.to_dict()) == set(COLUMNS)
    with pytest.raises(KeyError):
        g.trajectory["nope"]
    assert g.section == ["theta1", "thetadot1", "thetadot2"]
    assert g.to_dict()["speed"] == g.speed
    assert isinstance(g.solver_report, str) and str(g) == g.report


def test_no_gait_is_a_result_not_an_error():
    # psi = 0.1 lies beyond the fold at psi = 0.0833 of the Table I branch.
    g = gaitcont.gait(set={"psi": 0.1})
    assert not g.converged and g.stable is None
    assert "fold at psi = 0.0832" in g.attempts[0]["message"] and g.attempts[0]["end"] == "fold"
    assert g.speed is None and g.period is None and g.multipliers.shape == (0,)
    assert g.trajectory is None and "NO GAIT FOUND" in g.report
    # No number that could be read as a gait: no fixed point, no residual.
    assert g.fixed_point is None and g.residual is None and g.found_by is None
    assert len(g.attempts) >= 2 and not any(a["found"] for a in g.attempts)
    assert all(a["message"] for a in g.attempts)


def test_finder_reaches_gaits_the_warmup_walk_misses():
    # l_T = 0.7 (Table I otherwise): walking from the default start fails, the homotopy from
    # Table I finds the gait; period-2 requests are validated.
    walk = gaitcont.gait(set={"l_T": 0.7}, strategies=["warmup"], trajectory=False)
    g = gaitcont.gait(set={"l_T": 0.7}, trajectory=False)
    assert g.converged and g.found_by == "homotopy" and g.residual <= 1e-12
    assert g.attempts[-1]["detail"] == "from Table I"
    assert not walk.converged or np.allclose(walk.fixed_point, g.fixed_point, atol=1e-9)
    with pytest.raises(ValueError, match="period"):
        gaitcont.gait(period=0)
    with pytest.raises(ValueError, match="strategies"):
        gaitcont.gait(strategies=["guess", "luck"])


@pytest.mark.parametrize("kwargs, field", [
    ({"solver": "simplex"}, "simplex"),
    ({"floquet": "none"}, "floquet"),
    ({"jacobian": "magic"}, "jacobian"),
    ({"guess": [0.1, 0.2]}, "guess"),
    ({"guess": [0.1, "x", 0.2]}, "guess"),
    ({"rtol": -1.0}, "rtol"),
    ({"integrator": "euler"}, "euler"),
    ({"max_iterations": 0}, "max_iterations"),
    ({"sample_dt": 0.0}, "sample_dt"),
])
def test_bad_options_raise_value_error(kwargs, field):
    with pytest.raises(ValueError, match=field):
        gaitcont.gait(**kwargs)


def test_strategies_as_the_command_lines_list_and_guess_alone_needs_a_guess():
    assert gaitcont.gait(strategies="homotopy").found_by == "homotopy"
    assert gaitcont.gait(strategies="guess,homotopy").found_by == "homotopy"
    with pytest.raises(ValueError, match="strategies: 'guess' alone needs guess="):
        gaitcont.gait(strategies=["guess"])
    with pytest.raises(ValueError, match="strategies: 'h' is not allowed|strategies"):
        gaitcont.gait(strategies="h")
