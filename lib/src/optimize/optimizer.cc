// This file is longer than 500 lines: the NLopt driver (one Run shared by the penalised and
// the native-constraint phases, their C callbacks and the phase loop) reads as one unit.
#include "gaitcont/optimize/optimizer.h"

#include "gaitcont/common/demand.h"
#include "gaitcont/common/interrupt.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <optional>
#include <stdexcept>
#include <utility>

namespace gaitcont {

namespace {

using Clock = std::chrono::steady_clock;

// Penalty of the bound-only algorithms (optimizer.h): a constraint violation counts at most
// this much, and a point where f is undefined ranks kUndefinedPenalty below the base, below
// every defined infeasible point.
constexpr double kViolationCap = 1.0;
constexpr double kUndefinedPenalty = 2.0;
// Trust radius at which MLSL's inner COBYLA searches stop (fraction of the bound width):
// coarse, since they only rank basins; the polish refines the best one to `xtol`.
constexpr double kMlslLocalXtol = 1e-3;
// Evaluations of one MLSL inner search.
constexpr int kMlslLocalEvaluations = 60;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

std::string ResultName(nlopt::result r) {
  const char* s = nlopt_result_to_string(static_cast<nlopt_result>(r));
  return s != nullptr ? s : fmt::format("NLOPT_RESULT_{}", static_cast<int>(r));
}

std::string AlgorithmName(nlopt::algorithm a) {
  const char* s = nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a));
  return s != nullptr ? s : "unknown";
}

double Violation(const PointEvaluation& e) {
  double v = 0.0;
  for (double c : e.constraints) v += std::max(0.0, c);
  return v;
}

bool Feasible(const PointEvaluation& e) {
  if (!e.defined) return false;
  for (double c : e.constraints) {
    if (!(c <= 0.0)) return false;
  }
  return true;
}

// State shared by the NLopt callbacks of one run.
class Run {
 public:
  Run(const OptimizationProblem& problem, const OptimizerOptions& options,
      OptimizerSummary* summary)
      : problem_(problem), options_(options), summary_(summary), start_time_(Clock::now()) {}

  int n() const { return static_cast<int>(problem_.variables.size()); }
  int m() const { return static_cast<int>(problem_.constraint_names.size()); }

  std::vector<double> ToX(const double* u) const {
    std::vector<double> x(n());
    for (int i = 0; i < n(); ++i) {
      const auto& v = problem_.variables[i];
      // NLopt keeps to [0, 1]; the clamp guards the last ulp of the affine map.
      x[i] =
          std::clamp(v.lower + std::clamp(u[i], 0.0, 1.0) * (v.upper - v.lower), v.lower, v.upper);
    }
    return x;
  }
  std::vector<double> ToU(const std::vector<double>& x) const {
    std::vector<double> u(n());
    for (int i = 0; i < n(); ++i) {
      const auto& v = problem_.variables[i];
      u[i] = std::clamp((x[i] - v.lower) / (v.upper - v.lower), 0.0, 1.0);
    }
    return u;
  }

