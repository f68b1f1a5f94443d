// Input files are read with a bound: devices, FIFOs and directories are refused without
// reading them (a FIFO without waiting for a writer), and so are files over the limit; the
// message names the flag, the file and the limit.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli/cli_test_util.h"
#include "gaitcont/common/input_file.h"
#include "gaitcont/io/parameter_settings.h"

namespace gaitcont {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::RunCliArgs;
using testing::TempDir;

std::string MessageOf(const std::string& path) {
  try {
    (void)ReadInputFile(path, "--params", "the parameter file", kMaxParameterFileBytes);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(read)";
}

TEST(InputFile, DevicesFifosDirectoriesAndLargeFilesAreRefused) {
  const std::string dir = TempDir("input_file");
  EXPECT_NE(MessageOf("/dev/zero").find("character device"), std::string::npos)
      << MessageOf("/dev/zero");
  EXPECT_NE(MessageOf("/dev/urandom").find("1 MiB"), std::string::npos)
      << MessageOf("/dev/urandom");
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(MessageOf(fifo).find("a FIFO"), std::string::npos) << MessageOf(fifo);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  EXPECT_NE(MessageOf(dir).find("is a directory"), std::string::npos) << MessageOf(dir);
  const std::string big = dir + "/big.yaml";
  std::ofstream(big) << std::string(kMaxParameterFileBytes + 1, '#');
  EXPECT_NE(MessageOf(big).find("larger than the limit of 1 MiB"), std::string::npos)
      << MessageOf(big);
  const std::string ok = dir + "/ok.yaml";
  std::ofstream(ok) << std::string(kMaxParameterFileBytes, '#');
  EXPECT_EQ(ReadInputFile(ok, "--params", "the parameter file", kMaxParameterFileBytes).size(),
            kMaxParameterFileBytes);
  EXPECT_NE(MessageOf(dir + "/none").find("No such file"), std::string::npos);
}

TEST(InputFile, CommandLineParams) {
  const std::string dir = TempDir("input_file_cli");
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string big = dir + "/big.yaml";
  std::ofstream(big) << std::string(kMaxParameterFileBytes + 10, '#');
  struct Case {
    std::string path, says;
  };
  for (const Case& c :
       {Case{"/dev/zero", "character device"}, Case{"/dev/urandom", "character device"},
        Case{fifo, "a FIFO"}, Case{dir, "is a directory"}, Case{big, "1 MiB"}}) {
    const CliResult r = RunCliArgs({"gait", "--params", c.path});
    EXPECT_EQ(r.exit_code, 2) << c.path << "\n" << r.out;
    EXPECT_NE(r.out.find("--params"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(c.path), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << r.out;
  }
  // The Python module's path (and any library caller) is bounded the same way.
  EXPECT_THROW(ReadParameterFile("/dev/zero"), std::invalid_argument);
}

}  // namespace
}  // namespace gaitcont
