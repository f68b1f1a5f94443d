#include "stdout_buffer.h"

#include <unistd.h>

#include <cerrno>

namespace gaitcont::cli {

StdoutBuffer::StdoutBuffer() { setp(buffer_, buffer_ + kSize); }

StdoutBuffer::~StdoutBuffer() { Flush(); }

bool StdoutBuffer::Flush() {
  const char* p = pbase();
  while (p < pptr()) {
    const ssize_t n = ::write(1, p, static_cast<std::size_t>(pptr() - p));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (error_ == 0) error_ = n < 0 ? errno : EIO;
      break;  // the rest is lost; the error is reported at the end
    }
    p += n;
  }
  setp(buffer_, buffer_ + kSize);
  return error_ == 0;
}

StdoutBuffer::int_type StdoutBuffer::overflow(int_type c) {
  Flush();
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  *pptr() = traits_type::to_char_type(c);
  pbump(1);
  return c;
}

int StdoutBuffer::sync() { return Flush() ? 0 : -1; }

}  // namespace gaitcont::cli
