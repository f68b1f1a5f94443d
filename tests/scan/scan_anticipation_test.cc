// Steps ended early at an anticipated singular failure (sim/failure_approach.h) lose no gait:
// the (psi, R) design map of the benchmarks, scanned with and without the anticipation, has
// the same gait at every cell that had one. The fast suite scans every other line and cell
// of the 61 x 51 map (31 x 26, ~5 s for both scans); scan_anticipation_full_test (label
// slow) the whole map (~15-30 s; on 2026-12-18: 2059 gaits, bit-identical, no other cell's
// status changed).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gaitcont/io/specs.h"
#include "gaitcont/models.h"
#include "gaitcont/scan/scan.h"

#include "scan/csv_rows.h"

namespace gaitcont {
namespace {

// Both scans solve each cell by Newton to residual <= 1e-12 from the same starts; a cell
// whose path is unchanged reproduces its z* to the bit, one reached on another path agrees
// to a few times the residual tolerance.
constexpr double kSameGait = 1e-9;

using ::gaitcont::testing::Col;
using ::gaitcont::testing::Rows;

#ifdef GAITCONT_FULL_MAP
constexpr const char* kGrid = "psi=-0.2:0.1:61,R=0:0.5:51";
constexpr std::size_t kCells = 61 * 51;
constexpr long kMinGaits = 2000;
#else
constexpr const char* kGrid = "psi=-0.2:0.1:31,R=0:0.5:26";
constexpr std::size_t kCells = 31 * 26;
constexpr long kMinGaits = 500;
#endif

std::string Scan(bool anticipate) {
  auto map = MakeReturnMap("torso_biped");  // Table I
  IntegratorOptions io = map->integrator();
  io.max_time = 3.0;  // `gaitcont scan`'s default --max-step-time
  io.anticipate_failures = anticipate;
  map->set_integrator(io);
  ScanOptions o;
  o.grid = ParseGrid(kGrid);
  o.threads = 1;
  const ScanResult r = RunScan(*map, o);
  EXPECT_TRUE(r.IsSolutionUsable());
  return r.csv;
}

TEST(ScanAnticipationTest, KeepsEveryGaitOfThePsiRDesignMap) {
  const auto before = Rows(Scan(false));
  const auto after = Rows(Scan(true));
  ASSERT_EQ(before.size(), after.size());
  ASSERT_EQ(before.size(), kCells + 1);
  const auto& header = before[0];
  ASSERT_EQ(header, after[0]);
  const int status = Col(header, "status");
  const std::vector<int> z = {Col(header, "theta1"), Col(header, "thetadot1"),
                              Col(header, "thetadot2")};
  long gaits = 0, found = 0;
  std::map<std::string, long> relabelled;
  for (std::size_t i = 1; i < before.size(); ++i) {
    const auto& b = before[i];
    const auto& a = after[i];
    if (b[status] != "ok") {
      if (a[status] == "ok") ++found;
      if (a[status] != b[status]) ++relabelled[b[status] + " -> " + a[status]];
      continue;
    }
    ++gaits;
    ASSERT_EQ(a[status], "ok") << "cell " << b[0] << " lost its gait: " << a[status];
    for (int c : z) {
      EXPECT_NEAR(std::stod(a[c]), std::stod(b[c]), kSameGait)
          << "cell " << b[0] << ", " << header[c];
    }
  }
  EXPECT_GT(gaits, kMinGaits);
  std::cout << gaits << " gaits kept, " << found << " cells newly with a gait\n";
  for (const auto& [change, n] : relabelled) std::cout << "  " << n << " cells " << change << '\n';
}

}  // namespace
}  // namespace gaitcont
