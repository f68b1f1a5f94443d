#include "subprocess.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "gaitcont/common/interrupt.h"

extern char** environ;

namespace gaitcont::internal {

namespace {

// An unnamed file for the child's output: made by mkstemp and unlinked at once.
int OutputFile() {
  std::error_code ec;
  std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
  if (ec) dir = "/tmp";
  std::string name = (dir / "gaitcont-output.XXXXXX").string();
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd >= 0) ::unlink(name.c_str());
  return fd;
}

// Frees the posix_spawn objects on every path out of RunProgram.
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  SpawnSetup() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attr);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

}  // namespace

ProgramRun RunProgram(const std::vector<std::string>& argv, std::size_t max_output) {
  if (argv.empty() || argv.front().empty())
    throw std::invalid_argument("RunProgram: no program given");
  ProgramRun run;
  const int out = OutputFile();
  if (out < 0) {
    run.spawn_error = errno;
    return run;
  }
  SpawnSetup s;
  posix_spawn_file_actions_addopen(&s.actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&s.actions, out, 1);
  posix_spawn_file_actions_adddup2(&s.actions, out, 2);
  sigset_t defaults, empty;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  sigemptyset(&empty);
  posix_spawnattr_setsigdefault(&s.attr, &defaults);
  posix_spawnattr_setsigmask(&s.attr, &empty);
  posix_spawnattr_setflags(&s.attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);

  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int err = ::posix_spawnp(&pid, args[0], &s.actions, &s.attr, args.data(), environ);
  if (err != 0) {
    ::close(out);
    run.spawn_error = err;
    return run;
  }

  using Clock = std::chrono::steady_clock;
  Clock::time_point forwarded{};
  bool killed = false;
  int status = 0;
  for (;;) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) break;  // not our child any more: nothing to wait for
    if (InterruptRequested()) {
      if (!run.interrupted) {
        run.interrupted = true;
        forwarded = Clock::now();
        ::kill(pid, SIGINT);
      } else if (!killed && Clock::now() - forwarded > std::chrono::seconds(2)) {
        killed = true;
        ::kill(pid, SIGKILL);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status)) {
    run.exited = true;
    run.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    run.signal = WTERMSIG(status);
  }
  if (InterruptRequested()) run.interrupted = true;

  std::string text(max_output, '\0');
  std::size_t got = 0;
  if (::lseek(out, 0, SEEK_SET) == 0) {
    while (got < text.size()) {
      const ssize_t n = ::read(out, text.data() + got, text.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      got += static_cast<std::size_t>(n);
    }
  }
  text.resize(got);
  run.output = std::move(text);
  ::close(out);
  return run;
}

}  // namespace gaitcont::internal
