"""gaitcont.load_plugin: the example's compass-gait plugin adds its model; refused plugins
raise ValueError naming the file."""

import math
import os

import pytest

import gaitcont


@pytest.fixture(scope="module")
def plugin():
    path = os.environ.get("GAITCONT_TEST_PLUGIN")
    if not path:
        pytest.skip("GAITCONT_TEST_PLUGIN is not set (tests/python/CMakeLists.txt)")
    return path


def test_load_plugin_adds_the_model_with_its_parameters(plugin):
    added = gaitcont.load_plugin(plugin)
    assert added in (["compass_gait"], [])  # [] when an earlier test loaded it
    assert gaitcont.load_plugin(plugin) == []
    info = next(m for m in gaitcont.models() if m["name"] == "compass_gait")
    assert info["origin"] == plugin
    assert info["parameters"] == ["m", "m_H", "a", "b", "phi", "g"]


def test_the_plugins_gait_has_finite_multipliers(plugin):
    gaitcont.load_plugin(plugin)
    g = gaitcont.gait(gaitcont.Params(model="compass_gait", phi=0.05))
    assert g.converged and g.model == "compass_gait"
    assert len(g.multipliers_abs) == 3
    assert all(math.isfinite(m) for m in g.multipliers_abs)


def test_unknown_model_names_the_plugins_model(plugin):
    gaitcont.load_plugin(plugin)
    with pytest.raises(ValueError, match="known models are torso_biped.*compass_gait"):
        gaitcont.Params(model="no_such_walker")


def test_missing_file_is_refused_by_name():
    with pytest.raises(ValueError, match="plugin '/nonexistent/libw.so': no such file"):
        gaitcont.load_plugin("/nonexistent/libw.so")


def test_plugin_built_against_other_headers_is_refused():
    path = os.environ.get("GAITCONT_WRONG_ABI_PLUGIN")
    if not path:
        pytest.skip("GAITCONT_WRONG_ABI_PLUGIN is not set")
    with pytest.raises(ValueError, match="built against other gaitcont headers"):
        gaitcont.load_plugin(path)


def _speed_of(params):
    return gaitcont.gait(params).speed


def test_params_of_a_plugin_model_go_to_spawned_workers(plugin):
    # A spawned worker starts without the plugin: the pickle carries it and loads it there.
    import multiprocessing
    gaitcont.load_plugin(plugin)
    p = gaitcont.Params(model="compass_gait", phi=0.05)
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(1) as pool:
        speeds = pool.map_async(_speed_of, [p]).get(timeout=120)
    assert speeds == [gaitcont.gait(p).speed]
