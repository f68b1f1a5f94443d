// Input files are read whole, with a bound: a device (/dev/zero, /dev/urandom), a FIFO or a
// directory is refused without reading it (and a FIFO without blocking on it), and so is a
// file larger than the limit of its kind.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace gaitcont {

inline constexpr std::size_t kMaxParameterFileBytes = std::size_t{1} << 20;  // 1 MiB
inline constexpr std::size_t kMaxCheckpointBytes = std::size_t{256} << 20;   // 256 MiB
inline constexpr std::size_t kMaxCsvFileBytes = std::size_t{256} << 20;      // 256 MiB

// "1 MiB", "256 MiB", "4096 bytes".
std::string ByteLimitText(std::size_t bytes);

// The bytes of the regular file at `path`. Throws std::invalid_argument
// "LABEL: 'PATH': REASON" ("'PATH': REASON" when the label is empty) when it cannot be opened (with
// the system's reason), is a directory or not a regular file, or holds more than max_bytes (naming
// the limit); `what` says what the file is ("the parameter file").
std::string ReadInputFile(const std::string& path, std::string_view label, std::string_view what,
                          std::size_t max_bytes);

}  // namespace gaitcont
