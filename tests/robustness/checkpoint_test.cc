// The scan checkpoint: one run at a time (a lock beside it), records whose checksum matches
// but whose rows are not the line's are refused, and a device or an oversized file is not
// read.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli/cli_test_util.h"
#include "gaitcont/common/input_file.h"
#include "gaitcont/io/specs.h"
#include "gaitcont/models.h"
#include "gaitcont/scan/scan.h"

namespace gaitcont {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::TempDir;

std::unique_ptr<ReturnMap> SeedMap() {
  auto map = MakeReturnMap("torso_biped");
  IntegratorOptions io = map->integrator();
  io.max_time = 3.0;
  map->set_integrator(io);
  return map;
}

ScanOptions SmallScan() {
  ScanOptions o;
  o.grid = ParseGrid("psi=-0.04:0.04:3,R=0.25:0.4:4");
  o.threads = 1;
  return o;
}

std::string Record(long line, const std::string& text) {
  return fmt::format("line {} {} {:016x}\n{}end {}\n", line, text.size(), Fnv1a64(text), text,
                     line);
}

TEST(Checkpoint, SecondRunOnTheSameCheckpointIsRefused) {
  const std::string dir = TempDir("checkpoint_lock");
  auto map = SeedMap();
  const ScanSetup setup(*map, SmallScan());
  const std::string path = dir + "/map.csv.partial";
  {
    ScanCheckpoint first(path, setup, false);
    try {
      ScanCheckpoint second(path, setup, false);
      ADD_FAILURE() << "a second run opened the checkpoint";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("in use by another scan"), std::string::npos)
          << e.what();
    }
    EXPECT_TRUE(fs::exists(path));  // the first run's work is untouched
  }
  EXPECT_FALSE(fs::exists(path + ".lock"));  // released and removed
  ScanCheckpoint third(path, setup, false);  // free again
  third.Remove();
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".lock"));
}

// The command line: a scan whose checkpoint another process holds exits 2 naming the file.
TEST(Checkpoint, CommandLineRefusesALockedCheckpoint) {
  const std::string dir = TempDir("checkpoint_lock_cli");
  const std::string csv = dir + "/map.csv";
  const int fd = ::open((csv + ".partial.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const auto r = testing::RunCliArgs(
      {"scan", "--grid", "psi=-0.04:0.04:3,R=0.25:0.4:4", "--csv", csv, "--quiet"});
  ::close(fd);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("map.csv.partial"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("in use"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(csv));
}

TEST(Checkpoint, RecordsThatAreNotTheirLineAreRefused) {
  const std::string dir = TempDir("checkpoint_records");
  auto map = SeedMap();
  ScanOptions o = SmallScan();
  o.checkpoint = dir + "/map.csv.partial";
  o.stop_after_lines = 1;
  (void)RunScan(*map, o);
  const std::string good = ReadFile(o.checkpoint);
  const ScanSetup setup(*map, o);
  std::string line0;
  {
    const ScanCheckpoint c(o.checkpoint, setup, false);
    ASSERT_EQ(c.resumed().size(), 1u);
    line0 = c.resumed().begin()->second;
  }
  auto rows = [](const std::string& text) { return std::count(text.begin(), text.end(), '\n'); };
  ASSERT_EQ(rows(line0), setup.grid().line_length());
  const std::string one_row = line0.substr(0, line0.find('\n') + 1);
  std::string extra_column = line0;
  extra_column.insert(extra_column.find('\n'), ",7");
  std::string shifted;  // line 1's indices (the last row's newline cut below)
  const int n = setup.grid().line_length();
  for (int i = 0; i < n; ++i)
    shifted += fmt::format("{}{}", n + i, one_row.substr(one_row.find(',')));
  std::string with_nul = line0;
  with_nul[line0.find(',') + 1] = '\0';
  for (const std::string& forged :
       {Record(1, line0), Record(1, one_row), Record(0, extra_column),
        Record(1, shifted.substr(0, shifted.size() - 1)), Record(0, with_nul),
        Record(1, line0 + line0), Record(0, line0)}) {
    std::ofstream(o.checkpoint, std::ios::binary) << good << forged;
    const ScanCheckpoint c(o.checkpoint, setup, false);
    EXPECT_EQ(c.resumed().size(), 1u) << forged;
    EXPECT_EQ(c.resumed().begin()->second, line0);
  }
  // A genuine second line is still taken.
  std::string line1;
  for (int i = 0; i < n; ++i)
    line1 += fmt::format("{}{}", n + i, one_row.substr(one_row.find(',')));
  std::ofstream(o.checkpoint, std::ios::binary) << good << Record(1, line1);
  const ScanCheckpoint c(o.checkpoint, setup, false);
  EXPECT_EQ(c.resumed().size(), 2u);
}

TEST(Checkpoint, DevicesAndOversizedFilesAreNotRead) {
  const std::string dir = TempDir("checkpoint_devices");
  auto map = SeedMap();
  const ScanSetup setup(*map, SmallScan());
  const std::string path = dir + "/map.csv.partial";
  fs::create_symlink("/dev/zero", path);
  try {
    ScanCheckpoint c(path, setup, false);
    ADD_FAILURE() << "/dev/zero was read as a checkpoint";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("character device"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_symlink(path));
  fs::remove(path);
  // A sparse file one byte over the limit: refused by its size, unread.
  {
    std::ofstream(path) << "";
    fs::resize_file(path, kMaxCheckpointBytes + 1);
  }
  try {
    ScanCheckpoint c(path, setup, false);
    ADD_FAILURE() << "an oversized checkpoint was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("256 MiB"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitcont
