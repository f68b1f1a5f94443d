// The gaitcont command line: a thin CLI11 front end. Flags parse into the library's options,
// one library call does the work, the report is printed and results are written whole.
// Each subcommand lives in its own file and adds itself here.
#include <CLI/CLI.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "common.h"
#include "gaitcont/common/interrupt.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/plugin.h"
#include "gaitcont/version.h"
#include "parse_errors.h"
#include "stdout_buffer.h"

namespace {

using namespace gaitcont::cli;

int Main(int argc, char** argv) {
  CLI::App app{
      "gaitcont: periodic gaits, stability and continuation of walking robots with impacts"};
  app.set_version_flag("--version", std::string("gaitcont ") + GAITCONT_VERSION);
  app.require_subcommand(1);
  std::vector<std::string> plugins;
  app.add_option("--plugin", plugins,
                 "A model plugin (shared library, docs/plugins.md) to load before the "
                 "subcommand runs; repeatable")
      ->type_name("FILE")
      ->allow_extra_args(false);
  const std::vector<Command> commands = {
      AddSimulateCommand(app), AddGaitCommand(app),        AddModelsCommand(app),
      AddFiguresCommand(app),  AddPlotCommand(app),        AddOptimizeCommand(app),
      AddContinueCommand(app), AddStudyCommand(app),       AddScanCommand(app),
      AddCurveCommand(app),    AddSensitivityCommand(app), AddLyapunovCommand(app),
      AddOrbitCommand(app),    AddFloorStepsCommand(app),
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
    const std::vector<std::string> args(argv + 1, argv + argc);
    std::cerr << "gaitcont: error: " << ParseErrorMessage(app, e, args) << "\n";
    return kExitBadInput;
  }
  for (const auto& path : plugins) {
    WithFlag("--plugin", [&] { return gaitcont::LoadPlugin(path); });
  }
  for (const auto& c : commands) {
    if (c.app->parsed()) {
      CheckNumberValues(*c.app);
      return c.run();
    }
  }
  return kExitBadInput;
}

// Ctrl-C (SIGINT) and SIGTERM ask the computation to stop (common/interrupt.h): it winds down
// within a few map evaluations, and no result file is written (common/output_file.h). The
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

// 74 (EX_IOERR of sysexits.h): the report could not be written to stdout.
constexpr int kExitOutputError = 74;

// A closed stdin, stdout or stderr would be reused by the next file opened (a result file
// would receive the report). Each gets a stand-in: /dev/null for stdin and stderr, and for
// stdout /dev/full, so that writing to a closed stdout fails as it should. True when stdout
// was closed.
bool OpenStandardDescriptors() {
  bool stdout_closed = false;
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    if (fd == 1) stdout_closed = true;
    const int opened = ::open(fd == 1 ? "/dev/full" : "/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
    if (opened >= 0 && opened != fd) {
      ::dup2(opened, fd);
      ::close(opened);
    }
  }
  return stdout_closed;
}

// Whether everything written to stdout reached it (a full disk, a closed stdout, a reader
// gone); says why on stderr when not.
bool StdoutWritten(gaitcont::cli::StdoutBuffer* out, bool stdout_closed) {
  std::cout.flush();
  if (out->Flush() && std::cout.good()) return true;
  const int err = out->error();
  const std::string why = stdout_closed ? std::string("it is closed")
                          : err != 0    ? std::strerror(err)
                                        : "";
  std::cerr << "gaitcont: error: cannot write the report to stdout"
            << (why.empty() ? "" : " (" + why + ")") << "\n";
  return false;
}

int Run(int argc, char** argv) {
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

}  // namespace

int main(int argc, char** argv) {
  const bool stdout_closed = OpenStandardDescriptors();
  gaitcont::cli::StdoutBuffer out;
  std::streambuf* const old = std::cout.rdbuf(&out);
  InstallInterruptHandlers();
  const int code = Run(argc, argv);
  const bool written = StdoutWritten(&out, stdout_closed);
  std::cout.rdbuf(old);
  if (!written && code == kExitOk) return kExitOutputError;
  return code;
}
