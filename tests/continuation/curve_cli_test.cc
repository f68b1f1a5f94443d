// `gaitcont curve` on the command line: the period-doubling curve in (l_T, R) from the event
// located in l_T, written as CSV and JSON that read back; bad input named with exit 2; no
// event in the interval reported with exit 3 and no file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "cli/cli_test_util.h"

namespace gaitcont {
namespace {

using testing::CliResult;
using testing::ReadFile;
using testing::RunCli;
using testing::TempDir;

TEST(CurveCliTest, PeriodDoublingCurveToCsvAndJson) {
  const std::string dir = TempDir("curve_cli");
  const CliResult r = RunCli(
      "curve --from-event pd --param l_T --from 0 --to 1 --param2 R "
      "--from2 0.28 --to2 0.32 --quiet --csv " +
      dir + "/pd.csv --json " + dir + "/pd.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("pd curve in (l_T, R)"), std::string::npos) << r.out;
  const std::string csv = ReadFile(dir + "/pd.csv");
  EXPECT_EQ(csv.rfind("index,kind,l_T,R,theta1,thetadot1,thetadot2,speed,", 0), 0u) << csv;
  const auto j = nlohmann::json::parse(ReadFile(dir + "/pd.json"));
  EXPECT_EQ(j["curve"]["kind"], "pd");
  EXPECT_EQ(j["curve"]["termination"], "reached_bounds");
  const auto& pts = j["curve"]["points"];
  ASSERT_GE(pts.size(), 3u);
  EXPECT_DOUBLE_EQ(pts.front()["p2"].get<double>(), 0.28);
  EXPECT_DOUBLE_EQ(pts.back()["p2"].get<double>(), 0.32);
  for (const auto& p : pts) {
    // On a period-doubling curve the critical multiplier is -1 to the corrector's tolerance.
    EXPECT_NEAR(p["critical"]["re"].get<double>(), -1.0, 1e-8);
    EXPECT_NEAR(p["critical"]["im"].get<double>(), 0.0, 1e-8);
  }
}

TEST(CurveCliTest, BadInputIsNamedAndNoEventIsReported) {
  const std::string dir = TempDir("curve_cli_bad");
  CliResult r = RunCli(
      "curve --from-event flip --param l_T --from 0 --to 1 --param2 R "
      "--from2 0 --to2 0.45");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--from-event: 'flip' is not allowed: fold, pd or ns"), std::string::npos)
      << r.out;
  r = RunCli("curve --from-event pd --param nope --from 0 --to 1 --param2 R --from2 0 --to2 1");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--param:"), std::string::npos) << r.out;
  r = RunCli("curve --from-event pd --param l_T --param2 R --from2 0 --to2 0.45");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--from/--to"), std::string::npos) << r.out;
  // l_T in [0.2, 0.4]: the branch is stable throughout, no period doubling.
  r = RunCli(
      "curve --from-event pd --param l_T --from 0.2 --to 0.4 --param2 R --from2 0 "
      "--to2 0.45 --quiet --csv " +
      dir + "/none.csv");
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("no period_doubling on the branch in l_T"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/none.csv"));
}

}  // namespace
}  // namespace gaitcont
