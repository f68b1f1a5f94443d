// Ctrl-C: a long run stops within a bounded time, exits 130 and leaves no result file, whole
// or partial, and no temporary file behind.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_test_util.h"

extern char** environ;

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
  CliResult r;
  int fds[2];
  if (::pipe(fds) != 0) return r;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  std::vector<std::string> all = {GAITCONT_CLI};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int err = ::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (err != 0) {
    ::close(fds[0]);
    return r;
  }
  // A sanitised build on a loaded machine can take seconds to reach main().
  const auto start = std::chrono::steady_clock::now();
  while (!CatchesSigint(pid) &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto t0 = std::chrono::steady_clock::now();
  ::kill(pid, SIGINT);
  std::array<char, 4096> buf{};
  for (;;) {
    const ssize_t n = ::read(fds[0], buf.data(), buf.size());
    if (n <= 0) break;
    r.out.append(buf.data(), static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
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
