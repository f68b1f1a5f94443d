// The command line's own parse errors: a mistyped subcommand or option with the nearest name,
// a flag given twice named, and `--set` with several assignments at once.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_test_util.h"
#include "gaitcont/models.h"

namespace gaitcont {
namespace {

using testing::CliResult;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunCliArgs;

TEST(CommandLine, AMistypedSubcommandIsNamedWithTheNearestOne) {
  const CliResult r = RunCliArgs({"gati"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("unknown subcommand 'gati' (did you mean 'gait'?)"));
  // Nothing near: no suggestion.
  const CliResult far = RunCliArgs({"xyzzyplugh"});
  EXPECT_EQ(far.exit_code, 2) << far.out;
  EXPECT_THAT(far.out, HasSubstr("unknown subcommand 'xyzzyplugh'"));
  EXPECT_THAT(far.out, Not(HasSubstr("did you mean")));
}

TEST(CommandLine, AMistypedOptionIsNamedWithTheNearestOne) {
  const CliResult r = RunCliArgs({"gait", "--sett", "psi=0.01"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("gait: unknown option '--sett' (did you mean '--set'?)"));
  const CliResult eq = RunCliArgs({"continue", "--parm=l_T", "--from", "0", "--to", "1"});
  EXPECT_EQ(eq.exit_code, 2) << eq.out;
  EXPECT_THAT(eq.out, HasSubstr("unknown option '--parm' (did you mean '--param'?)"));
}

TEST(CommandLine, ValuesThatAreNotNumbersOrEmptyAreRefusedNamingTheFlag) {
  // Every refusal is one "gaitcont: error: FLAG: ..." line with exit 2; an empty number is
  // not read as 0, a negative seed not wrapped to a huge one.
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"continue", "--param", "l_T", "--from", "abc", "--to", "1"},
       "--from: 'abc' is not allowed: a number"},
      {{"continue", "--param", "l_T", "--from", "0.2", "--to", "0.4", "--threads", "1.5"},
       "--threads: '1.5' is not allowed: an integer"},
      {{"continue", "--param", "l_T", "--from", "", "--to", "1"},
       "--from: an empty value is not allowed: give a number"},
      {{"floor-steps", "--max-height", ""}, "--max-height: an empty value is not allowed"},
      {{"continue", "--param", "l_T", "--from", "1e400", "--to", "1"}, "--from: '1e400' overflows"},
      {{"gait", "--rtol", "1e-400"}, "--rtol: '1e-400' underflows"},
      {{"continue", "--param", "l_T", "--from", "0.3", "--to", "0.4", "--for", "l_T=0.1"},
       "--for: the family parameter 'l_T' must differ from --param"},
      {{"study", "stability", "--plane", "R=0:2:3,psi=0:0.1:3"},
       "--plane: plane psi_R: parameter R = 2 is out of range"},
      {{"study", "fig10", "--R", ""}, "--R: '' is not a finite number"},
      {{"optimize", "--vars", ""}, "--vars: '' has an empty name"},
      {{"optimize", "--seed", "-1"}, "--seed: '-1' is not allowed: an integer 0.."},
      {{"gait", "--strategies", "guess"}, "--strategies: 'guess' alone needs --guess"},
      {{"gait", "--sample-dt", "0"}, "--sample-dt: sample_dt = 0 is out of range"},
      {{"study", "fig10", "--step-scale", "0"}, "--step-scale: step_scale = 0"},
      {{"continue", "--param", "control", "--from", "0", "--to", "1"},
       "parameter 'control' is a choice (uvpdw, uvpdw_u2 or passive), not a number"},
      // An empty section state is refused by every command that takes one (it read as the
      // option not given).
      {{"gait", "--guess", ""}, "--guess: the value is empty: allowed a section state"},
      {{"simulate", "--initial", ""}, "--initial: the value is empty"},
      {{"lyapunov", "--initial", ""}, "--initial: the value is empty"},
      {{"orbit", "--param", "psi", "--from", "0", "--to", "0.01", "--start", ""},
       "--start: the value is empty"},
      {{"sensitivity", "--guess", ""}, "--guess: the value is empty"},
      {{"floor-steps", "--guess", ""}, "--guess: the value is empty"},
  };
  for (const auto& [args, message] : cases) {
    const CliResult r = RunCliArgs(args);
    std::string line;
    for (const auto& a : args) line += a + " ";
    EXPECT_EQ(r.exit_code, 2) << line << "\n" << r.out;
    EXPECT_EQ(r.out.rfind("gaitcont: error: ", 0), 0u) << line << "\n" << r.out;
    EXPECT_THAT(r.out, HasSubstr(message)) << line;
  }
}

TEST(CommandLine, APluginAfterTheSubcommandIsPointedBeforeIt) {
  const CliResult r = RunCliArgs({"models", "--plugin", "x.so"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("models: --plugin goes before the subcommand: gaitcont --plugin "
                               "FILE models ..."));
}

TEST(CommandLine, AFlagGivenTwiceIsNamed) {
  const CliResult r = RunCliArgs({"continue", "--param", "l_T", "--from", "0", "--to", "1", "--for",
                                  "R=0.1", "--for", "R=0.2"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--for: given 2 times; allowed once"));
}

TEST(CommandLine, SetTakesSeveralAssignmentsSeparatedByCommas) {
  const CliResult both = RunCliArgs({"simulate", "--steps", "1", "--set", "a=0.6,b=0.4"});
  const CliResult apart =
      RunCliArgs({"simulate", "--steps", "1", "--set", "a=0.6", "--set", "b=0.4"});
  EXPECT_EQ(both.exit_code, apart.exit_code) << both.out;
  EXPECT_EQ(both.out, apart.out);
  const CliResult neither = RunCliArgs({"simulate", "--steps", "1"});
  EXPECT_NE(both.out, neither.out);  // the assignments took effect
  const CliResult bad = RunCliArgs({"simulate", "--steps", "1", "--set", "a=0.6,b"});
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_THAT(bad.out, HasSubstr("--set: 'b' is not KEY=VALUE"));
}

TEST(CommandLine, TrajectoryCsvNumbersAreTheShortestThatReadBack) {
  const std::string dir = testing::TempDir("command_line_csv");
  const CliResult r = RunCliArgs({"simulate", "--steps", "1", "--csv", dir + "/w.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::istringstream in(testing::ReadFile(dir + "/w.csv"));
  std::string line;
  std::getline(in, line);  // the header
  int fields = 0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) {
      const double v = std::stod(cell);
      EXPECT_EQ(cell, fmt::format("{}", v));  // "0.2", not "0.20000000000000001"
      ++fields;
    }
  }
  EXPECT_GT(fields, 100);
}

TEST(CommandLine, ModelsListsParametersInAlignedColumns) {
  const CliResult r = RunCliArgs({"models"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const ModelInfo& m : ListModels()) {
    const std::size_t block = r.out.find(m.name + "\n");
    ASSERT_NE(block, std::string::npos) << m.name;
    // Each parameter's line: "default" and the description start in the same column.
    std::size_t default_at = std::string::npos, description_at = std::string::npos;
    for (const auto& p : m.parameters) {
      const std::size_t start = r.out.find("\n    " + p.name + " ", block);
      ASSERT_NE(start, std::string::npos) << p.name;
      const std::string line = r.out.substr(start + 1, r.out.find('\n', start + 1) - start - 1);
      const std::size_t d = line.find(" default "), e = line.rfind(p.description);
      ASSERT_NE(e, std::string::npos) << line;
      if (default_at == std::string::npos) {
        default_at = d;
        description_at = e;
      }
      EXPECT_EQ(d, default_at) << m.name << ": " << line;
      EXPECT_EQ(e, description_at) << m.name << ": " << line;
    }
  }
}

}  // namespace
}  // namespace gaitcont
