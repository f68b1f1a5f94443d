// `gaitcont gait`: report, JSON keys, exit codes, and agreement with the library.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli/cli_test_util.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/models.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/version.h"

namespace gaitcont {
namespace {

using testing::CliResult;
using testing::ReadFile;
using testing::RunCli;
using testing::TableOneFile;
using testing::TempDir;

TEST(GaitCliTest, TableOneJsonHasTheDocumentedKeysAndMatchesTheLibrary) {
  const std::string dir = TempDir("gait_json");
  const CliResult r = RunCli("gait --params " + TableOneFile() + " --json " + dir +
                             "/g.json --trajectory " + dir + "/t.csv");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("STABLE"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(dir + "/g.json"));
  for (const char* key :
       {"model", "params", "converged", "fixed_point", "residual", "iterations", "period",
        "step_length", "speed", "specific_resistance", "alpha", "thetaH_dot_min",
        "impact_energy_loss", "multipliers", "max_multiplier_abs", "stable", "solver", "floquet"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["model"], "torso_biped");
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_TRUE(j["stable"].get<bool>());
  ASSERT_EQ(j["fixed_point"].size(), 3u);
  ASSERT_EQ(j["multipliers"].size(), 3u);
  for (const auto& m : j["multipliers"]) {
    EXPECT_TRUE(m.contains("re") && m.contains("im") && m.contains("abs"));
  }
  EXPECT_NEAR(j["specific_resistance"].get<double>(), std::tan(0.01), 1e-9);
  // Same numbers as the library, to the last digit (same code path, same options).
  auto map = MakeReturnMap("torso_biped");
  GaitFinderOptions o;
  o.gait.floquet_fd = true;
  const GaitResult g = FindGait(*map, o);
  ASSERT_TRUE(g.converged);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(j["fixed_point"][i].get<double>(), g.fixed_point.z[i]);
  EXPECT_EQ(j["speed"].get<double>(), g.figures.speed);
  EXPECT_EQ(j["max_multiplier_abs"].get<double>(), g.max_multiplier_abs());
  // The trajectory is one period of that gait.
  const std::string csv = ReadFile(dir + "/t.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,theta1,theta2,theta3,dtheta1,dtheta2,dtheta3,u1,u2,E,Xg,Zg");
  std::istringstream lines(csv);
  std::string line, last;
  std::getline(lines, line);
  std::getline(lines, line);
  EXPECT_EQ(std::stod(line.substr(line.find(',') + 1)), g.fixed_point.z[0]);  // theta1 at t = 0
  while (std::getline(lines, line)) last = line;
  EXPECT_LE(std::stod(last), j["period"].get<double>());
  EXPECT_GT(std::stod(last), j["period"].get<double>() - 0.005 - 1e-12);
}

TEST(GaitCliTest, CeresSolverAndExactOnlyFloquet) {
  const std::string dir = TempDir("gait_ceres");
  const CliResult r = RunCli("gait --params " + TableOneFile() +
                             " --solver ceres --floquet exact --json " + dir + "/g.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(dir + "/g.json"));
  EXPECT_EQ(j["solver"], "ceres");
  EXPECT_EQ(j["floquet"], "exact");
  EXPECT_LE(j["residual"].get<double>(), 1e-12);
  EXPECT_FALSE(j.contains("multipliers_fd"));
}

TEST(GaitCliTest, NoGaitExitsThreeWithTheReason) {
  const std::string dir = TempDir("gait_none");
  const CliResult r = RunCli("gait --set phi=0 --json " + dir + "/g.json");
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("NO GAIT FOUND"), std::string::npos) << r.out;
  const std::string text = ReadFile(dir + "/g.json");
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  const auto j = nlohmann::json::parse(text);
  EXPECT_FALSE(j["converged"].get<bool>());
  EXPECT_TRUE(j["stable"].is_null()) << j["stable"];  // unknown, not "unstable"
  EXPECT_TRUE(j["fixed_point"].is_null());
  EXPECT_TRUE(j["residual"].is_null());
  EXPECT_FALSE(j["message"].get<std::string>().empty());
}

TEST(GaitCliTest, BadInputExitsTwoNamingTheField) {
  struct Case {
    std::string args, needle;
  };
  for (const Case& c : std::vector<Case>{
           {"gait --set m=-1", "m"},
           {"gait --set R=1.5", "R"},
           {"gait --set psi=2", "psi"},
           {"gait --set nope=1", "nope"},
           {"gait --set m=abc", "m"},
           {"gait --set control=pid", "control"},
           {"gait --guess 1,2", "--guess"},
           {"gait --guess a,b,c", "--guess"},
           {"gait --solver lm", "solver"},
           {"gait --floquet maybe", "--floquet"},
           {"gait --rtol 0", "rtol"},
           {"gait --json /nonexistent_dir/g.json", "--json"},
           {"gait --params /nonexistent.yaml", "nonexistent.yaml"},
           {"gait --model nosuch", "nosuch"},
           {"gait --unknown-flag", "unknown-flag"},
       }) {
    const CliResult r = RunCli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.needle), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_EQ(r.out.find("terminate called"), std::string::npos) << r.out;
  }
}

TEST(GaitCliTest, HelpListsWorkingSubcommandsAndVersionPrints) {
  const CliResult h = RunCli("--help");
  EXPECT_EQ(h.exit_code, 0);
  for (const char* sub : {"simulate", "gait", "models"})
    EXPECT_NE(h.out.find(sub), std::string::npos) << sub;
  const CliResult v = RunCli("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find(GAITCONT_VERSION), std::string::npos) << v.out;
}

}  // namespace
}  // namespace gaitcont