  // Evaluates at u unless u is the point just evaluated (NLopt asks for the objective and the
  // constraints in separate calls at the same point). May throw what the evaluator throws.
  // `exact_x` (optional) is the point itself when the caller has it (the start), so that the
  // evaluator sees it bit for bit rather than through the scaling and back.
  const PointEvaluation& EvaluateAt(const double* u, const std::vector<double>* exact_x = nullptr) {
    // Ctrl-C / KeyboardInterrupt (common/interrupt.h): the callbacks turn this into NLopt's
    // forced stop, so the run ends at once rather than spending its budget on failed gaits.
    if (InterruptRequested()) throw std::runtime_error("interrupted");
    if (have_last_ && std::equal(last_u_.begin(), last_u_.end(), u)) {
      ++summary_->repeated_points;
      return last_;
    }
    const std::vector<double> x = exact_x != nullptr ? *exact_x : ToX(u);
    have_last_ = false;
    PointEvaluation e = problem_.evaluate(x);
    if (e.defined) {
      GAITCONT_DEMAND(static_cast<int>(e.constraints.size()) == m(),
                      fmt::format("the evaluator returned {} constraint values, the problem "
                                  "declares {}",
                                  e.constraints.size(), m()));
      bool finite = std::isfinite(e.objective);
      for (double c : e.constraints) finite = finite && std::isfinite(c);
      if (!finite) {
        // Never hand NaN or infinity to NLopt: a non-finite value is no value.
        e.defined = false;
        e.note = "the evaluator returned a non-finite value";
      }
    }
    if (!e.defined) e.constraints.assign(m(), kUndefinedConstraintValue);
    last_u_.assign(u, u + n());
    last_ = std::move(e);
    have_last_ = true;
    Record(x, last_);
    return last_;
  }

  // The value maximised by the bound-only algorithms.
  double Penalised(const PointEvaluation& e) const {
    if (!e.defined) return problem_.infeasible_value - kUndefinedPenalty;
    if (Feasible(e)) return e.objective;
    return problem_.infeasible_value - std::min(Violation(e), kViolationCap);
  }
  // The objective NLopt sees with native constraints (its constraints are those of `e`).
  double Native(const PointEvaluation& e) const {
    return e.defined ? e.objective : problem_.infeasible_value - kUndefinedPenalty;
  }

  // Called by the callbacks when the evaluator threw: stop NLopt, keep the message.
  void Fail(std::string message) {
    if (!error_) error_ = std::move(message);
    if (current_ != nullptr) current_->force_stop();
  }

  const std::optional<std::string>& error() const { return error_; }
  void set_current(nlopt::opt* opt, std::string phase) {
    current_ = opt;
    phase_ = std::move(phase);
    phase_evaluations_ = 0;
  }
  long phase_evaluations() const { return phase_evaluations_; }
  double elapsed() const { return Seconds(start_time_); }
  // The best point by the penalised value (feasible or not): where the polish starts when no
  // feasible point was found.
  const std::vector<double>& best_penalised_u() const { return best_penalised_u_; }

 private:
  void Record(const std::vector<double>& x, const PointEvaluation& e) {
    const long index = summary_->evaluations++;
    ++phase_evaluations_;
    const bool feasible = Feasible(e);
    if (!e.defined) ++summary_->undefined_evaluations;
    if (feasible) {
      ++summary_->feasible_evaluations;
      if (!summary_->feasible_found || e.objective > summary_->best_objective) {
        summary_->feasible_found = true;
        summary_->best_x = x;
        summary_->best_objective = e.objective;
        summary_->best_constraints = e.constraints;
        summary_->best_evaluation = index;
      }
    }
    const double p = Penalised(e);
    if (best_penalised_u_.empty() || p > best_penalised_) {
      best_penalised_ = p;
      best_penalised_u_ = last_u_;
    }
    if (options_.progress) {
      OptimizerProgress progress;
      progress.phase = phase_;
      progress.evaluations = summary_->evaluations;
      progress.feasible_found = summary_->feasible_found;
      progress.best_objective = summary_->best_objective;
      progress.x = x;
      progress.feasible = feasible;
      options_.progress(progress);
    }
  }

  const OptimizationProblem& problem_;
  const OptimizerOptions& options_;
  OptimizerSummary* summary_;
  Clock::time_point start_time_;
  nlopt::opt* current_ = nullptr;
  std::string phase_ = "start";
  long phase_evaluations_ = 0;
  std::optional<std::string> error_;
  std::vector<double> last_u_;
  PointEvaluation last_;
  bool have_last_ = false;
  std::vector<double> best_penalised_u_;
  double best_penalised_ = 0.0;
};

