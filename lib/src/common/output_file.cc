#include "gaitcont/common/output_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "gaitcont/common/interrupt.h"

namespace gaitcont {

namespace {

namespace fs = std::filesystem;

std::string Reason(int err) { return std::strerror(err); }

// Whether `path` lies in /proc or /dev/fd, whose links (/dev/stdout -> /proc/self/fd/1 ->
// "pipe:[...]") name open files rather than paths: such a file is opened, never replaced.
bool IsDescriptorLink(const std::string& path) {
  return path.rfind("/proc/", 0) == 0 || path.rfind("/dev/fd/", 0) == 0;
}

// The final target of the symbolic links at `path` (the path itself when it is no link);
// the target need not exist. Stops at a descriptor link. Throws std::runtime_error with
// ELOOP's text past 40 links.
std::string FinalTarget(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops <= 40; ++hops) {
    if (IsDescriptorLink(p)) return p;
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::vector<char> buf(PATH_MAX + 1);
    const ssize_t n = ::readlink(p.c_str(), buf.data(), buf.size() - 1);
    if (n < 0) return p;
    const fs::path link(std::string(buf.data(), static_cast<std::size_t>(n)));
    p = link.is_absolute() ? link.string() : (fs::path(p).parent_path() / link).string();
  }
  throw std::runtime_error(fmt::format("'{}': {}", path, Reason(ELOOP)));
}

std::string DirectoryOf(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? std::string(".") : dir.string();
}

// A temporary file beside `target`, made by mkstemp (O_EXCL, never through a link); -1 and
// errno on failure.
int MakeTemp(const std::string& target, std::string* tmp) {
  std::string leaf = ".";
  leaf += fs::path(target).filename().string();
  leaf += ".tmp.XXXXXX";
  std::string name = (fs::path(DirectoryOf(target)) / leaf).string();
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd >= 0) *tmp = name;
  return fd;
}

// The process's umask, read once (umask(2) can only be read by setting it).
mode_t Umask() {
  static const mode_t mask = [] {
    const mode_t m = ::umask(022);
    ::umask(m);
    return m;
  }();
  return mask;
}

void WriteAll(int fd, std::string_view bytes, const std::string& what) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(fmt::format("write to '{}' failed ({})", what, Reason(errno)));
    }
    done += static_cast<std::size_t>(w);
  }
}

void SyncDirectory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the rename is done; durability is best effort here
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void CheckOutputPath(const std::string& path, std::string_view option) {
  if (path.empty()) throw std::invalid_argument(fmt::format("{}: the path is empty", option));
  auto fail = [&](const std::string& why) {
    return std::invalid_argument(fmt::format("{}: cannot write '{}' ({})", option, path, why));
  };
  std::string target;
  try {
    target = FinalTarget(path);
  } catch (const std::runtime_error&) {
    throw fail(Reason(ELOOP));
  }
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw fail("it is a directory");
    if (!S_ISREG(st.st_mode) || IsDescriptorLink(target)) {
      if (::access(target.c_str(), W_OK) != 0) throw fail(Reason(errno));
      return;  // a device or FIFO, written directly
    }
  } else if (errno != ENOENT) {
    throw fail(Reason(errno));
  }
  std::string tmp;
  const int fd = MakeTemp(target, &tmp);
  if (fd < 0) throw fail(Reason(errno));
  ::close(fd);
  ::unlink(tmp.c_str());
}

bool ReplacesAFile(const std::string& path) {
  if (path.empty()) return false;
  std::string target;
  try {
    target = FinalTarget(path);
  } catch (const std::runtime_error&) {
    return false;
  }
  if (IsDescriptorLink(target)) return false;
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0) return errno == ENOENT;
  return S_ISREG(st.st_mode);
}

void ThrowIfInterrupted() {
  if (InterruptRequested()) throw Interrupted();
}

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  ThrowIfInterrupted();
  if (path.empty()) throw std::runtime_error("cannot write a file with an empty path");
  target_ = FinalTarget(path);
  struct stat st {};
  const bool exists = ::stat(target_.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) {
    throw std::runtime_error(fmt::format("cannot write '{}' (it is a directory)", path));
  }
  if (exists && (!S_ISREG(st.st_mode) || IsDescriptorLink(target_))) {
    // A device, FIFO or socket (or an open file named by /dev/stdout): written in place,
    // never replaced by a regular file.
    // A FIFO's open waits for its reader; Ctrl-C ends the wait as an interrupt.
    do {
      fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    } while (fd_ < 0 && errno == EINTR && !InterruptRequested());
    if (fd_ < 0 && InterruptRequested()) throw Interrupted();
    if (fd_ < 0)
      throw std::runtime_error(fmt::format("cannot write '{}' ({})", path, Reason(errno)));
    return;
  }
  fd_ = MakeTemp(target_, &tmp_);
  if (fd_ < 0) {
    throw std::runtime_error(
        fmt::format("cannot create a temporary file beside '{}' ({})", path, Reason(errno)));
  }
  const mode_t mode = exists ? (st.st_mode & 07777) : (0644 & ~Umask());
  if (::fchmod(fd_, mode) != 0) {
    const int err = errno;
    ::close(fd_);
    ::unlink(tmp_.c_str());
    fd_ = -1;
    throw std::runtime_error(fmt::format("cannot set the mode of '{}' ({})", tmp_, Reason(err)));
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
}

void AtomicFile::Write(std::string_view bytes) {
  if (fd_ < 0) throw std::runtime_error(fmt::format("'{}' is already closed", path_));
  WriteAll(fd_, bytes, tmp_.empty() ? path_ : tmp_);
}

void AtomicFile::Commit() {
  if (fd_ < 0) throw std::runtime_error(fmt::format("'{}' is already closed", path_));
  if (InterruptRequested()) throw Interrupted();  // the destructor removes the temporary file
  if (tmp_.empty()) {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0)
      throw std::runtime_error(fmt::format("write to '{}' failed ({})", path_, Reason(errno)));
    return;
  }
  if (::fsync(fd_) != 0) {
    throw std::runtime_error(fmt::format("write to '{}' failed ({})", tmp_, Reason(errno)));
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0)
    throw std::runtime_error(fmt::format("write to '{}' failed ({})", tmp_, Reason(errno)));
  if (::rename(tmp_.c_str(), target_.c_str()) != 0) {
    throw std::runtime_error(
        fmt::format("cannot rename '{}' to '{}' ({})", tmp_, target_, Reason(errno)));
  }
  tmp_.clear();
  SyncDirectory(DirectoryOf(target_));
}

void WriteFileAtomically(const std::string& path, std::string_view content) {
  AtomicFile f(path);
  f.Write(content);
  f.Commit();
}

}  // namespace gaitcont
