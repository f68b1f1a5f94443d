// `gaitcont scan` on the command line: the same bytes on 1 and 2 threads (under mpirun:
// scan_mpi_test.cc), a stopped or interrupted run resumed to the same bytes without recomputing,
// bad input named with exit 2, and the --figures option.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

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

TEST(ScanCliTest, OneAndTwoThreadsWriteTheSameBytes) {
  const std::string dir = TempDir("scan_threads");
  const CliResult one = RunCli(Scan(dir + "/one.csv", "--threads 1"));
  ASSERT_EQ(one.exit_code, 0) << one.out;
  const CliResult two = RunCli(Scan(dir + "/two.csv", "--threads 2"));
  ASSERT_EQ(two.exit_code, 0) << two.out;
  const std::string a = ReadFile(dir + "/one.csv");
  EXPECT_EQ(a, ReadFile(dir + "/two.csv"));
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 21);  // header + 20 points
  EXPECT_EQ(a.rfind("index,psi,R,status,speed,", 0), 0u) << a;
  EXPECT_FALSE(std::filesystem::exists(dir + "/one.csv.partial"));  // removed when done
  // Progress on stderr: points, rate, time left.
  EXPECT_TRUE(std::regex_search(
      one.out, std::regex(R"(scan: 20/20 points \(100\.0%\), 5/5 lines, [0-9.]+ points/s, done)")))
      << one.out;
}

TEST(ScanCliTest, StoppedRunResumesToTheSameBytesWithoutRecomputing) {
  const std::string dir = TempDir("scan_resume");
  const CliResult whole = RunCli(Scan(dir + "/whole.csv", "--threads 1"));
  ASSERT_EQ(whole.exit_code, 0) << whole.out;
  const std::string csv = dir + "/map.csv";
  const CliResult stopped = RunCli(Scan(csv, "--threads 1 --stop-after-lines 2"));
  EXPECT_EQ(stopped.exit_code, 130) << stopped.out;
  EXPECT_FALSE(std::filesystem::exists(csv)) << "a stopped run wrote the final CSV";
  ASSERT_TRUE(std::filesystem::exists(csv + ".partial"));
  EXPECT_NE(stopped.out.find("stopped after 2 new lines (2 of 5 done)"), std::string::npos)
      << stopped.out;
  const CliResult resumed = RunCli(Scan(csv, "--threads 2"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("resumed 2 of 5 lines"), std::string::npos) << resumed.out;
  // Only the 3 missing lines (12 points) were computed.
  EXPECT_NE(resumed.out.find("scan: 12 points computed"), std::string::npos) << resumed.out;
  EXPECT_EQ(ReadFile(csv), ReadFile(dir + "/whole.csv"));
  EXPECT_FALSE(std::filesystem::exists(csv + ".partial"));

  // A checkpoint of other arguments is refused naming it; --fresh discards it.
  ASSERT_EQ(RunCli(Scan(csv, "--threads 1 --stop-after-lines 1")).exit_code, 130);
  const CliResult other = RunCli("scan --params " + TableOneFile() +
                                 " --grid psi=-0.06:0.06:5,R=0.2:0.35:3 --csv " + csv);
  EXPECT_EQ(other.exit_code, 2) << other.out;
  EXPECT_NE(other.out.find("gaitcont: error: --csv: the checkpoint"), std::string::npos)
      << other.out;
  const CliResult fresh = RunCli("scan --params " + TableOneFile() +
                                 " --grid psi=-0.06:0.06:5,R=0.2:0.35:3 --fresh --csv " + csv);
  EXPECT_EQ(fresh.exit_code, 0) << fresh.out;
  EXPECT_EQ(fresh.out.find("resumed"), std::string::npos) << fresh.out;  // none kept
  EXPECT_NE(fresh.out.find("scan: 15/15 points"), std::string::npos) << fresh.out;
}

TEST(ScanCliTest, InterruptedRunKeepsAConsistentCheckpointAndResumes) {
  const std::string dir = TempDir("scan_sigint");
  // Long enough (about 1-2 s on one thread) to be interrupted half-way.
  const std::string grid = "psi=-0.06:0.06:12,R=0.2:0.35:12";
  const std::string args =
      "scan --params " + TableOneFile() + " --grid " + grid + " --threads 1 --csv ";
  const std::string csv = dir + "/map.csv";
  // Start, wait for the first finished line in the checkpoint, send SIGINT, report the status.
  const std::string script = std::string(GAITCONT_CLI) + " " + args + csv + " > " + dir +
                             "/log 2>&1 & pid=$!; for i in $(seq 1 500); do grep -q '^end ' " +
                             csv +
                             ".partial 2>/dev/null && break; sleep 0.01; done; kill -INT $pid; "
                             "wait $pid; echo $?";
  FILE* p = ::popen(script.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[256] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, p);
  ::pclose(p);
  const std::string rc(buf, n);
  const std::string log = ReadFile(dir + "/log");
  if (rc.rfind("0", 0) == 0) GTEST_SKIP() << "the scan finished before the signal arrived";
  EXPECT_EQ(rc, "130\n") << log;
  EXPECT_FALSE(std::filesystem::exists(csv)) << log;
  EXPECT_NE(log.find("rerun the same command to resume"), std::string::npos) << log;
  const CliResult resumed = RunCli(args + csv);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out;
  EXPECT_TRUE(std::regex_search(resumed.out, std::regex("resumed [1-9][0-9]* of 12 lines")))
      << resumed.out;
  const CliResult whole = RunCli(args + dir + "/whole.csv --quiet");
  ASSERT_EQ(whole.exit_code, 0) << whole.out;
  EXPECT_EQ(ReadFile(csv), ReadFile(dir + "/whole.csv"));
}

TEST(ScanCliTest, BadInputExitsTwoNamingTheField) {
  const std::string dir = TempDir("scan_bad");
  const std::string p = "scan --params " + TableOneFile() + " ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--grid psi=0:1", "--grid: axis psi: '0:1' is not LO:HI:N"},
      {"--grid nope=0:1:3", "--grid: 'nope' is not a parameter of model torso_biped: allowed"},
      {"--grid psi=0:1:0", "--grid: axis psi N: '0' is not allowed"},
      {"--grid psi=0.1:-0.1:3", "--grid: axis psi: LO = 0.1 and HI = -0.1 are not allowed"},
      {"--grid psi=nan:0.1:3", "--grid: axis psi LO: 'nan' is not a finite number"},
      {"--grid psi=0:0.1:3 --what map", "--what: 'map' is not allowed: gait or basin"},
      {"--grid psi=0:0.1:3 --csv /nonexistent/dir/x.csv",
       "--csv: cannot write '/nonexistent/dir/x.csv'"},
      {"--grid psi=0:0.1:3 --what basin", "--grid: 'psi' is not a section coordinate"},
      {"--grid R=-1:0.1:3", "--grid: axis R: parameter R = -1 is out of range"},
      {"--grid psi=0:0.1:3 --max-steps 0 --what basin", "--max-steps: 0 is out of range"},
      {"--grid psi=0:0.1:3 --figures " + dir + "/none", "--figures: needs --csv"},
      {"--grid psi=0:0.1:3 --csv " + dir + "/m.csv --figures " + dir + "/f",
       "--figures: the grid has 1 axes: heat maps need 2"},
  };
  for (const auto& [args, message] : cases) {
    const CliResult r = RunCli(p + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
    EXPECT_EQ(r.out.rfind("gaitcont: error: ", 0), 0u) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
  }
}

