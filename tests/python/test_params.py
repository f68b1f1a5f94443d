"""Parameter sets: from a file, a dict, keyword overrides; bad input is a ValueError naming
the field."""

import copy
import os

import pytest

import gaitcont

TABLE1 = {"m": 5.0, "m_T": 5.0, "I": 0.001, "I_T": 0.001, "a": 0.5, "b": 0.5, "l_T": 0.3,
          "R": 0.3, "psi": 0.0, "phi": 0.01, "g": 9.81, "control": "uvpdw"}


def test_defaults_are_table1_and_equal_the_file(table1):
    p = gaitcont.Params()
    assert p.model == "torso_biped"
    d = p.to_dict()
    for k, v in TABLE1.items():
        assert d[k] == v, k
    assert gaitcont.Params(table1) == gaitcont.Params.from_file(table1)
    assert gaitcont.Params(table1).to_dict() == d


def test_dict_keywords_and_copies():
    p = gaitcont.Params({"psi": 0.05, "control": "uvpdw"}, R=0.35)
    assert p["psi"] == 0.05 and p.R == 0.35 and p["control"] == "uvpdw"
    q = p.replace(psi=0.1)
    assert q.psi == 0.1 and p.psi == 0.05
    p["l_T"] = 0.4
    assert p.l_T == 0.4
    assert gaitcont.Params(p.to_dict()) == p
    assert gaitcont.Params(p) == p and copy.deepcopy(p) == p
    assert "psi" in p and set(p.names) == set(TABLE1) | {"gamma"}
    assert gaitcont.Params.from_dict({"model": "torso_biped", "m": 6}).m == 6.0
    infos = {i["name"]: i for i in p.info()}
    assert infos["psi"]["unit"] == "rad" and infos["m"]["default"] == 5.0


def test_other_models():
    names = [m["name"] for m in gaitcont.models()]
    assert "torso_biped" in names and "rimless_wheel" in names
    p = gaitcont.Params(model="rimless_wheel")
    assert p.model == "rimless_wheel"


def test_models_declare_their_monitor_failures_and_design_variables():
    models = {m["name"]: m for m in gaitcont.models()}
    torso = models["torso_biped"]
    assert torso["monitor"]["name"] == "thetaH_dot" and torso["monitor"]["unit"] == "rad/s"
    assert torso["monitor"]["threshold"] == 0.05
    assert [f["name"] for f in torso["failures"]] == ["fall", "singularity"]
    assert all(f["physical"] for f in torso["failures"])
    assert torso["design_variables"] == {"psi": (-0.3, 0.3), "R": (0.0, 0.5)}
    wheel = models["rimless_wheel"]
    assert [f["name"] for f in wheel["failures"]] == ["rolls_back"]
    assert wheel["monitor"]["threshold"] == float("-inf")
    assert models["simplest_walker"]["design_variables"] == {}
    # The gait's figures are named for the model's monitor.
    g = gaitcont.gait(model="rimless_wheel")
    assert g.theta_dot_min > 0 and not hasattr(g, "thetaH_dot_min")


@pytest.mark.parametrize("kwargs, field", [
    ({"bogus": 1.0}, "bogus"),             # unknown parameter
    ({"m": -1.0}, "m"),                    # out of range
    ({"psi": float("nan")}, "psi"),        # not finite
    ({"m": "heavy"}, "m"),                 # wrong type
    ({"m_T": True}, "m_T"),                # a bool is not a number
    ({"control": "magic"}, "control"),     # not one of the choices
    ({"control": 3}, "control"),           # a choice needs a name
    ({"R": 1.5}, "R"),                     # R < a + b on the whole set
])
def test_bad_values_raise_value_error_naming_the_field(kwargs, field):
    with pytest.raises(ValueError, match=field):
        gaitcont.Params(**kwargs)
    with pytest.raises(ValueError, match=field):
        gaitcont.Params(dict(kwargs))
    p = gaitcont.Params()
    with pytest.raises(ValueError, match=field):
        p.replace(**kwargs)
    with pytest.raises(ValueError, match=field):
        gaitcont.gait(set=kwargs)
    assert p == gaitcont.Params()  # unchanged by the failed calls


def test_setitem_is_validated_and_atomic():
    p = gaitcont.Params()
    with pytest.raises(ValueError, match="phi"):
        p["phi"] = -2.0
    assert p.phi == 0.01


