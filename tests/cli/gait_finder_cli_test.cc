// The gait finder through the command line: cold `gait --set`, the honest failure, period-2
// gaits, and `continue` starting where the parameter set is.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli/cli_test_util.h"

namespace gaitcont {
namespace {

using testing::CliResult;
using ::testing::HasSubstr;
using testing::ReadFile;
using testing::RunCli;
using testing::TempDir;

TEST(GaitFinderCli, ColdGaitWithOneParameterChangedIsFoundByHomotopy) {
  const std::string dir = TempDir("finder_lT");
  const CliResult r = RunCli("gait --set l_T=0.7 --json " + dir + "/g.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("Gait search"));
  EXPECT_THAT(r.out, HasSubstr("homotopy   FOUND from Table I"));
  const auto j = nlohmann::json::parse(ReadFile(dir + "/g.json"));
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["found_by"], "homotopy");
  ASSERT_EQ(j["fixed_point"].size(), 3u);
  EXPECT_LE(j["residual"].get<double>(), 1e-12);
  ASSERT_FALSE(j["attempts"].empty());
  EXPECT_TRUE(j["attempts"].back()["found"].get<bool>());
}

TEST(GaitFinderCli, BeyondTheFoldTheAnswerIsNoneWithNoNumbersThatLookLikeAGait) {
  const std::string dir = TempDir("finder_fold");
  const CliResult r = RunCli("gait --set psi=0.1 --set R=0.3 --json " + dir + "/g.json");
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_THAT(r.out, HasSubstr("NO GAIT FOUND"));
  EXPECT_THAT(r.out, HasSubstr("reached a fold at psi = 0.0832"));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("Fixed point (section")));
  const auto j = nlohmann::json::parse(ReadFile(dir + "/g.json"));
  EXPECT_FALSE(j["converged"].get<bool>());
  EXPECT_TRUE(j["fixed_point"].is_null());
  EXPECT_TRUE(j["residual"].is_null());
  EXPECT_TRUE(j["speed"].is_null());
  EXPECT_TRUE(j["max_multiplier_abs"].is_null());
  EXPECT_TRUE(j["multipliers"].empty());
  EXPECT_TRUE(j["residual_history"].empty());
  EXPECT_TRUE(j["found_by"].is_null());
  ASSERT_GE(j["attempts"].size(), 3u);
  EXPECT_EQ(j["attempts"][0]["strategy"], "homotopy");
  EXPECT_THAT(j["attempts"][0]["message"].get<std::string>(), HasSubstr("before psi = 0.1"));
  for (const auto& a : j["attempts"]) EXPECT_FALSE(a["found"].get<bool>());
}

TEST(GaitFinderCli, StrategiesCanBeChosenAndBadNamesAreRefused) {
  const CliResult only_walk = RunCli("gait --set l_T=0.7 --strategies warmup");
  EXPECT_THAT(only_walk.out, ::testing::Not(HasSubstr("homotopy")));
  const CliResult bad = RunCli("gait --strategies homotopy,telepathy");
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_THAT(bad.out, HasSubstr("--strategies: 'telepathy' is not allowed"));
  const CliResult period = RunCli("gait --period 9");
  EXPECT_EQ(period.exit_code, 2) << period.out;
  EXPECT_THAT(period.out, HasSubstr("--period: 9 is out of range: allowed 1..8"));
}

TEST(GaitFinderCli, ContinueStartsAtTheParameterSetsValueAndEveryFamilyMemberStarts) {
  const std::string dir = TempDir("finder_continue");
  // Table I has psi = 0 inside [-0.1, 0]: the branch starts there, not at --from.
  const CliResult r =
      RunCli("continue --param psi --from -0.1 --to 0 --quiet --json " + dir + "/b.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(dir + "/b.json"));
  ASSERT_EQ(j["branches"].size(), 1u);
  EXPECT_EQ(j["branches"][0]["start"].get<double>(), 0.0);
  // The README's family: every R has a start (R = 0.1 had none before the finder).
  const CliResult f =
      RunCli("continue --param l_T --from 0 --to 1 --for R=0.1,0.2,0.3,0.4 --quiet");
  EXPECT_EQ(f.exit_code, 0) << f.out;
}

TEST(GaitFinderCli, TheOptimisersOptimumIsAGaitTheGaitCommandFinds) {
  // The optimiser reaches its optimum (psi = 0.0824, R = 0.5) by warm starts from Table I;
  // `gait` at those values, from the parameters alone, finds the same gait.
  const std::string dir = TempDir("finder_optimum");
  const CliResult opt = RunCli("optimize --json " + dir + "/o.json");
  ASSERT_EQ(opt.exit_code, 0) << opt.out;
  const auto o = nlohmann::json::parse(ReadFile(dir + "/o.json"));
  const double psi = o["optimum"]["psi"].get<double>(), R = o["optimum"]["R"].get<double>();
  const CliResult g =
      RunCli(fmt::format("gait --set psi={:.17g} --set R={:.17g} --json {}/g.json", psi, R, dir));
  ASSERT_EQ(g.exit_code, 0) << g.out;
  const auto j = nlohmann::json::parse(ReadFile(dir + "/g.json"));
  EXPECT_EQ(j["found_by"], "homotopy");
  // Both solves stop at ||P(z) - z|| <= 1e-12; the speed is smooth in z*: 1e-9 leaves the
  // conditioning of the two solves (max |mu| = 0.84 here) three decades.
  EXPECT_NEAR(j["speed"].get<double>(), o["speed"].get<double>(), 1e-9);
  EXPECT_TRUE(j["stable"].get<bool>());
}

}  // namespace
}  // namespace gaitcont
