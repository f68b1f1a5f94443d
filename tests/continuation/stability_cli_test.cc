// `gaitcont study stability` and `gaitcont figures stability`: the files written, the figures
// drawn from them, and bad input refused by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_test_util.h"

namespace gaitcont {
namespace {

using testing::CliResult;
using testing::PngSize;
using testing::ReadFile;
using testing::RunCliArgs;
using testing::TempDir;

namespace fs = std::filesystem;

// One small plane around Table I's period doubling in l_T (0.737 m at R = 0.3 m).
const std::string kPlane = "R=0.25:0.35:3,l_T=0.6:0.9:4";

TEST(StabilityCliTest, TheStudyWritesTheScanAndTheCurveAndTheFiguresDrawThem) {
  const std::string dir = TempDir("stability_cli") + "/study";  // made by the command
  const CliResult r =
      RunCliArgs({"study", "stability", "--plane", kPlane, "--out", dir, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("plane (l_T, R)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pd curve in (l_T, R)"), std::string::npos) << r.out;
  const std::string scan = ReadFile(dir + "/stability_l_T_R_scan.csv");
  EXPECT_EQ(scan.rfind("index,R,l_T,status,", 0), 0u) << scan;
  const std::string curve = ReadFile(dir + "/stability_l_T_R_pd_1.csv");
  EXPECT_EQ(curve.rfind("index,kind,l_T,R,", 0), 0u) << curve;
  EXPECT_NE(curve.find(",pd,"), std::string::npos);

  const std::string figs = TempDir("stability_cli_figures");
  const CliResult f = RunCliArgs(
      {"figures", "stability", "--study", dir, "--out", figs, "--width", "640", "--height", "480"});
  ASSERT_EQ(f.exit_code, 0) << f.out;
  for (const char* map : {"speed", "max_multiplier", "stable_region"}) {
    const std::string stem = figs + "/stability_l_T_R_scan_" + map;
    const auto [w, h] = PngSize(stem + ".png");
    EXPECT_EQ(w, 640u) << map;
    EXPECT_EQ(h, 480u) << map;
    const std::string gp = ReadFile(stem + ".gp");
    EXPECT_NE(gp.find("period-doubling curve"), std::string::npos) << map;
    EXPECT_NE(gp.find("stability region in the (l_{T}, R) plane"), std::string::npos) << gp;
  }
  // White exactly at |mu| = 1 on the multiplier map's diverging scale.
  EXPECT_NE(ReadFile(figs + "/stability_l_T_R_scan_max_multiplier.gp").find("1 '#f7f7f7'"),
            std::string::npos);
}

void ExpectRefused(const std::vector<std::string>& args, const std::string& words) {
  const CliResult r = RunCliArgs(args);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(words), std::string::npos) << r.out;
}

TEST(StabilityCliTest, BadInputIsRefusedByName) {
  const std::string dir = TempDir("stability_cli_bad");
  ExpectRefused({"study", "stability", "--plane", "R=0:0.45:3", "--out", dir},
                "--plane: 'R=0:0.45:3' has 1 axes");
  ExpectRefused({"study", "stability", "--plane", "R=0:0.45:3,l_Q=0:1:3", "--out", dir},
                "'l_Q' is not a parameter");
  ExpectRefused({"study", "stability", "--R", "0.1", "--out", dir}, "--R: only for fig10");
  ExpectRefused({"study", "fig10", "--plane", kPlane, "--out", dir}, "--plane: only for stability");
  ExpectRefused({"study", "stabilty", "--out", dir}, "fig10 or stability");
  ExpectRefused({"figures", "stability", "--study", dir, "--out", dir},
                "holds no stability_<plane>_scan.csv");
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace gaitcont
