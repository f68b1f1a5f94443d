// Every string that enters a gnuplot script (titles, column names, labels, file names) is a
// gnuplot string literal holding exactly that text: a hostile one draws as text and runs
// nothing. Each case would create the file P through gnuplot's system() if it escaped its
// quotes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli/cli_test_util.h"

namespace gaitcont {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::RunCliArgs;
using testing::TempDir;

// Ways out of a gnuplot string, each ending in system('touch P').
std::vector<std::string> Hostile(const std::string& planted) {
  const std::string cmd = "system('touch " + planted + "')";
  return {
      "\\\"; " + cmd + " #",           // a backslash before the escaped double quote
      "\"; " + cmd + " #",             // a double quote
      "'; " + cmd + "; '",             // a single quote
      "a\n" + cmd + "\n",              // a newline ends the command
      "a\r" + cmd,                     // a carriage return
      "`touch " + planted + "`",       // gnuplot's backquote substitution
      "@" + cmd + " {/Symbol a}_x^2",  // enhanced-text markup and macros
  };
}

TEST(GnuplotQuoting, HostileTitle) {
  const std::string dir = TempDir("quoting_title");
  const std::string csv = dir + "/w.csv";
  std::ofstream(csv) << "t,E\n0,1\n1,2\n";
  const std::string planted = dir + "/P";
  int k = 0;
  for (const auto& title : Hostile(planted)) {
    const std::string out = dir + "/t" + std::to_string(k++) + ".svg";
    const CliResult r =
        RunCliArgs({"plot", csv, "--x", "t", "--y", "E", "--out", out, "--title", title});
    EXPECT_EQ(r.exit_code, 0) << title << "\n" << r.out;
    EXPECT_TRUE(fs::is_regular_file(out)) << title;
    EXPECT_FALSE(fs::exists(planted)) << "a command ran for --title " << title;
  }
}

TEST(GnuplotQuoting, HostileColumnNames) {
  const std::string dir = TempDir("quoting_columns");
  const std::string planted = dir + "/P";
  int k = 0;
  for (const auto& column : Hostile(planted)) {
    if (column.find_first_of(",\n\r") != std::string::npos) continue;  // not one CSV header field
    const std::string csv = dir + "/c" + std::to_string(k) + ".csv";
    std::ofstream(csv) << "t," << column << ",stable\n0,1,1\n1,2,0\n2,3,0\n";
    const std::string out = dir + "/c" + std::to_string(k++) + ".png";
    // As a y column (legend, y label) beside a plain one, and as the x column (x label).
    const bool as_x = k % 2 == 0;
    const CliResult r =
        as_x ? RunCliArgs({"plot", csv, "--x", column, "--y", "t", "--out", out})
             : RunCliArgs({"plot", csv, "--x", "t", "--y", column + ",t", "--out", out});
    EXPECT_EQ(r.exit_code, 0) << column << "\n" << r.out;
    EXPECT_TRUE(fs::is_regular_file(out)) << column;
    EXPECT_FALSE(fs::exists(planted)) << "a command ran for the column " << column;
  }
  EXPECT_GE(k, 4);
}

TEST(GnuplotQuoting, HostileFileNames) {
  const std::string dir = TempDir("quoting_files");
  int k = 0;
  // Run in each case's directory, so that a relative "touch P" would land there.
  for (const auto& name : Hostile("P")) {
    if (name.find('/') != std::string::npos) continue;  // not a file name
    const std::string sub = dir + "/d" + std::to_string(k++);
    fs::create_directories(sub);
    const std::string csv = sub + "/" + name + ".csv";
    std::ofstream(csv) << "t,E\n0,1\n1,2\n";
    const CliResult r =
        RunCliArgs({"plot", csv, "--x", "t", "--y", "E", "--out", sub + "/" + name + ".svg"}, sub);
    if (name.find_first_of("\n\r") != std::string::npos) {
      // A control character would change the name inside the script: refused.
      EXPECT_EQ(r.exit_code, 2) << r.out;
      EXPECT_NE(r.out.find("control character"), std::string::npos) << r.out;
      EXPECT_EQ(r.out.find('\r'), std::string::npos) << "the name is echoed raw: " << r.out;
    } else {
      EXPECT_EQ(r.exit_code, 0) << name << "\n" << r.out;
      EXPECT_TRUE(fs::is_regular_file(sub + "/" + name + ".svg")) << name;
    }
    EXPECT_FALSE(fs::exists(sub + "/P")) << "a command ran for the file " << name;
  }
  EXPECT_GE(k, 5);
}

// The heat maps of a scan CSV under a hostile name, and the Fig. 10 panels of study CSVs
// with hostile curve labels, in a directory with a quote in its name.
TEST(GnuplotQuoting, HostileScanAndStudyFiles) {
  const std::string base = TempDir("quoting_scan");
  const std::string dir = base + "/it's here";
  fs::create_directories(dir);
  const std::string planted = base + "/P";
  // Run in `base`, so that the relative "touch P" would land there.
  const std::string name = "s';system('touch P');'";
  const std::string scan_csv = dir + "/" + name + ".csv";
  std::ofstream(scan_csv) << "index,psi,R,status,speed,stable,max_multiplier_abs\n"
                             "0,0,0.1,ok,0.5,1,0.5\n1,0,0.2,ok,0.6,0,1.5\n"
                             "2,0.1,0.1,ok,0.5,1,0.5\n3,0.1,0.2,no_gait,,,\n";
  CliResult r = RunCliArgs({"figures", "scan", "--csv", scan_csv, "--out", dir + "/maps"}, base);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(fs::is_regular_file(dir + "/maps/" + name + "_speed.svg")) << r.out;
  EXPECT_FALSE(fs::exists(planted));

  const std::string study = dir + "/study";
  fs::create_directories(study);
  // The label as a CSV field: quoted, its double quotes doubled.
  const std::string label = "\"R=0.1\\\"\"; system('touch " + planted + "') #\"";
  for (const std::string param : {"l_T", "m_T", "psi"}) {
    std::ofstream(study + "/fig10_" + param + ".csv") << "label,param,value,event,speed,stable\n"
                                                      << label << "," << param << ",0.1,,0.5,1\n"
                                                      << label << "," << param << ",0.2,fold,0.6,\n"
                                                      << label << "," << param << ",0.3,,0.55,0\n";
  }
  r = RunCliArgs({"figures", "fig10", "--study", study, "--out", dir + "/fig10"});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(fs::is_regular_file(dir + "/fig10/fig10.svg")) << r.out;
  EXPECT_FALSE(fs::exists(planted));

  // A panel parameter names files: only a name is accepted.
  std::ofstream(study + "/fig10_psi.csv") << "label,param,value,event,speed,stable\n"
                                          << "R=0.1,../../x,0.1,,0.5,1\n";
  r = RunCliArgs({"figures", "fig10", "--study", study, "--out", dir + "/fig10"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("not a parameter name"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace gaitcont
