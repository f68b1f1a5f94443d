// The checkpoint of a scan (scan/scan.h): finished lines kept in a file that a rerun resumes
// from.
#pragma once

#include <map>
#include <mutex>
#include <string>

#include "gaitcont/scan/scan_setup.h"

namespace gaitcont {

// Finished lines kept in a file: a header with the signature's hash, then one record per
// line. A record is written whole by one write(2) and closed by a checksum line, so a killed
// run leaves at worst a truncated last record, which the next open drops.
//
//   gaitcont-scan-checkpoint 1 <hash> <lines>
//   line <k> <bytes> <fnv1a64 of the text>
//   <text: the line's CSV rows>
//   end <k>
class ScanCheckpoint {
 public:
  // Opens `path` (creating it) for the setup's signature and reads its finished lines.
  // Holds an exclusive lock (flock on PATH.lock) until destroyed or Remove(). Throws
  // std::invalid_argument when another run holds the lock, when the file holds another
  // signature (unless `fresh`, which starts it anew), or is not a regular file of at most
  // kMaxCheckpointBytes (common/input_file.h); std::runtime_error on I/O failure.
  ScanCheckpoint(std::string path, const ScanSetup& setup, bool fresh);
  ~ScanCheckpoint();
  ScanCheckpoint(const ScanCheckpoint&) = delete;
  ScanCheckpoint& operator=(const ScanCheckpoint&) = delete;

  const std::string& path() const { return path_; }
  // The lines read at open (line -> CSV rows).
  const std::map<long, std::string>& resumed() const { return resumed_; }
  // Appends a finished line; thread-safe. Throws std::runtime_error on I/O failure.
  void Append(long line, const std::string& text);
  // Deletes the file and its lock (after the final CSV was written).
  void Remove();

 private:
  std::string path_;
  void Lock();
  void Unlock();
  void Open(const ScanSetup& setup, bool fresh);  // reads, cleans and opens for appends

  std::map<long, std::string> resumed_;
  int fd_ = -1;
  int lock_fd_ = -1;
  std::mutex mutex_;
};

}  // namespace gaitcont
