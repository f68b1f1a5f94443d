// The command line over the registry: `gaitcont models` lists the models with their
// parameters and units, and `gaitcont gait --model NAME` finds the classic models' gaits
// (compared with data/benchmarks and the rimless wheel's closed form).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "benchmarks.h"
#include "cli/cli_test_util.h"
#include "gaitcont/model/rimless_wheel.h"
#include "gaitcont/models.h"

namespace gaitcont {
namespace {

using ::gaitcont::testing::BenchmarkValue;
using ::gaitcont::testing::CliResult;
using ::gaitcont::testing::Doubles;
using ::gaitcont::testing::ReadFile;
using ::gaitcont::testing::RunCli;
using ::gaitcont::testing::TempDir;
using ::testing::HasSubstr;

// The CLI's default integration tolerance rtol = 1e-11 and Newton's residual 1e-12: the
// 1e-9 asked for the published simplest-walker fixed point holds with two decades of margin.
constexpr double kCliTolerance = 1e-9;

// The block of `gaitcont models` output that describes one model (up to the blank line).
std::string Block(const std::string& out, const std::string& name) {
  const std::size_t at = out.find(name + "\n");
  if (at == std::string::npos) return "";
  return out.substr(at, out.find("\n\n", at) - at);
}

TEST(ClassicCli, ModelsListsTheModelsWithParametersAndUnits) {
  const CliResult r = RunCli("models");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const auto& m : ListModels()) {
    const std::string block = Block(r.out, m.name);
    ASSERT_FALSE(block.empty()) << m.name << " missing from\n" << r.out;
    for (const auto& p : m.parameters) {
      // "    NAME     UNIT     default ...": the name and its unit on one line.
      const std::size_t line = block.find("    " + p.name + " ");
      ASSERT_NE(line, std::string::npos) << m.name << ": " << p.name << "\n" << block;
      const std::string text = block.substr(line, block.find('\n', line) - line);
      EXPECT_NE(text.find(" " + p.unit + " "), std::string::npos) << text;
    }
  }
  const std::vector<std::string> names = {"torso_biped", "rimless_wheel", "simplest_walker",
                                          "kneed_walker"};
  for (const auto& n : names) EXPECT_FALSE(Block(r.out, n).empty()) << n;
  // Their own parameter names: the wheel's spoke geometry, the walker's single slope.
  EXPECT_NE(Block(r.out, "rimless_wheel").find("    alpha    rad"), std::string::npos);
  EXPECT_NE(Block(r.out, "rimless_wheel").find("    l        m"), std::string::npos);
  EXPECT_NE(Block(r.out, "simplest_walker").find("    gamma    rad"), std::string::npos);
  EXPECT_EQ(Block(r.out, "simplest_walker").find("    m "), std::string::npos);
  // What each model declares of itself: its monitor, its failure kinds, its design variables.
  const std::string torso = Block(r.out, "torso_biped");
  EXPECT_THAT(torso, HasSubstr("monitor: thetaH_dot (thetadot_H, rad/s)"));
  EXPECT_THAT(torso, HasSubstr("a usable gait keeps its minimum >= 0.05"));
  EXPECT_THAT(torso, HasSubstr("failures: fall (physical"));
  EXPECT_THAT(torso, HasSubstr("singularity (physical"));
  EXPECT_THAT(torso, HasSubstr("design variables: psi in [-0.3, 0.3], R in [0, 0.5]"));
  const std::string wheel = Block(r.out, "rimless_wheel");
  EXPECT_THAT(wheel, HasSubstr("failures: rolls_back (physical"));
  EXPECT_THAT(wheel, HasSubstr("design variables: alpha in [0.2, 0.45]"));
  EXPECT_THAT(Block(r.out, "simplest_walker"), HasSubstr("design variables: none proposed"));
}

TEST(ClassicCli, ModelsNamedListsThatModelOnly) {
  const CliResult all = RunCli("models");
  const CliResult one = RunCli("models rimless_wheel");
  ASSERT_EQ(one.exit_code, 0) << one.out;
  EXPECT_EQ(Block(one.out, "rimless_wheel"), Block(all.out, "rimless_wheel"));
  EXPECT_TRUE(Block(one.out, "torso_biped").empty()) << one.out;
  const CliResult bad = RunCli("models rimless_whee");
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("unknown model 'rimless_whee': allowed torso_biped"), std::string::npos)
      << bad.out;
}

