// gaitcont continue: branches of gaits in one parameter, one branch per value of --for.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "common.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/common/printable.h"
#include "gaitcont/continuation/branch_output.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/io/json.h"
#include "gaitcont/io/parameter_settings.h"
#include "gaitcont/version.h"

namespace gaitcont::cli {

namespace {

// "NAME=V1,V2,..." -> the name and the values.
void ParseFamily(const std::string& text, std::string* name, std::vector<double>* values) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw std::invalid_argument(
        fmt::format("--for: '{}' is not allowed: expected NAME=V1,V2,... (e.g. R=0.1,0.2)", text));
  }
  *name = text.substr(0, eq);
  *values = ParseNumberList(text.substr(eq + 1), "--for");
}

// The events --stop-at takes: the bifurcations.
constexpr const char* kStopAtNames = "fold, period_doubling, neimark_sacker";

// "fold,period_doubling" -> the events.
std::vector<BranchEventType> ParseStopAt(const std::string& text) {
  std::vector<BranchEventType> out;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    BranchEventType t = BranchEventType::kEnd;
    for (BranchEventType b : {BranchEventType::kFold, BranchEventType::kPeriodDoubling,
                              BranchEventType::kNeimarkSacker}) {
      if (item == ToString(b)) t = b;
    }
    if (t == BranchEventType::kEnd) {
      throw std::invalid_argument(
          fmt::format("--stop-at: '{}' is not allowed: a comma-separated list of {}",
                      Printable(item), kStopAtNames));
    }
    out.push_back(t);
    begin = end + 1;
  }
  return out;
}

// A progress line of a point as the table prints it: the branch, its points so far and the
// last point's parameter, speed, period, max |mu| and stability.
std::string ProgressLine(const ContinuationProgress& p, const std::string& param) {
  return fmt::format(
      "branch {}: {} points, {} = {:.8g}, speed {:.6g}, period {:.6g}, "
      "max|mu| {:.8f}, {}",
      p.label, p.points, param, p.parameter, p.speed, p.period, p.max_multiplier_abs,
      p.stable ? "stable" : "unstable");
}

}  // namespace

