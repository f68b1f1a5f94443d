// Running the built `gaitcont` binary from tests.
#pragma once

#include <array>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <sys/wait.h>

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
    return (std::uint32_t(std::uint8_t(b[i])) << 24) | (std::uint32_t(std::uint8_t(b[i + 1])) << 16) |
           (std::uint32_t(std::uint8_t(b[i + 2])) << 8) | std::uint32_t(std::uint8_t(b[i + 3]));
  };
  return {be(16), be(20)};
}

inline std::string TableOneFile() { return std::string(GAITCONT_DATA_DIR) + "/params/table1.yaml"; }

}  // namespace gaitcont::testing
