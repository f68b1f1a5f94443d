// `gaitcont scan` under `mpirun -n 2`: the same bytes as one thread.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli/cli_test_util.h"

namespace gaitcont {
namespace {

using testing::CliResult;
using testing::ReadFile;
using testing::RunCli;
using testing::TableOneFile;
using testing::TempDir;

// 5 x 4 points around Table I (psi = 0, R = 0.3): 5 lines of 4.
const std::string kGrid = "psi=-0.06:0.06:5,R=0.2:0.35:4";

std::string Scan(const std::string& csv, const std::string& extra = "") {
  return "scan --params " + TableOneFile() + " --grid " + kGrid + " --csv " + csv + " " + extra;
}

bool HaveMpirun() { return std::system("command -v mpirun > /dev/null 2>&1") == 0; }

TEST(ScanCliTest, MpirunWithTwoRanksWritesTheSameBytesAsOneThread) {
  if (!HaveMpirun()) GTEST_SKIP() << "mpirun is not installed (Debian: openmpi-bin)";
  const std::string dir = TempDir("scan_mpi");
  const CliResult one = RunCli(Scan(dir + "/one.csv", "--threads 1 --quiet"));
  ASSERT_EQ(one.exit_code, 0) << one.out;
  // Open MPI's plugins are loaded and unloaded at run time and keep allocations until exit;
  // LeakSanitizer (make asan) cannot name their unloaded modules to suppress them, so the two
  // ranks run without leak checking. Everything else of the scan is leak-checked in the
  // threaded tests.
  const std::string cmd =
      std::string("ASAN_OPTIONS=detect_leaks=0 mpirun --allow-run-as-root --oversubscribe -n 2 ") +
      GAITCONT_CLI + " " + Scan(dir + "/mpi.csv") + " 2>&1";
  CliResult mpi;
  {
    FILE* p = ::popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) mpi.out.append(buf, n);
    const int status = ::pclose(p);
    mpi.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ASSERT_EQ(mpi.exit_code, 0) << mpi.out;
  EXPECT_NE(mpi.out.find("2 rank(s)"), std::string::npos) << mpi.out;  // really two ranks
  EXPECT_EQ(ReadFile(dir + "/mpi.csv"), ReadFile(dir + "/one.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/mpi.csv.partial"));
}

}  // namespace
}  // namespace gaitcont
