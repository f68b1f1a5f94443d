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

#include "gaitcont/optimize/fixed_point_cache.h"

namespace gaitcont {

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

// The gait optimiser's evaluator: parameters -> gait -> speed and constraints.
class GaitEvaluator {
 public:
  GaitEvaluator(const ReturnMap& map, const GaitOptimizationOptions& options,
                GaitOptimizationSummary* summary)
      : map_(map.Clone()),
        options_(options),
        summary_(summary),
        cache_(options.cache_size),
        use_monitor_(std::isfinite(options.min_thetaH_dot)) {}

  std::vector<std::string> ConstraintNames() const {
    std::vector<std::string> names = {"stability_margin"};
    if (use_monitor_) names.push_back("min_thetaH_dot");
    return names;
  }

  struct Solved {
    PointEvaluation evaluation;
    GaitResult gait;
  };

  // Solves the gait at x (the variables' values) and evaluates the constraints.
  Solved Solve(const std::vector<double>& x) {
    Solved out;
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
      Candidate warm = SolveFrom(near->z);
      ++summary_->warm_starts;
      if (!warm.gait.converged) ++summary_->warm_start_failures;
      best = std::move(warm);
    }
    if (!best || (options_.cold_retry && !IsFeasible(best->evaluation))) {
      Candidate cold = SolveFrom(std::nullopt);
      ++summary_->cold_starts;
      if (!best || Better(cold, *best)) best = std::move(cold);
    }
    if (best->gait.converged) cache_.Insert(u, best->gait.fixed_point.z);
    out.evaluation = std::move(best->evaluation);
    out.gait = std::move(best->gait);
    return out;
  }

  // The callback of Maximize: also keeps the gait of the best feasible point, by the rule
  // Maximize uses (the first of the largest objectives among feasible points).
  PointEvaluation operator()(const std::vector<double>& x) {
    Solved s;
    if (start_ && x == start_x_) {
      s = *start_;  // the start, solved already for the report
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

  Candidate SolveFrom(const std::optional<SectionVector>& guess) {
    GaitOptions go;
    go.fixed_point = options_.gait_solver;
    go.fixed_point.initial_guess = guess;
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
    if (!std::isfinite(f->max_abs) || (use_monitor_ && !std::isfinite(fig.thetaH_dot_min))) {
      e.note = "non-finite multipliers or monitor";
      return e;
    }
    e.defined = true;
    e.objective = fig.speed;
    e.constraints.push_back(f->max_abs - (1.0 - options_.margin));
    if (use_monitor_) e.constraints.push_back(options_.min_thetaH_dot - fig.thetaH_dot_min);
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
  bool use_monitor_;
  std::vector<double> start_x_;
  std::optional<Solved> start_;
  std::optional<Solved> best_;
  std::vector<double> best_x_;
};

std::string PointText(const std::vector<OptimizationVariable>& vars, const std::vector<double>& x) {
  std::string s;
  for (std::size_t i = 0; i < vars.size() && i < x.size(); ++i) {
    s += fmt::format("{}{} = {:.10g}", i > 0 ? ", " : "", vars[i].name, x[i]);
  }
  return s;
}

std::string MultipliersLine(const GaitResult& g) {
  const FloquetResult* f = g.floquet();
  if (f == nullptr || !f->ok) return "(not available)";
  std::string s;
  for (const auto& m : f->multipliers) {
    s += (s.empty() ? "" : ", ") +
         (m.im == 0.0 ? fmt::format("{:+.6f}", m.re) : fmt::format("{:+.6f}{:+.6f}i", m.re, m.im));
  }
  return s;
}

}  // namespace

std::vector<OptimizationVariable> GaitOptimizationOptions::DefaultVariables() {
  return {{"psi", -0.3, 0.3}, {"R", 0.0, 0.5}};
}

FixedPointOptions GaitOptimizationOptions::DefaultGaitSolver() {
  FixedPointOptions o;
  o.solver = FixedPointSolverType::kNewton;
  o.jacobian = JacobianMethod::kFiniteDifference;
  return o;
}

bool GaitOptimizationOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (variables.empty()) return fail("variables: at least one variable is required");
  if (!(margin >= 0.0 && margin < 1.0))
    return fail(
        fmt::format("margin = {} is out of range: allowed 0 <= margin < 1", FormatDouble(margin)));
  if (std::isnan(min_thetaH_dot) || min_thetaH_dot == std::numeric_limits<double>::infinity())
    return fail(fmt::format(
        "min_thetaH_dot = {} is out of range: allowed a finite number (or -inf: no constraint)",
        FormatDouble(min_thetaH_dot)));
  if (cache_size < 1 || cache_size > 100000)
    return fail(fmt::format("cache_size = {} is out of range: allowed 1..100000", cache_size));
  std::string inner;
  if (!optimizer.IsValid(&inner)) return fail("optimizer." + inner);
  if (!gait_solver.IsValid(&inner)) return fail("gait_solver." + inner);
  return true;
}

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

std::vector<OptimizationVariable> ResolveVariables(const std::vector<std::string>& names,
                                                   const std::vector<OptimizationVariable>& bounds,
                                                   std::string_view bounds_field) {
  for (const auto& b : bounds) {
    if (std::find(names.begin(), names.end(), b.name) == names.end()) {
      throw std::invalid_argument(fmt::format("{}: '{}' is not among the optimised variables ({})",
                                              bounds_field, b.name, fmt::join(names, ", ")));
    }
  }
  const auto defaults = GaitOptimizationOptions::DefaultVariables();
  std::vector<OptimizationVariable> vars;
  for (const auto& name : names) {
    auto given = std::find_if(bounds.begin(), bounds.end(),
                              [&](const OptimizationVariable& b) { return b.name == name; });
    if (given != bounds.end()) {
      vars.push_back(*given);
      continue;
    }
    auto def = std::find_if(defaults.begin(), defaults.end(),
                            [&](const OptimizationVariable& b) { return b.name == name; });
    if (def == defaults.end()) {
      throw std::invalid_argument(fmt::format(
          "{}: no bounds for '{}': give them as {}=LOWER:UPPER (defaults exist only for psi and R)",
          bounds_field, name, name));
    }
    vars.push_back(*def);
  }
  return vars;
}

GaitOptimizationSummary OptimizeGait(const ReturnMap& map, const GaitOptimizationOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(why);
  CheckVariables(map, options.variables);
  const Clock::time_point t0 = Clock::now();

  GaitOptimizationSummary s;
  s.model = std::string(map.model_name());
  s.variables = options.variables;
  s.margin = options.margin;
  s.min_thetaH_dot = options.min_thetaH_dot;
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
  problem.infeasible_value = kInfeasibleSpeed;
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
  }
  s.termination = s.optimizer.termination;
  s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (s.feasible_found) {
    s.message = fmt::format(
        "fastest stable gait v = {:.9f} m/s at {} (max |multiplier| {:.6f} <= {:.6f}, min "
        "thetadot_H {:.6f} >= {}); {}",
        s.speed, PointText(s.variables, s.optimum), s.gait.max_multiplier_abs(), 1.0 - s.margin,
        s.gait.figures.thetaH_dot_min, FormatDouble(s.min_thetaH_dot), s.optimizer.message);
  } else {
    s.message = "no stable gait found within the bounds: " + s.optimizer.message;
  }
  return s;
}

