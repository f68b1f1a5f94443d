// The gaitcont command line: a thin CLI11 front end. Flags parse into the library's options,
// one library call does the work, the report is printed and results are written whole.
// Each subcommand lives in its own file and adds itself here.
#include <CLI/CLI.hpp>

#include <csignal>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "common.h"
#include "gaitcont/io/output_file.h"
#include "gaitcont/sim/interrupt.h"

namespace {

using namespace gaitcont::cli;

int Main(int argc, char** argv) {
  CLI::App app{"gaitcont: periodic gaits, stability and continuation of walking robots with impacts"};
  app.set_version_flag("--version", std::string("gaitcont ") + GAITCONT_VERSION);
  app.require_subcommand(1);
  const std::vector<Command> commands = {
      AddSimulateCommand(app),
      AddGaitCommand(app),
      AddModelsCommand(app),
      AddFiguresCommand(app),
      AddPlotCommand(app),
      AddOptimizeCommand(app),
      AddContinueCommand(app),
      AddStudyCommand(app),
      AddScanCommand(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "gaitcont: " << e.what() << "\n";
    return kExitBadInput;
  }
  for (const auto& c : commands) {
    if (c.app->parsed()) return c.run();
  }
  return kExitBadInput;
}

// Ctrl-C (SIGINT) and SIGTERM ask the computation to stop (sim/interrupt.h): it winds down
// within a few map evaluations, and no result file is written (io/output_file.h). The
// handler is reset by the first signal, so a second Ctrl-C ends the program at once.
extern "C" void OnInterrupt(int) { gaitcont::RequestInterrupt(); }

void InstallInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnInterrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// 128 + SIGINT, as a shell reports a program ended by Ctrl-C.
constexpr int kExitInterrupted = 130;

}  // namespace

int main(int argc, char** argv) {
  InstallInterruptHandlers();
  try {
    const int code = Main(argc, argv);
    if (gaitcont::InterruptRequested()) {
      std::cerr << "gaitcont: interrupted\n";
      return kExitInterrupted;
    }
    return code;
  } catch (const gaitcont::Interrupted& e) {
    std::cerr << "gaitcont: " << e.what() << "\n";
    return kExitInterrupted;
  } catch (const std::invalid_argument& e) {
    std::cerr << "gaitcont: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "gaitcont: failed: " << e.what() << "\n";
    return 1;
  } catch (...) {
    std::cerr << "gaitcont: failed with an unknown error\n";
    return 1;
  }
}
