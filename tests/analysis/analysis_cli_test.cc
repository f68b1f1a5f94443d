// The analysis commands (sensitivity, lyapunov, orbit, floor-steps): results equal to the
// library's, JSON under the number rule, bad input refused with exit 2 naming the flag, a
// numerical failure exit 3 with no numbers that look like a result.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "analysis/analysis_test_util.h"
#include "cli/cli_test_util.h"
#include "gaitcont/analysis/gait_sensitivity.h"
#include "gaitcont/analysis/lyapunov.h"

namespace gaitcont {
namespace {

using testing::ReadFile;
using testing::RunCliArgs;
using testing::TableOneFile;
using testing::TempDir;

TEST(AnalysisCliTest, SensitivityJsonIsTheLibrarysNorm) {
  const std::string dir = TempDir("analysis_cli_sensitivity");
  const std::string json = dir + "/gsn.json";
  const auto r = RunCliArgs({"sensitivity", "--params", TableOneFile(), "--disturbances",
                             "floor,push:thetadot1", "--json", json});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("disturbance floor: norm"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(json));
  ASSERT_TRUE(j["sensitivity"]["ok"].get<bool>());
  // The library on the same gait (the defaults are Table I, the CLI's integrator defaults).
  auto map = MakeReturnMap("torso_biped");
  const GaitResult g = analysis_test::SolveOrDie(*map);
  SensitivityOptions o;
  o.disturbances = {ParseDisturbance(*map, "floor"), ParseDisturbance(*map, "push:thetadot1")};
  const SensitivityResult s = GaitSensitivity(*map, g.fixed_point.z, o);
  ASSERT_TRUE(s.ok);
  // Both start from the fixed point to 1e-12 (the gait finder's and SolveGait's solves):
  // the norms agree to ~1e-10 relative.
  for (int k = 0; k < 2; ++k) {
    const double cli = j["sensitivity"]["responses"][k]["norm"].get<double>();
    EXPECT_NEAR(cli, s.responses[k].norm, 1e-8 * s.responses[k].norm);
  }
}

TEST(AnalysisCliTest, LyapunovOnTheTableOneGait) {
  const std::string dir = TempDir("analysis_cli_lyapunov");
  const std::string json = dir + "/l.json";
  const auto r = RunCliArgs({"lyapunov", "--params", TableOneFile(), "--transient", "150",
                             "--steps", "100", "--json", json});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(json));
  const double largest = j["lyapunov"]["largest"].get<double>();
  // log |mu_max| of the Table I gait (exact multipliers, README): 0.645911270020.
  EXPECT_NEAR(largest, std::log(0.645911270020), 1e-6);
}

TEST(AnalysisCliTest, FailuresAndBadInput) {
  // A walk that fails in its first step: exit 3, no exponents printed.
  auto r = RunCliArgs({"lyapunov", "--initial", "-0.2,0.3,-0.5", "--steps", "10"});
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("no exponents"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("largest"), std::string::npos) << r.out;
  r = RunCliArgs({"lyapunov", "--steps", "0"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--steps"), std::string::npos) << r.out;
  r = RunCliArgs({"sensitivity", "--disturbances", "wind"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--disturbances"), std::string::npos) << r.out;
  r = RunCliArgs({"sensitivity", "--model", "simplest_walker", "--disturbances", "floor"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = RunCliArgs({"sensitivity", "--indicators", "cadence"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--indicators"), std::string::npos) << r.out;
  r = RunCliArgs({"orbit", "--param", "gamma", "--from", "0.05", "--to", "0.05"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = RunCliArgs({"orbit", "--param", "slope", "--from", "0.05", "--to", "0.06"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--param"), std::string::npos) << r.out;
  // An end beyond the model's range is named by its flag, before any walk.
  r = RunCliArgs({"orbit", "--param", "gamma", "--from", "0.05", "--to", "2"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--to: parameter gamma = 2 is out of range"), std::string::npos) << r.out;
  r = RunCliArgs(
      {"orbit", "--param", "gamma", "--from", "0.05", "--to", "0.06", "--figure", "diagram.txt"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--figure: 'diagram.txt' must end in .svg or .png"), std::string::npos)
      << r.out;
  r = RunCliArgs({"floor-steps", "--model", "simplest_walker"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = RunCliArgs({"floor-steps", "--max-height", "-1"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--max-height"), std::string::npos) << r.out;
}

TEST(AnalysisCliTest, OrbitCsvAndFloorSteps) {
  const std::string dir = TempDir("analysis_cli_orbit");
  const std::string csv = dir + "/orbit.csv";
  const std::string params = std::string(GAITCONT_DATA_DIR) + "/params/compass_gait.yaml";
  auto r =
      RunCliArgs({"orbit", "--params", params, "--param", "gamma", "--from", "0.05", "--to", "0.06",
                  "--points", "3", "--transient", "200", "--keep", "4", "--quiet", "--csv", csv});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string text = ReadFile(csv);
  EXPECT_EQ(text.substr(0, text.find('\n')), "gamma,k,ok,period,theta1,thetadot1,thetadot2");
  // From the model's default start the compass gait walks at 0.05 and 0.055 rad and falls at
  // 0.06 (its basin is narrow): 4 kept states each for the first two values, then one row
  // for the fall carrying no numbers but the parameter, plus the header.
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 10) << text;
  EXPECT_NE(text.find("\n0.059999999999999998,,0,,,,\n"), std::string::npos) << text;
  EXPECT_NE(r.out.find("step 5: fall"), std::string::npos) << r.out;
  r = RunCliArgs({"floor-steps", "--params", TableOneFile(), "--max-height", "0.1", "--tolerance",
                  "1e-3", "--recovery-steps", "100"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("step down"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("step up"), std::string::npos) << r.out;
}

// floor-steps where there is no limit: an unstable gait is refused before any walk (exit 3,
// no number that looks like a limit), and a direction where no height tried is recovered
// from is a reported failure (exit 3; JSON: ok false, height null, the reason), never a limit
// of 0 "back in 0 steps".
TEST(AnalysisCliTest, FloorStepsWithoutALimitPrintNone) {
  const std::string dir = TempDir("analysis_cli_floor_none");
  const std::string compass = std::string(GAITCONT_DATA_DIR) + "/params/compass_gait.yaml";
  auto r = RunCliArgs({"floor-steps", "--params", compass, "--set", "gamma=0.08", "--json",
                       dir + "/unstable.json"});
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("not stable"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("step down"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("walks of up to"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/unstable.json"));
  // A recovery tolerance below the accuracy of z*: not even the undisturbed walk is back.
  const std::string json = dir + "/tight.json";
  r = RunCliArgs({"floor-steps", "--params", TableOneFile(), "--recovery-tolerance", "1e-14",
                  "--max-height", "0.02", "--tolerance", "1e-3", "--recovery-steps", "30", "--json",
                  json});
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("step down  no limit: no height recovered from"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("step up    no limit: no height recovered from"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("in 0 steps"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(json));
  EXPECT_FALSE(j["ok"].get<bool>());
  for (const char* side : {"step_down", "step_up"}) {
    EXPECT_FALSE(j[side]["ok"].get<bool>()) << side;
    EXPECT_TRUE(j[side]["height"].is_null()) << side;
    EXPECT_TRUE(j[side]["recovery_steps"].is_null()) << side;
    EXPECT_NE(j[side]["failure"].get<std::string>().find("undisturbed walk"), std::string::npos)
        << j[side]["failure"];
  }
}

// The simplest walker's structural zero multiplier: the exponent -inf (text "-inf", JSON null
// with zero_directions and a note), the other two reported, exit 0.
TEST(AnalysisCliTest, LyapunovOfAZeroMultiplierIsMinusInfinity) {
  const std::string dir = TempDir("analysis_cli_lyapunov_zero");
  const std::string json = dir + "/l.json";
  const auto r = RunCliArgs({"lyapunov", "--model", "simplest_walker", "--quiet", "--json", json});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("  -inf "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("directions mapped to zero"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(json))["lyapunov"];
  ASSERT_TRUE(j["ok"].get<bool>());
  ASSERT_EQ(j["exponents"].size(), 3u);
  EXPECT_TRUE(j["exponents"][0].is_number());
  EXPECT_TRUE(j["exponents"][1].is_number());
  EXPECT_TRUE(j["exponents"][2].is_null());
  EXPECT_EQ(j["zero_directions"].get<int>(), 1);
  EXPECT_FALSE(j["note"].get<std::string>().empty());
  // The walk settles on the stable gait (|mu| < 1): the largest exponent is negative.
  EXPECT_LT(j["largest"].get<double>(), 0.0);
}

// orbit: period 1 then no period (chaos at 0.089 rad) is no period doubling; a grid where
// every walk falls draws an empty figure saying so and exits 0 as a completed diagram.
TEST(AnalysisCliTest, OrbitWithoutADoublingOrWithoutPoints) {
  const std::string dir = TempDir("analysis_cli_orbit_none");
  const std::string compass = std::string(GAITCONT_DATA_DIR) + "/params/compass_gait.yaml";
  const std::string json = dir + "/pd.json";
  auto r = RunCliArgs({"orbit", "--params", compass, "--param", "gamma", "--from", "0.07", "--to",
                       "0.089", "--points", "2", "--transient", "1500", "--start",
                       "-0.2989,1.1399,0.2164", "--quiet", "--json", json});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("no period doubling seen on this grid"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(json))["orbit"];
  EXPECT_TRUE(j["first_period_doubling"].is_null());
  EXPECT_EQ(j["columns"][0]["period"].get<int>(), 1);
  EXPECT_EQ(j["columns"][1]["period"].get<int>(), 0);
  const std::string svg = dir + "/o.svg";
  r = RunCliArgs({"orbit", "--params", compass,    "--param",   "gamma",       "--from", "0.07",
                  "--to",  "0.08",     "--points", "3",         "--transient", "10",     "--keep",
                  "4",     "--figure", svg,        "--threads", "1",           "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("invalid"), std::string::npos) << r.out;
  ASSERT_TRUE(std::filesystem::is_regular_file(svg)) << r.out;
  EXPECT_NE(ReadFile(svg).find("no value kept a walk"), std::string::npos);
}

// Ctrl-C: `timeout -s INT --preserve-status 0.5` delivers SIGINT after 0.5 s to a run that
// needs minutes (an orbit diagram of 10^4 values, 10^7 Lyapunov steps); it exits 130 within a
// few map evaluations and writes nothing.
testing::CliResult Interrupted(const std::string& args, double* seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string cmd =
      std::string("timeout -s INT --preserve-status 0.5 ") + GAITCONT_CLI + " " + args + " 2>&1";
  testing::CliResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

TEST(AnalysisCliTest, CtrlCStopsAndWritesNothing) {
  const std::string dir = TempDir("analysis_cli_interrupt");
  const std::string compass = std::string(GAITCONT_DATA_DIR) + "/params/compass_gait.yaml";
  for (const std::string& args : {"orbit --params " + compass +
                                      " --param gamma --from 0.05 --to 0.055 --points 10000 "
                                      "--transient 100000 --quiet --csv " +
                                      dir + "/o.csv --json " + dir + "/o.json",
                                  "lyapunov --steps 10000000 --quiet --json " + dir + "/l.json"}) {
    double s = 0;
    const testing::CliResult r = Interrupted(args, &s);
    EXPECT_EQ(r.exit_code, 130) << args << "\n" << r.out;
    EXPECT_LT(s, 5.0) << args;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      ADD_FAILURE() << "left behind: " << e.path();
    }
  }
}

}  // namespace
}  // namespace gaitcont
