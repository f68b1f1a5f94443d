#include "gaitcont/io/output_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "gaitcont/sim/interrupt.h"

namespace gaitcont {

namespace {

std::string TempName(const std::string& path) {
  return fmt::format("{}.tmp.{}", path, static_cast<long>(::getpid()));
}

}  // namespace

void CheckOutputPath(const std::string& path, std::string_view option) {
  namespace fs = std::filesystem;
  if (path.empty()) throw std::invalid_argument(fmt::format("{}: the path is empty", option));
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw std::invalid_argument(fmt::format("{}: cannot write '{}' (it is a directory)", option, path));
  }
  const std::string tmp = TempName(path);
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (f == nullptr) {
    throw std::invalid_argument(
        fmt::format("{}: cannot write '{}' ({})", option, path, std::strerror(errno)));
  }
  std::fclose(f);
  std::remove(tmp.c_str());
}

void ThrowIfInterrupted() {
  if (InterruptRequested()) throw Interrupted();
}

void WriteFileAtomically(const std::string& path, std::string_view content) {
  ThrowIfInterrupted();
  const std::string tmp = TempName(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", tmp));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error(fmt::format("write to '{}' failed", tmp));
    }
  }
  if (InterruptRequested()) {
    std::remove(tmp.c_str());
    throw Interrupted();
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("cannot rename '{}' to '{}' ({})", tmp, path,
                                         std::strerror(err)));
  }
}

}  // namespace gaitcont
