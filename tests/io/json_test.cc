// The JSON layer (io/json.h): the number rule (non-finite -> null, never NaN in the text),
// the keys and their order for a gait, a failed gait, a walk, a branch and an optimisation,
// and the writers equal to the views they are built from.
#include "gaitcont/io/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "continuation/toy_maps.h"
#include "gaitcont/continuation/branch.h"
#include "gaitcont/models.h"
#include "gaitcont/poincare/gait.h"

namespace gaitcont {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<std::string> Keys(const OrderedJson& j) {
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  return keys;
}

// A non-finite double anywhere in the value. nlohmann would print one as null too, but the
// layer must not rely on that: it writes null itself, so the value holds none.
bool HasNonFinite(const OrderedJson& j) {
  if (j.is_number_float()) return !std::isfinite(j.get<double>());
  for (const auto& e : j) {
    if ((e.is_array() || e.is_object() || e.is_number_float()) && HasNonFinite(e)) return true;
  }
  return false;
}

TEST(JsonTest, NonFiniteNumbersAreNull) {
  EXPECT_TRUE(JsonNumber(kNaN).is_null());
  EXPECT_TRUE(JsonNumber(kInf).is_null());
  EXPECT_TRUE(JsonNumber(-kInf).is_null());
  EXPECT_TRUE(JsonNumber(0.1).is_number_float());
  EXPECT_EQ(JsonNumber(0.1).get<double>(), 0.1);
  EXPECT_EQ(JsonArray(std::vector<double>{1.5, kNaN, -kInf}).dump(), "[1.5,null,null]");
  SectionVector z(2);
  z << 0.25, kNaN;
  EXPECT_EQ(JsonArray(z).dump(), "[0.25,null]");
  const OrderedJson m = Multiplier{kNaN, 0.5, kInf};
  EXPECT_EQ(m.dump(), R"({"re":null,"im":0.5,"abs":null})");
  GaitFigures f;
  f.period = 1.25;
  f.speed = kNaN;
  f.monitor_min = -kInf;
  const OrderedJson jf = f;
  EXPECT_EQ(Keys(jf), (std::vector<std::string>{"period", "step_length", "speed",
                                                "specific_resistance", "alpha", "monitor_min"}));
  EXPECT_EQ(jf["period"].get<double>(), 1.25);
  EXPECT_TRUE(jf["speed"].is_null());
  EXPECT_TRUE(jf["monitor_min"].is_null());
}

TEST(JsonTest, ParamsAreTheMapsInItsOrder) {
  const auto map = MakeReturnMap("torso_biped");
  const OrderedJson p = JsonParams(*map);
  std::vector<std::string> expected;
  for (const auto& info : map->parameter_info()) expected.push_back(info.name);
  for (const auto& c : map->choice_info()) expected.push_back(c.name);
  EXPECT_EQ(Keys(p), expected);
  for (const auto& info : map->parameter_info()) {
    EXPECT_EQ(p[info.name].get<double>(), map->GetParameter(info.name)) << info.name;
  }
}

TEST(JsonTest, GaitHasTheReportsKeysAndNumbers) {
  const auto map = MakeReturnMap("torso_biped");
  GaitOptions o;
  o.floquet_fd = true;
  const GaitResult g = SolveGait(*map, o);
  ASSERT_TRUE(g.converged) << g.fixed_point.FullReport();
  const GaitRunInfo info{"newton", "both"};
  const OrderedJson j = WithMonitorNames(GaitView{*map, g, info}, *map);
  EXPECT_EQ(GaitReportJson(*map, g, info), JsonText(j));
  EXPECT_EQ(Keys(j), (std::vector<std::string>{"model",
                                               "params",
                                               "converged",
                                               "fixed_point",
                                               "residual",
                                               "iterations",
                                               "period",
                                               "step_length",
                                               "speed",
                                               "specific_resistance",
                                               "alpha",
                                               "thetaH_dot_min",
                                               "impact_energy_loss",
                                               "multipliers",
                                               "max_multiplier_abs",
                                               "stable",
                                               "monitor",
                                               "solver",
                                               "floquet",
                                               "version",
                                               "section",
                                               "termination",
                                               "message",
                                               "map_evaluations",
                                               "residual_history",
                                               "period_steps",
                                               "found_by",
                                               "attempts",
                                               "multipliers_exact",
                                               "multipliers_fd",
                                               "input_work",
                                               "invariant_drift",
                                               "integrator"}));
  EXPECT_EQ(j["params"], JsonParams(*map));
  ASSERT_EQ(j["fixed_point"].size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(j["fixed_point"][i].get<double>(), g.fixed_point.z[i]);
  EXPECT_EQ(j["speed"].get<double>(), g.figures.speed);
  EXPECT_EQ(j["thetaH_dot_min"].get<double>(), g.figures.monitor_min);  // the model's name
  EXPECT_EQ(j["monitor"]["name"], "thetaH_dot");
  EXPECT_EQ(j["monitor"]["unit"], "rad/s");
  EXPECT_EQ(j["monitor"]["threshold"].get<double>(), 0.05);
  EXPECT_EQ(j["multipliers"], OrderedJson(*g.floquet()));
  EXPECT_EQ(j["multipliers_exact"], OrderedJson(*g.floquet_exact));
  EXPECT_EQ(j["stable"].get<bool>(), g.stable());
  EXPECT_EQ(j["integrator"], OrderedJson(map->integrator()));
  EXPECT_EQ(Keys(j["integrator"]), (std::vector<std::string>{"method", "rtol", "atol"}));
  // The same gait without its map (a report's other_gaits).
  const OrderedJson alone = g;
  EXPECT_EQ(Keys(alone),
            (std::vector<std::string>{"fixed_point", "residual", "period", "speed", "step_length",
                                      "multipliers", "max_multiplier_abs", "stable"}));
  EXPECT_EQ(alone["fixed_point"], j["fixed_point"]);
  EXPECT_FALSE(HasNonFinite(j)) << j.dump(2);
}

TEST(JsonTest, FailedGaitHasNoNumberThatCouldBeReadAsAGait) {
  const auto map = MakeReturnMap("torso_biped");
  GaitResult g;
  g.converged = false;
  g.fixed_point.termination = FixedPointTermination::kMaxIterations;
  g.fixed_point.message = "no convergence";
  g.fixed_point.z = SectionVector::Constant(3, kNaN);
  g.fixed_point.residual = kInf;
  g.fixed_point.residual_history = {1.0, kNaN};
  g.figures.speed = kNaN;
  g.figures.period = 1.0;  // left over from a failed solve: not written
  GaitAttempt a;
  a.strategy = GaitStrategy::kWarmup;
  a.message = "the walker fell";
  a.map_evaluations = 7;
  g.attempts.push_back(a);
  const OrderedJson j = WithMonitorNames(GaitView{*map, g, GaitRunInfo{"newton", "exact"}}, *map);
  EXPECT_FALSE(j["converged"].get<bool>());
  for (const char* key : {"fixed_point", "residual", "period", "speed", "step_length",
                          "max_multiplier_abs", "stable", "found_by"}) {
    EXPECT_TRUE(j[key].is_null()) << key;
  }
  EXPECT_EQ(j["multipliers"], OrderedJson::array());
  EXPECT_EQ(j["residual_history"], OrderedJson::array());
  EXPECT_FALSE(j.contains("input_work"));
  EXPECT_FALSE(j.contains("multipliers_exact"));
  EXPECT_EQ(j["message"], "no convergence");
  ASSERT_EQ(j["attempts"].size(), 1u);
  EXPECT_EQ(j["attempts"][0].dump(),
            R"({"strategy":"warmup","detail":"","found":false,"message":"the walker fell",)"
            R"("map_evaluations":7})");
  const OrderedJson alone = g;
  EXPECT_TRUE(alone["fixed_point"].is_null());
  EXPECT_TRUE(alone["stable"].is_null());
  EXPECT_FALSE(HasNonFinite(j)) << j.dump(2);
}

TEST(JsonTest, WalkWritesAFailedStepWithoutItsFigures) {
  const auto map = MakeReturnMap("torso_biped");
  WalkResult w;
  StepRecord ok;
  ok.z_start = SectionVector::Constant(3, 0.1);
  ok.z_next = SectionVector::Constant(3, 0.2);
  ok.duration = 0.5;
  ok.figures.step_length = 0.25;
  StepRecord fell = ok;
  fell.outcome = StepOutcome::kFall;
  fell.message = "the hip touched the ground";
  fell.z_next = SectionVector::Constant(3, kNaN);
  w.steps = {ok, fell};
  w.total_time = kNaN;
  const SectionVector z0 = ok.z_start;
  const OrderedJson j = WithMonitorNames(WalkView{*map, z0, w}, *map);
  EXPECT_EQ(WalkReportJson(*map, z0, w), JsonText(j));
  EXPECT_EQ(Keys(j), (std::vector<std::string>{"model", "version", "params", "section", "initial",
                                               "completed", "total_time", "steps"}));
  EXPECT_TRUE(j["total_time"].is_null());
  const OrderedJson& s0 = j["steps"][0];
  const OrderedJson& s1 = j["steps"][1];
  EXPECT_FALSE(s0.contains("message"));
  EXPECT_EQ(s0["speed"].get<double>(), 0.5);
  EXPECT_EQ(s1["message"], "the hip touched the ground");
  EXPECT_TRUE(s1["z_after"].is_null());
  EXPECT_FALSE(s1.contains("speed"));
  EXPECT_EQ(Keys(s1), (std::vector<std::string>{"outcome", "message", "z_before", "z_after",
                                                "period", "failure_time", "invariant_drift",
                                                "thetaH_dot_min", "rhs_evaluations"}));
  // A failed step has no period, the time it failed at instead; a step that failed before
  // its stance was integrated (no right-hand side) has no drift or minimum either.
  EXPECT_TRUE(s1["period"].is_null());
  EXPECT_EQ(s1["failure_time"].get<double>(), 0.5);
  EXPECT_TRUE(s1["invariant_drift"].is_null());
  EXPECT_TRUE(s1["thetaH_dot_min"].is_null());
  EXPECT_FALSE(HasNonFinite(j)) << j.dump(2);
  w.steps[1].rhs_evaluations = 40;
  w.steps[1].min_monitor = 0.01;
  const OrderedJson ran = WithMonitorNames(WalkView{*map, z0, w}, *map);
  EXPECT_EQ(ran["steps"][1]["thetaH_dot_min"].get<double>(), 0.01);
  EXPECT_EQ(ran["steps"][1]["rhs_evaluations"].get<int>(), 40);
}

TEST(JsonTest, BranchWithAFold) {
  // The toy fold (toy_maps.h): from the upper branch at p = 0.55 around the fold at p = 0.3.
  const auto map = testing::FoldMap(0.55);
  ContinuationOptions o;
  o.parameter = "p";
  o.from = 0.55;
  o.to = 0.0;
  o.start_solver.initial_guess = testing::Vec({0.7});
  BranchSummary b = ContinueBranch(map, o);
  ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
  b.settings = {{"c", kNaN}};  // an unset value is null, not NaN
  const std::vector<BranchSummary> branches{b};
  const OrderedJson j = WithMonitorNames(BranchesView{map, branches, o}, map);
  EXPECT_EQ(BranchesJson(branches, map, o), JsonText(j));
  EXPECT_EQ(Keys(j), (std::vector<std::string>{"gaitcont", "model", "parameters", "section",
                                               "options", "branches"}));
  EXPECT_EQ(j["parameters"], JsonParams(map));
  EXPECT_EQ(j["options"]["start"].get<double>(), 0.55);  // start NaN: from
  ASSERT_EQ(j["branches"].size(), 1u);
  const OrderedJson& jb = j["branches"][0];
  EXPECT_EQ(jb, OrderedJson(b));
  EXPECT_TRUE(jb["settings"]["c"].is_null());
  EXPECT_EQ(jb["start_solve"], OrderedJson(b.start_solve));
  EXPECT_TRUE(jb["start_solve"]["converged"].get<bool>());
  ASSERT_EQ(jb["points"].size(), b.points.size());
  const OrderedJson& p0 = jb["points"][0];
  EXPECT_EQ(Keys(p0),
            (std::vector<std::string>{"value", "z", "figures", "multipliers", "max_multiplier_abs",
                                      "stable", "residual", "arclength", "corrector_iterations"}));
  EXPECT_EQ(p0["value"].get<double>(), b.points[0].parameter);
  EXPECT_EQ(p0["figures"], OrderedJson(b.points[0].figures));
  int folds = 0, ends = 0;
  for (std::size_t k = 0; k < b.events.size(); ++k) {
    const OrderedJson& e = jb["events"][k];
    EXPECT_EQ(e["event"], std::string(ToString(b.events[k].type)));
    if (IsBifurcation(b.events[k].type)) {
      ++folds;
      EXPECT_EQ(e["critical"], OrderedJson(b.events[k].critical));
      EXPECT_TRUE(e.contains("test_value"));
      EXPECT_FALSE(e.contains("termination"));
    } else {
      ++ends;
      EXPECT_TRUE(e.contains("termination") && e.contains("outcome"));
      // No step failed at an end that is not physical: no outcome (not "heel_strike").
      if (b.events[k].outcome == StepOutcome::kHeelStrike) {
        EXPECT_TRUE(e["outcome"].is_null()) << e.dump();
      } else {
        EXPECT_EQ(e["outcome"], std::string(ToString(b.events[k].outcome)));
      }
      EXPECT_FALSE(e.contains("critical"));
    }
  }
  EXPECT_EQ(folds, 1);
  EXPECT_GE(ends, 1);
  EXPECT_FALSE(HasNonFinite(j)) << j.dump(2);
}

TEST(JsonTest, OptimizationWithoutAFeasiblePoint) {
  const auto map = MakeReturnMap("torso_biped");
  GaitOptimizationSummary s;
  s.model = "torso_biped";
  s.variables = {{"psi", -0.1, 0.1}};
  s.start = {0.0};
  s.monitor = "thetaH_dot";
  s.min_monitor = -kInf;  // the constraint dropped
  s.message = "no stable gait";
  OptimizerPhase phase;
  phase.name = "cobyla";
  phase.seconds = 1.5;  // not written: the same input gives the same bytes
  s.optimizer.phases.push_back(phase);
  const OrderedJson j = WithMonitorNames(GaitOptimizationView{*map, s}, *map);
  EXPECT_EQ(GaitOptimizationReportJson(*map, s), JsonText(j));
  const std::vector<std::string> keys = Keys(j);
  ASSERT_GE(keys.size(), 4u);
  EXPECT_EQ(keys.front(), "version");
  EXPECT_EQ(keys[keys.size() - 3], "params");
  EXPECT_EQ(keys[keys.size() - 2], "start_params");
  EXPECT_EQ(keys.back(), "integrator");
  // Without an optimum the parameter set is the start's.
  EXPECT_EQ(j["params"], j["start_params"]);
  EXPECT_TRUE(j["min_thetaH_dot"].is_null());
  EXPECT_TRUE(j["optimum"].is_null());
  EXPECT_TRUE(j["speed"].is_null());
  EXPECT_TRUE(j["fixed_point"].is_null());
  EXPECT_TRUE(j["stable"].is_null());  // no gait: neither stable nor unstable
  EXPECT_EQ(j["bounds"].dump(), R"({"psi":[-0.1,0.1]})");
  EXPECT_EQ(j["start"].dump(), R"({"psi":0.0})");
  EXPECT_EQ(Keys(j["phases"][0]),
            (std::vector<std::string>{"name", "nlopt_algorithm", "nlopt_result", "evaluations"}));
  EXPECT_FALSE(HasNonFinite(j)) << j.dump(2);
}

}  // namespace
}  // namespace gaitcont
