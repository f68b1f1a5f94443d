// gaitcont curve: a fold, period-doubling or Neimark-Sacker curve in two parameters, started
// from the event a one-parameter continuation locates (or from a gait near it).
#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "common.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/continuation/bifurcation_curve.h"
#include "gaitcont/io/curve_figure.h"
#include "gaitcont/io/json.h"
#include "gaitcont/version.h"

namespace gaitcont::cli {

Command AddCurveCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    std::string event, param, param2, csv, json, figures;
    double from = std::nan(""), to = std::nan(""), start_at = std::nan("");
    double from2 = std::nan(""), to2 = std::nan("");
    double step = CurveOptions{}.initial_step, max_step = CurveOptions{}.max_step;
    int max_points = CurveOptions{}.max_points;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand(
      "curve", "Follow a fold, period-doubling or Neimark-Sacker point in two parameters");
  args->model.Add(sub);
  sub->add_option("--from-event", args->event, "The bifurcation followed: fold, pd or ns")
      ->required();
  sub->add_option("--param", args->param, "The first parameter (where the event is located)")
      ->required();
  sub->add_option("--from", args->from, "Start of the interval of --param searched for the event");
  sub->add_option("--to", args->to, "End of that interval");
  sub->add_option("--start-at", args->start_at,
                  "Start from the gait at this value of --param instead (corrected onto the "
                  "curve)");
  sub->add_option("--param2", args->param2, "The second parameter")->required();
  sub->add_option("--from2", args->from2, "Lower bound of --param2 along the curve")->required();
  sub->add_option("--to2", args->to2, "Upper bound of --param2 along the curve")->required();
  sub->add_option("--step", args->step, "Initial pseudo-arclength step in (z, p1, p2)")
      ->capture_default_str();
  sub->add_option("--max-step", args->max_step, "Largest step")->capture_default_str();
  sub->add_option("--max-points", args->max_points, "Most points per direction")
      ->capture_default_str();
  sub->add_option("--csv", args->csv,
                  "Write the curve as CSV: both parameters, the fixed point, speed, period, "
                  "step length, the critical multiplier, codim-2 labels");
  sub->add_option("--json", args->json, "Write the curve as JSON");
  sub->add_option(
      "--figures", args->figures,
      "Draw the curve in the parameter plane (and the speed along it) into this directory");
  sub->add_flag("--quiet", args->quiet, "No progress on stderr");
  sub->footer(
      "The curve is followed both ways from its start until --param2 leaves [--from2, --to2],\n"
      "the walker's step fails (singularity, fall, no heel strike) or a Neimark-Sacker pair\n"
      "turns real. Exit status: 0 a curve, 3 no start (no event, or no convergence onto the\n"
      "curve), 2 bad input.");
  return {sub, [args, sub]() {
            const Args& a = *args;
            CheckFiles(*sub, {{"--csv", a.csv, FileUse::kOutput},
                              {"--json", a.json, FileUse::kOutput},
                              {"--params", a.model.params_file, FileUse::kInput}});
            auto map = a.model.Build();
            CurveOptions o;
            o.kind = CurveKindFromString(a.event, "--from-event");
            o.parameter = a.param;
            o.parameter2 = a.param2;
            o.from2 = a.from2;
            o.to2 = a.to2;
            o.initial_step = a.step;
            // The default largest step grows to a larger --step; one given is kept (and
            // checked below).
            o.max_step = sub->count("--max-step") > 0 ? a.max_step : std::max(a.max_step, a.step);
            o.max_points = a.max_points;
            WithFlag("--param", [&] { return map->GetParameter(a.param); });
            WithFlag("--param2", [&] { return map->GetParameter(a.param2); });
            std::string why;
            if (!o.IsValid(&why)) {
              throw std::invalid_argument(NameOption(
                  why, {{"steps", "--step <= --max-step"}, {"max_points", "--max-points"}}));
            }
            // Made before the work, so that a directory that cannot be made is bad input.
            if (!a.figures.empty()) MakeOutputDirectory(a.figures, "--figures");
            const bool at = std::isfinite(a.start_at);
            if (!at && !(std::isfinite(a.from) && std::isfinite(a.to))) {
              throw std::invalid_argument(
                  "--from/--to: give the interval of --param where the event lies (or "
                  "--start-at VALUE)");
            }
            ThrottledProgress progress("curve", a.quiet);  // (its clock starts here)
            std::string no_start;
            const std::optional<CurveStart> found = WithFlag("--param", [&] {
              return LocateCurveStart(*map, o.kind, a.param, a.from, a.to,
                                      at ? std::optional<double>(a.start_at) : std::nullopt,
                                      &no_start);
            });
            if (!found) {
              std::cout << fmt::format("curve: {}\n", no_start);
              return kExitNumericalFailure;
            }
            const CurveStart start = *found;
            if (!a.quiet) {
              std::cerr << fmt::format("curve: starting at {} = {:.9g}, {} = {:.9g}\n", a.param,
                                       start.p1, a.param2, map->GetParameter(a.param2));
              o.progress = [&progress](int points, double p1, double p2) {
                progress.Maybe(
                    [&] { return fmt::format("{} points, at ({:.6g}, {:.6g})", points, p1, p2); });
              };
            }
            const CurveSummary c = ContinueBifurcationCurve(*map, start, o);
            std::cout << fmt::format("gaitcont {} — {} curve of model {} in ({}, {})\n\n",
                                     GAITCONT_VERSION, ToString(o.kind), map->model_name(), a.param,
                                     a.param2);
            std::cout << c.FullReport();
            if (!a.csv.empty()) WriteFileAtomically(a.csv, CurveCsv(c, *map));
            if (!a.json.empty()) WriteFileAtomically(a.json, CurveJson(c, *map));
            if (!a.figures.empty() && !c.points.empty()) {
              FigureOptions fo;
              fo.out_dir = a.figures;
              fo.width = 1200;
              fo.height = 500;
              for (const auto& f : RenderCurveFigure(c, *map, fo))
                std::cout << "wrote " << f << "\n";
            }
            return c.IsSolutionUsable() ? kExitOk : kExitNumericalFailure;
          }};
}

}  // namespace gaitcont::cli