std::string Describe(const std::exception_ptr& p) {
  try {
    std::rethrow_exception(p);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

// NLopt callbacks (minimisation of the negated value). Nothing is thrown across them: an
// exception from the evaluator stops the run and is reported.
double PenalisedCallback(unsigned /*n*/, const double* u, double* /*grad*/, void* data) {
  Run* run = static_cast<Run*>(data);
  try {
    return -run->Penalised(run->EvaluateAt(u));
  } catch (...) {
    run->Fail(Describe(std::current_exception()));
    return 0.0;  // ignored: NLopt stops
  }
}

double NativeObjectiveCallback(unsigned /*n*/, const double* u, double* /*grad*/, void* data) {
  Run* run = static_cast<Run*>(data);
  try {
    return -run->Native(run->EvaluateAt(u));
  } catch (...) {
    run->Fail(Describe(std::current_exception()));
    return 0.0;
  }
}

void NativeConstraintsCallback(unsigned m, double* result, unsigned /*n*/, const double* u,
                               double* /*grad*/, void* data) {
  Run* run = static_cast<Run*>(data);
  try {
    const PointEvaluation& e = run->EvaluateAt(u);
    for (unsigned i = 0; i < m; ++i) result[i] = e.constraints[i];
  } catch (...) {
    run->Fail(Describe(std::current_exception()));
    for (unsigned i = 0; i < m; ++i) result[i] = kUndefinedConstraintValue;
  }
}

struct PhaseSpec {
  std::string name;
  nlopt::algorithm algorithm = nlopt::LN_COBYLA;
  bool native_constraints = false;
  int max_evaluations = 0;
  double initial_step = 0.0;  // 0: NLopt's choice (global algorithms)
};

// How one phase ended, in summary terms.
struct PhaseOutcome {
  OptimizerTermination termination = OptimizerTermination::kConverged;
  std::string detail;  // for failures
};

PhaseOutcome RunPhase(Run& run, const OptimizerOptions& options, const PhaseSpec& spec,
                      std::vector<double>* u, OptimizerSummary* summary) {
  const unsigned n = static_cast<unsigned>(run.n());
  const Clock::time_point t0 = Clock::now();
  nlopt::opt opt(spec.algorithm, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_xtol_abs(std::vector<double>(n, options.xtol));
  opt.set_maxeval(spec.max_evaluations);
  if (options.max_seconds > 0) {
    // At least a millisecond: 0 would mean "no limit" to NLopt.
    opt.set_maxtime(std::max(1e-3, options.max_seconds - run.elapsed()));
  }
  if (spec.initial_step > 0) opt.set_initial_step(std::vector<double>(n, spec.initial_step));
  if (spec.algorithm == nlopt::G_MLSL_LDS) {
    nlopt::opt local(nlopt::LN_COBYLA, n);
    local.set_xtol_abs(std::vector<double>(n, kMlslLocalXtol));
    local.set_maxeval(kMlslLocalEvaluations);
    opt.set_local_optimizer(local);
  }
  if (spec.native_constraints) {
    opt.set_min_objective(NativeObjectiveCallback, &run);
    if (run.m() > 0) {
      opt.add_inequality_mconstraint(NativeConstraintsCallback, &run,
                                     std::vector<double>(static_cast<std::size_t>(run.m()), 0.0));
    }
  } else {
    opt.set_min_objective(PenalisedCallback, &run);
  }
  nlopt::srand(options.seed);
  run.set_current(&opt, spec.name);

  OptimizerPhase phase;
  phase.name = spec.name;
  phase.nlopt_algorithm = AlgorithmName(spec.algorithm);
  PhaseOutcome outcome;
  double f = 0.0;
  try {
    const nlopt::result r = opt.optimize(*u, f);
    phase.nlopt_result = ResultName(r);
    if (r == nlopt::MAXEVAL_REACHED) {
      outcome.termination = OptimizerTermination::kMaxEvaluations;
    } else if (r == nlopt::MAXTIME_REACHED) {
      outcome.termination = OptimizerTermination::kMaxTime;
    } else {
      outcome.termination = OptimizerTermination::kConverged;
    }
  } catch (const nlopt::forced_stop&) {
    phase.nlopt_result = ResultName(nlopt::FORCED_STOP);
    outcome.termination =
        run.error() ? OptimizerTermination::kEvaluationError : OptimizerTermination::kFailure;
    outcome.detail = run.error() ? *run.error() : "NLopt was stopped";
  } catch (const nlopt::roundoff_limited&) {
    phase.nlopt_result = ResultName(nlopt::ROUNDOFF_LIMITED);
    outcome.termination = OptimizerTermination::kRoundoffLimited;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    // NLOPT_FAILURE (std::runtime_error) or NLOPT_INVALID_ARGS (std::invalid_argument):
    // reported, not thrown, since a run may already hold a good point.
    phase.nlopt_result = ResultName(opt.last_optimize_result());
    outcome.termination = OptimizerTermination::kFailure;
    outcome.detail = e.what();
  }
  phase.evaluations = run.phase_evaluations();
  run.set_current(nullptr, spec.name);
  phase.seconds = Seconds(t0);
  summary->phases.push_back(std::move(phase));
  return outcome;
}

std::string Join(const std::vector<double>& x, const std::vector<OptimizationVariable>& vars) {
  std::string s;
  for (std::size_t i = 0; i < x.size() && i < vars.size(); ++i) {
    if (i > 0) s += ", ";
    s += fmt::format("{} = {:.10g}", vars[i].name, x[i]);
  }
  return s;
}

}  // namespace

std::string_view ToString(OptimizationAlgorithm a) {
  switch (a) {
    case OptimizationAlgorithm::kCobyla:
      return "cobyla";
    case OptimizationAlgorithm::kDirectL:
      return "direct-l";
    case OptimizationAlgorithm::kMlsl:
      return "mlsl";
    case OptimizationAlgorithm::kIsres:
      return "isres";
  }
  return "unknown";
}

OptimizationAlgorithm OptimizationAlgorithmFromString(std::string_view name) {
  for (auto a : {OptimizationAlgorithm::kCobyla, OptimizationAlgorithm::kDirectL,
                 OptimizationAlgorithm::kMlsl, OptimizationAlgorithm::kIsres}) {
    if (name == ToString(a)) return a;
  }
  throw std::invalid_argument(
      fmt::format("algorithm '{}' is not allowed: one of cobyla, direct-l, mlsl, isres", name));
}

bool IsGlobal(OptimizationAlgorithm a) { return a != OptimizationAlgorithm::kCobyla; }

std::string_view ToString(OptimizerTermination t) {
  switch (t) {
    case OptimizerTermination::kConverged:
      return "converged";
    case OptimizerTermination::kMaxEvaluations:
      return "max_evaluations";
    case OptimizerTermination::kMaxTime:
      return "max_time";
    case OptimizerTermination::kRoundoffLimited:
      return "roundoff_limited";
    case OptimizerTermination::kNoFeasiblePoint:
      return "no_feasible_point";
    case OptimizerTermination::kEvaluationError:
      return "evaluation_error";
    case OptimizerTermination::kFailure:
      return "failure";
  }
  return "unknown";
}

bool OptimizerOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (max_global_evaluations < 1 || max_global_evaluations > 10000000)
    return fail(fmt::format("max_global_evaluations = {} is out of range: allowed 1..10000000",
                            max_global_evaluations));
  if (max_local_evaluations < 1 || max_local_evaluations > 10000000)
    return fail(fmt::format("max_local_evaluations = {} is out of range: allowed 1..10000000",
                            max_local_evaluations));
  if (!(xtol > 0 && xtol < 1))
    return fail(fmt::format("xtol = {} is out of range: allowed 0 < xtol < 1", xtol));
  if (!(initial_step > 0 && initial_step <= 1))
    return fail(
        fmt::format("initial_step = {} is out of range: allowed 0 < step <= 1", initial_step));
  if (!(polish_initial_step > 0 && polish_initial_step <= 1))
    return fail(fmt::format("polish_initial_step = {} is out of range: allowed 0 < step <= 1",
                            polish_initial_step));
  if (!(max_seconds >= 0 && std::isfinite(max_seconds)))
    return fail(
        fmt::format("max_seconds = {} is out of range: allowed >= 0 (0: no limit)", max_seconds));
  return true;
}

OptimizerSummary Maximize(const OptimizationProblem& problem, const OptimizerOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("optimizer options: " + why);
  const auto& vars = problem.variables;
  if (vars.empty()) throw std::invalid_argument("variables: at least one variable is required");
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const auto& v = vars[i];
    if (!(std::isfinite(v.lower) && std::isfinite(v.upper) && v.lower < v.upper)) {
      throw std::invalid_argument(
          fmt::format("bounds of {}: [{}, {}] is not allowed: finite, with lower < upper", v.name,
                      v.lower, v.upper));
    }
  }
  if (!problem.evaluate) throw std::invalid_argument("evaluate: no evaluator given");
  if (!std::isfinite(problem.infeasible_value))
    throw std::invalid_argument("infeasible_value must be finite");
  std::vector<double> start = problem.start;
  if (start.empty()) {
    for (const auto& v : vars) start.push_back(0.5 * (v.lower + v.upper));
  }
  if (start.size() != vars.size()) {
    throw std::invalid_argument(
        fmt::format("start: {} values given for {} variables", start.size(), vars.size()));
  }
  for (std::size_t i = 0; i < vars.size(); ++i) {
    if (!(start[i] >= vars[i].lower && start[i] <= vars[i].upper)) {
      throw std::invalid_argument(fmt::format("start: {} = {} is outside its bounds [{}, {}]",
                                              vars[i].name, start[i], vars[i].lower,
                                              vars[i].upper));
    }
  }

  OptimizerSummary s;
  s.algorithm = options.algorithm;
  s.variables = vars;
  s.start = start;
  Run run(problem, options, &s);

  // Every algorithm evaluates the start first (it is cobyla's first point anyway).
  std::vector<double> u = run.ToU(start);
  PhaseOutcome outcome;
  try {
    (void)run.EvaluateAt(u.data(), &start);
  } catch (...) {
    outcome.termination = OptimizerTermination::kEvaluationError;
    outcome.detail = Describe(std::current_exception());
  }

  if (outcome.termination != OptimizerTermination::kEvaluationError) {
    PhaseSpec main;
    main.name = std::string(ToString(options.algorithm));
    switch (options.algorithm) {
      case OptimizationAlgorithm::kCobyla:
        main.algorithm = nlopt::LN_COBYLA;
        main.native_constraints = true;
        main.max_evaluations = options.max_local_evaluations;
        main.initial_step = options.initial_step;
        break;
      case OptimizationAlgorithm::kDirectL:
        main.algorithm = nlopt::GN_DIRECT_L;
        main.max_evaluations = options.max_global_evaluations;
        break;
      case OptimizationAlgorithm::kMlsl:
        main.algorithm = nlopt::G_MLSL_LDS;
        main.max_evaluations = options.max_global_evaluations;
        break;
      case OptimizationAlgorithm::kIsres:
        main.algorithm = nlopt::GN_ISRES;
        main.native_constraints = true;
        main.max_evaluations = options.max_global_evaluations;
        break;
    }
    outcome = RunPhase(run, options, main, &u, &s);

    const bool stopped = outcome.termination == OptimizerTermination::kEvaluationError ||
                         outcome.termination == OptimizerTermination::kMaxTime;
    if (IsGlobal(options.algorithm) && options.polish && !stopped) {
      std::vector<double> u0 = s.feasible_found ? run.ToU(s.best_x) : run.best_penalised_u();
      PhaseSpec polish;
      polish.name = "polish";
      polish.algorithm = nlopt::LN_COBYLA;
      polish.native_constraints = true;
      polish.max_evaluations = options.max_local_evaluations;
      polish.initial_step = options.polish_initial_step;
      const PhaseOutcome p = RunPhase(run, options, polish, &u0, &s);
      // A failure of the polish does not undo the global phase's result.
      outcome = p;
    }
  }
  s.seconds = run.elapsed();

  const std::string last = s.phases.empty() ? "start" : s.phases.back().name;
  const std::string nlopt_result = s.phases.empty() ? "" : s.phases.back().nlopt_result;
  s.termination = outcome.termination;
  if (outcome.termination == OptimizerTermination::kEvaluationError) {
    s.message = fmt::format("the evaluation failed in phase {} after {} evaluations: {}", last,
                            s.evaluations, outcome.detail);
  } else if (!s.feasible_found) {
    s.termination = OptimizerTermination::kNoFeasiblePoint;
    s.message = fmt::format(
        "none of the {} evaluated points was feasible ({} without a value); the last phase, "
        "{}, ended with {}",
        s.evaluations, s.undefined_evaluations, last, nlopt_result);
  } else {
    std::string why_stop;
    switch (outcome.termination) {
      case OptimizerTermination::kConverged:
        why_stop = fmt::format("a step below xtol = {:.1e} of the bound widths", options.xtol);
        if (nlopt_result != "XTOL_REACHED") why_stop = nlopt_result;
        break;
      case OptimizerTermination::kMaxEvaluations:
        why_stop =
            fmt::format("the evaluation limit of the phase ({})", s.phases.back().evaluations);
        break;
      case OptimizerTermination::kMaxTime:
        why_stop = fmt::format("the time limit ({:.3g} s used of {:.3g} s)", s.seconds,
                               options.max_seconds);
        break;
      case OptimizerTermination::kRoundoffLimited:
        why_stop = "round-off limited progress";
        break;
      case OptimizerTermination::kFailure:
        why_stop = "an NLopt failure: " + outcome.detail;
        break;
      default:
        why_stop = nlopt_result;
        break;
    }
    s.message = fmt::format("best objective {:.12g} at {} (evaluation {} of {}); {} stopped on {}",
                            s.best_objective, Join(s.best_x, vars), s.best_evaluation + 1,
                            s.evaluations, last, why_stop);
  }
  return s;
}

