// The gait finder's homotopy (continuation/gait_finder.h): reference gaits solved once per
// process, and the fixed point followed from a reference to the target's parameters along a
// path of parameter sets, with what ended a path that did not arrive.
#include "gait_homotopy.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include "gaitcont/common/interrupt.h"
#include "gaitcont/continuation/homotopy_map.h"
#include "gaitcont/continuation/iterated_return_map.h"

namespace gaitcont::internal {

namespace {

std::string Describe(const Values& changing) {
  std::string out;
  for (const auto& [name, value] : changing) {
    out += fmt::format("{}{} = {}", out.empty() ? "" : ", ", name, fmt::format("{:.7g}", value));
  }
  return out;
}

FixedPointOptions ExactSolver(const FixedPointOptions& user) {
  FixedPointOptions o = ContinuationOptions::DefaultStartSolver();
  o.residual_tolerance = user.residual_tolerance;
  o.max_iterations = user.max_iterations;
  return o;
}

// Reference fixed points, solved once per process for each model, reference, integrator and
// tolerance (a scan or a study asks for them thousands of times).
struct ReferenceKey {
  std::string model, reference;
  int method;
  double rtol, atol, max_time, tolerance;
  auto Tie() const { return std::tie(model, reference, method, rtol, atol, max_time, tolerance); }
  bool operator<(const ReferenceKey& o) const { return Tie() < o.Tie(); }
};

// What ended a homotopy leg before lambda = 1 (GaitAttempt::end): a fold passed on the way
// (after which the branch turned back: whatever ends it later lies behind the fold), else
// the outcome at a located physical end.
std::string LegEnd(const BranchSummary& b) {
  if (!b.EventsOf(BranchEventType::kFold).empty()) return "fold";
  if (b.termination == BranchTermination::kPhysicalEnd && !b.events.empty()) {
    return std::string(ToString(b.events.back().outcome));
  }
  return "";
}

// An event message of the homotopy branch without its " at homotopy = <lambda>" (the
// caller names the point in the model's own parameters).
std::string WithoutLambda(std::string message) {
  const std::string tag = fmt::format(" at {} = ", HomotopyReturnMap::kParameter);
  const std::size_t at = message.find(tag);
  if (at == std::string::npos) return message;
  std::size_t stop = at + tag.size();
  while (stop < message.size() && message[stop] != ':' && message[stop] != ' ') ++stop;
  return message.erase(at, stop - at);
}

// Why a homotopy leg did not reach lambda = 1, in the target's parameters.
std::string LegFailure(const HomotopyReturnMap& h, const BranchSummary& b,
                       const std::string& target) {
  if (b.termination == BranchTermination::kStartFailed) return b.message;
  std::string folds;
  for (const BranchEvent* e : b.EventsOf(BranchEventType::kFold)) {
    folds += fmt::format("{}{}", folds.empty() ? "" : "; ", h.DescribeAt(e->parameter));
  }
  const BranchEvent* end = b.events.empty() ? nullptr : &b.events.back();
  std::string where, why;  // where the branch stops, and why
  if (end != nullptr && b.termination == BranchTermination::kPhysicalEnd) {
    where = "ends at " + h.DescribeAt(end->parameter);
    why = WithoutLambda(end->message);
  } else if (b.termination == BranchTermination::kReachedFrom) {
    where = "returns to the start";
  } else {
    where = fmt::format("stops ({})", ToString(b.termination));
    why = WithoutLambda(b.message);
  }
  const std::string then = why.empty() ? where : fmt::format("{}: {}", where, why);
  if (!folds.empty()) {
    return fmt::format(
        "reached a fold at {} before {}: no gait on this branch beyond it (the branch then "
        "turns back and {})",
        folds, target, then);
  }
  return why.empty() ? fmt::format("the branch {} before {}", where, target)
                     : fmt::format("the branch {} before {}: {}", where, target, why);
}

}  // namespace

Values NumericValues(const ReturnMap& map) {
  Values v;
  for (const auto& info : map.parameter_info())
    v.emplace_back(info.name, map.GetParameter(info.name));
  return v;
}

Choices ChoiceValues(const ReturnMap& map) {
  Choices c;
  for (const auto& info : map.choice_info()) c.emplace_back(info.name, map.GetChoice(info.name));
  return c;
}

// The values of `values` for the names of `like` (a reference lists every parameter of the
// model; the target's map may have more, e.g. a decorator's own).
Values Restrict(const Values& values, const Values& like) {
  Values out;
  for (const auto& [name, _] : like) {
    for (const auto& [n, v] : values) {
      if (n == name) out.emplace_back(n, v);
    }
  }
  return out;
}

// A period-1 gait of `map` (||P(z) - z|| small) is not a period-k gait for k > 1.
bool IsLowerPeriod(const ReturnMap& base, const SectionVector& z) {
  const StepRecord r = base.Evaluate(z);
  if (!r.ok()) return false;
  // A period-2 orbit's two points differ by far more than the fixed-point tolerance; 1e-7
  // (in the section's units) leaves five decades to the 1e-12 tolerance of the solve.
  return (r.z_next - z).lpNorm<Eigen::Infinity>() < 1e-7;
}

// The map whose fixed points are the period-k gaits.
std::unique_ptr<ReturnMap> PeriodMap(const ReturnMap& map, int period) {
  if (period == 1) return map.Clone();
  return std::make_unique<IteratedReturnMap>(map.Clone(), period);
}

ReferenceSolve SolveReference(const ReturnMap& target, const ReferenceGait& ref,
                              const FixedPointOptions& user) {
  static std::mutex mutex;
  static std::map<ReferenceKey, ReferenceSolve> cache;
  const IntegratorOptions& io = target.integrator();
  const ReferenceKey key{std::string(target.model_name()),
                         ref.name,
                         static_cast<int>(io.method),
                         io.rtol,
                         io.atol,
                         io.max_time,
                         user.residual_tolerance};
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = cache.find(key);
    // A cached solve counts its evaluations as when it was made: the counts reported do not
    // depend on what the process solved before (a scan's cells on any thread count, Python
    // calls in any order).
    if (it != cache.end()) return it->second;
  }
  ReferenceSolve out;
  auto map = target.Clone();
  try {
    map->SetParameters(ref.values, ref.choices);
  } catch (const std::invalid_argument& e) {
    out.message = fmt::format("the reference {} is not admitted: {}", ref.name, e.what());
    return out;
  }
  FixedPointOptions o = ExactSolver(user);
  o.initial_guess = ref.guess;
  const FixedPointSummary s = FindFixedPoint(*map, o);
  out.map_evaluations = s.map_evaluations;
  out.ok = s.IsSolutionUsable();
  out.z = s.z;
  if (!out.ok) out.message = fmt::format("no gait at the reference {}: {}", ref.name, s.message);
  if (!InterruptRequested()) {
    const std::lock_guard<std::mutex> lock(mutex);
    cache.emplace(key, out);
  }
  return out;
}

