// The same input gives the same bytes of output: every result file of every command, run
// twice (timings are printed in the text reports, never written to result files).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/cli_test_util.h"

namespace gaitcont {
namespace {

using testing::ReadFile;
using testing::RunCli;
using testing::TableOneFile;
using testing::TempDir;

// Runs `args` (OUT stands for the run's directory) twice and compares each named file.
void ExpectSameBytes(const std::string& name, const std::string& args,
                     const std::vector<std::string>& files) {
  std::vector<std::string> first;
  for (int run = 0; run < 2; ++run) {
    const std::string dir = TempDir("same_bytes_" + name + std::to_string(run));
    std::string a = args;
    for (std::size_t at; (at = a.find("OUT")) != std::string::npos;) a.replace(at, 3, dir);
    const auto r = RunCli(a);
    ASSERT_EQ(r.exit_code, 0) << a << "\n" << r.out;
    for (std::size_t k = 0; k < files.size(); ++k) {
      const std::string bytes = ReadFile(dir + "/" + files[k]);
      ASSERT_FALSE(bytes.empty()) << files[k];
      if (run == 0)
        first.push_back(bytes);
      else
        EXPECT_EQ(bytes, first[k]) << name << ": " << files[k] << " differs between two runs";
    }
  }
}

TEST(SameBytes, Gait) {
  ExpectSameBytes("gait",
                  "gait --params " + TableOneFile() +
                      " --floquet both --json OUT/g.json --trajectory OUT/t.csv",
                  {"g.json", "t.csv"});
}

TEST(SameBytes, Simulate) {
  ExpectSameBytes("simulate", "simulate --steps 5 --json OUT/s.json --csv OUT/s.csv",
                  {"s.json", "s.csv"});
}

TEST(SameBytes, Optimize) {
  ExpectSameBytes("optimize",
                  "optimize --quiet --algorithm cobyla --max-local-evaluations 20 --bounds "
                  "psi=-0.1:0.1,R=0.2:0.4 "
                  "--json OUT/o.json",
                  {"o.json"});
}

TEST(SameBytes, Continue) {
  ExpectSameBytes("continue",
                  "continue --quiet --param psi --from -0.1 --to 0.08 --start 0 --json OUT/b.json "
                  "--csv OUT/b.csv",
                  {"b.json", "b.csv"});
}

TEST(SameBytes, FigureData) { ExpectSameBytes("figures", "figures fig9 --out OUT", {"fig9.dat"}); }

}  // namespace
}  // namespace gaitcont