std::string OptimizerSummary::BriefReport() const {
  return fmt::format("{}: {} ({} evaluations, {} feasible, {:.3f} s): {}", ToString(algorithm),
                     ToString(termination), evaluations, feasible_evaluations, seconds, message);
}

std::string OptimizerSummary::FullReport() const {
  std::string out = fmt::format("Optimizer: {}\n  termination  {}\n  message      {}\n",
                                ToString(algorithm), ToString(termination), message);
  for (const auto& p : phases) {
    out += fmt::format("  phase {:<9} NLopt {:<12} {:>6} evaluations  {:.3f} s  -> {}\n", p.name,
                       p.nlopt_algorithm, p.evaluations, p.seconds, p.nlopt_result);
  }
  out += fmt::format(
      "  evaluations  {} ({} feasible, {} undefined, {} repeated calls served from memory)\n",
      evaluations, feasible_evaluations, undefined_evaluations, repeated_points);
  out += fmt::format("  start        {}\n", Join(start, variables));
  if (feasible_found) {
    out += fmt::format("  best         {}  objective {:.12g}\n", Join(best_x, variables),
                       best_objective);
  } else {
    out += "  best         (no feasible point)\n";
  }
  out += fmt::format("  time         {:.3f} s\n", seconds);
  return out;
}

}  // namespace gaitcont
