// gnuplot runs without a shell: output paths with quotes, semicolons and blanks are file
// names and nothing else; a failing or interrupted gnuplot leaves no temporary image, and an
// interrupt reaches gnuplot (forwarded by gaitcont) and ends the command with exit 130.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_test_util.h"
#include "gaitcont/common/interrupt.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/io/figures.h"
#include "gaitcont/models.h"

namespace gaitcont {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::RunCliArgs;
using testing::TempDir;

// Files whose names hold ".tmp" (temporary images) in dir.
std::vector<std::string> TemporaryFiles(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp") != std::string::npos)
      out.push_back(e.path().string());
  }
  return out;
}

std::string SmallCsv(const std::string& dir) {
  const std::string csv = dir + "/walk.csv";
  std::ofstream(csv) << "t,E\n0,1\n1,2\n2,1.5\n";
  return csv;
}

// Sets GAITCONT_FAKE_GNUPLOT for the scope.
struct FakeMode {
  explicit FakeMode(const char* mode) { ::setenv("GAITCONT_FAKE_GNUPLOT", mode, 1); }
  ~FakeMode() { ::unsetenv("GAITCONT_FAKE_GNUPLOT"); }
};

TEST(GnuplotRun, QuotesInTheOutputPathRunNoCommand) {
  const std::string dir = TempDir("gnuplot_run_quotes");
  const std::string csv = SmallCsv(dir);
  const std::string planted = dir + "/P";
  // Run in dir, so that a relative "touch P" would land there.
  for (const char* const text :
       {"x';touch P;'.svg", "x\";touch P;\".svg", "$(touch P).svg", "a b `touch P`.png"}) {
    const std::string name = text;
    const std::string out = dir + "/" + name;
    const CliResult r = RunCliArgs({"plot", csv, "--x", "t", "--y", "E", "--out", out}, dir);
    EXPECT_EQ(r.exit_code, 0) << name << "\n" << r.out;
    EXPECT_TRUE(fs::is_regular_file(out)) << name;
    EXPECT_FALSE(fs::exists(planted)) << "a command ran for --out " << name;
  }
  EXPECT_TRUE(TemporaryFiles(dir).empty());
}

TEST(GnuplotRun, DirectoryWithAnApostrophe) {
  const std::string dir = TempDir("gnuplot_run_apostrophe") + "/Bob's figs";
  fs::create_directories(dir);
  const std::string csv = SmallCsv(dir);
  const CliResult r = RunCliArgs({"plot", csv, "--x", "t", "--y", "E", "--out", dir + "/e.svg"});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(fs::is_regular_file(dir + "/e.svg"));
}

TEST(GnuplotRun, MissingGnuplotIsNamed) {
  const std::string dir = TempDir("gnuplot_run_missing");
  FigureOptions o;
  o.out_dir = dir;
  o.gnuplot = "gaitcont-no-such-gnuplot";
  try {
    RenderCsvPlot(SmallCsv(dir), "t", {"E"}, dir + "/e.svg", "t", o);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gaitcont-no-such-gnuplot' was not found"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(TemporaryFiles(dir).empty());
}

TEST(GnuplotRun, FailureLeavesNoTemporaryImage) {
  const std::string dir = TempDir("gnuplot_run_failure");
  const FakeMode mode("fail");
  FigureOptions o;
  o.out_dir = dir;
  o.gnuplot = GAITCONT_FAKE_GNUPLOT;
  try {
    RenderCsvPlot(SmallCsv(dir), "t", {"E"}, dir + "/e.svg", "t", o);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("failure on purpose"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(TemporaryFiles(dir).empty()) << TemporaryFiles(dir).front();
  EXPECT_FALSE(fs::exists(dir + "/e.svg"));

  // The figures of a gait: Fig. 9 (two images) and the animation.
  auto map = MakeReturnMap("torso_biped");
  const GaitResult g = SolveGait(*map, GaitOptions{});
  ASSERT_TRUE(g.converged);
  EXPECT_THROW(RenderFig9(*map, g.fixed_point.z, o), std::runtime_error);
  o.steps = 1;
  EXPECT_THROW(RenderAnimation(*map, g.fixed_point.z, o), std::runtime_error);
  EXPECT_TRUE(TemporaryFiles(dir).empty()) << TemporaryFiles(dir).front();
  EXPECT_FALSE(fs::exists(dir + "/animation.gif"));
}

TEST(GnuplotRun, InterruptStopsGnuplotAndLeavesNoTemporaryImage) {
  const std::string dir = TempDir("gnuplot_run_interrupt");
  const FakeMode mode("hang");
  FigureOptions o;
  o.out_dir = dir;
  o.gnuplot = GAITCONT_FAKE_GNUPLOT;
  const auto t0 = std::chrono::steady_clock::now();
  std::thread ctrl_c([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    RequestInterrupt();
  });
  EXPECT_THROW(RenderCsvPlot(SmallCsv(dir), "t", {"E"}, dir + "/e.svg", "t", o), Interrupted);
  ctrl_c.join();
  ClearInterrupt();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_TRUE(TemporaryFiles(dir).empty()) << TemporaryFiles(dir).front();
}

// `figures animation` with the fake gnuplot first on PATH, SIGINT sent to gaitcont alone
// (not its process group) while gnuplot runs: gaitcont forwards it, exits 130 and removes
// animation.tmp.gif.
TEST(GnuplotRun, InterruptedFiguresCommandExits130) {
  const std::string dir = TempDir("gnuplot_run_cli_interrupt");
  const std::string bin = dir + "/bin", out = dir + "/out";
  fs::create_directories(bin);
  fs::create_symlink(GAITCONT_FAKE_GNUPLOT, bin + "/gnuplot");
  const std::string path =
      bin + ":" + (std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin");
  const std::string mode = "GAITCONT_FAKE_GNUPLOT=hang";
  const std::string path_var = "PATH=" + path;
  std::vector<char*> env = {const_cast<char*>(mode.c_str()), const_cast<char*>(path_var.c_str()),
                            nullptr};
  std::vector<std::string> args = {GAITCONT_CLI, "figures", "animation", "--steps",
                                   "1",          "--out",   out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  ASSERT_EQ(::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), env.data()), 0);
  posix_spawn_file_actions_destroy(&actions);
  // The fake creates animation.tmp.gif when it starts.
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(out + "/animation.tmp.gif") &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(fs::exists(out + "/animation.tmp.gif"));
  const auto t1 = std::chrono::steady_clock::now();
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count(), 5.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(TemporaryFiles(out).empty()) << TemporaryFiles(out).front();
  EXPECT_FALSE(fs::exists(out + "/animation.gif"));
}

}  // namespace
}  // namespace gaitcont
