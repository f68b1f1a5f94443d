"""gaitcont.continue_ / gaitcont.branch equal `gaitcont continue --json` to the last digit."""

import numpy as np
import pytest

import gaitcont
from conftest import json_of, same

FIGURES = {"period": "period", "step_length": "step_length", "speed": "speed",
           "specific_resistance": "specific_resistance", "alpha": "alpha",
           "thetaH_dot_min": "thetaH_dot_min"}

# A short branch in psi from Table I up to a little beyond the fold near 0.083 rad (where
# the stable gait meets an unstable one), with large steps: a few seconds.
ARGS = ["--param", "psi", "--from", "0.07", "--to", "0.1", "--step", "0.005"]
KWARGS = dict(param="psi", from_=0.07, to=0.1, step=0.005)


def assert_branch_equals_json(b, jb, section):
    assert b.label == jb["label"] and b.parameter == jb["parameter"]
    assert b.steps == jb["steps"] and b.origin == jb["origin"]
    assert b.settings == jb["settings"]
    assert b.from_ == jb["from"] and b.to == jb["to"] and b.start == jb["start"]
    assert b.start_converged == jb["start_solve"]["converged"]
    assert b.start_message == jb["start_solve"]["message"]
    for key in ("termination", "message", "backward_termination", "backward_message",
                "map_evaluations", "jacobian_evaluations", "start_search_evaluations",
                "rejected_steps"):
        assert getattr(b, key) == jb[key], key
    n = len(jb["points"])
    assert b.points.shape == (n, 14) and b.z.shape == (n, len(section))
    assert b.multipliers.shape == (n, len(section))
    for i, p in enumerate(jb["points"]):
        assert b.points["value"][i] == p["value"]
        assert b.z[i].tolist() == p["z"]
        for col, key in FIGURES.items():
            assert b.points[col][i] == p["figures"][key], (i, col)
        for k, m in enumerate(p["multipliers"]):
            assert b.multipliers[i, k].real == m["re"] and b.multipliers[i, k].imag == m["im"]
            assert b.multipliers_abs[i, k] == m["abs"]
        assert b.points["max_multiplier_abs"][i] == p["max_multiplier_abs"]
        assert bool(b.points["stable"][i]) == p["stable"]
        assert b.points["residual"][i] == p["residual"]
        assert b.points["arclength"][i] == p["arclength"]
        assert b.points["corrector_iterations"][i] == p["corrector_iterations"]
    assert len(b.events) == len(jb["events"])
    for e, je in zip(b.events, jb["events"]):
        assert e.event == je["event"] and e.value == je["value"]
        assert e.bracket == je["bracket"] and e.located == je["located"]
        assert e.after_point == je["after_point"] and e.message == je["message"]
        if "z" in je:
            assert e.z.tolist() == je["z"] and e.stable == je["stable"]
            for key in FIGURES:
                assert getattr(e, key) == je["figures"][key], key
            assert [(m.real, m.imag) for m in e.multipliers] == [
                (m["re"], m["im"]) for m in je["multipliers"]]
        else:
            assert e.z is None
        if "critical" in je:
            assert e.critical == complex(je["critical"]["re"], je["critical"]["im"])
            assert e.critical_abs == je["critical"]["abs"] and e.test_value == je["test_value"]
        else:
            assert e.termination == je["termination"] and e.outcome == je["outcome"]


def test_branch_equals_the_command_line(run_cli):
    code, out = run_cli("continue", *ARGS, "--quiet")
    assert code == 0
    j = json_of(out["--json"])
    b = gaitcont.branch(**KWARGS)
    assert len(j["branches"]) == 1
    assert_branch_equals_json(b, j["branches"][0], j["section"])
    assert b.usable and "fold" in [e.event for e in b.events]
    assert np.all(np.isfinite(b.points.data))
    assert isinstance(b.report, str) and isinstance(b.brief, str)


def test_family_equals_the_command_line(run_cli):
    # At phi = 0 no energy is put in: no gait, a branch without points (exit 3).
    code, out = run_cli("continue", *ARGS, "--for", "phi=0.01,0", "--stop-at", "fold",
                        "--threads", "2", "--quiet")
    assert code == 3
    j = json_of(out["--json"])
    c = gaitcont.continue_(**KWARGS, for_={"phi": [0.01, 0.0]}, stop_at=["fold"], threads=2)
    assert len(c) == len(j["branches"]) == 2
    for b, jb in zip(c, j["branches"]):
        assert_branch_equals_json(b, jb, j["section"])
    assert [b.label for b in c] == ["phi=0.01", "phi=0"]
    assert c[0].termination == "stop_event" and c[0].usable
    assert not c.usable and not c[1].usable and c[1].termination == "start_failed"
    # The search for a start that is not there costs maps too, and they are counted.
    assert c[1].map_evaluations == c[1].jacobian_evaluations == 0
    assert c[1].start_search_evaluations > 0 and c[0].start_search_evaluations > 0
    assert c[1].points.shape == (0, 14) and c[1].z.shape == (0, 3)
    assert c.params == j["parameters"] and c.section == j["section"]
    assert "continuation of model torso_biped in psi" in c.report
    # The string form of --for and --stop-at work too.
    c2 = gaitcont.continue_(**KWARGS, for_="l_T=0.3", stop_at="fold", threads=1)
    assert np.array_equal(c2[0].points.data, c[0].points.data)


@pytest.mark.parametrize("kwargs, field", [
    (dict(param="speed", from_=0.0, to=1.0), "speed"),
    (dict(param="psi", from_=0.1, to=0.1), "to"),
    (dict(param="m", from_=-1.0, to=1.0), "m"),
    (dict(param="psi", from_=0.0, to=0.1, method="magic"), "magic"),
    (dict(param="psi", from_=0.0, to=0.1, stop_at="end"), "stop_at"),
    (dict(param="psi", from_=0.0, to=0.1, max_points=0), "max_points"),
    (dict(param="psi", from_=0.0, to=0.1, for_={"R": []}), "for_"),
    (dict(param="psi", from_=0.0, to=0.1, for_="R"), "for_"),
    (dict(param="psi", from_=0.0, to=0.1, guess=[1.0]), "guess"),
    (dict(param="psi", from_=0.0, to=0.1, max_step=-1.0), "max_step: -1"),
    (dict(param="psi", from_=0.0, to=0.1, max_step=float("nan")), "max_step: nan"),
    (dict(param="psi", from_=0.0, to=0.1, start=10 ** 400), "start: must be a number"),
    (dict(param="psi", from_=0.0, to=0.1, start=True), "start: must be a number, not a bool"),
])
def test_bad_options_raise_value_error(kwargs, field):
    with pytest.raises(ValueError, match=field):
        gaitcont.continue_(**kwargs)