Command AddContinueCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    std::string param, family, guess, method = "arclength", csv, json, stop_at;
    double from = std::nan(""), to = std::nan(""), start = std::nan("");
    double step = 0.0, min_step = 0.0, max_step = 0.0;
    int threads = 0, max_points = ContinuationOptions{}.max_points, every = 1;
    double max_step_time = IntegratorOptions{}.max_time;
    bool period2 = false, quiet = false, refine = false;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand(
      "continue", "Continue gaits in a parameter: branches, figures, multipliers, bifurcations");
  args->model.Add(sub);
  sub->add_option("--param", args->param, "The continued parameter (see `gaitcont models`)")
      ->required();
  sub->add_option("--from", args->from, "Start of the parameter interval")->required();
  sub->add_option("--to", args->to, "End of the parameter interval")->required();
  sub->add_option("--start", args->start,
                  "Where the first gait is solved (default: the parameter set's own value when "
                  "it lies in [--from, --to], else the nearer end); inside the interval the "
                  "branch is continued both ways");
  sub->add_option("--for", args->family,
                  "One branch per value of another parameter, NAME=V1,V2,... (e.g. R=0.1,0.2)");
  sub->add_option("--step", args->step,
                  "Step length along the branch in parameter units (initial and largest; "
                  "default |to - from| / 50 and / 20)");
  sub->add_option("--min-step", args->min_step, "Smallest step (default 1e-9 |to - from|)");
  sub->add_option("--max-step", args->max_step, "Largest step (overrides --step's)");
  sub->add_option("--method", args->method,
                  "arclength (pseudo-arclength, passes folds) or natural (parameter steps)")
      ->capture_default_str();
  sub->add_option("--guess", args->guess,
                  "Initial guess of the first gait (section coordinates), tried before the gait "
                  "finder's other strategies")
      ->check(SectionStateText());
  sub->add_option("--stop-at", args->stop_at,
                  std::string("Events that end a branch, comma-separated: ") + kStopAtNames);
  sub->add_option("--max-step-time", args->max_step_time,
                  "A step that has not struck the ground after this long fails (s, or the "
                  "model's time unit): the branch ends there as no_heel_strike (study and scan "
                  "use 3 s, about three Table I periods, which ends a stall sooner)")
      ->capture_default_str();
  sub->add_option("--print-every", args->every,
                  "Print every N-th point in the table (special points always)")
      ->check(IntegerIn(1, 1000000))
      ->capture_default_str();
  sub->add_flag("--period2", args->period2,
                "Also continue the period-2 branch from every located period doubling");
  sub->add_flag("--refine-figures", args->refine,
                "Refined monitor minimum and invariant drift at every point (slower)");
  sub->add_option("--max-points", args->max_points, "Most points per direction of a branch")
      ->capture_default_str();
  sub->add_option("--threads", args->threads, "Threads (0: the machine's cores)")
      ->check(IntegerIn(0, 1024, " (0: all cores)"))
      ->capture_default_str();
  sub->add_option("--csv", args->csv, "Write every point and event as CSV");
  sub->add_option("--json", args->json, "Write the branches as JSON");
  sub->add_flag("--quiet", args->quiet, "No progress on stderr");
  sub->footer(
      "Exit status: 0 every branch started, 3 a branch found no gait at its start, 2 bad "
      "input.\nThe output does not depend on --threads.");
  return {
      sub, [args, sub]() {
        const Args& a = *args;
        CheckFiles(*sub, {{"--csv", a.csv, FileUse::kOutput},
                          {"--json", a.json, FileUse::kOutput},
                          {"--params", a.model.params_file, FileUse::kInput}});
        auto map = a.model.Build();
        SetMaxStepTime(a.max_step_time, map.get());
        ContinuationOptions o;
        o.parameter = a.param;
        o.from = a.from;
        o.to = a.to;
        o.start = a.start;
        o.method = WithFlag("--method", [&] { return ContinuationMethodFromString(a.method); });
        o.initial_step = a.step;
        if (!(a.max_step >= 0) || !std::isfinite(a.max_step)) {
          throw std::invalid_argument(fmt::format(
              "--max-step: {} is out of range: allowed > 0 (0 or absent: --step's)", a.max_step));
        }
        o.max_step = a.max_step > 0 ? a.max_step : a.step;
        if (a.max_step > 0 && a.step > a.max_step) o.initial_step = a.max_step;
        o.min_step = a.min_step;
        o.max_points = a.max_points;
        o.refine_figures = a.refine;
        std::optional<SectionVector> guess;
        if (!a.guess.empty()) guess = ParseSection(a.guess, *map, "--guess");
        // The branch starts at the parameter set's own value when it lies in the interval,
        // else at the nearer end (reached from the parameter set's gait by homotopy).
        if (std::isnan(a.start) && std::isfinite(a.from) && std::isfinite(a.to) &&
            !a.param.empty()) {
          o.start =
              WithFlag("--param", [&] { return DefaultBranchStart(*map, a.param, a.from, a.to); });
        }
        if (!a.stop_at.empty()) o.stop_at = ParseStopAt(a.stop_at);
        std::string why;
        if (!o.IsValid(&why)) {
          throw std::invalid_argument(
              NameOption(why, {{"from", "--from"},
                               {"to", "--to"},
                               {"start", "--start"},
                               {"initial_step", "--step"},
                               {"max_step", "--max-step"},
                               {"min_step", "--min-step"},
                               {"max_points", "--max-points"},
                               {"threads", "--threads"},
                               {"parameter", "--param"},
                               {"steps", "--min-step <= --step <= --max-step"}}));
        }
        std::vector<BranchJob> jobs;
        if (!a.family.empty()) {
          std::string name;
          std::vector<double> values;
          ParseFamily(a.family, &name, &values);
          if (name == a.param) {
            throw std::invalid_argument(fmt::format(
                "--for: the family parameter '{}' must differ from --param (the continued one)",
                name));
          }
          jobs = FamilyJobs(o, name, values, a.period2);
        } else {
          BranchJob job;
          job.label = fmt::format("{}", a.param);
          job.options = o;
          job.switch_period_doubling = a.period2;
          jobs.push_back(std::move(job));
        }
        // The first gait of every branch by the gait finder, followed from the base gait.
        UseGaitFinder(*map, o, guess, &jobs);
        ThrottledProgress progress("continue", a.quiet);
        const std::string param = a.param;
        const auto branches =
            RunBranches(*map, jobs, a.threads, [&](const ContinuationProgress& p) {
              progress.Maybe([&] { return ProgressLine(p, param); });
            });
        std::cout << fmt::format("gaitcont {} — continuation of model {} in {}\n\n",
                                 GAITCONT_VERSION, map->model_name(), a.param);
        std::cout << BranchesText(branches, a.every);
        if (!a.csv.empty()) WriteFileAtomically(a.csv, BranchesCsv(branches, *map));
        if (!a.json.empty()) WriteFileAtomically(a.json, BranchesJson(branches, *map, o));
        for (const auto& b : branches) {
          if (!b.IsSolutionUsable()) return kExitNumericalFailure;
        }
        return kExitOk;
      }};
}

}  // namespace gaitcont::cli
