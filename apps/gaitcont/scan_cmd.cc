// gaitcont scan: design maps (a gait per grid point) and basins of attraction over a grid,
// on threads and, launched by mpirun, across MPI ranks (scan_mpi.cc).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "common.h"
#include "gaitcont/common/interrupt.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/io/scan_figures.h"
#include "gaitcont/io/specs.h"
#include "gaitcont/scan/scan.h"
#include "scan_mpi.h"

namespace gaitcont::cli {

namespace {

inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT, the shell's convention

// Progress on stderr, at most once a second and once at the end.
class ProgressPrinter {
 public:
  ProgressPrinter(bool quiet, const Grid& grid, long lines_done)
      : quiet_(quiet), t0_(std::chrono::steady_clock::now()), last_(t0_) {
    p_.lines_total = grid.lines();
    p_.points_total = grid.size();
    p_.lines_done = lines_done;
    p_.points_done = lines_done * grid.line_length();
  }
  void Line(long points) {
    ++p_.lines_done;
    p_.points_done += points;
    p_.points_this_run += points;
    const auto now = std::chrono::steady_clock::now();
    p_.seconds = std::chrono::duration<double>(now - t0_).count();
    if (quiet_ || (now - last_ < std::chrono::seconds(1) && p_.lines_done < p_.lines_total)) return;
    last_ = now;
    std::cerr << ProgressLine(p_) << "\n";
  }

