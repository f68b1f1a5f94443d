// The scan's checkpoint file (scan/scan.h, ScanCheckpoint).
#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "gaitcont/io/output_file.h"
#include "gaitcont/scan/scan.h"

namespace gaitcont {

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

// The finished lines of `content` (after the header); stops at the first record that is
// truncated or fails its checksum (a killed writer), keeping those before it.
std::map<long, std::string> ParseRecords(const std::string& content, std::size_t pos, long lines) {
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
    out[line] = std::move(text);
  }
  return out;
}

}  // namespace

ScanCheckpoint::ScanCheckpoint(std::string path, const ScanSetup& setup, bool fresh)
    : path_(std::move(path)) {
  const std::uint64_t hash = setup.SignatureHash();
  const long lines = setup.grid().lines();
  const std::string header = HeaderLine(hash, lines);
  std::string content;
  std::error_code ec;
  if (std::filesystem::exists(path_, ec)) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw std::runtime_error(fmt::format("cannot read the checkpoint '{}'", path_));
    std::stringstream ss;
    ss << in.rdbuf();
    content = ss.str();
  }
  if (!content.empty() && !fresh) {
    if (content.compare(0, header.size(), header) != 0) {
      throw std::invalid_argument(fmt::format(
          "--csv: the checkpoint '{}' was written by a scan with other arguments (or is not a "
          "scan checkpoint): allowed a rerun with the same arguments; delete the file or pass "
          "--fresh to start anew",
          path_));
    }
    resumed_ = ParseRecords(content, header.size(), lines);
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

ScanCheckpoint::~ScanCheckpoint() {
  if (fd_ >= 0) ::close(fd_);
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
}

}  // namespace gaitcont
