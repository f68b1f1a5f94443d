// The `gaitcont simulate` command line, run as a program: exit codes, the CSV trajectory and
// the JSON records it writes, its failure report and its refusal of bad --set values.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_test_util.h"
#include "gaitcont/model/torso_biped_params.h"
#include "gaitcont/models.h"

namespace gaitcont {
namespace {

using testing::CliResult;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunCli;
using testing::TableOneFile;
using testing::TempDir;

// The CSV holds %.17g numbers: theta3 = (theta1 + theta2)/2 + psi to round-off.
constexpr double kCsvRoundOff = 1e-15;

std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(SimulateCli, ThreeStepsWriteCsvAndJson) {
  const std::string dir = TempDir("simulate_three_steps");
  const std::string csv = dir + "/walk.csv", json = dir + "/walk.json";
  const CliResult r =
      RunCli("simulate --params " + TableOneFile() + " --steps 3 --csv " + csv + " --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("All 3 steps completed"));
  // The table's monitor column is named by the model's symbol.
  EXPECT_THAT(r.out, HasSubstr("min thetadot_H"));
  const CliResult sw = RunCli("simulate --model simplest_walker --steps 1");
  ASSERT_EQ(sw.exit_code, 0) << sw.out;
  EXPECT_THAT(sw.out, HasSubstr("min -thetadot"));
  EXPECT_THAT(sw.out, Not(HasSubstr("thetadot_H")));

  const auto rows = ReadCsv(csv);
  ASSERT_GT(rows.size(), 50u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"t", "theta1", "theta2", "theta3", "dtheta1",
                                               "dtheta2", "dtheta3", "u1", "u2", "E", "Xg", "Zg"}));
  const double psi = TorsoBipedParams{}.psi;
  double t_prev = -1;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 12u) << "row " << k;
    std::vector<double> v;
    for (const auto& c : rows[k]) v.push_back(std::stod(c));
    for (double x : v) ASSERT_TRUE(std::isfinite(x)) << "row " << k;
    EXPECT_GT(v[0], t_prev) << "time increases, row " << k;
    t_prev = v[0];
    EXPECT_NEAR(v[3], (v[1] + v[2]) / 2 + psi, kCsvRoundOff) << "row " << k;  // Eq. (3)
    EXPECT_NEAR(v[6], (v[4] + v[5]) / 2, kCsvRoundOff) << "row " << k;        // Eq. (4)
    EXPECT_EQ(v[8], 0.0) << "u2 = 0 under Eq. (42), row " << k;
  }

  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["model"], "torso_biped");
  EXPECT_EQ(j["completed"], true);
  ASSERT_EQ(j["steps"].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& s = j["steps"][k];
    EXPECT_EQ(s["outcome"], "heel_strike");
    ASSERT_TRUE(s.contains("z_before") && s.contains("z_after")) << s.dump();
    ASSERT_EQ(s["z_before"].size(), 3u);
    ASSERT_EQ(s["z_after"].size(), 3u);
    if (k > 0) {
      EXPECT_EQ(s["z_before"], j["steps"][k - 1]["z_after"]) << "steps chain";
    }
  }
  // The walk starts at the model's default start.
  const SectionVector z0 = MakeReturnMap("torso_biped")->DefaultStart();
  EXPECT_EQ(j["steps"][0]["z_before"], nlohmann::json(std::vector<double>(z0.begin(), z0.end())));
}

TEST(SimulateCli, TooSlowStartExitsThreeWithTheOutcome) {
  const CliResult r =
      RunCli("simulate --params " + TableOneFile() + " --steps 3 --initial=-0.2,0.1,-0.1");
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_THAT(r.out, HasSubstr("singularity"));
  EXPECT_THAT(r.out, HasSubstr("FAILED at step 1"));
  EXPECT_THAT(r.out, HasSubstr("thetadot_H reached 0"));
  // The step's collapse towards the singularity is recognised and the step ended there ...
  EXPECT_THAT(r.out, HasSubstr("(anticipated: the failure function at"));
  // ... unless asked to integrate on to the zero itself: the same failure, later.
  const CliResult plain = RunCli("simulate --params " + TableOneFile() +
                                 " --steps 3 --initial=-0.2,0.1,-0.1 --no-anticipation");
  EXPECT_EQ(plain.exit_code, 3) << plain.out;
  EXPECT_THAT(plain.out, HasSubstr("thetadot_H reached 0"));
  EXPECT_THAT(plain.out, Not(HasSubstr("anticipated")));
}

TEST(SimulateCli, BadSetExitsTwoNamingTheField) {
  for (const auto& [set, field] :
       std::vector<std::pair<std::string, std::string>>{{"m=-1", "parameter m = -1"},
                                                        {"m=abc", "--set m"},
                                                        {"foo=1", "'foo'"},
                                                        {"control=foo", "control"},
                                                        {"R=2", "parameter R = 2"}}) {
    const CliResult r = RunCli("simulate --params " + TableOneFile() + " --set " + set);
    EXPECT_EQ(r.exit_code, 2) << set << "\n" << r.out;
    EXPECT_THAT(r.out, HasSubstr(field)) << set;
  }
}

// --help (simulate, gait, models) and --version are checked by tests/cli/gait_cli_test.cc.

}  // namespace
}  // namespace gaitcont
