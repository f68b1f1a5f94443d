// Results are written whole or not at all: to a temporary file made by mkstemp (O_EXCL, an
// unpredictable name) in the target's directory, fsync'ed, renamed over the target, and the
// directory fsync'ed. A symbolic link at the output path is followed to its final target,
// which is written (the link stays). A target that is not a regular file (a character device
// such as /dev/null or /dev/stdout, a FIFO) is written directly, never replaced. An existing
// file keeps its permission bits; a new one gets 0644 less the umask. After an interrupt
// request (common/interrupt.h: Ctrl-C) nothing is written: the results of an interrupted
// computation are incomplete.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace gaitcont {

// Throws std::invalid_argument "OPTION: cannot write PATH (reason)" when the file cannot be
// written there (an empty path, a directory, a missing or read-only directory); checked
// before a long computation starts. Leaves nothing behind (a probe, if any, is made by
// mkstemp and removed).
void CheckOutputPath(const std::string& path, std::string_view option);

// Whether a write to `path` makes or replaces a regular file (the final target of its links
// is one, or does not exist yet), rather than writing a device, FIFO or socket in place.
bool ReplacesAFile(const std::string& path);

// Thrown instead of writing a result once an interrupt was requested.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted: no results were written") {}
};

// Throws Interrupted when an interrupt was requested.
void ThrowIfInterrupted();

// An output file written in pieces and committed whole (see the top of this file). The
// destructor removes the temporary file of an uncommitted write. Not thread-safe.
class AtomicFile {
 public:
  // Opens the temporary file (or the device or FIFO); throws std::runtime_error naming the
  // path and the system's reason.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void Write(std::string_view bytes);
  // fsync, rename over the target, fsync of the directory; throws Interrupted (removing the
  // temporary file) after an interrupt request.
  void Commit();

 private:
  std::string path_;    // as given
  std::string target_;  // the final target of the links at path_
  std::string tmp_;     // empty when writing a device or FIFO directly
  int fd_ = -1;
};

// Writes content to path atomically; throws std::runtime_error on an I/O failure and
// Interrupted (writing nothing) after an interrupt request.
void WriteFileAtomically(const std::string& path, std::string_view content);

}  // namespace gaitcont
