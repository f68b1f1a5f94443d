// `gaitcont continue` and `gaitcont study fig10` on the command line: the CSV's columns and
// event rows, the same files for 1 and 2 threads, exit codes and messages for bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_test_util.h"

namespace gaitcont {
namespace {

using ::gaitcont::testing::CliResult;
using ::gaitcont::testing::ReadFile;
using ::gaitcont::testing::RunCli;
using ::gaitcont::testing::TempDir;

// data/benchmarks/simplest_walker.yaml, stable_period1_upper_limit_text.checks:
// reproduced_flip_gamma 0.0150884 (+-2e-7).
constexpr double kFlipReproduced = 0.0150884;
constexpr double kFlipUncertainty = 2e-7;
constexpr const char* kSimplestGuess = "0.200310900544287,-0.199832473004977,-0.015822999948318";

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int Column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    return -1;
  }
};

Csv ParseCsv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  csv.header = Split(line);
  while (std::getline(in, line)) csv.rows.push_back(Split(line));
  return csv;
}

TEST(ContinueCli, SimplestWalkerPeriodDoublingAndPeriodTwoBranch) {
  const std::string dir = TempDir("continue_simplest");
  const CliResult r =
      RunCli(std::string("continue --model simplest_walker --param gamma ") +
             "--from 0.009 --to 0.017 --step 0.0005 --guess " + kSimplestGuess +
             " --period2 --quiet --csv " + dir + "/b.csv --json " + dir + "/b.json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const Csv csv = ParseCsv(ReadFile(dir + "/b.csv"));
  for (const char* c : {"branch", "param", "value", "speed", "period", "step_length",
                        "specific_resistance", "max_multiplier_abs", "stable", "event", "steps"}) {
    EXPECT_GE(csv.Column(c), 0) << "missing column " << c;
  }
  const int ev = csv.Column("event"), val = csv.Column("value"), steps = csv.Column("steps");
  const int branch = csv.Column("branch"), stable = csv.Column("stable");
  int doublings = 0, period2_points = 0, ends = 0;
  for (const auto& row : csv.rows) {
    ASSERT_EQ(row.size(), csv.header.size());
    if (row[ev] == "period_doubling" && row[branch] == "0") {
      ++doublings;
      EXPECT_NEAR(std::stod(row[val]), kFlipReproduced, kFlipUncertainty);
    }
    if (row[ev].empty() && row[steps] == "2") ++period2_points;
    if (row[ev] == "end") ++ends;
    if (row[ev].empty()) {
      EXPECT_TRUE(row[stable] == "0" || row[stable] == "1");
    }
  }
  EXPECT_EQ(doublings, 1);
  EXPECT_GE(period2_points, 5);
  EXPECT_EQ(ends, 2);  // each branch's far end (both start at their own first point)
  const auto j = nlohmann::json::parse(ReadFile(dir + "/b.json"));
  ASSERT_EQ(j["branches"].size(), 2u);
  EXPECT_EQ(j["branches"][1]["steps"], 2);
  EXPECT_EQ(j["model"], "simplest_walker");
  // The table labels the period doubling; the period-2 branch covers the range from it, not
  // the interval asked for.
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(\n +\d+  PD +0\.01508)"))) << r.out;
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex(R"(period2@[^:]*: \d+ points, gamma from 0\.0151\d* to 0\.017 )"
                        R"(\(interval \[0\.009, 0\.017\]\))")))
      << r.out;
}

// The rows of a continue report's tables: PT, TY and the rest of the line.
struct TableRow {
  int pt = 0;
  std::string ty, rest;
};
std::vector<TableRow> TableRows(const std::string& out) {
  std::vector<TableRow> rows;
  const std::regex row(R"(^ +(\d+)  (LP|PD|NS|EP|  ) (.*)$)");
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, row)) rows.push_back({std::stoi(m[1]), m[2], m[3]});
  }
  return rows;
}