std::string GaitOptimizationSummary::BriefReport() const {
  if (!feasible_found) {
    return fmt::format("optimize {}: {} after {} evaluations ({:.3f} s): {}",
                       ToString(optimizer.algorithm), ToString(termination), optimizer.evaluations,
                       seconds, message);
  }
  return fmt::format("optimize {}: v = {:.9f} m/s at {} ({} evaluations, {:.3f} s, {})",
                     ToString(optimizer.algorithm), speed, PointText(variables, optimum),
                     optimizer.evaluations, seconds, ToString(termination));
}

std::string GaitOptimizationSummary::FullReport() const {
  std::string out = fmt::format("gaitcont optimize — fastest stable gait of model {}\n\n", model);
  out += "Variables and bounds\n";
  for (const auto& v : variables) {
    out +=
        fmt::format("  {:<6} in [{}, {}]\n", v.name, FormatDouble(v.lower), FormatDouble(v.upper));
  }
  out += fmt::format("Constraints\n  a period-1 gait exists, max |multiplier| <= 1 - margin = {}",
                     FormatDouble(1.0 - margin));
  if (std::isfinite(min_thetaH_dot)) {
    out += fmt::format(", min thetadot_H >= {} rad/s", FormatDouble(min_thetaH_dot));
  }
  out += "\n";
  for (const auto& n : notes) out += "Note: " + n + "\n";

  out += "\nStart\n";
  out += fmt::format("  {}\n", PointText(variables, start));
  if (start_gait.converged) {
    out += fmt::format("  speed {:.9f} m/s, max |multiplier| {:.6f}, min thetadot_H {:.6f}{}\n",
                       start_gait.figures.speed, start_gait.max_multiplier_abs(),
                       start_gait.figures.thetaH_dot_min, start_feasible ? "" : " (infeasible)");
  } else {
    out += "  no gait: " + start_gait.fixed_point.message + "\n";
  }

  out += "\nOptimum\n";
  if (feasible_found) {
    for (std::size_t i = 0; i < variables.size(); ++i) {
      out += fmt::format("  {:<6} = {:+.9f}\n", variables[i].name, optimum[i]);
    }
    const GaitFigures& f = gait.figures;
    out += fmt::format("  speed v               = {:.9f} m/s\n", f.speed);
    if (start_gait.converged) {
      out += fmt::format("  gain over the start   = {:+.9f} m/s ({:+.2f} %)\n", gain(),
                         100.0 * gain() / start_gait.figures.speed);
    }
    out += fmt::format("  period T              = {:.9f} s\n", f.period);
    out += fmt::format("  step length dX_g      = {:.9f} m\n", f.step_length);
    out += fmt::format("  specific resistance   = {:.9f}\n", f.specific_resistance);
    out += fmt::format("  min thetadot_H        = {:.9f} rad/s\n", f.thetaH_dot_min);
    out += fmt::format("  max |multiplier|      = {:.9f}\n", gait.max_multiplier_abs());
    out += fmt::format("  multipliers           = {}\n", MultipliersLine(gait));
    std::string z;
    for (int i = 0; i < gait.fixed_point.z.size(); ++i) {
      z += fmt::format("{}{:+.12f}", i > 0 ? ", " : "", gait.fixed_point.z[i]);
    }
    out += fmt::format("  fixed point z*        = ({})\n", z);
  } else {
    out += "  none: no evaluated point had a gait meeting every constraint\n";
  }

  out += "\n" + optimizer.FullReport();
  out += fmt::format(
      "  gait solves  {} ({} warm-started, {} of them failed; {} by walking from the default "
      "start), {} inadmissible points, {} map evaluations\n",
      gait_solves, warm_starts, warm_start_failures, cold_starts, inadmissible_points,
      map_evaluations);
  out += fmt::format("\nVerdict: {}\n", message);
  return out;
}

}  // namespace gaitcont