 private:
  bool quiet_;
  std::chrono::steady_clock::time_point t0_, last_;
  ScanProgress p_;
};

}  // namespace

Command AddScanCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    std::string grid, what = "gait", csv, solver = "newton", figures, guess;
    int threads = -1;
    int max_steps = ScanOptions{}.max_steps;
    double tol = ScanOptions{}.tolerance;
    double max_step_time = 3.0;
    long stop_after_lines = 0;
    bool fresh = false, quiet = false, no_warm_start = false, all_gaits = false;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand(
      "scan", "Design maps (a gait per grid point) and basins of attraction over a grid");
  args->model.Add(sub);
  sub->add_option("--grid", args->grid,
                  "The grid, NAME=LO:HI:N,... (last axis fastest): model parameters for "
                  "--what gait, section coordinates for --what basin")
      ->required();
  sub->add_option("--what", args->what, "gait (a gait per point) or basin (steps to the gait)")
      ->capture_default_str();
  sub->add_option("--csv", args->csv,
                  "Write the CSV here (default: stdout); FILE.partial is the checkpoint a rerun "
                  "resumes from");
  sub->add_option("--threads", args->threads,
                  "Threads per process (default: all cores; 1 per rank under mpirun)")
      ->check(IntegerIn(0, 1024, " (0: all cores)"));
  sub->add_option("--solver", args->solver, "Fixed-point solver: newton or ceres")
      ->capture_default_str();
  sub->add_option("--max-step-time", args->max_step_time,
                  "A step that has not struck the ground after this long fails (s)")
      ->capture_default_str();
  sub->add_option("--guess", args->guess,
                  "Gait: an initial guess of the fixed point (section coordinates), tried first "
                  "at a cell without a solved neighbour")
      ->check(SectionStateText());
  sub->add_flag("--all-gaits", args->all_gaits,
                "Gait: also run every gait-finder strategy at each cell and report every "
                "distinct gait (columns gaits, other_gaits; slower)");
  sub->add_flag("--no-warm-start", args->no_warm_start,
                "Solve every gait from the cold start instead of the line's previous gait");
  sub->add_option("--max-steps", args->max_steps, "Basin: steps walked at most from each state")
      ->capture_default_str();
  sub->add_option("--tol", args->tol, "Basin: ||z_k - z*||_inf below this counts as arrived")
      ->capture_default_str();
  sub->add_flag("--fresh", args->fresh, "Discard the checkpoint FILE.partial instead of resuming");
  sub->add_option("--stop-after-lines", args->stop_after_lines,
                  "Testing aid: stop (as if interrupted) after this many lines were computed");
  sub->add_option("--figures", args->figures,
                  "Draw heat maps of the CSV into this directory (needs --csv and two axes)");
  sub->add_flag("--quiet", args->quiet, "No progress on stderr");
  sub->footer(
      "Exit status: 0 the scan is complete (failed points are rows, not errors), 2 bad input,\n"
      "3 basin: no gait at the model's parameters, 130 interrupted (rerun to resume).\n"
      "Under `mpirun -n N gaitcont scan ...` the lines are divided among the ranks by blocks and\n"
      "rank 0 writes the CSV, byte-identical to a one-thread run.");
  return {
      sub, [args, sub]() {
        const Args& a = *args;
        MpiSession session;
        // An error that ends this rank alone aborts the whole job in ~MpiSession, before
        // main() could print it: it is printed here first, naming the rank.
        auto body = [&]() -> int {
          const MpiWorld& world = session.world();
          const bool root = world.rank == 0;
          // Everything that can be wrong with the input is found before any work, on every
          // rank; the ranks agree before going on (rank 0 reports).
          std::unique_ptr<ReturnMap> map;
          std::unique_ptr<ScanSetup> setup;
          std::unique_ptr<ScanCheckpoint> checkpoint;
          ScanOptions o;
          std::exception_ptr bad;
          try {
            if (root) {
              CheckFiles(*sub, {{"--csv", a.csv, FileUse::kOutput},
                                {"--params", a.model.params_file, FileUse::kInput}});
            }
            if (!a.figures.empty()) {
              if (a.csv.empty()) {
                throw std::invalid_argument("--figures: needs --csv (the figures draw the file)");
              }
              const std::size_t axes = ParseGrid(a.grid, "--grid").axes.size();
              if (axes != 2) {
                throw std::invalid_argument(fmt::format(
                    "--figures: the grid has {} axes: heat maps need 2 (--grid P1=...,P2=...)",
                    axes));
              }
              if (root) MakeOutputDirectory(a.figures, "--figures");
            }
            if (!(a.max_step_time > 0 && std::isfinite(a.max_step_time))) {
              throw std::invalid_argument(fmt::format(
                  "--max-step-time: {} is out of range: allowed a finite number > 0 (s)",
                  a.max_step_time));
            }
            if (a.threads < -1) {
              throw std::invalid_argument(fmt::format(
                  "--threads: {} is out of range: allowed 0 (all cores)..1024", a.threads));
            }
            map = a.model.Build();
            IntegratorOptions io = map->integrator();
            io.max_time = a.max_step_time;
            map->set_integrator(io);
            o.kind = ScanKindFromString(a.what, "--what");
            o.grid = ParseGrid(a.grid, "--grid");
            o.gait.fixed_point.solver = FixedPointSolverTypeFromString(a.solver);
            if (!a.guess.empty())
              o.gait.fixed_point.initial_guess = ParseSection(a.guess, *map, "--guess");
            o.warm_start = !a.no_warm_start;
            o.all_gaits = a.all_gaits;
            o.max_steps = a.max_steps;
            o.tolerance = a.tol;
            o.threads = a.threads >= 0 ? a.threads : (world.active ? 1 : 0);
            o.fresh = a.fresh;
            o.stop_after_lines = a.stop_after_lines;
            // A device or FIFO (--csv /dev/stdout) is written in place, with no checkpoint
            // beside it.
            if (!a.csv.empty() && ReplacesAFile(a.csv)) o.checkpoint = a.csv + ".partial";
            setup = std::make_unique<ScanSetup>(*map, o);
            // Rank 0 reads the checkpoint (a file of other arguments is bad input too).
            if (root && setup->usable() && !o.checkpoint.empty()) {
              checkpoint = std::make_unique<ScanCheckpoint>(o.checkpoint, *setup, o.fresh);
            }
          } catch (...) {
            bad = std::current_exception();
          }
          if (!MpiAllOk(world, bad == nullptr)) {
            session.ExitTogether();  // every rank leaves here: finalise, do not abort
            if (!root) return kExitBadInput;
            if (bad) std::rethrow_exception(bad);
            throw std::invalid_argument("another MPI rank rejected the arguments");
          }
          if (!setup->usable()) {
            session.ExitTogether();
            if (root) std::cerr << "gaitcont: scan basin: " << setup->failure() << "\n";
            return kExitNumericalFailure;
          }
          // Ctrl-C and SIGTERM request an interrupt (main.cc's handler): finished lines stay in
          // the checkpoint, the CSV is not written.
          const Grid& grid = setup->grid();
          // Every rank learns from rank 0 which lines are left.
          std::map<long, std::string> lines;
          std::vector<long> todo;
          if (root) {
            if (checkpoint) {
              lines = checkpoint->resumed();
              if (!lines.empty()) {
                std::cerr << fmt::format("scan: resumed {} of {} lines from {}\n", lines.size(),
                                         grid.lines(), o.checkpoint);
              } else if (!a.quiet) {
                std::cerr << fmt::format(
                    "scan: checkpoint {} (finished lines are kept there until "
                    "the CSV is written)\n",
                    o.checkpoint);
              }
            }
            for (long k = 0; k < grid.lines(); ++k) {
              if (!lines.count(k)) todo.push_back(k);
            }
          }
          todo = MpiBroadcastLines(world, std::move(todo));
          if (root && !a.quiet) {
            std::cerr << fmt::format(
                "scan {}: {} points in {} lines of {}, {} left, {} rank(s) x {} thread(s)\n",
                ToString(o.kind), grid.size(), grid.lines(), grid.line_length(), todo.size(),
                world.size, o.threads == 0 ? "all" : std::to_string(o.threads));
          }
          ProgressPrinter printer(a.quiet || !root, grid, static_cast<long>(lines.size()));
          const auto t0 = std::chrono::steady_clock::now();
          MpiRun run;
          if (world.active) {
            run = MpiComputeLines(world, *setup, todo, o.threads, o.stop_after_lines,
                                  checkpoint.get(), &lines,
                                  [&](long points) { printer.Line(points); });
          } else {
            const LinesRun lr = ComputeLines(*setup, todo, o.threads, o.stop_after_lines,
                                             [&](long line, const std::string& text) {
                                               if (checkpoint) checkpoint->Append(line, text);
                                               lines.emplace(line, text);
                                               printer.Line(grid.line_length());
                                             });
            run.computed = lr.computed;
            run.interrupted = lr.interrupted || lr.stopped;
          }
          if (!root) return run.interrupted ? kExitInterrupted : kExitOk;
          const double seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const bool complete = static_cast<long>(lines.size()) == grid.lines();
          if (run.interrupted || !complete) {
            std::cerr << fmt::format(
                "scan: stopped after {} new lines ({} of {} done){}; rerun the same command to "
                "resume\n",
                run.computed, lines.size(), grid.lines(),
                checkpoint ? ", kept in " + checkpoint->path() : std::string(" (no --csv: lost)"));
            return kExitInterrupted;
          }
          const std::string csv = setup->Csv(lines);
          if (a.csv.empty()) {
            std::cout << csv;
          } else {
            WriteFileAtomically(a.csv, csv);
            if (checkpoint) checkpoint->Remove();
            std::cout << fmt::format("wrote {} ({} points)\n", a.csv, grid.size());
          }
          if (!a.quiet) {
            const long pts = run.computed * grid.line_length();
            std::cerr << fmt::format(
                "scan: {} points computed in {:.2f} s ({:.1f} points/s) on {} rank(s)\n", pts,
                seconds, seconds > 0 ? pts / seconds : 0.0, world.size);
          }
          if (!a.figures.empty()) {
            ScanFigureOptions fo;
            fo.out_dir = a.figures;
            fo.model = std::string(map->model_name());
            if (o.kind == ScanKind::kBasin) {
              const auto names = map->section_names();
              for (std::size_t k = 0; k < names.size(); ++k) {
                fo.gait_point.emplace_back(names[k], setup->gait_z()[static_cast<Eigen::Index>(k)]);
              }
            }
            for (const auto& f : RenderScanFigures(a.csv, fo)) std::cout << "wrote " << f << "\n";
          }
          return kExitOk;
        };
        try {
          return body();
        } catch (const std::exception& e) {
          session.ReportAbort(e.what());
          throw;
        }
      }};
}

}  // namespace gaitcont::cli
