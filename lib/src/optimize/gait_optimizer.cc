#include "gaitcont/optimize/gait_optimizer.h"

#include "gaitcont/continuation/gait_finder.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "gait_optimizer_text.h"
#include "gaitcont/optimize/fixed_point_cache.h"

namespace gaitcont {

using internal::ObjectiveTitle;
using internal::PointText;

namespace {

using Clock = std::chrono::steady_clock;

// Walking speed is positive for every forward gait, so 0 lies below every feasible objective:
// the base of the penalty (optimize/optimizer.h).
constexpr double kInfeasibleSpeed = 0.0;

const ParameterInfo* FindInfo(const std::vector<ParameterInfo>& infos, std::string_view name) {
  for (const auto& i : infos) {
    if (i.name == name) return &i;
  }
  return nullptr;
}

std::string KnownNames(const std::vector<ParameterInfo>& infos) {
  std::string s;
  for (const auto& i : infos) s += (s.empty() ? "" : ", ") + i.name;
  return s;
}

bool IsFeasible(const PointEvaluation& e) {
  if (!e.defined) return false;
  for (double c : e.constraints) {
    if (!(c <= 0.0)) return false;
  }
  return true;
}

double Violation(const PointEvaluation& e) {
  double v = 0.0;
  for (double c : e.constraints) v += std::max(0.0, c);
  return v;
}

// The value maximised for an objective (the specific resistance negated: minimised).
double ObjectiveOf(GaitObjective objective, const GaitResult& g) {
  switch (objective) {
    case GaitObjective::kSpeed:
      return g.figures.speed;
    case GaitObjective::kStabilityMargin:
      return 1.0 - g.max_multiplier_abs();
    case GaitObjective::kSpecificResistance:
      return -g.figures.specific_resistance;
  }
  return g.figures.speed;
}

// The gait optimiser's evaluator: parameters -> gait -> objective and constraints. Its options
// have the model's defaults filled in (OptimizeGait does that).
class GaitEvaluator {
 public:
  GaitEvaluator(const ReturnMap& map, const GaitOptimizationOptions& options,
                GaitOptimizationSummary* summary)
      : map_(map.Clone()),
        options_(options),
        summary_(summary),
        cache_(options.cache_size),
        min_monitor_(*options.min_monitor),
        use_monitor_(std::isfinite(min_monitor_)),
        monitor_(map.monitor().name) {}

  std::vector<std::string> ConstraintNames() const {
    std::vector<std::string> names = {"stability_margin"};
    if (use_monitor_) names.push_back(fmt::format("min_{}", monitor_));
    if (options_.objective == GaitObjective::kSpecificResistance) names.push_back("target_speed");
    return names;
  }

  struct Solved {
    PointEvaluation evaluation;
    GaitResult gait;
  };

  // Solves the gait at x (the variables' values) and evaluates the constraints.
  Solved Solve(const std::vector<double>& x) {
    Solved out;
    ++summary_->points_solved;
    std::vector<std::pair<std::string, double>> values;
    for (std::size_t i = 0; i < x.size(); ++i)
      values.emplace_back(options_.variables[i].name, x[i]);
    try {
      map_->SetParameters(values, {});
    } catch (const std::invalid_argument& e) {
      // A combination the model refuses (e.g. R >= a + b): no gait there.
      ++summary_->inadmissible_points;
      out.evaluation.note = std::string("inadmissible parameters: ") + e.what();
      return out;
    }
    const std::vector<double> u = Scaled(x);
    std::optional<Candidate> best;
    if (const FixedPointCache::Entry* near = cache_.Nearest(u)) {
      Candidate warm = SolveFrom(near->z, near->jacobian);
      ++summary_->warm_starts;
      if (!warm.gait.converged) ++summary_->warm_start_failures;
      best = std::move(warm);
    }
    if (!best || (options_.cold_retry && !IsFeasible(best->evaluation))) {
      Candidate cold = SolveFrom(std::nullopt);
      ++summary_->cold_starts;
      if (!best || Better(cold, *best)) best = std::move(cold);
    }
    if (best->gait.converged) {
      // With the gait's exact DP: the next warm start nearby begins with Broyden iterations
      // from it (fixed_point.h), a map evaluation each instead of a Jacobian's seven.
      const FloquetResult* f = best->gait.floquet();
      cache_.Insert(u, best->gait.fixed_point.z,
                    f != nullptr && f->ok ? f->jacobian : SectionMatrix());
    }
    out.evaluation = std::move(best->evaluation);
    out.gait = std::move(best->gait);
    return out;
  }

