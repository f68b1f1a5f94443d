#include "gaitcont/common/input_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace gaitcont {

namespace {

const char* KindOf(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Closes the descriptor on every path out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string ByteLimitText(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0) {
    return fmt::format("{} MiB", bytes >> 20);
  }
  if (bytes >= 1024 && bytes % 1024 == 0) return fmt::format("{} KiB", bytes >> 10);
  return fmt::format("{} bytes", bytes);
}

std::string ReadInputFile(const std::string& path, std::string_view label, std::string_view what,
                          std::size_t max_bytes) {
  auto fail = [&](const std::string& why) {
    if (label.empty()) return std::invalid_argument(fmt::format("'{}': {}", path, why));
    return std::invalid_argument(fmt::format("{}: '{}': {}", label, path, why));
  };
  if (path.empty()) throw std::invalid_argument(fmt::format("{}: the path is empty", label));
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused below anyway).
  Descriptor d{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY)};
  if (d.fd < 0) {
    throw fail(fmt::format("cannot open {} ({})", what, std::strerror(errno)));
  }
  struct stat st {};
  if (::fstat(d.fd, &st) != 0)
    throw fail(fmt::format("cannot read {} ({})", what, std::strerror(errno)));
  if (S_ISDIR(st.st_mode))
    throw fail(fmt::format("{} is a directory: allowed a regular file", what));
  if (!S_ISREG(st.st_mode)) {
    throw fail(fmt::format("{} is {}: allowed a regular file of at most {}", what,
                           KindOf(st.st_mode), ByteLimitText(max_bytes)));
  }
  auto too_large = [&] {
    return fail(fmt::format("{} is larger than the limit of {}", what, ByteLimitText(max_bytes)));
  };
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) throw too_large();
  const int flags = ::fcntl(d.fd, F_GETFL);
  if (flags >= 0) ::fcntl(d.fd, F_SETFL, flags & ~O_NONBLOCK);
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  // Read to the end (the file may have grown since fstat), one byte past the limit at most.
  for (;;) {
    if (got == text.size()) {
      if (text.size() > max_bytes) throw too_large();
      text.resize(std::min(max_bytes + 1, std::max<std::size_t>(4096, text.size() * 2)));
    }
    const ssize_t n = ::read(d.fd, text.data() + got, text.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw fail(fmt::format("cannot read {} ({})", what, std::strerror(errno)));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > max_bytes) throw too_large();
  text.resize(got);
  return text;
}

}  // namespace gaitcont
