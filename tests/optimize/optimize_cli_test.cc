// `gaitcont optimize`: report, JSON keys, exit codes, bad input, agreement with the library.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

#include "cli/cli_test_util.h"
#include "gaitcont/models.h"
#include "gaitcont/optimize/gait_optimizer.h"

namespace gaitcont {
namespace {

using testing::CliResult;
using ::testing::HasSubstr;
using testing::ReadFile;
using testing::RunCli;
using testing::TableOneFile;
using testing::TempDir;

TEST(OptimizeCliTest, DefaultRunJsonHasTheDocumentedKeysAndMatchesTheLibrary) {
  const std::string dir = TempDir("optimize_json");
  const CliResult r = RunCli("optimize --params " + TableOneFile() + " --json " + dir + "/o.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("Optimum"));
  EXPECT_THAT(r.out, HasSubstr("gain over the start"));
  EXPECT_THAT(r.out, HasSubstr("multipliers"));
  const auto j = nlohmann::json::parse(ReadFile(dir + "/o.json"));
  for (const char* key :
       {"vars", "bounds", "algorithm", "optimum", "speed", "max_multiplier_abs", "stable",
        "evaluations", "start_speed", "multipliers", "termination", "gain", "params"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["vars"], nlohmann::json::parse(R"(["psi", "R"])"));
  EXPECT_EQ(j["bounds"]["psi"], nlohmann::json::parse("[-0.3, 0.3]"));
  EXPECT_EQ(j["bounds"]["R"], nlohmann::json::parse("[0.0, 0.5]"));
  EXPECT_EQ(j["algorithm"], "direct-l");
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_LE(j["max_multiplier_abs"].get<double>(), 0.95);
  EXPECT_GT(j["speed"].get<double>(), j["start_speed"].get<double>());
  EXPECT_EQ(j["multipliers"].size(), 3u);
  // The same numbers as the library with the same options, to the last digit.
  auto map = MakeReturnMap("torso_biped");
  const GaitOptimizationOptions defaults;
  const GaitOptimizationSummary s = OptimizeGait(*map, defaults);
  ASSERT_TRUE(s.IsSolutionUsable());
  EXPECT_EQ(j["optimum"]["psi"].get<double>(), s.optimum[0]);
  EXPECT_EQ(j["optimum"]["R"].get<double>(), s.optimum[1]);
  EXPECT_EQ(j["speed"].get<double>(), s.speed);
  EXPECT_EQ(j["start_speed"].get<double>(), s.start_speed());
  EXPECT_EQ(j["evaluations"].get<long>(), s.optimizer.evaluations);
  // The optimum lies on R's upper bound: the report and the JSON say so; the bounds carry
  // their units.
  EXPECT_THAT(r.out, HasSubstr("R      = +0.500000000 m  (on the upper bound)"));
  EXPECT_THAT(r.out, HasSubstr("Note: R = 0.5 m is on its upper bound: the optimum may lie "
                               "beyond it"));
  EXPECT_THAT(r.out, HasSubstr("psi    in [-0.3, 0.3] rad"));
  EXPECT_EQ(j["on_bounds"], nlohmann::json::parse(R"(["R = 0.5 m is on its upper bound"])"));
  EXPECT_EQ(j["units"]["R"], "m");
  // The counts add up: the points solved are the start and the evaluations (the first of
  // which is the start itself), the gait solves the warm and the cold ones.
  const long points = j["points_solved"].get<long>();
  EXPECT_EQ(points, 1 + j["evaluations"].get<long>() - j["start_reused"].get<long>());
  EXPECT_EQ(j["gait_solves"].get<long>(),
            j["warm_starts"].get<long>() + j["cold_starts"].get<long>());
  EXPECT_GE(j["gait_solves"].get<long>(), points - j["inadmissible_points"].get<long>());
  EXPECT_THAT(r.out, HasSubstr(fmt::format("points solved {} = 1 start + {} evaluations", points,
                                           j["evaluations"].get<long>())));
  const long evaluations = j["evaluations"].get<long>();
  const long feasible = j["feasible_evaluations"].get<long>();
  const long undefined = j["undefined_evaluations"].get<long>();
  EXPECT_THAT(r.out, HasSubstr(fmt::format("evaluations  {} = {} feasible + {} infeasible + {} "
                                           "undefined",
                                           evaluations, feasible,
                                           evaluations - feasible - undefined, undefined)));
  // `params` are the optimum's parameter set, `start_params` the start's.
  EXPECT_EQ(j["params"]["R"].get<double>(), s.optimum[1]);
  EXPECT_EQ(j["params"]["psi"].get<double>(), s.optimum[0]);
  EXPECT_EQ(j["start_params"]["R"].get<double>(), 0.3);
}

TEST(OptimizeCliTest, TheSavedOptimumReadsBackAsAParameterFile) {
  const std::string dir = TempDir("optimize_save");
  const CliResult r = RunCli(
      "optimize --quiet --vars psi --bounds psi=-0.1:0.2 --algorithm cobyla --set R=0.4 "
      "--json " +
      dir + "/o.json --save-params " + dir + "/best.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(dir + "/o.json"));
  const std::string yaml = ReadFile(dir + "/best.yaml");
  EXPECT_THAT(yaml, HasSubstr("model: torso_biped\n"));
  EXPECT_THAT(yaml, HasSubstr("# gaitcont optimize: the speed"));
  // The gait of the saved parameters is the optimum's, to the solver's accuracy.
  const CliResult g = RunCli("gait --params " + dir + "/best.yaml --json " + dir + "/g.json");
  ASSERT_EQ(g.exit_code, 0) << g.out;
  const auto gj = nlohmann::json::parse(ReadFile(dir + "/g.json"));
  EXPECT_EQ(gj["params"]["psi"].get<double>(), j["optimum"]["psi"].get<double>());
  EXPECT_EQ(gj["params"]["R"].get<double>(), 0.4);
  EXPECT_EQ(gj["params"], j["params"]);
  EXPECT_NEAR(gj["speed"].get<double>(), j["speed"].get<double>(), 1e-9);
  // No optimum: no file.
  const CliResult none = RunCli(
      "optimize --quiet --margin 0.9 --max-evaluations 40 "
      "--max-local-evaluations 40 --save-params " +
      dir + "/no.yaml");
  EXPECT_EQ(none.exit_code, 3) << none.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/no.yaml"));
}

TEST(OptimizeCliTest, TheStabilityMarginObjectiveFindsAMoreStableGait) {
  const std::string dir = TempDir("optimize_margin");
  const CliResult r = RunCli(
      "optimize --quiet --objective stability_margin --vars psi --bounds psi=-0.1:0.08 "
      "--algorithm cobyla --json " +
      dir + "/o.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("gaitcont optimize — most stable gait of model torso_biped"));
  const auto j = nlohmann::json::parse(ReadFile(dir + "/o.json"));
  EXPECT_EQ(j["objective"], "stability_margin");
  const double margin = j["objective_value"].get<double>();
  EXPECT_DOUBLE_EQ(margin, 1.0 - j["max_multiplier_abs"].get<double>());
  // More stable than the start (Table I: max |mu| 0.6459).
  EXPECT_GT(margin, 1.0 - j["start_max_multiplier_abs"].get<double>() + 1e-3);
}

TEST(OptimizeCliTest, TheSpecificResistanceObjectiveMeetsTheTargetSpeed) {
  // Under UVPDW the specific resistance is tan(phi) and the speed grows with phi: the least
  // specific resistance at 0.45 m/s is the phi of that speed.
  const std::string dir = TempDir("optimize_sr");
  const CliResult r = RunCli(
      "optimize --quiet --objective specific_resistance --target-speed 0.45 "
      "--speed-tolerance 0.005 --vars phi --bounds phi=0.002:0.02 --algorithm cobyla --json " +
      dir + "/o.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(dir + "/o.json"));
  EXPECT_EQ(j["objective"], "specific_resistance");
  EXPECT_EQ(j["target_speed"].get<double>(), 0.45);
  const double v = j["speed"].get<double>();
  EXPECT_LE(std::abs(v - 0.45), 0.005);
  const double phi = j["optimum"]["phi"].get<double>();
  EXPECT_NEAR(j["objective_value"].get<double>(), std::tan(phi), 1e-6);
  // The slowest gait allowed: near the lower edge of the speed band.
  EXPECT_LT(v, 0.45 - 0.003);
  EXPECT_LT(phi, 0.01);  // slower than Table I's 0.488 m/s at phi = 0.01
}

TEST(OptimizeCliTest, VarsBoundsAndAlgorithmAreHonoured) {
  const std::string dir = TempDir("optimize_vars");
  const CliResult r = RunCli(
      "optimize --quiet --vars psi --bounds psi=-0.1:0.2 --algorithm cobyla "
      "--margin 0.1 --set R=0.4 --json " +
      dir + "/o.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(dir + "/o.json"));
  EXPECT_EQ(j["vars"], nlohmann::json::parse(R"(["psi"])"));
  EXPECT_EQ(j["algorithm"], "cobyla");
  EXPECT_EQ(j["margin"].get<double>(), 0.1);
  EXPECT_EQ(j["params"]["R"].get<double>(), 0.4);  // held
  const double psi = j["optimum"]["psi"].get<double>();
  EXPECT_GE(psi, -0.1);
  EXPECT_LE(psi, 0.2);
  EXPECT_LE(j["max_multiplier_abs"].get<double>(), 0.9);
  EXPECT_EQ(j["phases"].size(), 1u);  // cobyla has no polish phase
}

TEST(OptimizeCliTest, NoFeasiblePointExitsThreeWithNullOptimum) {
  const std::string dir = TempDir("optimize_none");
  const CliResult r = RunCli(
      "optimize --quiet --margin 0.9 --max-evaluations 40 "
      "--max-local-evaluations 40 --json " +
      dir + "/o.json");
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_THAT(r.out, HasSubstr("no stable gait"));
  const auto j = nlohmann::json::parse(ReadFile(dir + "/o.json"));
  EXPECT_TRUE(j["optimum"].is_null());
  EXPECT_TRUE(j["speed"].is_null());
  EXPECT_TRUE(j["stable"].is_null());  // no gait: neither stable nor unstable
  EXPECT_EQ(j["termination"], "no_feasible_point");
}

TEST(OptimizeCliTest, BadInputExitsTwoNamingTheField) {
  struct Case {
    const char* args;
    const char* expect;
  };
  for (const Case& c : {
           Case{"--vars psy", "--vars: 'psy' is not a numeric parameter"},
           Case{"--vars psi,psi", "--vars: 'psi' is named twice"},
           Case{"--bounds R=0:1", "a + b"},
           Case{"--bounds R=-0.1:0.5", "lower bound of R"},
           Case{"--bounds psi=0.3:-0.3", "lower < upper"},
           Case{"--bounds psi=0:x", "--bounds (psi)"},
           Case{"--bounds m=1:2", "'m' is not among the optimised variables"},
           Case{"--vars psi,l_T", "no bounds for 'l_T'"},
           Case{"--algorithm simplex", "one of cobyla, direct-l, mlsl, isres"},
           Case{"--margin 1", "margin"},
           Case{"--xtol 0", "xtol"},
           Case{"--max-evaluations 0", "max_global_evaluations"},
           Case{"--json /nonexistent_dir/o.json", "--json"},
           Case{"--save-params /nonexistent_dir/b.yaml", "--save-params"},
           Case{"--objective fastest", "one of speed, stability_margin, specific_resistance"},
           Case{"--objective specific_resistance", "--target-speed"},
           Case{"--objective specific_resistance --target-speed -1", "--target-speed"},
           Case{"--target-speed 0.4", "--target-speed: allowed only with --objective"},
           Case{"--speed-tolerance 0", "--speed-tolerance"},
       }) {
    const CliResult r = RunCli(std::string("optimize --quiet ") + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out;
    EXPECT_THAT(r.out, HasSubstr(c.expect)) << c.args;
  }
}

}  // namespace
}  // namespace gaitcont