TEST(ContinueCli, NaturalContinuationSaysFoldAndTheTableLabelsIt) {
  const std::string dir = TempDir("continue_natural");
  const CliResult r = RunCli(
      "continue --param psi --from 0 --to 0.1 --method natural --quiet "
      "--csv " +
      dir + "/n.csv");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("    PT  TY             psi        speed       period      max|mu|  "
                       "stability\n"),
            std::string::npos)
      << r.out;
  // The range covered, up to the fold at 0.0833 (not the interval [0, 0.1]), and the end's
  // name: fold.
  EXPECT_TRUE(std::regex_search(
      r.out,
      std::regex(R"(branch psi: \d+ points, psi from 0 to 0\.0832\d* \(interval \[0, 0\.1\]\))")))
      << r.out;
  EXPECT_NE(r.out.find("ends: not_run / fold"), std::string::npos) << r.out;
  const std::vector<TableRow> rows = TableRows(r.out);
  ASSERT_FALSE(rows.empty()) << r.out;
  EXPECT_EQ(rows.back().ty, "LP") << r.out;
  EXPECT_NE(rows.back().rest.find("fold (natural continuation ends)"), std::string::npos);
  // PT numbers the branch's rows in the CSV's order, every row printed (--print-every 1).
  const Csv csv = ParseCsv(ReadFile(dir + "/n.csv"));
  ASSERT_EQ(rows.size(), csv.rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].pt, static_cast<int>(i) + 1);
  const auto& last = csv.rows.back();
  EXPECT_EQ(last[csv.Column("event")], "fold");
  EXPECT_EQ(last[csv.Column("termination")], "fold");
  EXPECT_NEAR(std::stod(last[csv.Column("value")]), 0.08327, 1e-4);
  // --print-every 10: every tenth regular point, the last and every special point.
  const CliResult sparse =
      RunCli("continue --param psi --from 0 --to 0.1 --method natural --quiet --print-every 10");
  ASSERT_EQ(sparse.exit_code, 0) << sparse.out;
  const std::vector<TableRow> few = TableRows(sparse.out);
  EXPECT_LT(few.size(), rows.size() / 3);
  EXPECT_EQ(few.back().ty, "LP");
  EXPECT_EQ(few.back().pt, rows.back().pt);
}

TEST(ContinueCli, AGaitComingToAStandstillEndsTheBranch) {
  // phi down to 0: the UVPDW law feeds no energy there and the speed falls to 0.
  const std::string dir = TempDir("continue_standstill");
  const CliResult r =
      RunCli("continue --param phi --from 0 --to 0.01 --quiet --csv " + dir + "/p.csv");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("ends: degenerate_gait / not_run"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the walker stands still"), std::string::npos) << r.out;
  const std::vector<TableRow> rows = TableRows(r.out);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front().ty, "EP");
  EXPECT_NE(rows.front().rest.find("degenerate_gait"), std::string::npos);
  const Csv csv = ParseCsv(ReadFile(dir + "/p.csv"));
  const int ev = csv.Column("event"), speed = csv.Column("speed");
  double fastest = 0.0, slowest = 1e9;
  for (const auto& row : csv.rows) {
    if (!row[ev].empty()) continue;
    fastest = std::max(fastest, std::stod(row[speed]));
    slowest = std::min(slowest, std::stod(row[speed]));
  }
  EXPECT_GE(slowest, 0.01 * 0.48) << "a standing-still point is on the branch";
  EXPECT_GT(fastest, 0.48);
  EXPECT_EQ(csv.rows.front()[csv.Column("termination")], "degenerate_gait");
}