ContinuationOptions HomotopyOptions(const SectionVector& z0, const GaitFinderOptions& options) {
  ContinuationOptions o;
  o.parameter = std::string(HomotopyReturnMap::kParameter);
  o.from = 0.0;
  o.to = 1.0;
  o.start = 0.0;
  o.start_solver = ExactSolver(options.gait.fixed_point);
  o.start_solver.initial_guess = z0;
  o.max_points = options.max_homotopy_points;
  o.residual_tolerance = options.gait.fixed_point.residual_tolerance;
  // Steps of up to homotopy_max_step of the path (a tenth by default: a smooth path is
  // crossed in about a dozen points), the first half of that.
  o.max_step = options.homotopy_max_step;
  o.initial_step = 0.5 * options.homotopy_max_step;
  // Folds located to 1e-6 in lambda: named to the digits reported. A physical end only to
  // 1e-4 by default: the steps next to the controller singularity are stiff (tens of
  // milliseconds each), and the seven further bisections would cost more than the whole path.
  o.event_tolerance = 1e-6;
  o.end_tolerance = options.homotopy_end_tolerance;
  o.label = "homotopy";
  return o;
}

// Follows the gait z0 at the parameters `from` (the target's choices) to the target's
// parameters along `waypoints` (each a full parameter set; the last is the target's).
Followed FollowPath(const ReturnMap& target, const Values& from, const SectionVector& z0,
                    const std::vector<Values>& waypoints, const GaitFinderOptions& options) {
  Followed out;
  Values at = from;
  SectionVector z = z0;
  const std::string target_text =
      Describe(HomotopyReturnMap(target.Clone(), from, waypoints.back()).ChangingAt(1.0));
  std::string folds_passed;
  for (const Values& next : waypoints) {
    HomotopyReturnMap h(target.Clone(), at, next);
    const BranchSummary b = ContinueBranch(h, HomotopyOptions(z, options));
    out.map_evaluations += b.map_evaluations + b.jacobian_evaluations;
    if (b.termination != BranchTermination::kReachedTo || b.points.empty() ||
        b.points.back().parameter != 1.0) {
      out.message = LegFailure(h, b, target_text);
      out.end = LegEnd(b);
      return out;
    }
    for (const BranchEvent* e : b.EventsOf(BranchEventType::kFold)) {
      folds_passed +=
          fmt::format("{}{}", folds_passed.empty() ? "" : "; ", h.DescribeAt(e->parameter));
    }
    z = b.points.back().z;
    at = next;
  }
  out.ok = true;
  out.z = z;
  out.message =
      folds_passed.empty() ? "no fold on the way" : fmt::format("passed folds at {}", folds_passed);
  return out;
}

// The paths tried from `from` to `to`: the straight line, then one parameter at a time, the
// smallest relative change first.
std::vector<std::vector<Values>> Paths(const Values& from, const Values& to) {
  std::vector<std::vector<Values>> paths{{to}};
  std::vector<std::pair<double, std::size_t>> changed;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const double a = from[i].second, b = to[i].second;
    if (a == b) continue;
    const double scale = std::max({std::abs(a), std::abs(b), 1e-300});
    changed.emplace_back(std::abs(b - a) / scale, i);
  }
  if (changed.size() < 2) return paths;
  std::stable_sort(changed.begin(), changed.end());
  std::vector<Values> staged;
  Values at = from;
  for (const auto& [_, i] : changed) {
    at[i].second = to[i].second;
    staged.push_back(at);
  }
  paths.push_back(std::move(staged));
  return paths;
}

}  // namespace gaitcont::internal