def test_bad_files(tmp_path, table1):
    missing = str(tmp_path / "nope.yaml")
    with pytest.raises(ValueError, match="nope.yaml"):
        gaitcont.Params(missing)
    with pytest.raises(ValueError, match="nope.yaml"):
        gaitcont.gait(missing)
    bad = tmp_path / "bad.yaml"
    bad.write_text("m: [1, 2\n")
    with pytest.raises(ValueError, match="malformed YAML"):
        gaitcont.Params(str(bad))
    text = open(table1, encoding="utf-8").read()
    unknown = tmp_path / "unknown.yaml"
    unknown.write_text(text + "speed: 3\n")
    with pytest.raises(ValueError, match="speed"):
        gaitcont.Params(unknown)  # os.PathLike works too
    wrong_type = tmp_path / "type.yaml"
    wrong_type.write_text(text.replace("m_T: 5.0", "m_T: heavy"))
    with pytest.raises(ValueError, match="m_T"):
        gaitcont.Params(str(wrong_type))
    missing_key = tmp_path / "missing.yaml"
    missing_key.write_text("\n".join(l for l in text.splitlines() if not l.startswith("l_T")))
    with pytest.raises(ValueError, match="l_T"):
        gaitcont.Params(str(missing_key))


def test_bad_arguments():
    with pytest.raises(ValueError, match="params"):
        gaitcont.gait(42)
    with pytest.raises(ValueError, match="model"):
        gaitcont.Params(model="no_such_model")
    with pytest.raises(ValueError, match="model"):
        gaitcont.gait(gaitcont.Params(), model="rimless_wheel")
    with pytest.raises(ValueError, match="set"):
        gaitcont.gait(set=[("psi", 0.1)])
    with pytest.raises(KeyError):
        gaitcont.Params()["nope"]
    with pytest.raises(AttributeError):
        gaitcont.Params().nope
    assert os.path.basename(__file__) == "test_params.py"


def test_replace_cannot_change_the_model():
    p = gaitcont.Params()
    with pytest.raises(ValueError, match="model"):
        p.replace(model="nosuch")
    with pytest.raises(ValueError, match="model"):
        p.replace(model="rimless_wheel")
    with pytest.raises(ValueError, match="model"):
        p["model"] = "nosuch"
    assert p.replace(model="torso_biped", m=6.0).m == 6.0
    assert p.model == "torso_biped" and p.m == 5.0


def test_numpy_bools_huge_ints_and_arrays_are_value_errors_naming_the_field():
    np = pytest.importorskip("numpy")
    p = gaitcont.Params()
    for bad in (np.bool_(True), np.array(True), 10 ** 400, -(10 ** 400), np.array([5.0, 6.0]),
                np.array([[5.0]]), np.zeros(0)):
        with pytest.raises(ValueError, match="parameter m must be a number"):
            p.replace(m=bad)
        with pytest.raises(ValueError, match="parameter m"):
            gaitcont.Params(m=bad)
    assert p.m == 5.0
    # numpy numbers are numbers.
    assert p.replace(m=np.float64(6.0)).m == 6.0
    assert p.replace(m=np.int32(7)).m == 7.0
    assert p.replace(m=np.array(8.0)).m == 8.0
    with pytest.raises(ValueError, match="guess"):
        gaitcont.gait(guess=[np.bool_(True), 0.8, 0.7])
    with pytest.raises(ValueError, match="guess"):
        gaitcont.gait(guess=[10 ** 400, 0.8, 0.7])


def test_numpy_complex_is_refused_not_truncated_to_its_real_part():
    np = pytest.importorskip("numpy")
    with pytest.raises(ValueError, match="parameter psi must be a number.*complex"):
        gaitcont.Params(psi=np.complex128(0.05 + 0.3j))
    with pytest.raises(ValueError, match="initial"):
        gaitcont.simulate(initial=[np.complex128(-0.2 + 5j), 1.0, -0.9], steps=1)


def test_set_cannot_change_the_model_and_to_dict_reads_back_for_any_model():
    with pytest.raises(ValueError, match="model"):
        gaitcont.simulate(set={"model": "rimless_wheel"}, steps=1)
    for model in ("torso_biped", "rimless_wheel", "kneed_walker"):
        p = gaitcont.Params(model=model)
        d = p.to_dict()
        assert d["model"] == model and list(d)[0] == "model"
        assert gaitcont.Params(d) == p


def test_params_pickle_for_multiprocessing():
    import pickle
    for p in (gaitcont.Params(psi=0.05), gaitcont.Params(model="kneed_walker")):
        q = pickle.loads(pickle.dumps(p))
        assert q == p and q.model == p.model
