// Ctrl-C: a long run stops within a bounded time, exits 130 and leaves no result file, whole
// or partial, and no temporary file behind.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/cli_test_util.h"

namespace gaitcont {
namespace {

using testing::CliResult;
using testing::TempDir;

// `timeout -s INT --preserve-status 0.5` delivers SIGINT after 0.5 s and exits with the
// program's own status. Each run below needs far longer than that uninterrupted (tens of
// seconds at least), so the signal always lands mid-computation.
CliResult Interrupted(const std::string& args, double* seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string cmd =
      std::string("timeout -s INT --preserve-status 0.5 ") + GAITCONT_CLI + " " + args + " 2>&1";
  CliResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void ExpectNothingWritten(const std::string& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ADD_FAILURE() << "left behind: " << e.path();
  }
}

TEST(Interrupt, ContinuationStopsAndWritesNothing) {
  const std::string dir = TempDir("interrupt_continue");
  double s = 0;
  const CliResult r = Interrupted(
      "continue --param l_T --from 0 --to 1 --step 1e-6 --max-step 1e-6 --quiet --csv " + dir +
          "/b.csv --json " + dir + "/b.json",
      &s);
  EXPECT_EQ(r.exit_code, 130) << r.out;
  EXPECT_NE(r.out.find("interrupted"), std::string::npos) << r.out;
  // 0.5 s to the signal, then a few map evaluations to wind down.
  EXPECT_LT(s, 5.0);
  ExpectNothingWritten(dir);
}

TEST(Interrupt, OptimisationStopsAndWritesNothing) {
  const std::string dir = TempDir("interrupt_optimize");
  double s = 0;
  const CliResult r = Interrupted(
      "optimize --algorithm isres --max-evaluations 1000000 --quiet --json " + dir + "/o.json", &s);
  EXPECT_EQ(r.exit_code, 130) << r.out;
  EXPECT_LT(s, 5.0);
  ExpectNothingWritten(dir);
}

TEST(Interrupt, StudyStopsAndWritesNothing) {
  const std::string dir = TempDir("interrupt_study");
  double s = 0;
  const CliResult r = Interrupted("study fig10 --step-scale 0.01 --quiet --out " + dir, &s);
  EXPECT_EQ(r.exit_code, 130) << r.out;
  EXPECT_LT(s, 5.0);
  ExpectNothingWritten(dir);
}

}  // namespace
}  // namespace gaitcont
