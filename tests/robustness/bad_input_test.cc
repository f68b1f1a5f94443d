// Every input path of every command refuses bad input with one line naming the field (and the
// value, and what is allowed where there is a range), and exit code 2. The cases are the rows
// of docs/robustness.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli/cli_test_util.h"
#include "gaitcont/io/parameter_settings.h"
#include "gaitcont/io/specs.h"
#include "gaitcont/scan/grid.h"

namespace gaitcont {
namespace {

using testing::CliResult;
using testing::RunCli;
using testing::TableOneFile;
using testing::TempDir;

struct BadInput {
  std::string args;                // after `gaitcont`; FILE: stands for the case's file
  std::vector<std::string> names;  // what the message must name (field, value, range)
  std::string file_content = "";   // written to FILE when non-empty ("<empty>": empty file)
};

// One directory per test: CTest runs the tests of this file as parallel processes.
std::string Dir() {
  static const std::string dir = TempDir(
      std::string("bad_input_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  return dir;
}

void Check(const BadInput& c, int index) {
  std::string args = c.args;
  if (!c.file_content.empty()) {
    const std::string path = Dir() + "/case" + std::to_string(index) + ".yaml";
    std::ofstream(path) << (c.file_content == "<empty>" ? "" : c.file_content);
    for (std::size_t at; (at = args.find("FILE")) != std::string::npos;) args.replace(at, 4, path);
  }
  for (std::size_t at; (at = args.find("TABLE1")) != std::string::npos;)
    args.replace(at, 6, TableOneFile());
  for (std::size_t at; (at = args.find("TMP")) != std::string::npos;) args.replace(at, 3, Dir());
  const CliResult r = RunCli(args);
  EXPECT_EQ(r.exit_code, 2) << "gaitcont " << args << "\n" << r.out;
  // One line, from gaitcont, no stack trace or uncaught exception.
  std::string out = r.out;
  while (!out.empty() && out.back() == '\n') out.pop_back();
  EXPECT_EQ(out.find('\n'), std::string::npos)
      << "gaitcont " << args << " printed more than one line:\n"
      << r.out;
  EXPECT_EQ(out.rfind("gaitcont: ", 0), 0u) << "gaitcont " << args << "\n" << r.out;
  EXPECT_EQ(out.find("terminate called"), std::string::npos) << r.out;
  for (const auto& n : c.names) {
    EXPECT_NE(out.find(n), std::string::npos)
        << "gaitcont " << args << "\nshould name '" << n << "':\n"
        << r.out;
  }
}

void CheckAll(const std::vector<BadInput>& cases) {
  for (std::size_t i = 0; i < cases.size(); ++i) Check(cases[i], static_cast<int>(i));
}

// Parameter files: unknown keys, wrong types, NaN and infinities, out-of-range values,
// constraints between parameters, malformed YAML, empty files, a missing file.
TEST(BadInput, ParameterFiles) {
  const std::string t1 =
      "m: 5\nm_T: 5\nI: 0.1\nI_T: 0.2\na: 0.5\nb: 0.5\nl_T: 0.3\nR: 0.3\npsi: 0\nphi: 0.01\ng: "
      "9.81\n";
  CheckAll({
      {"gait --params FILE", {"nosuch", "unknown key", "known are"}, "nosuch: 1\n"},
      {"gait --params FILE", {"'m'", "must be a number"}, "m: [1, 2]\n"},
      {"gait --params FILE", {"'m'", "quoted string"}, "m: \"5.0\"\n"},
      {"gait --params FILE", {"'m'", ".nan", "finite"}, "m: .nan\n"},
      {"gait --params FILE", {"'m'", ".inf", "finite"}, "m: .inf\n"},
      {"gait --params FILE", {"m = -1", "m > 0"}, "m: -1\n"},
      {"gait --params FILE", {"case", "R"}, t1 + "R: 1.5\n"},
      {"gait --params FILE", {"'m_T'", "missing"}, "m: 5\n"},
      {"gait --params FILE", {"malformed YAML", "line"}, "m: {{{[\n"},
      {"gait --params FILE", {"empty"}, "<empty>"},
      {"gait --params FILE", {"mapping"}, "- 1\n- 2\n"},
      {"gait --params FILE", {"'m'", "twice"}, t1 + "m: 4\n"},
      {"gait --params FILE", {"control", "bogus", "one of"}, t1 + "control: bogus\n"},
      {"gait --params FILE", {"model", "nosuch"}, "model: nosuch\n"},
      {"gait --params TMP/none.yaml", {"none.yaml", "cannot open"}},
      {"gait --params TABLE1 --model rimless_wheel", {"torso_biped", "rimless_wheel"}},
      {"gait --params TMP", {"--params", "is a directory"}},
      // One YAML document; a number is a plain scalar, neither quoted nor tagged.
      {"gait --params FILE", {"2 YAML documents", "allowed one"}, t1 + "---\nm: 6\n"},
      {"gait --params FILE", {"2 YAML documents"}, t1 + "...\nm: 6\n"},
      {"gait --params FILE", {"'m'", "explicit tag", "plain number"}, "m: !!str 5\n"},
      {"gait --params FILE", {"'m'", "explicit tag"}, "m: !!float 5\n"},
  });
}

// --set and the other number fields: not KEY=VALUE, unknown names, NaN, infinities, text,
// out of range, wrong length of a state.
TEST(BadInput, SetAndNumberFields) {
  CheckAll({
      {"gait --set m", {"--set", "KEY=VALUE"}},
      {"gait --set =5", {"--set", "KEY=VALUE"}},
      {"gait --set nosuch=1", {"--set", "nosuch", "known are"}},
      {"gait --set m=nan", {"--set m", "nan", "finite"}},
      {"gait --set m=inf", {"--set m", "inf"}},
      {"gait --set m=5x", {"--set m", "5x"}},
      {"gait --set m=-1", {"--set", "m = -1", "m > 0"}},
      {"gait --set R=5", {"--set", "R"}},
      {"gait --set control=bogus", {"--set", "bogus", "uvpdw"}},
      {"gait --model rimless_wheel --set m_T=1", {"--set", "m_T", "rimless_wheel"}},
      {"gait --guess 1,2", {"--guess", "3 are needed"}},
      {"gait --guess a,b,c", {"--guess", "'a'"}},
      {"gait --guess nan,0,0", {"--guess", "nan"}},
      {"simulate --initial 1,2,inf", {"--initial", "inf"}},
      {"simulate --initial 1,2", {"--initial", "1,2"}},
      {"gait --rtol 0", {"--rtol", "rtol = 0", "1e-15"}},
      {"gait --rtol nan", {"--rtol", "nan"}},
      {"gait --rtol abc", {"--rtol", "abc"}},
      {"gait --atol -1", {"--atol", "-1"}},
      {"simulate --steps 0", {"--steps", "'0'", "an integer 1..100000"}},
      {"simulate --steps abc", {"--steps", "abc"}},
      {"simulate --sample-dt 0", {"--sample-dt", "sample_dt = 0"}},
  });
}

// Messages: the value as it was (control characters escaped), the flag's own name, the range.
TEST(BadInput, Messages) {
  CheckAll({
      {"gait --params FILE", {"'m'", "1e-400", "underflows"}, "m: 1e-400\n"},
      {"gait --params FILE", {"'m'", "1e400", "overflows"}, "m: 1e400\n"},
      {"gait --set m=1e-400", {"--set m", "underflows"}},
      {"gait --params FILE", {"no\\x1bsuch", "unknown key"}, "no\x1bsuch: 1\n"},
      {"gait --params FILE", {"control", "a\\x07b"}, "control: \"a\\ab\"\n"},
      {"simulate --steps 1.5", {"--steps", "'1.5'", "an integer 1..100000"}},
      {"figures fig8 --width 5.5", {"--width", "'5.5'", "100..8000"}},
      {"scan --grid psi=-0.1:0.1:3 --threads -1", {"--threads", "'-1'", "0..1024"}},
      {"continue --param l_T --from 0 --to 1 --min-step 0.5 --step 0.1",
       {"--min-step", "--step", "0.5"}},
  });
  // A NUL byte in a value is shown as \0, not written raw.
  try {
    (void)ParseNumber(std::string_view("5\0x", 3), "--set m");
    ADD_FAILURE() << "5\\0x was taken as a number";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'5\\0x'"), std::string::npos) << e.what();
  }
  // A raw control character never reaches the terminal.
  const std::string path = Dir() + "/esc.yaml";
  std::ofstream(path) << "no\x1bsuch: 1\n";
  const CliResult r = RunCli("gait --params " + path);
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << r.out;
}

// Blanks are ignored around every field of a grid axis, N included (as around LO and HI).
TEST(BadInput, BlanksInGridFields) {
  const Grid g = ParseGrid("psi = -0.1 : 0.1 : 3 , R=0.2:0.3: 2");
  ASSERT_EQ(g.axes.size(), 2u);
  EXPECT_EQ(g.axes[0].name, "psi");
  EXPECT_EQ(g.axes[0].n, 3);
  EXPECT_EQ(g.axes[1].n, 2);
  EXPECT_THROW(ParseGrid("psi=-0.1:0.1: "), std::invalid_argument);
}

// Names from fixed lists: models, solvers, methods, algorithms, events, figures, studies.
TEST(BadInput, Names) {
  CheckAll({
      {"gait --model bogus", {"bogus", "torso_biped"}},
      {"gait --solver bogus", {"--solver", "bogus", "newton"}},
      {"gait --floquet bogus", {"--floquet", "bogus", "exact"}},
      {"gait --integrator bogus", {"--integrator", "bogus", "dop853"}},
      {"optimize --algorithm bogus", {"--algorithm", "bogus", "cobyla"}},
      {"optimize --vars nosuch", {"--vars", "nosuch"}},
      {"continue --param nosuch --from 0 --to 1", {"nosuch", "torso_biped"}},
      {"continue --param l_T --from 0 --to 1 --method bogus", {"--method", "bogus", "arclength"}},
      {"continue --param l_T --from 0 --to 1 --stop-at bogus", {"--stop-at", "bogus", "fold"}},
      {"figures fig11", {"fig11"}},
      {"study fig11", {"fig11", "fig10"}},
      {"bogus", {"subcommand"}},
      {"models --bogus", {"--bogus"}},
  });
}

// Ranges and lists of the long-running commands.
TEST(BadInput, RangesAndLists) {
  CheckAll({
      {"continue --param l_T --from 1 --to 1", {"--from", "1", "empty"}},
      {"continue --param l_T --from 0 --to nan", {"--to", "nan"}},
      {"continue --param l_T --from 0 --to 1 --step -1", {"--step", "-1", ">= 0"}},
      {"continue --param l_T --from 0 --to 1 --max-step -1", {"--max-step", "-1"}},
      {"continue --param l_T --from 0 --to 1 --threads -1", {"threads", "-1"}},
      {"continue --param l_T --from 0 --to 1 --for R=a", {"--for", "'a'"}},
      {"continue", {"--param", "required"}},
      {"optimize --vars psi,R --bounds 1", {"--bounds", "'1'", "NAME=LOWER:UPPER"}},
      {"optimize --max-evaluations -5", {"--max-evaluations", "-5"}},
      {"optimize --margin 2", {"--margin", "2", "margin < 1"}},
      {"study fig10 --R 0.1,nan", {"--R", "nan"}},
      {"study fig10 --step-scale 0", {"step_scale", "0"}},
      // Beyond the scales whose branches are the same (docs/continuation.md): a first step
      // onto the other branch, or a budget of points that no longer crosses the sweep.
      {"study fig10 --step-scale 100", {"--step-scale", "allowed 0.01..50"}},
      {"study fig10 --step-scale 0.001", {"--step-scale", "allowed 0.01..50"}},
      {"study fig10 --R 0.3,0.2,0.3", {"--R", "R = 0.3 is given twice"}},
      {"sensitivity --indicators speed,speed", {"--indicators", "'speed' is named twice"}},
      {"sensitivity --disturbances floor,floor", {"--disturbances", "'floor' is named twice"}},
      {"figures fig8 --width 5", {"--width", "5", "100..8000"}},
      {"figures fig8 --steps 0", {"steps", "0"}},
      {"plot TMP/none.csv --x t --y E --out TMP/p.svg", {"none.csv", "cannot open"}},
  });
}

// Output paths that cannot be written are refused before the computation starts, and nothing
// is left behind.
TEST(BadInput, UnwritableOutputPaths) {
  CheckAll({
      {"gait --json TMP/no/such/dir/g.json", {"--json", "g.json", "No such file"}},
      {"gait --json TMP", {"--json", "directory"}},
      {"gait --trajectory TMP/no/t.csv", {"--trajectory", "t.csv"}},
      {"simulate --csv TMP/no/w.csv", {"--csv", "w.csv"}},
      {"simulate --json TMP/no/w.json", {"--json", "w.json"}},
      {"optimize --json TMP/no/o.json", {"--json", "o.json"}},
      {"continue --param l_T --from 0 --to 1 --csv TMP/no/b.csv", {"--csv", "b.csv"}},
      {"continue --param l_T --from 0 --to 1 --json TMP/no/b.json", {"--json", "b.json"}},
      // A missing directory is made when its parent exists; one under a missing parent is not.
      {"study fig10 --out TMP/no/dir", {"--out", "not a directory"}},
      {"figures fig8 --out /proc/none", {"--out", "/proc/none"}},
  });
  EXPECT_FALSE(std::filesystem::exists(Dir() + "/no"));
}

}  // namespace
}  // namespace gaitcont