  // The callback of Maximize: also keeps the gait of the best feasible point, by the rule
  // Maximize uses (the first of the largest objectives among feasible points).
  PointEvaluation operator()(const std::vector<double>& x) {
    Solved s;
    if (start_ && x == start_x_ && summary_->start_reused == 0) {
      s = *start_;  // the start, solved already for the report
      summary_->start_reused = 1;
    } else {
      s = Solve(x);
    }
    if (IsFeasible(s.evaluation) &&
        (!best_ || s.evaluation.objective > best_->evaluation.objective)) {
      best_ = s;
      best_x_ = x;
    }
    return std::move(s.evaluation);
  }

  void set_start(const std::vector<double>& x, const Solved& solved) {
    start_x_ = x;
    start_ = solved;
  }
  const std::optional<Solved>& best() const { return best_; }
  const std::vector<double>& best_x() const { return best_x_; }

 private:
  struct Candidate {
    PointEvaluation evaluation;
    GaitResult gait;
  };

  std::vector<double> Scaled(const std::vector<double>& x) const {
    std::vector<double> u(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& v = options_.variables[i];
      u[i] = (x[i] - v.lower) / (v.upper - v.lower);
    }
    return u;
  }

  Candidate SolveFrom(const std::optional<SectionVector>& guess,
                      const SectionMatrix& jacobian = SectionMatrix()) {
    GaitOptions go;
    go.fixed_point = options_.gait_solver;
    go.fixed_point.initial_guess = guess;
    if (guess && jacobian.size() > 0 && jacobian.allFinite()) {
      go.fixed_point.initial_jacobian = jacobian;
    }
    go.floquet_fd = false;
    go.floquet_exact = true;
    Candidate c;
    if (guess) {
      c.gait = SolveGait(*map_, go);
    } else {
      // Cold: the gait finder's walk from the default start. Its homotopy is left out here:
      // most of the box has no gait, and a homotopy that ends at the controller singularity
      // costs seconds (stiff steps as thetadot_H -> 0), so a global search would spend its
      // time proving absences; the warm starts from the cache reach the gaits connected to
      // the solved ones, and `gaitcont gait` (with the homotopy) finds the optimum's gait.
      GaitFinderOptions fo;
      fo.gait = go;
      fo.homotopy = false;
      fo.multistart = false;
      c.gait = FindGait(*map_, fo);
    }
    ++summary_->gait_solves;
    summary_->map_evaluations += c.gait.fixed_point.map_evaluations;
    if (c.gait.converged) ++summary_->map_evaluations;  // the figures' step
    if (c.gait.floquet_exact) summary_->map_evaluations += c.gait.floquet_exact->map_evaluations;
    c.evaluation = Evaluate(c.gait);
    return c;
  }

  PointEvaluation Evaluate(const GaitResult& g) const {
    PointEvaluation e;
    if (!g.converged) {
      e.note = "no period-1 gait: " + g.fixed_point.message;
      return e;
    }
    const FloquetResult* f = g.floquet();
    if (f == nullptr || !f->ok) {
      e.note = "no multipliers: " + (f != nullptr ? f->message : std::string("not computed"));
      return e;
    }
    const GaitFigures& fig = g.figures;
    if (!(std::isfinite(fig.speed) && fig.speed > 0.0)) {
      e.note = fmt::format("no forward gait: speed = {}", FormatDouble(fig.speed));
      return e;
    }
    if (!std::isfinite(f->max_abs) || (use_monitor_ && !std::isfinite(fig.monitor_min))) {
      e.note = "non-finite multipliers or monitor";
      return e;
    }
    const bool sr = options_.objective == GaitObjective::kSpecificResistance;
    if (sr && !(std::abs(fig.specific_resistance) <= kMaxSpecificResistance)) {
      e.note =
          fmt::format("specific resistance {} beyond {}", FormatDouble(fig.specific_resistance),
                      FormatDouble(kMaxSpecificResistance));
      return e;
    }
    e.defined = true;
    e.objective = ObjectiveOf(options_.objective, g);
    e.constraints.push_back(f->max_abs - (1.0 - options_.margin));
    if (use_monitor_) e.constraints.push_back(min_monitor_ - fig.monitor_min);
    if (sr) {
      e.constraints.push_back(std::abs(fig.speed - options_.target_speed) -
                              options_.speed_tolerance);
    }
    return e;
  }

