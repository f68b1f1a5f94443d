// Output files: what is at the output path is written, never replaced by something else. A
// device stays a device, a FIFO gets the bytes, a symbolic link stays a link and its target
// gets the content, a file keeps its mode, and a link planted where a temporary file might be
// made is not followed.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "cli/cli_test_util.h"
#include "gaitcont/common/interrupt.h"
#include "gaitcont/common/output_file.h"

namespace gaitcont {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::TempDir;

TEST(OutputFile, DevNullStaysACharacterDevice) {
  WriteFileAtomically("/dev/null", "gone\n");
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_NO_THROW(CheckOutputPath("/dev/null", "--json"));
}

TEST(OutputFile, FifoGetsTheBytes) {
  const std::string dir = TempDir("output_fifo");
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] {
    std::ifstream in(fifo);
    std::stringstream s;
    s << in.rdbuf();
    got = s.str();
  });
  CheckOutputPath(fifo, "--csv");
  WriteFileAtomically(fifo, "a,b\n1,2\n");
  reader.join();
  EXPECT_EQ(got, "a,b\n1,2\n");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  // Nothing else was made in the directory.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(OutputFile, SymlinkStaysALinkAndItsTargetIsWritten) {
  const std::string dir = TempDir("output_symlink");
  fs::create_directories(dir + "/real");
  std::ofstream(dir + "/real/result.json") << "old";
  fs::create_symlink("real/result.json", dir + "/link.json");   // relative
  fs::create_symlink(dir + "/link.json", dir + "/link2.json");  // a link to the link
  WriteFileAtomically(dir + "/link2.json", "new");
  EXPECT_TRUE(fs::is_symlink(dir + "/link.json"));
  EXPECT_TRUE(fs::is_symlink(dir + "/link2.json"));
  EXPECT_EQ(ReadFile(dir + "/real/result.json"), "new");
  // A dangling link: its target is created.
  fs::create_symlink("real/later.json", dir + "/dangling.json");
  CheckOutputPath(dir + "/dangling.json", "--json");
  WriteFileAtomically(dir + "/dangling.json", "made");
  EXPECT_TRUE(fs::is_symlink(dir + "/dangling.json"));
  EXPECT_EQ(ReadFile(dir + "/real/later.json"), "made");
  // No temporary file left in either directory.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir + "/real"), fs::directory_iterator()), 2);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 4);
}

TEST(OutputFile, PlantedLinkAtATemporaryNameIsNotFollowed) {
  const std::string dir = TempDir("output_planted");
  const std::string victim = dir + "/victim";
  std::ofstream(victim) << "precious";
  const std::string out = dir + "/out.json";
  // The names a writer could predict: <out>.tmp.<pid> and a few variants.
  for (const std::string& name :
       {out + ".tmp." + std::to_string(::getpid()), out + ".tmp", dir + "/.out.json.tmp"}) {
    fs::create_symlink(victim, name);
  }
  CheckOutputPath(out, "--json");
  WriteFileAtomically(out, "result");
  EXPECT_EQ(ReadFile(victim), "precious");
  EXPECT_EQ(ReadFile(out), "result");
  EXPECT_FALSE(fs::is_symlink(out));
  EXPECT_TRUE(fs::is_symlink(out + ".tmp." + std::to_string(::getpid())));
}

TEST(OutputFile, ExistingFileKeepsItsMode) {
  const std::string dir = TempDir("output_mode");
  const std::string out = dir + "/secret.json";
  std::ofstream(out) << "old";
  ASSERT_EQ(::chmod(out.c_str(), 0600), 0);
  WriteFileAtomically(out, "new");
  struct stat st {};
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  ASSERT_EQ(::chmod(out.c_str(), 0640), 0);
  WriteFileAtomically(out, "newer");
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_EQ(ReadFile(out), "newer");
  // A new file: 0644 less the umask (not mkstemp's 0600).
  const mode_t mask = ::umask(022);
  WriteFileAtomically(dir + "/fresh.json", "x");
  ::umask(mask);
  ASSERT_EQ(::stat((dir + "/fresh.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0644u);
}

TEST(OutputFile, CheckOutputPathLeavesNothing) {
  const std::string dir = TempDir("output_check");
  CheckOutputPath(dir + "/a.json", "--json");
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_THROW(CheckOutputPath(dir, "--json"), std::invalid_argument);
  EXPECT_THROW(CheckOutputPath(dir + "/no/a.json", "--json"), std::invalid_argument);
  try {
    CheckOutputPath("", "--json");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--json: the path is empty");
  }
}

TEST(OutputFile, WaitingForAFifosReaderEndsOnAnInterrupt) {
  // A FIFO's open waits for a reader. Ctrl-C (a signal without SA_RESTART, as the command
  // line installs it) ends the wait as an interrupt, not as a failed write.
  const std::string dir = TempDir("output_fifo_no_reader");
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  struct sigaction sa {
  }, old{};
  sa.sa_handler = [](int) {};
  sigemptyset(&sa.sa_mask);
  ASSERT_EQ(::sigaction(SIGUSR1, &sa, &old), 0);
  const pthread_t writer = ::pthread_self();
  std::atomic<bool> done{false};
  std::thread ctrl_c([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the writer waits in open
    RequestInterrupt();
    while (!done.load()) {  // until the writer has left open (a signal could come early)
      ::pthread_kill(writer, SIGUSR1);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  EXPECT_THROW(WriteFileAtomically(fifo, "a,b\n"), Interrupted);
  done.store(true);
  ctrl_c.join();
  ClearInterrupt();
  ::sigaction(SIGUSR1, &old, nullptr);
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST(OutputFile, ReplacesAFileOnlyForRegularFilesAndNewPaths) {
  const std::string dir = TempDir("output_replaces");
  EXPECT_TRUE(ReplacesAFile(dir + "/new.csv"));
  { std::ofstream(dir + "/old.csv") << "x"; }
  EXPECT_TRUE(ReplacesAFile(dir + "/old.csv"));
  fs::create_symlink(dir + "/old.csv", dir + "/to_file");
  EXPECT_TRUE(ReplacesAFile(dir + "/to_file"));
  fs::create_symlink("/dev/null", dir + "/to_null");
  EXPECT_FALSE(ReplacesAFile(dir + "/to_null"));
  EXPECT_FALSE(ReplacesAFile("/dev/null"));
  EXPECT_FALSE(ReplacesAFile("/dev/stdout"));
  ASSERT_EQ(::mkfifo((dir + "/pipe").c_str(), 0600), 0);
  EXPECT_FALSE(ReplacesAFile(dir + "/pipe"));
  EXPECT_FALSE(ReplacesAFile(dir));
  EXPECT_FALSE(ReplacesAFile(""));
}

// The command line writes through /dev/null too (it replaced the device when run as root).
TEST(OutputFile, CommandLineJsonToDevNull) {
  const auto r = testing::RunCliArgs({"gait", "--json", "/dev/null"});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

}  // namespace
}  // namespace gaitcont