TEST(ScanCliTest, ACsvOnADeviceHasNoCheckpointBesideIt) {
  // --csv through a link to /dev/full: the device is written in place (the write fails: exit
  // 1, naming the reason), and no checkpoint is made beside the link (or in /dev).
  const std::string dir = TempDir("scan_device");
  std::filesystem::create_symlink("/dev/full", dir + "/full.csv");
  const CliResult r =
      RunCli("scan --quiet --grid psi=0:0.1:2 --max-step-time 2 --csv " + dir + "/full.csv");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("No space left on device"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/full.csv.partial"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/full.csv.partial.lock"));
  EXPECT_FALSE(std::filesystem::exists("/dev/full.partial"));
}

TEST(ScanCliTest, BasinWithFiguresWritesTheCsvAndHeatMap) {
  const std::string dir = TempDir("scan_basin");
  // Around Table I's gait (theta1 ~ -0.2 rad, thetadot1 ~ 1 rad/s, see `gaitcont gait`).
  const CliResult r = RunCli("scan --params " + TableOneFile() +
                             " --what basin --grid theta1=-0.3:-0.1:3,thetadot1=0.6:1.4:3 "
                             "--max-steps 40 --tol 1e-5 --threads 2 --quiet --csv " +
                             dir + "/basin.csv --figures " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string csv = ReadFile(dir + "/basin.csv");
  EXPECT_EQ(csv.rfind("index,theta1,thetadot1,status,steps,distance\n", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 10);
  EXPECT_TRUE(std::filesystem::exists(dir + "/basin_steps.png")) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/basin_steps.svg")) << r.out;
}

}  // namespace
}  // namespace gaitcont
