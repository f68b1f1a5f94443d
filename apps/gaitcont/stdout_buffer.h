// std::cout's buffer, writing to file descriptor 1 and keeping the reason of the first failed
// write (a full disk, a closed stdout, a reader gone), so that the command can end with an
// error naming it instead of exit 0 with a lost report.
#pragma once

#include <streambuf>
#include <string>

namespace gaitcont::cli {

class StdoutBuffer : public std::streambuf {
 public:
  StdoutBuffer();
  ~StdoutBuffer() override;
  StdoutBuffer(const StdoutBuffer&) = delete;
  StdoutBuffer& operator=(const StdoutBuffer&) = delete;

  // Writes what is buffered; true when everything written so far reached fd 1.
  bool Flush();
  // The errno of the first failed write (0: none).
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override;
  int sync() override;

 private:
  static constexpr std::size_t kSize = 1 << 16;
  char buffer_[kSize];
  int error_ = 0;
};

}  // namespace gaitcont::cli
