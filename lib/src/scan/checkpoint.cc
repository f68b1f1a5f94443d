// The scan's checkpoint file (scan/checkpoint.h).
#include "gaitcont/scan/checkpoint.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "gaitcont/common/input_file.h"
#include "gaitcont/common/output_file.h"

namespace gaitcont {

std::uint64_t Fnv1a64(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

namespace {

constexpr std::string_view kMagic = "gaitcont-scan-checkpoint 1";

std::string HeaderLine(std::uint64_t hash, long lines) {
  return fmt::format("{} {:016x} {}\n", kMagic, hash, lines);
}

std::string Record(long line, const std::string& text) {
  return fmt::format("line {} {} {:016x}\n{}end {}\n", line, text.size(), Fnv1a64(text), text,
                     line);
}

// Reads the next "\n"-terminated line at *pos; false at the end or on a missing newline.
bool NextLine(const std::string& s, std::size_t* pos, std::string_view* line) {
  if (*pos >= s.size()) return false;
  const std::size_t nl = s.find('\n', *pos);
  if (nl == std::string::npos) return false;
  *line = std::string_view(s).substr(*pos, nl - *pos);
  *pos = nl + 1;
  return true;
}

// Whether `text` is what LineCsv writes for `line`: line_length rows, each "\n"-terminated,
// each with the header's number of fields, the first the point's index line * n + i.
bool ValidLineText(const std::string& text, long line, int line_length, std::size_t columns) {
  std::size_t pos = 0;
  for (int i = 0; i < line_length; ++i) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) return false;
    const std::string_view row = std::string_view(text).substr(pos, nl - pos);
    pos = nl + 1;
    std::size_t fields = 1;
    for (char c : row) {
      if (c == ',')
        ++fields;
      else if (static_cast<unsigned char>(c) < 0x20)
        return false;
    }
    if (fields != columns) return false;
    const std::string_view first = row.substr(0, row.find(','));
    long index = -1;
    const auto r = std::from_chars(first.data(), first.data() + first.size(), index);
    if (r.ec != std::errc() || r.ptr != first.data() + first.size()) return false;
    if (index != line * line_length + i) return false;
  }
  return pos == text.size();
}

// The finished lines of `content` (after the header); stops at the first record that is
// truncated, fails its checksum (a killed writer) or does not hold the rows of its line (a
// damaged or forged record), keeping those before it.
std::map<long, std::string> ParseRecords(const std::string& content, std::size_t pos, long lines,
                                         int line_length, std::size_t columns) {
  std::map<long, std::string> out;
  std::string_view head;
  while (NextLine(content, &pos, &head)) {
    long line = -1;
    std::size_t bytes = 0;
    char hash_text[17] = {};
    unsigned long long hash = 0;
    if (std::sscanf(std::string(head).c_str(), "line %ld %zu %16s", &line, &bytes, hash_text) != 3)
      break;
    const auto r = std::from_chars(hash_text, hash_text + std::strlen(hash_text), hash, 16);
    if (r.ec != std::errc() || line < 0 || line >= lines) break;
    if (pos + bytes > content.size()) break;
    std::string text = content.substr(pos, bytes);
    pos += bytes;
    std::string_view end;
    if (!NextLine(content, &pos, &end) || end != fmt::format("end {}", line)) break;
    if (Fnv1a64(text) != hash) break;
    if (out.count(line) != 0 || !ValidLineText(text, line, line_length, columns)) break;
    out[line] = std::move(text);
  }
  return out;
}

}  // namespace

ScanCheckpoint::ScanCheckpoint(std::string path, const ScanSetup& setup, bool fresh)
    : path_(std::move(path)) {
  Lock();
  try {
    Open(setup, fresh);
  } catch (...) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    Unlock();  // no destructor runs for a constructor that throws
    throw;
  }
}

