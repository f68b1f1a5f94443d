// gaitcont continue: branches of gaits in one parameter, one branch per value of --for.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <mutex>

#include "common.h"
#include "gaitcont/common/output_file.h"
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

// Progress on stderr, at most twice a second, and the last line of each branch.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), t0_(Clock::now()), last_(t0_) {}
  void operator()(const ContinuationProgress& p) {
    if (quiet_) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    std::cerr << fmt::format("continue: {:.1f} s, branch {}: {} points, at {:.6g} ({})\n",
                             std::chrono::duration<double>(now - t0_).count(), p.label, p.points,
                             p.parameter, p.stable ? "stable" : "unstable");
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool quiet_;
  Clock::time_point t0_, last_;
};

}  // namespace

Command AddContinueCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    std::string param, family, guess, method = "arclength", csv, json, stop_at;
    double from = std::nan(""), to = std::nan(""), start = std::nan("");
    double step = 0.0, min_step = 0.0, max_step = 0.0;
    int threads = 0, max_points = ContinuationOptions{}.max_points;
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
                  "finder's other strategies");
  sub->add_option("--stop-at", args->stop_at,
                  "Events that end a branch, comma-separated: fold, period_doubling, "
                  "neimark_sacker");
  sub->add_flag("--period2", args->period2,
                "Also continue the period-2 branch from every located period doubling");
  sub->add_flag("--refine-figures", args->refine,
                "Refined monitor minimum and invariant drift at every point (slower)");
  sub->add_option("--max-points", args->max_points, "Most points per direction of a branch")
      ->capture_default_str();
  sub->add_option("--threads", args->threads, "Threads (0: the machine's cores)")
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
        if (!a.stop_at.empty()) {
          std::string item;
          for (std::size_t i = 0; i <= a.stop_at.size(); ++i) {
            if (i == a.stop_at.size() || a.stop_at[i] == ',') {
              const BranchEventType t =
                  WithFlag("--stop-at", [&] { return BranchEventTypeFromString(item); });
              if (!IsBifurcation(t)) {
                throw std::invalid_argument(
                    fmt::format("--stop-at: '{}' is not allowed: one of fold, period_doubling, "
                                "neimark_sacker",
                                item));
              }
              o.stop_at.push_back(t);
              item.clear();
            } else {
              item += a.stop_at[i];
            }
          }
        }
        std::string why;
        if (!o.IsValid(&why)) {
          throw std::invalid_argument(
              NameFlag(why, {{"from", "--from"},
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
        Progress progress(a.quiet);
        const auto branches = RunBranches(
            *map, jobs, a.threads, [&progress](const ContinuationProgress& p) { progress(p); });
        std::cout << fmt::format("gaitcont {} — continuation of model {} in {}\n\n",
                                 GAITCONT_VERSION, map->model_name(), a.param);
        std::cout << BranchesText(branches);
        if (!a.csv.empty()) WriteFileAtomically(a.csv, BranchesCsv(branches, *map));
        if (!a.json.empty()) WriteFileAtomically(a.json, BranchesJson(branches, *map, o));
        for (const auto& b : branches) {
          if (!b.IsSolutionUsable()) return kExitNumericalFailure;
        }
        return kExitOk;
      }};
}

}  // namespace gaitcont::cli
