"""gaitcont.curve: the same curve as `gaitcont curve --json`, and bad input as ValueError."""

import json
import os
import subprocess
import tempfile

import numpy as np
import pytest

import gaitcont

CLI = os.environ["GAITCONT_CLI"]


def test_period_doubling_curve_matches_the_command_line():
    c = gaitcont.curve(from_event="pd", param="l_T", from_=0.0, to=1.0, param2="R",
                       from2=0.28, to2=0.32)
    assert c.usable and c.termination == "reached_bounds"
    assert c.points.columns[:2] == ("l_T", "R")
    assert c.points["R"][0] == 0.28 and c.points["R"][-1] == 0.32
    # On a period-doubling curve the critical multiplier is -1 to the corrector's tolerance.
    assert np.allclose(c.critical, -1.0, atol=1e-8)
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "pd.json")
        subprocess.run([CLI, "curve", "--from-event", "pd", "--param", "l_T", "--from", "0",
                        "--to", "1", "--param2", "R", "--from2", "0.28", "--to2", "0.32",
                        "--quiet", "--json", out], check=True, capture_output=True)
        with open(out) as f:
            j = json.load(f)["curve"]
    assert [p["p1"] for p in j["points"]] == c.points["l_T"].tolist()
    assert [p["p2"] for p in j["points"]] == c.points["R"].tolist()
    assert j["termination"] == c.termination
    # Each point's multipliers, as the JSON's (largest modulus first).
    assert c.multipliers.shape == (len(j["points"]), 3) == c.multipliers_abs.shape
    for i, p in enumerate(j["points"]):
        assert [(m.real, m.imag) for m in c.multipliers[i]] == [
            (m["re"], m["im"]) for m in p["multipliers"]]
        assert c.multipliers_abs[i].tolist() == [m["abs"] for m in p["multipliers"]]


def test_no_event_is_a_result_without_points_and_bad_input_is_value_error():
    c = gaitcont.curve(from_event="pd", param="l_T", from_=0.2, to=0.4, param2="R",
                       from2=0.0, to2=0.45)
    assert not c.usable and len(c.points) == 0
    assert "no period_doubling" in c.message
    # The same fields as a curve that started: the columns, both ends, the counts.
    assert c.points.shape == (0, 7) and c.termination == "start_failed"
    assert c.backward["termination"] == c.forward["termination"] == "start_failed"
    assert c.map_evaluations == 0 and "no period_doubling" in c.brief
    with pytest.raises(ValueError, match="from_event"):
        gaitcont.curve(from_event="flip", param="l_T", from_=0.0, to=1.0, param2="R",
                       from2=0.0, to2=0.45)
    with pytest.raises(ValueError, match="from_, to"):
        gaitcont.curve(from_event="pd", param="l_T", param2="R", from2=0.0, to2=0.45)
    # A largest step given below the first one is refused, not raised to it.
    with pytest.raises(ValueError, match="step, max_step"):
        gaitcont.curve(from_event="pd", param="l_T", from_=0.2, to=0.4, param2="R",
                       from2=0.0, to2=0.45, step=0.02, max_step=0.01)
    with pytest.raises(ValueError, match="from_: must be a number"):
        gaitcont.curve(from_event="pd", param="l_T", from_=10 ** 400, to=1.0, param2="R",
                       from2=0.0, to2=0.45)
