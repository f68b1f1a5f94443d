// with_file_limit BYTES PROGRAM [ARGS...]: runs PROGRAM with a file-size limit of BYTES and
// SIGXFSZ ignored, so that a write past the limit fails with EFBIG (a full disk, as a test
// sees it) instead of killing the process. For runs under mpirun, which does not pass an
// ignored SIGXFSZ on to its ranks.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: with_file_limit BYTES PROGRAM [ARGS...]\n");
    return 2;
  }
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGXFSZ, &ignore, nullptr);
  rlimit limit{};
  limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(std::strtoull(argv[1], nullptr, 10));
  if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) {
    std::perror("with_file_limit: setrlimit");
    return 2;
  }
  ::execv(argv[2], argv + 2);
  std::perror("with_file_limit: execv");
  return 127;
}