  // Feasible beats infeasible; among infeasible ones, defined beats undefined and a smaller
  // violation a larger one; among feasible ones the faster wins.
  static bool Better(const Candidate& a, const Candidate& b) {
    const bool fa = IsFeasible(a.evaluation), fb = IsFeasible(b.evaluation);
    if (fa != fb) return fa;
    if (fa) return a.evaluation.objective > b.evaluation.objective;
    if (a.evaluation.defined != b.evaluation.defined) return a.evaluation.defined;
    return a.evaluation.defined && Violation(a.evaluation) < Violation(b.evaluation);
  }

  std::unique_ptr<ReturnMap> map_;
  const GaitOptimizationOptions& options_;
  GaitOptimizationSummary* summary_;
  FixedPointCache cache_;
  double min_monitor_;  // the bound on the monitor's stance minimum (-inf: none)
  bool use_monitor_;
  std::string monitor_;
  std::vector<double> start_x_;
  std::optional<Solved> start_;
  std::optional<Solved> best_;
  std::vector<double> best_x_;
};

// Below every feasible objective: speed > 0, 1 - max|mu| >= margin >= 0, and -specific
// resistance >= -kMaxSpecificResistance.
double InfeasibleValue(GaitObjective objective) {
  switch (objective) {
    case GaitObjective::kSpeed:
      return kInfeasibleSpeed;
    case GaitObjective::kStabilityMargin:
      return -1.0;
    case GaitObjective::kSpecificResistance:
      return -2.0 * kMaxSpecificResistance;
  }
  return kInfeasibleSpeed;
}

}  // namespace

void CheckParameterNames(const ReturnMap& map, const std::vector<std::string>& names,
                         std::string_view field) {
  const std::vector<ParameterInfo> infos = map.parameter_info();
  for (const auto& name : names) {
    if (FindInfo(infos, name) == nullptr) {
      throw std::invalid_argument(
          fmt::format("{}: '{}' is not a numeric parameter of model {}: one of {}", field, name,
                      map.model_name(), KnownNames(infos)));
    }
  }
}

void CheckVariables(const ReturnMap& map, const std::vector<OptimizationVariable>& variables,
                    std::string_view field) {
  if (variables.empty()) {
    throw std::invalid_argument(fmt::format("{}: at least one variable is required", field));
  }
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const auto& v = variables[i];
    CheckParameterNames(map, {v.name}, field);
    for (std::size_t j = 0; j < i; ++j) {
      if (variables[j].name == v.name) {
        throw std::invalid_argument(fmt::format("{}: '{}' is named twice", field, v.name));
      }
    }
    if (!(std::isfinite(v.lower) && std::isfinite(v.upper) && v.lower < v.upper)) {
      throw std::invalid_argument(
          fmt::format("{}: bounds of {} [{}, {}] are not allowed: finite, with lower < upper",
                      field, v.name, FormatDouble(v.lower), FormatDouble(v.upper)));
    }
    // Each bound with the other parameters as they are: the model's own validation (which
    // knows coupled ranges such as R < a + b) decides.
    for (const auto& [which, value] : {std::pair{"lower", v.lower}, std::pair{"upper", v.upper}}) {
      std::unique_ptr<ReturnMap> probe = map.Clone();
      try {
        probe->SetParameter(v.name, value);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(fmt::format("{}: the {} bound of {} is not admissible: {}",
                                                field, which, v.name, e.what()));
      }
    }
  }
}