TEST(ContinueCli, AStallIsNoHeelStrikeWhicheverLimitItMeets) {
  // m_T at R = 0.1: the gait slows down without bound near m_T = 10.8 kg. At the default
  // 10 s the integrator runs out of steps first, at 3 s the time limit ends the step: both
  // are the same stall, no_heel_strike, and the range covered is the branch's, not [0, 20].
  const std::string common = "continue --param m_T --from 0 --to 20 --set R=0.1 --quiet ";
  const CliResult slow = RunCli(common);
  ASSERT_EQ(slow.exit_code, 0) << slow.out;
  EXPECT_TRUE(std::regex_search(
      slow.out, std::regex(R"(m_T from 0 to 10\.8\d* \(interval \[0, 20\]\), \d+ stable; )"
                           R"(ends: reached_from / no_heel_strike)")))
      << slow.out;
  EXPECT_NE(slow.out.find("integrator steps (t = "), std::string::npos) << slow.out;
  EXPECT_NE(slow.out.find("the gait stalls"), std::string::npos) << slow.out;
  EXPECT_EQ(slow.out.find("step_failed"), std::string::npos) << slow.out;
  const CliResult quick = RunCli(common + "--max-step-time 3");
  ASSERT_EQ(quick.exit_code, 0) << quick.out;
  EXPECT_TRUE(std::regex_search(
      quick.out, std::regex(R"(m_T from 0 to 10\.7\d* \(interval \[0, 20\]\), \d+ stable; )"
                            R"(ends: reached_from / no_heel_strike)")))
      << quick.out;
  EXPECT_NE(quick.out.find("no heel strike within the time limit of 3 s"), std::string::npos)
      << quick.out;
}

TEST(ContinueCli, StopAtHelpAndErrorListTheSameEvents) {
  const CliResult help = RunCli("continue --help");
  EXPECT_NE(help.out.find("comma-separated: fold, period_doubling, neimark_sacker"),
            std::string::npos)
      << help.out;
  const CliResult bad = RunCli("continue --param l_T --from 0.3 --to 0.4 --stop-at fall");
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("'fall' is not allowed: a comma-separated list of fold, "
                         "period_doubling, neimark_sacker"),
            std::string::npos)
      << bad.out;
  EXPECT_EQ(bad.out.find("singularity"), std::string::npos) << bad.out;
}

TEST(ContinueCli, SameFilesForOneAndTwoThreads) {
  const std::string dir = TempDir("continue_threads");
  const std::string common =
      "continue --param l_T --from 0.3 --to 0.5 --step 0.05 --for R=0.25,0.3,0.35 --quiet ";
  const CliResult one =
      RunCli(common + "--threads 1 --csv " + dir + "/1.csv --json " + dir + "/1.json");
  const CliResult two =
      RunCli(common + "--threads 2 --csv " + dir + "/2.csv --json " + dir + "/2.json");
  ASSERT_EQ(one.exit_code, 0) << one.out;
  ASSERT_EQ(two.exit_code, 0) << two.out;
  const std::string a = ReadFile(dir + "/1.csv"), b = ReadFile(dir + "/2.csv");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_EQ(ReadFile(dir + "/1.json"), ReadFile(dir + "/2.json"));
  // One branch per value, labelled by it, with its own points.
  const Csv csv = ParseCsv(a);
  const int label = csv.Column("label"), for_value = csv.Column("for_value");
  int seen[3] = {0, 0, 0};
  for (const auto& row : csv.rows) {
    if (row[label] == "R=0.25") ++seen[0];
    if (row[label] == "R=0.3") ++seen[1];
    if (row[label] == "R=0.35") ++seen[2];
    EXPECT_EQ(row[label], "R=" + row[for_value]);
  }
  for (int s : seen) EXPECT_GE(s, 4);
}

