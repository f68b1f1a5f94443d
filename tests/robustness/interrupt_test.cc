// Ctrl-C: a long run stops within a bounded time, exits 130 and leaves no result file, whole
// or partial, and no temporary file behind.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_test_util.h"

namespace gaitcont {
namespace {

using testing::CliResult;
using testing::TempDir;

// True once the process `pid` catches SIGINT: bit 1 (SIGINT = 2) of SigCgt in
// /proc/PID/status. Sending the signal before that would kill the program by the default
// action (also status 130) without its own handling, which is what these tests check.
bool CatchesSigint(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("SigCgt:", 0) == 0) {
      return (std::stoull(line.substr(7), nullptr, 16) & (1ULL << (SIGINT - 1))) != 0;
    }
  }
  return false;
}

// Runs `gaitcont ARGS...` without a shell, sends SIGINT 0.5 s after the program has
// installed its handler, and returns its output and exit code; `*seconds` is the time from
// the signal to the exit. Each run below needs far longer than 0.5 s uninterrupted (tens of
// seconds at least), so the signal always lands mid-computation.
CliResult Interrupted(const std::vector<std::string>& args, double* seconds) {
  std::chrono::steady_clock::time_point t0;
  const CliResult r = testing::RunCliArgs(args, "", [&t0](pid_t pid) {
    // A sanitised build on a loaded machine can take seconds to reach main().
    const auto start = std::chrono::steady_clock::now();
    while (!CatchesSigint(pid) &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    t0 = std::chrono::steady_clock::now();
    ::kill(pid, SIGINT);
  });
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void ExpectNothingWritten(const std::string& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ADD_FAILURE() << "left behind: " << e.path();
  }
}

TEST(Interrupt, ContinuationStopsAndWritesNothing) {
  const std::string dir = TempDir("interrupt_continue");
  double s = 0;
  const CliResult r = Interrupted(
      {"continue", "--param", "l_T", "--from", "0", "--to", "1", "--step", "1e-6", "--max-step",
       "1e-6", "--quiet", "--csv", dir + "/b.csv", "--json", dir + "/b.json"},
      &s);
  EXPECT_EQ(r.exit_code, 130) << r.out;
  EXPECT_NE(r.out.find("interrupted"), std::string::npos) << r.out;
  // A few map evaluations to wind down after the signal.
  EXPECT_LT(s, 5.0);
  ExpectNothingWritten(dir);
}

TEST(Interrupt, OptimisationStopsAndWritesNothing) {
  const std::string dir = TempDir("interrupt_optimize");
  double s = 0;
  const CliResult r = Interrupted({"optimize", "--algorithm", "isres", "--max-evaluations",
                                   "1000000", "--quiet", "--json", dir + "/o.json"},
                                  &s);
  EXPECT_EQ(r.exit_code, 130) << r.out;
  EXPECT_NE(r.out.find("interrupted"), std::string::npos) << r.out;
  EXPECT_LT(s, 5.0);
  ExpectNothingWritten(dir);
}

TEST(Interrupt, StudyStopsAndWritesNothing) {
  const std::string dir = TempDir("interrupt_study");
  double s = 0;
  const CliResult r =
      Interrupted({"study", "fig10", "--step-scale", "0.01", "--quiet", "--out", dir}, &s);
  EXPECT_EQ(r.exit_code, 130) << r.out;
  EXPECT_NE(r.out.find("interrupted"), std::string::npos) << r.out;
  EXPECT_LT(s, 5.0);
  ExpectNothingWritten(dir);
}

}  // namespace
}  // namespace gaitcont