TEST(ClassicCli, SimplestWalkerGaitIsBhounsules) {
  const std::string dir = TempDir("classic_simplest");
  const CliResult r =
      RunCli("gait --model simplest_walker --set gamma=0.009 --json " + dir + "/g.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(dir + "/g.json"));
  EXPECT_EQ(j["model"], "simplest_walker");
  EXPECT_EQ(j["params"]["gamma"].get<double>(), 0.009);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_EQ(j["section"], nlohmann::json({"theta", "thetadot", "phidot"}));
  // fixed_point holds (theta, thetadot, phidot); the published state is
  // [theta, thetadot, phi = 2 theta, phidot] (Bhounsule 2014, unverified, reproduced to 8e-14).
  const YAML::Node v =
      BenchmarkValue("simplest_walker.yaml", "stable_gait_gamma_0009_bhounsule2014");
  const std::vector<double> x = Doubles(v["fixed_point"]);
  ASSERT_EQ(j["fixed_point"].size(), 3u);
  EXPECT_NEAR(j["fixed_point"][0].get<double>(), x[0], kCliTolerance);
  EXPECT_NEAR(j["fixed_point"][1].get<double>(), x[1], kCliTolerance);
  EXPECT_NEAR(2 * j["fixed_point"][0].get<double>(), x[2], kCliTolerance);
  EXPECT_NEAR(j["fixed_point"][2].get<double>(), x[3], kCliTolerance);
  // Three multipliers (exact): the published complex pair and the structural zero.
  ASSERT_EQ(j["multipliers"].size(), 3u);
  const auto published = ::gaitcont::testing::Complexes(v["multipliers"]);
  for (int k = 0; k < 2; ++k) {
    const std::complex<double> mu(j["multipliers"][k]["re"].get<double>(),
                                  j["multipliers"][k]["im"].get<double>());
    EXPECT_LT(std::min(std::abs(mu - published[0]), std::abs(mu - published[1])), kCliTolerance);
  }
  EXPECT_LT(j["multipliers"][2]["abs"].get<double>(), 1e-12);
  EXPECT_LT(j["max_multiplier_abs"].get<double>(), 1.0);
}

// The kneed walker (two phases per step) finds its gait from its parameters alone: the
// reproduced gait of kneed_walker.yaml (CLI tolerances: the margin above holds), stable.
TEST(ClassicCli, KneedWalkerGaitFromItsParametersAlone) {
  const std::string dir = TempDir("classic_kneed");
  const CliResult r = RunCli("gait --model kneed_walker --json " + dir + "/g.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(dir + "/g.json"));
  EXPECT_EQ(j["model"], "kneed_walker");
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_TRUE(j["stable"].get<bool>());
  const YAML::Node v = BenchmarkValue("kneed_walker.yaml", "default_gait_reproduced");
  const std::vector<double> z = Doubles(v["section"]);
  ASSERT_EQ(j["fixed_point"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(j["fixed_point"][i].get<double>(), z[i], kCliTolerance) << i;
  }
  ASSERT_EQ(j["multipliers"].size(), 3u);
}

// The compass gait as the seed walker's passive limit (data/params/compass_gait.yaml), found
// by the gait finder from the parameters alone: its hip rate runs negative over the step, which
// is no standstill. Period as reproduced in data/benchmarks/compass_gait.yaml (10 digits, the
// CLI's rtol 1e-11 leaves a margin of 10).
TEST(ClassicCli, CompassGaitFromItsParameterFileAlone) {
  const std::string dir = TempDir("classic_compass");
  const CliResult r = RunCli("gait --params " + std::string(GAITCONT_DATA_DIR) +
                             "/params/compass_gait.yaml --json " + dir + "/g.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(dir + "/g.json"));
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_TRUE(j["stable"].get<bool>());
  const YAML::Node v = BenchmarkValue("compass_gait.yaml", "fixed_point_3deg_reproduced");
  EXPECT_NEAR(j["period"].get<double>(), v["step_period_s"]["g_9_81"].as<double>(), 1e-9);
}

TEST(ClassicCli, RimlessWheelGaitIsTheClosedForm) {
  const std::string dir = TempDir("classic_rimless");
  const CliResult r = RunCli("gait --model rimless_wheel --json " + dir + "/g.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(dir + "/g.json"));
  EXPECT_EQ(j["model"], "rimless_wheel");
  const RimlessWheelParams p;  // the defaults the CLI used
  for (const auto& info : RimlessWheelParams::Info()) {
    EXPECT_EQ(j["params"][info.name].get<double>(), p.Get(info.name)) << info.name;
  }
  // omega* = cot(2 alpha) sqrt(4 (g/l) sin alpha sin gamma), multiplier cos^2(2 alpha).
  const double w =
      std::sqrt(4 * p.g / p.l * std::sin(p.alpha) * std::sin(p.gamma)) / std::tan(2 * p.alpha);
  ASSERT_EQ(j["fixed_point"].size(), 1u);
  EXPECT_NEAR(j["fixed_point"][0].get<double>(), w, kCliTolerance);
  ASSERT_EQ(j["multipliers"].size(), 1u);
  EXPECT_NEAR(j["multipliers"][0]["re"].get<double>(), std::pow(std::cos(2 * p.alpha), 2),
              kCliTolerance);
  EXPECT_TRUE(j["stable"].get<bool>());
  // And the yaml's value for these (Tedrake's figure) parameters.
  EXPECT_NEAR(
      j["fixed_point"][0].get<double>(),
      BenchmarkValue("rimless_wheel.yaml", "tedrake_example_gamma_008")["omega_plus"].as<double>(),
      kCliTolerance);
}

// Spokes that close up (alpha -> 0): any rolling rate maps to itself (|mu| = 1), with steps
// of no length in no time. A fixed point of the map, but no gait: not reported as one.
TEST(ClassicCli, ARimlessWheelWithoutStepsHasNoGait) {
  const CliResult r = RunCli("gait --model rimless_wheel --set alpha=1e-300");
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("converged to a degenerate gait"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("period T"), std::string::npos) << r.out;  // no figures of a gait
  // Small spokes still walk: alpha = 0.01 (314 spokes) has its closed-form gait.
  const CliResult small = RunCli("gait --model rimless_wheel --set alpha=0.01");
  EXPECT_EQ(small.exit_code, 0) << small.out;
}

TEST(ClassicCli, ModelParametersAreTheModelsOwn) {
  // --set takes each model's names: a torso-biped name is unknown to the simplest walker, and
  // an out-of-range slope is bad input (exit 2) naming the field.
  CliResult r = RunCli("gait --model simplest_walker --set m_T=5");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("m_T"), std::string::npos) << r.out;
  r = RunCli("gait --model rimless_wheel --set alpha=1.0");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("alpha"), std::string::npos) << r.out;
  // A wheel without a rolling gait (gamma = 0.01 < alpha: too slow to vault) is a reported
  // numerical outcome (exit 3), not a crash.
  r = RunCli("gait --model rimless_wheel --set gamma=0.01");
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("NO GAIT FOUND"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace gaitcont
