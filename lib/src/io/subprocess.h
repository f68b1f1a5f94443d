// Running another program (gnuplot) without a shell (private to lib/src/io).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gaitcont::internal {

struct ProgramRun {
  int spawn_error = 0;  // errno of posix_spawnp (ENOENT: not found); 0 when it started
  bool exited = false;  // ended by exit(): exit_code is valid
  int exit_code = -1;
  int signal = 0;            // the signal that ended it, when it did not exit
  bool interrupted = false;  // an interrupt was requested while it ran (and forwarded to it)
  std::string output;        // its stdout and stderr, at most the first max_output bytes
  bool ok() const { return spawn_error == 0 && exited && exit_code == 0; }
};

// Runs argv[0] (searched on PATH) with the arguments argv[1..] as they are: no shell, so no
// character in them means anything but itself. stdin is /dev/null, stdout and stderr go to
// an unnamed temporary file that is read back. SIGINT and SIGTERM have their default
// action in the child. An interrupt request (common/interrupt.h) while it runs is forwarded as
// SIGINT, then SIGKILL after two seconds; the call returns once the child has ended.
ProgramRun RunProgram(const std::vector<std::string>& argv, std::size_t max_output = 64 * 1024);

}  // namespace gaitcont::internal
