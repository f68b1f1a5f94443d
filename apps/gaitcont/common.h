// Pieces shared by the subcommands of the gaitcont command line.
#pragma once

#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitcont/common/option_name.h"
#include "gaitcont/poincare/return_map.h"
#include "gaitcont/sim/integrator_options.h"

namespace gaitcont {
struct GaitFinderOptions;
}

namespace gaitcont::cli {

// Exit codes: 0 success, 2 bad input (the message names the field), 3 a numerical outcome
// that is not a success (no gait, the walker fell, ...), reported in full.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNumericalFailure = 3;

// A subcommand: its CLI11 app and what runs when it was chosen.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// Options shared by the subcommands that build a model.
struct ModelOptions {
  std::string model;
  std::string params_file;
  std::vector<std::string> sets;
  double rtol = IntegratorOptions{}.rtol;
  double atol = IntegratorOptions{}.atol;
  std::string method = "dop853";
  bool no_anticipation = false;
  bool no_stiff_switching = false;

  void Add(CLI::App* app);
  // The model's return map with the file's and --set's parameters; throws invalid_argument.
  std::unique_ptr<ReturnMap> Build() const;
};

// Sets the map's integrator time limit from --max-step-time; throws invalid_argument naming
// the flag for a value that is not finite and > 0.
void SetMaxStepTime(double seconds, ReturnMap* map);

// An output directory (`study --out`, `scan --figures`, `curve --figures`), made when it is
// missing and its parent exists; std::invalid_argument naming `flag` when it is no directory
// and cannot be made.
void MakeOutputDirectory(const std::string& path, const char* flag);

// Runs parse() and prefixes the message of an invalid_argument it throws with the flag's name,
// e.g. "--solver: solver 'x' is not allowed: one of newton, ceres".
template <class F>
auto WithFlag(const char* flag, F&& parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(flag) + ": " + e.what());
  }
}

// Parses --strategies "guess,homotopy,warmup,multistart" (any subset, any order of the
// names; the finder's order is fixed) into the finder's switches.
void SetStrategies(const std::string& text, GaitFinderOptions* options);
// Checks an integer flag's text before CLI11 converts it, so that a bad value ("1.5", "x",
// "-1") is refused with the range: "--steps: '1.5' is not allowed: an integer 1..100000".
// `note` follows the range, e.g. " (0: all cores)".
CLI::Validator IntegerIn(long lo, long hi, std::string note = "");
// Refuses an empty section state (--guess '', --initial ''), which would otherwise read as the
// option not given; the numbers themselves are checked against the model by ParseSection.
CLI::Validator SectionStateText();

// A file named on the command line, read or written by the command.
enum class FileUse { kInput, kOutput };
struct FileFlag {
  const char* flag;         // "--json"
  const std::string& path;  // its value (empty: not given)
  FileUse use;
};

// Checks the files of a subcommand before any work, throwing std::invalid_argument naming
// the flag: a flag given with an empty value ("--json: the path is empty"); an output that
// cannot be written (CheckOutputPath); two outputs on one file; an output on an input file
// (the same file by device and inode when it exists, by canonical path when it does not).
// Character devices (/dev/null, /dev/stdout) may be named more than once.
void CheckFiles(const CLI::App& sub, const std::vector<FileFlag>& files);

// Progress on stderr while a command computes: at most one line each half second, each
// "COMMAND: T s, TEXT" (T the seconds since the printer was made); nothing when quiet.
class ThrottledProgress {
 public:
  ThrottledProgress(std::string command, bool quiet);
  // Prints the line of text() when half a second has passed since the last one (text() is
  // not called otherwise).
  void Maybe(const std::function<std::string()>& text);
  // Prints the line now (unless quiet).
  void Now(const std::string& text);
  double Seconds() const;

 private:
  using Clock = std::chrono::steady_clock;
  std::string command_;
  bool quiet_;
  Clock::time_point t0_, last_;
};

// Parses a section state "A,B,C" of the map's dimension.
SectionVector ParseSection(const std::string& text, const ReturnMap& map, const char* field);

// CSV text of a trajectory, filled by the returned sink.
struct CsvTrajectory {
  std::string text;
  TrajectorySink Sink(const ReturnMap& map);
};

// Each subcommand adds itself to the app.
Command AddSimulateCommand(CLI::App& app);
Command AddGaitCommand(CLI::App& app);
Command AddModelsCommand(CLI::App& app);
Command AddFiguresCommand(CLI::App& app);
Command AddPlotCommand(CLI::App& app);
Command AddOptimizeCommand(CLI::App& app);
Command AddContinueCommand(CLI::App& app);
Command AddStudyCommand(CLI::App& app);
Command AddScanCommand(CLI::App& app);
Command AddCurveCommand(CLI::App& app);
Command AddSensitivityCommand(CLI::App& app);
Command AddLyapunovCommand(CLI::App& app);
Command AddOrbitCommand(CLI::App& app);
Command AddFloorStepsCommand(CLI::App& app);

}  // namespace gaitcont::cli