GaitOptimizationSummary OptimizeGait(const ReturnMap& map,
                                     const GaitOptimizationOptions& options_given) {
  std::string why;
  if (!options_given.IsValid(&why)) throw std::invalid_argument(why);
  // The model's defaults for what the options leave unset.
  GaitOptimizationOptions options = options_given;
  if (options.variables.empty()) options.variables = ResolveVariables(map, {}, {});
  if (!options.min_monitor) options.min_monitor = map.monitor().threshold;
  CheckVariables(map, options.variables);
  const Clock::time_point t0 = Clock::now();

  GaitOptimizationSummary s;
  s.model = std::string(map.model_name());
  s.objective = options.objective;
  s.target_speed = options.target_speed;
  s.speed_tolerance = options.speed_tolerance;
  s.variables = options.variables;
  for (const auto& v : options.variables) {
    const auto infos = map.parameter_info();
    const ParameterInfo* info = FindInfo(infos, v.name);
    s.units.push_back(info != nullptr && info->unit != "-" ? info->unit : "");
  }
  s.margin = options.margin;
  s.monitor = std::string(map.monitor().name);
  s.monitor_symbol = std::string(map.monitor().symbol);
  s.monitor_unit = std::string(map.monitor().unit);
  s.min_monitor = *options.min_monitor;
  s.seed = options.optimizer.seed;
  for (const auto& v : options.variables) {
    if (v.name == "phi") {
      s.notes.push_back("phi is optimised: the specific resistance tan(phi) is not held fixed");
    }
  }

  GaitEvaluator evaluator(map, options, &s);

  // The start: the map's own values, solved for the report (and the first warm start).
  std::vector<double> start, clamped;
  for (const auto& v : options.variables) {
    const double value = map.GetParameter(v.name);
    start.push_back(value);
    clamped.push_back(std::clamp(value, v.lower, v.upper));
  }
  s.start = start;
  s.start_clamped = start != clamped;
  {
    GaitEvaluator::Solved at_start = evaluator.Solve(start);
    s.start_gait = at_start.gait;
    s.start_feasible = IsFeasible(at_start.evaluation);
    if (!s.start_clamped) evaluator.set_start(start, at_start);
  }
  if (s.start_clamped) {
    s.notes.push_back(fmt::format("the start {} lies outside the bounds; the search began at {}",
                                  PointText(options.variables, start),
                                  PointText(options.variables, clamped)));
  }

  OptimizationProblem problem;
  problem.variables = options.variables;
  problem.start = clamped;
  problem.constraint_names = evaluator.ConstraintNames();
  problem.infeasible_value = InfeasibleValue(options.objective);
  problem.evaluate = [&evaluator](const std::vector<double>& x) { return evaluator(x); };
  s.optimizer = Maximize(problem, options.optimizer);

  s.feasible_found = s.optimizer.feasible_found;
  if (s.feasible_found) {
    s.optimum = s.optimizer.best_x;
    if (evaluator.best() && evaluator.best_x() == s.optimum) {
      s.gait = evaluator.best()->gait;
    } else {
      // Both sides apply the same rule to the same sequence, so this is not expected; solve
      // again rather than report a gait from elsewhere.
      s.gait = evaluator.Solve(s.optimum).gait;
    }
    s.speed = s.gait.figures.speed;
    s.objective_value = options.objective == GaitObjective::kSpecificResistance
                            ? s.gait.figures.specific_resistance
                            : ObjectiveOf(options.objective, s.gait);
  }
  s.termination = s.optimizer.termination;
  s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (s.feasible_found) {
    std::string what;
    switch (options.objective) {
      case GaitObjective::kSpeed:
        what = fmt::format("v = {:.9f} m/s", s.speed);
        break;
      case GaitObjective::kStabilityMargin:
        what = fmt::format("1 - max |multiplier| = {:.9f} (v = {:.9f} m/s)", s.objective_value,
                           s.speed);
        break;
      case GaitObjective::kSpecificResistance:
        what = fmt::format("specific resistance {:.9f} at v = {:.9f} m/s (target {} +- {})",
                           s.objective_value, s.speed, FormatDouble(s.target_speed),
                           FormatDouble(s.speed_tolerance));
        break;
    }
    s.message =
        fmt::format("{} {} at {} (max |multiplier| {:.6f} <= {:.6f}, min {} {:.6f} >= {}); {}",
                    ObjectiveTitle(options.objective), what, PointText(s.variables, s.optimum),
                    s.gait.max_multiplier_abs(), 1.0 - s.margin, map.monitor().symbol,
                    s.gait.figures.monitor_min, FormatDouble(s.min_monitor), s.optimizer.message);
    for (const auto& b : s.OnBounds()) {
      s.notes.push_back(b + ": the optimum may lie beyond it; widen --bounds if the model allows");
    }
  } else {
    s.message =
        fmt::format("no stable gait{} found within the bounds: {}",
                    options.objective == GaitObjective::kSpecificResistance
                        ? fmt::format(" at v = {} +- {} m/s", FormatDouble(options.target_speed),
                                      FormatDouble(options.speed_tolerance))
                        : std::string(),
                    s.optimizer.message);
  }
  return s;
}

}  // namespace gaitcont
