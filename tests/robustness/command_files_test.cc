// The files and streams of a command: two outputs on one file, or an output on an input, are
// refused before any work (exit 2); an empty path is refused, not ignored; a report that
// cannot be written to stdout is an error (exit 74); a trajectory too long to write is
// refused before the walk.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli/cli_test_util.h"

namespace gaitcont {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::ReadFile;
using testing::RunCliArgs;
using testing::TableOneFile;
using testing::TempDir;

void ExpectRefused(const std::vector<std::string>& args, const std::vector<std::string>& names) {
  const CliResult r = RunCliArgs(args);
  std::string cmd;
  for (const auto& a : args) cmd += " " + a;
  EXPECT_EQ(r.exit_code, 2) << cmd << "\n" << r.out;
  for (const auto& n : names)
    EXPECT_NE(r.out.find(n), std::string::npos) << cmd << "\nshould name " << n << ":\n" << r.out;
}

TEST(CommandFiles, TwoOutputsOnOneFileOrAnOutputOnAnInput) {
  const std::string dir = TempDir("command_files_same");
  const std::string x = dir + "/x";
  ExpectRefused({"simulate", "--steps", "1", "--csv", x, "--json", x},
                {"--json", "--csv", "same file"});
  ExpectRefused({"gait", "--json", x, "--trajectory", x}, {"--trajectory", "--json", "same file"});
  ExpectRefused({"continue", "--param", "l_T", "--from", "0", "--to", "1", "--csv", x, "--json",
                 dir + "/./x"},
                {"--json", "--csv"});
  EXPECT_FALSE(fs::exists(x));
  // An output on the parameter file, by name, through a link and through a hard link.
  const std::string params = dir + "/p.yaml";
  fs::copy_file(TableOneFile(), params);
  fs::create_symlink("p.yaml", dir + "/link.yaml");
  fs::create_hard_link(params, dir + "/hard.yaml");
  for (const std::string& out : {params, dir + "/link.yaml", dir + "/hard.yaml"}) {
    ExpectRefused({"gait", "--params", params, "--json", out}, {"--params", "--json", "same file"});
    ExpectRefused({"optimize", "--params", params, "--json", out}, {"--params", "--json"});
    ExpectRefused({"simulate", "--params", params, "--csv", out}, {"--params", "--csv"});
  }
  EXPECT_EQ(ReadFile(params), ReadFile(TableOneFile()));
  // A device twice is fine.
  const CliResult r =
      RunCliArgs({"simulate", "--steps", "1", "--csv", "/dev/null", "--json", "/dev/null"});
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

TEST(CommandFiles, EmptyPathsAreRefused) {
  ExpectRefused({"gait", "--json", ""}, {"--json: the path is empty"});
  ExpectRefused({"gait", "--trajectory", ""}, {"--trajectory: the path is empty"});
  ExpectRefused({"simulate", "--csv", ""}, {"--csv: the path is empty"});
  ExpectRefused({"gait", "--params", ""}, {"--params: the path is empty"});
  ExpectRefused({"simulate", "--initial", ""}, {"--initial", "empty"});
  ExpectRefused({"plot", "", "--x", "t", "--y", "E", "--out", "a.svg"}, {"csv: the path is empty"});
}

// Runs gaitcont with stdout on /dev/full or closed, stderr captured.
CliResult RunWithStdout(const std::vector<std::string>& args, bool closed) {
  CliResult r;
  int fds[2];
  if (::pipe(fds) != 0) return r;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (closed) {
    posix_spawn_file_actions_addclose(&actions, 1);
  } else {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/full", O_WRONLY, 0);
  }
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
  if (err == 0) {
    char buf[4096];
    ssize_t n;
    while ((n = ::read(fds[0], buf, sizeof buf)) > 0)
      r.out.append(buf, static_cast<std::size_t>(n));
    int status = 0;
    ::waitpid(pid, &status, 0);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ::close(fds[0]);
  return r;
}

TEST(CommandFiles, FailedWriteToStdoutIsAnError) {
  CliResult r = RunWithStdout({"models"}, false);
  EXPECT_EQ(r.exit_code, 74) << r.out;
  EXPECT_NE(r.out.find("cannot write the report to stdout (No space left on device)"),
            std::string::npos)
      << r.out;
  r = RunWithStdout({"models"}, true);
  EXPECT_EQ(r.exit_code, 74) << r.out;
  EXPECT_NE(r.out.find("stdout (it is closed)"), std::string::npos) << r.out;
  // With stdout closed, a result file does not receive the report.
  const std::string dir = TempDir("command_files_stdout");
  r = RunWithStdout({"simulate", "--steps", "1", "--json", dir + "/s.json"}, true);
  EXPECT_EQ(r.exit_code, 74) << r.out;
  EXPECT_EQ(ReadFile(dir + "/s.json").rfind("{", 0), 0u) << ReadFile(dir + "/s.json");
}

// A full disk: the system's reason is in the message.
TEST(CommandFiles, FullDiskNamesTheReason) {
  const CliResult r = RunCliArgs({"simulate", "--steps", "1", "--json", "/dev/full"});
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("'/dev/full' failed (No space left on device)"), std::string::npos) << r.out;
}

TEST(CommandFiles, TrajectoryTooLongIsRefusedBeforeTheWalk) {
  const std::string dir = TempDir("command_files_rows");
  const auto t0 = std::chrono::steady_clock::now();
  ExpectRefused({"simulate", "--steps", "100000", "--sample-dt", "1e-6", "--csv", dir + "/w.csv"},
                {"--sample-dt", "--steps", "1e+07 rows"});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_TRUE(fs::is_empty(dir));
  // Within the bound: written whole.
  const CliResult r =
      RunCliArgs({"simulate", "--steps", "2", "--sample-dt", "0.001", "--csv", dir + "/w.csv"});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_GT(ReadFile(dir + "/w.csv").size(), 1000u);
}

}  // namespace
}  // namespace gaitcont
