// Threads and failures: a thread that cannot be created is no crash (`continue --threads N`
// goes on with the threads it has, or this one: the child gets a stack limit of 1 TiB, which
// glibc takes as the size of every new thread's stack, so each thread creation fails with
// EAGAIN while the main thread runs as usual); a write that fails while worker threads run
// stops them and is reported (the child's file-size limit stands in for a full disk).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "cli/cli_test_util.h"

namespace gaitcont {
namespace {

using testing::CliResult;

// Runs `all` (all[0] looked up in PATH), stdout and stderr captured together.
CliResult Spawn(std::vector<std::string> all) {
  int fds[2];
  CliResult r;
  if (::pipe(fds) == 0) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int err = ::posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (err == 0) {
      char buf[4096];
      ssize_t n;
      while ((n = ::read(fds[0], buf, sizeof buf)) > 0)
        r.out.append(buf, static_cast<std::size_t>(n));
      int status = 0;
      ::waitpid(pid, &status, 0);
      r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    }
    ::close(fds[0]);
  }
  return r;
}

// Runs gaitcont ARGS with the soft limit of `resource` set to `value` for the child only.
CliResult RunWithLimit(int resource, rlim_t value, const std::vector<std::string>& args) {
  rlimit old{};
  ::getrlimit(resource, &old);
  rlimit limit = old;
  limit.rlim_cur = value;
  if (limit.rlim_max != RLIM_INFINITY && limit.rlim_max < limit.rlim_cur)
    limit.rlim_cur = limit.rlim_max;
  ::setrlimit(resource, &limit);
  std::vector<std::string> all = {GAITCONT_CLI};
  all.insert(all.end(), args.begin(), args.end());
  const CliResult r = Spawn(std::move(all));
  ::setrlimit(resource, &old);
  return r;
}

// RLIMIT_STACK raised to 1 TiB: glibc takes it as every new thread's stack size.
CliResult RunWithHugeThreadStacks(const std::vector<std::string>& args) {
  return RunWithLimit(RLIMIT_STACK, static_cast<rlim_t>(1) << 40, args);
}

TEST(Threads, ContinuationWhenNoThreadCanBeCreated) {
  const std::string dir = testing::TempDir("threads_continue");
  auto args = [&](const std::string& csv) {
    return std::vector<std::string>{"continue", "--param", "l_T",   "--from",    "0.3",
                                    "--to",     "0.32",    "--for", "R=0.2,0.3", "--threads",
                                    "2",        "--quiet", "--csv", csv};
  };
  const CliResult plain = testing::RunCliArgs(args(dir + "/plain.csv"));
  ASSERT_EQ(plain.exit_code, 0) << plain.out;
  const CliResult r = RunWithHugeThreadStacks(args(dir + "/limited.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("terminate called"), std::string::npos) << r.out;
  // The same branches (result files hold no timings), computed on the main thread.
  EXPECT_EQ(testing::ReadFile(dir + "/limited.csv"), testing::ReadFile(dir + "/plain.csv"));
}

TEST(Threads, ScanWhoseCheckpointWriteFailsWhileWorkersRunEndsCleanly) {
  // A full disk, as the file-size limit makes it: the checkpoint (FILE.partial) cannot grow
  // past 2000 bytes, a few lines into the scan, while two worker threads compute. The command
  // must stop its threads and report the error, not abort ("terminate called ...").
  // SIGXFSZ is ignored (an ignored signal stays ignored in the child), so the write fails with
  // EFBIG instead of killing the process.
  const std::string dir = testing::TempDir("threads_fsize");
  struct sigaction ignore {
  }, old{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGXFSZ, &ignore, &old);
  const CliResult r = RunWithLimit(RLIMIT_FSIZE, 2000,
                                   {"scan", "--grid", "psi=-0.1:0.1:40,R=0.1:0.4:4", "--threads",
                                    "2", "--csv", dir + "/map.csv"});
  ::sigaction(SIGXFSZ, &old, nullptr);
  EXPECT_GT(r.exit_code, 0) << r.out;    // a reported error ...
  EXPECT_LT(r.exit_code, 128) << r.out;  // ... not a signal (abort would be -6)
  EXPECT_NE(r.out.find("File too large"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("terminate called"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/map.csv"));  // no partial result as the result
}

TEST(Threads, MpiScanWhoseCheckpointWriteFailsEndsTheJobNamingTheError) {
  // The same full disk under `mpirun -n 2`: rank 0's checkpoint append fails while its worker
  // thread computes and rank 1 sends lines. The job must end with the error named (before
  // MPI_Abort ends the other rank), not with "terminate called" or a silent exit 1. The
  // shared-memory transport is left out (it needs files larger than the limit).
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const std::string dir = testing::TempDir("threads_mpi_fsize");
  std::vector<std::string> args = {"mpirun",
                                   "--allow-run-as-root",
                                   "--oversubscribe",
                                   "--mca",
                                   "btl",
                                   "self,tcp",
                                   "-n",
                                   "2",
                                   GAITCONT_WITH_FILE_LIMIT,
                                   "2000",
                                   GAITCONT_CLI,
                                   "scan",
                                   "--grid",
                                   "psi=-0.1:0.1:40,R=0.1:0.4:4",
                                   "--csv",
                                   dir + "/map.csv"};
  const CliResult r = Spawn(args);
  EXPECT_GT(r.exit_code, 0) << r.out;
  EXPECT_LT(r.exit_code, 128) << r.out;
  EXPECT_NE(r.out.find("gaitcont: failed on MPI rank 0: cannot append to the checkpoint"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("File too large"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("terminate called"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/map.csv"));
}

}  // namespace
}  // namespace gaitcont