TEST(ContinueCli, BadInputIsRejectedWithTheFieldNamed) {
  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> cases = {
      {"continue --param nosuch --from 0 --to 1", "nosuch"},
      {"continue --param l_T --from 0.3 --to 0.3", "from = to"},
      {"continue --param l_T --from -0.1 --to 0.4", "l_T >= 0"},
      {"continue --param l_T --from 0.3 --to 0.4 --for R=abc", "--for"},
      {"continue --param l_T --from 0.3 --to 0.4 --for R", "--for"},
      {"continue --param l_T --from 0.3 --to 0.4 --for l_T=0.1", "family parameter"},
      {"continue --param l_T --from 0.3 --to 0.4 --stop-at end", "--stop-at"},
      {"continue --param l_T --from 0.3 --to 0.4 --method newton", "newton"},
      {"continue --param l_T --from 0.3 --to 0.4 --start 0.9", "start"},
      {"continue --param l_T --from 0.3 --to 0.4 --threads -2", "threads"},
      {"continue --param l_T --from 0.3 --to 0.4 --max-step-time 0", "--max-step-time: 0"},
      {"continue --param l_T --from 0.3 --to 0.4 --max-step-time nan", "--max-step-time"},
      {"continue --param l_T --from 0.3 --to 0.4 --print-every 0", "--print-every"},
      {"continue --param l_T --from 0.3 --to 0.4 --csv /nonexistent/dir/x.csv", "--csv"},
      {"study fig11", "fig11"},
      {"study fig10 --out /nonexistent/dir", "--out"},
      {"study fig10 --R 0.1,2.0", "R = 2"},
  };
  for (const auto& c : cases) {
    const CliResult r = RunCli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.needle), std::string::npos) << c.args << "\n" << r.out;
  }
}

TEST(ContinueCli, NoGaitAtTheStartExitsThree) {
  // psi = 0.1 lies beyond the fold at psi = 0.0833 of the Table I branch (R = 0.3): no
  // gait to start from, and the reason names the fold.
  const CliResult r = RunCli("continue --param psi --from 0.1 --to 0.12 --quiet");
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("start_failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("fold at psi = 0.0832"), std::string::npos) << r.out;
  // No solver ran at the start: no solver summary, no residual (it would read "nan").
  EXPECT_NE(r.out.find("no gait to start from"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("after 0 iterations"), std::string::npos) << r.out;
  // The gait finder's search for the start is counted: "0 of P, 0 of P with DP, N in the
  // search for the start".
  const std::size_t at = r.out.find(" in the search for the start");
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::size_t comma = r.out.rfind(", ", at);
  EXPECT_GT(std::stol(r.out.substr(comma + 2, at - comma - 2)), 0) << r.out;
}

TEST(StudyCli, Fig10MakesAMissingOutputDirectory) {
  // `study fig10 --out study/` (the README's command) makes study/ when its parent exists.
  const std::string dir = TempDir("study_mkdir");
  const CliResult r = RunCli("study fig10 --R 0.3 --step-scale 4 --quiet --out " + dir + "/new/");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/new/fig10_psi.csv"));
  const CliResult deep = RunCli("study fig10 --R 0.3 --quiet --out " + dir + "/no/such/dir");
  EXPECT_EQ(deep.exit_code, 2) << deep.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/no"));
}

TEST(StudyCli, Fig10WritesThreeCsvFiles) {
  const std::string dir = TempDir("study_fig10");
  // One radius and coarse steps: the files and their shape, not the study's numbers
  // (fig10_study_test.cc checks those).
  const CliResult r = RunCli("study fig10 --R 0.1,0.3 --step-scale 4 --quiet --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // The table's columns line up: every row of a sweep as long as its header (the columns are
  // right-aligned to their widest entry).
  std::istringstream in(r.out);
  std::string line;
  std::size_t header = 0;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.rfind("  R ", 0) == 0) {
      header = line.size();
    } else if (header > 0 && line.rfind("  0.", 0) == 0) {
      EXPECT_EQ(line.size(), header) << r.out;
      ++rows;
    } else {
      header = 0;
    }
  }
  EXPECT_EQ(rows, 6) << r.out;  // two radii, three sweeps
  for (const char* name : {"l_T", "m_T", "psi"}) {
    const Csv csv = ParseCsv(ReadFile(dir + "/fig10_" + name + ".csv"));
    ASSERT_GE(csv.rows.size(), 5u) << name;
    const int param = csv.Column("param");
    ASSERT_GE(param, 0);
    EXPECT_EQ(csv.rows.front()[param], name);
  }
  EXPECT_NE(r.out.find("period_doubling"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace gaitcont
