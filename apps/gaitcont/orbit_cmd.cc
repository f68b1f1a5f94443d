// gaitcont orbit: the orbit diagram of a walker over one parameter (long walks, the last
// section states against the parameter), on all cores, as CSV, JSON and a figure.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <mutex>

#include "common.h"
#include "gaitcont/analysis/orbit_diagram.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/io/analysis_output.h"
#include "gaitcont/io/figures.h"
#include "gaitcont/version.h"

namespace gaitcont::cli {

Command AddOrbitCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    std::string param, start, csv, json, figure, coordinate;
    double from = std::nan(""), to = std::nan("");
    int points = OrbitDiagramOptions{}.points;
    int transient = OrbitDiagramOptions{}.transient;
    int keep = OrbitDiagramOptions{}.keep;
    int threads = 0;
    double tolerance = OrbitDiagramOptions{}.period_tolerance;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  auto* sub =
      app.add_subcommand("orbit",
                         "Orbit diagram: long walks over a parameter, the last section states kept "
                         "(period doublings, chaos)");
  args->model.Add(sub);
  sub->add_option("--param", args->param, "The parameter varied")->required();
  sub->add_option("--from", args->from, "First value")->required();
  sub->add_option("--to", args->to, "Last value")->required();
  sub->add_option("--points", args->points, "Values from --from to --to, both included")
      ->capture_default_str()
      ->check(IntegerIn(2, 100000));
  sub->add_option("--transient", args->transient, "Steps walked before keeping")
      ->capture_default_str()
      ->check(IntegerIn(0, 10000000));
  sub->add_option("--keep", args->keep, "Section states kept per value")
      ->capture_default_str()
      ->check(IntegerIn(2, 100000));
  sub->add_option("--start", args->start,
                  "Section state every walk starts from (default: the model's start)")
      ->check(SectionStateText());
  sub->add_option("--period-tolerance", args->tolerance,
                  "Relative tolerance of the period detection")
      ->capture_default_str();
  sub->add_option("--threads", args->threads, "Threads (0: all cores)")
      ->capture_default_str()
      ->check(IntegerIn(0, 1024, " (0: all cores)"));
  sub->add_option("--csv", args->csv, "Write the kept states as CSV (one row per state)");
  sub->add_option("--json", args->json, "Write the diagram as JSON");
  sub->add_option("--figure", args->figure, "Draw the diagram (.png or .svg, with gnuplot)");
  sub->add_option("--coordinate", args->coordinate,
                  "Section coordinate drawn by --figure (default: the first)");
  sub->add_flag("--quiet", args->quiet, "No progress on stderr");
  sub->footer(
      "Every value is walked from the same start. The period of a value is the smallest p with\n"
      "the kept states repeating every p steps (0: none, chaos or a longer period). Exit\n"
      "status: 0 the diagram (values where the walker fell are reported as such), 2 bad\n"
      "input, 130 interrupted (nothing written).");
  return {
      sub, [args, sub]() {
        const Args& a = *args;
        CheckFiles(*sub, {{"--csv", a.csv, FileUse::kOutput},
                          {"--json", a.json, FileUse::kOutput},
                          {"--figure", a.figure, FileUse::kOutput},
                          {"--params", a.model.params_file, FileUse::kInput}});
        if (!a.figure.empty()) CheckImagePath(a.figure, "--figure");
        auto map = a.model.Build();
        OrbitDiagramOptions o;
        o.parameter = a.param;
        o.from = a.from;
        o.to = a.to;
        o.points = a.points;
        o.transient = a.transient;
        o.keep = a.keep;
        o.threads = a.threads;
        o.period_tolerance = a.tolerance;
        if (!a.start.empty()) o.start = ParseSection(a.start, *map, "--start");
        WithFlag("--param", [&] { return map->GetParameter(a.param); });
        const std::vector<std::string> names = map->section_names();
        int coordinate = 0;
        if (!a.coordinate.empty()) {
          coordinate = -1;
          for (std::size_t i = 0; i < names.size(); ++i) {
            if (names[i] == a.coordinate) coordinate = static_cast<int>(i);
          }
          if (coordinate < 0) {
            std::string known;
            for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
            throw std::invalid_argument(
                fmt::format("--coordinate: '{}' is not allowed: one of {}", a.coordinate, known));
          }
        }
        std::string why;
        if (!o.IsValid(&why)) {
          throw std::invalid_argument(
              NameOption(why, {{"from", "--from"}, {"period_tolerance", "--period-tolerance"}}));
        }
        const auto t0 = std::chrono::steady_clock::now();
        if (!a.quiet) {
          auto last = std::make_shared<std::chrono::steady_clock::time_point>(t0);
          o.progress = [last, t0](int done, int total) {
            const auto now = std::chrono::steady_clock::now();
            if (done < total && now - *last < std::chrono::milliseconds(500)) return;
            *last = now;
            std::cerr << fmt::format("orbit: {:.1f} s, {} of {} values\n",
                                     std::chrono::duration<double>(now - t0).count(), done, total);
          };
        }
        // The interval's ends within the model's range, named by their flags.
        for (const auto& [flag, value] : {std::pair{"--from", a.from}, std::pair{"--to", a.to}}) {
          WithFlag(flag, [&, v = value] { map->Clone()->SetParameter(a.param, v); });
        }
        const OrbitDiagram d = ComputeOrbitDiagram(*map, o);
        ThrowIfInterrupted();
        std::cout << fmt::format("gaitcont {} — orbit diagram of model {} over {}\n\n",
                                 GAITCONT_VERSION, map->model_name(), a.param);
        std::cout << fmt::format("{:>16}  {:>6}  {}\n", a.param, "period",
                                 names[static_cast<std::size_t>(coordinate)] + " (kept)");
        for (const OrbitColumn& c : d.columns) {
          if (!c.ok) {
            std::cout << fmt::format("{:16.9g}  {:>6}  {}\n", c.value, "-", c.message);
            continue;
          }
          double lo = c.states.front()[coordinate], hi = lo;
          for (const SectionVector& z : c.states) {
            lo = std::min(lo, z[coordinate]);
            hi = std::max(hi, z[coordinate]);
          }
          std::cout << fmt::format("{:16.9g}  {:>6}  {:.9f} .. {:.9f}\n", c.value,
                                   c.period == 0 ? std::string("none") : std::to_string(c.period),
                                   lo, hi);
        }
        const std::optional<double> pd = d.FirstPeriodDoubling();
        std::cout << (pd ? fmt::format("\nfirst period doubling seen at {} = {:.9g}\n", a.param,
                                       *pd)
                         : std::string("\nno period doubling seen on this grid\n"));
        if (!a.csv.empty()) WriteFileAtomically(a.csv, OrbitDiagramCsv(*map, d));
        if (!a.json.empty()) WriteFileAtomically(a.json, OrbitDiagramJson(*map, d));
        if (!a.figure.empty()) {
          // The figure is drawn from the CSV: the --csv file, or one next to the image.
          const std::string csv = a.csv.empty() ? a.figure + ".csv" : a.csv;
          if (a.csv.empty()) WriteFileAtomically(csv, OrbitDiagramCsv(*map, d));
          FigureOptions fo;
          (void)RenderOrbitDiagram(csv, a.param, names[static_cast<std::size_t>(coordinate)],
                                   5 + coordinate, a.figure,
                                   fmt::format("{}: orbit diagram, last {} of {} steps",
                                               map->model_name(), o.keep, o.transient + o.keep),
                                   fo);
        }
        return kExitOk;
      }};
}

}  // namespace gaitcont::cli