void ScanCheckpoint::Open(const ScanSetup& setup, bool fresh) {
  const std::uint64_t hash = setup.SignatureHash();
  const long lines = setup.grid().lines();
  const std::string header = HeaderLine(hash, lines);
  std::string content;
  std::error_code ec;
  if (std::filesystem::exists(path_, ec)) {
    content = ReadInputFile(path_, "--csv", "the checkpoint", kMaxCheckpointBytes);
  }
  if (!content.empty() && !fresh) {
    if (content.compare(0, header.size(), header) != 0) {
      throw std::invalid_argument(fmt::format(
          "--csv: the checkpoint '{}' was written by a scan with other arguments (or is not a "
          "scan checkpoint): allowed a rerun with the same arguments; delete the file or pass "
          "--fresh to start anew",
          path_));
    }
    const std::string columns_line = setup.Header();
    const std::size_t columns =
        static_cast<std::size_t>(std::count(columns_line.begin(), columns_line.end(), ',')) + 1;
    resumed_ = ParseRecords(content, header.size(), lines, setup.grid().line_length(), columns);
  }
  // Rewrite the file with just the good records, so appends follow a whole record.
  std::string clean = header;
  for (const auto& [line, text] : resumed_) clean += Record(line, text);
  if (clean != content) WriteFileAtomically(path_, clean);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) {
    throw std::runtime_error(
        fmt::format("cannot open the checkpoint '{}' ({})", path_, std::strerror(errno)));
  }
}

// One run per checkpoint: an exclusive flock on PATH.lock, held until the checkpoint is
// closed. The lock file is checked to be the one at the path after locking (a run that
// finished may have removed it in between), so two runs never hold locks on two files.
void ScanCheckpoint::Lock() {
  const std::string lock_path = path_ + ".lock";
  for (int attempt = 0; attempt < 10; ++attempt) {
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) {
      throw std::invalid_argument(fmt::format("--csv: cannot create the checkpoint lock '{}' ({})",
                                              lock_path, std::strerror(errno)));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd);
      if (err == EWOULDBLOCK) {
        throw std::invalid_argument(
            fmt::format("--csv: the checkpoint '{}' is in use by another scan (locked through "
                        "'{}'): allowed one run "
                        "per output file at a time",
                        path_, lock_path));
      }
      throw std::invalid_argument(fmt::format("--csv: cannot lock the checkpoint '{}' ({})",
                                              lock_path, std::strerror(err)));
    }
    struct stat held {
    }, at_path{};
    if (::fstat(fd, &held) == 0 && ::stat(lock_path.c_str(), &at_path) == 0 &&
        held.st_dev == at_path.st_dev && held.st_ino == at_path.st_ino) {
      lock_fd_ = fd;
      return;
    }
    ::close(fd);  // removed by the run that held it: lock the new one
  }
  throw std::invalid_argument(fmt::format("--csv: cannot lock the checkpoint '{}'", lock_path));
}

// Removed while still held: a run waiting on it finds the path gone and locks a new file.
void ScanCheckpoint::Unlock() {
  if (lock_fd_ < 0) return;
  std::error_code ec;
  std::filesystem::remove(path_ + ".lock", ec);
  ::close(lock_fd_);
  lock_fd_ = -1;
}

ScanCheckpoint::~ScanCheckpoint() {
  if (fd_ >= 0) ::close(fd_);
  Unlock();
}

void ScanCheckpoint::Append(long line, const std::string& text) {
  const std::string rec = Record(line, text);
  const std::lock_guard<std::mutex> lock(mutex_);
  // One write(2) per record on an O_APPEND descriptor: a kill leaves a prefix of it at most.
  std::size_t done = 0;
  while (done < rec.size()) {
    const ssize_t w = ::write(fd_, rec.data() + done, rec.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(
          fmt::format("cannot append to the checkpoint '{}' ({})", path_, std::strerror(errno)));
    }
    done += static_cast<std::size_t>(w);
  }
}

void ScanCheckpoint::Remove() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  std::filesystem::remove(path_, ec);
  Unlock();
}

}  // namespace gaitcont
