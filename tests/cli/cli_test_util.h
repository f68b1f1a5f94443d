// Running the built `gaitcont` binary from tests.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <utility>

#include <vector>

extern char** environ;

namespace gaitcont::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

// Runs `gaitcont ARGS` through the shell, capturing its output and exit code.
inline CliResult RunCli(const std::string& args) {
  const std::string cmd = std::string(GAITCONT_CLI) + " " + args + " 2>&1";
  CliResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Runs `gaitcont ARGS...` without a shell (each argument reaches the program as it is), in
// the directory `cwd` when it is not empty; stdin is /dev/null. `started`, when given, is
// called with the child's pid once it is spawned, before its output is read.
inline CliResult RunCliArgs(const std::vector<std::string>& args, const std::string& cwd = "",
                            const std::function<void(pid_t)>& started = {}) {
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
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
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
  if (started) started(pid);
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
  return r;
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory under the build tree's temp folder for one test's files.
inline std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("gaitcont_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Width and height from a PNG's IHDR chunk (big-endian at bytes 16..23); {0, 0} when the file
// is not a PNG (so that a size comparison fails).
inline std::pair<std::uint32_t, std::uint32_t> PngSize(const std::string& path) {
  const std::string b = ReadFile(path);
  if (b.size() < 24 || b.substr(1, 3) != "PNG" || b.substr(12, 4) != "IHDR") return {0, 0};
  auto be = [&b](int i) {
    return (std::uint32_t(std::uint8_t(b[i])) << 24) |
           (std::uint32_t(std::uint8_t(b[i + 1])) << 16) |
           (std::uint32_t(std::uint8_t(b[i + 2])) << 8) | std::uint32_t(std::uint8_t(b[i + 3]));
  };
  return {be(16), be(20)};
}

inline std::string TableOneFile() { return std::string(GAITCONT_DATA_DIR) + "/params/table1.yaml"; }

}  // namespace gaitcont::testing
