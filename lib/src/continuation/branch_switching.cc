// Branch switching at a period doubling (ContinuePeriodDoubled): the period-2 branch, fixed
// points of P o P (IteratedReturnMap), started next to the located period-1 point along the
// critical eigenvector, checked to be a 2-cycle, and continued away from the bifurcation.
#include "gaitcont/continuation/branch.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "continuer.h"
#include "gaitcont/continuation/iterated_return_map.h"

namespace gaitcont {

namespace {

// ||P(z) - z|| of a period-2 gait started at offset e from the period-1 point is about 2e
// (P maps z* + e v to about z* - e v); below half of that the corrector went back to the
// period-1 branch.
constexpr double kPeriodTwoSeparation = 1.0;

}  // namespace

BranchSummary ContinuePeriodDoubled(const ReturnMap& map, const BranchEvent& event,
                                    const ContinuationOptions& options) {
  using internal::BVec;
  using internal::Continuer;
  using internal::Failure;
  using internal::Point;
  if (event.type != BranchEventType::kPeriodDoubling) {
    throw std::invalid_argument(fmt::format(
        "branch switching needs a period_doubling event, got a {} event", ToString(event.type)));
  }
  internal::CheckAgainstMap(map, options);
  if (event.z.size() != map.dim() || !event.z.allFinite() || !std::isfinite(event.parameter)) {
    throw std::invalid_argument(fmt::format(
        "branch switching: the event's gait must be {} finite numbers and a finite parameter",
        map.dim()));
  }
  const double lo = std::min(options.from, options.to), hi = std::max(options.from, options.to);
  if (!(event.parameter >= lo && event.parameter <= hi)) {
    throw std::invalid_argument(fmt::format(
        "branch switching: the period doubling at {} = {} is outside [{}, {}]", options.parameter,
        FormatDouble(event.parameter), FormatDouble(lo), FormatDouble(hi)));
  }
  const auto t0 = internal::Clock::now();
  BranchSummary s = internal::NewSummary(options);
  s.start = event.parameter;
  s.period = 2 * MapIterations(map);
  s.origin =
      fmt::format("period doubling at {} = {}", options.parameter, FormatDouble(event.parameter));
  auto fail = [&](std::string why) {
    internal::EndAtStart(&s, BranchTermination::kSwitchFailed, event.parameter,
                         "branch switching failed: " + why);
    s.start_solve.termination = FixedPointTermination::kStepFailed;
    s.start_solve.message = s.message;
    s.seconds = internal::SecondsSince(t0);
    return s;
  };
  // The period-1 side: DP, the critical eigenvector and the branch tangent there.
  Continuer c1(map, options, &s);
  const int n = c1.n();
  Point p1;
  Failure f;
  if (!c1.StartAt(event.z, event.parameter, &p1, &f)) return fail(f.message);
  p1.tangent = internal::Tangent(p1, internal::ParameterAxis(n), n);
  SectionVector v;
  double mu = 0.0;
  if (!RealEigenvector(p1.DP, -1.0, &v, &mu)) return fail("DP has no real multiplier near -1");
  // Direction of the new branch: the eigenvector, orthogonal to the period-1 tangent (the
  // period-1 branch meets that hyperplane only at distance ~sqrt(offset)).
  BVec d = BVec::Zero(n + 1);
  d.head(n) = v;
  d -= d.dot(p1.tangent) * p1.tangent;
  d.normalize();
  // The period-2 side: P o P.
  const IteratedReturnMap map2(map.Clone(), 2);
  Continuer c2(map2, options, &s);
  Point base;
  if (!c2.StartAt(event.z, event.parameter, &base, &f)) return fail(f.message);
  const double scale = options.switch_offset / d.head(n).lpNorm<Eigen::Infinity>();
  Point start;
  if (!c2.Correct(p1.y + scale * d, d, base.Fq, d, &start, &f, /*full=*/true)) {
    return fail("no period-2 gait next to the period doubling: " + f.message);
  }
  SectionVector once;
  if (!c1.Plain(start.y.head(n), start.p, &once, &f)) return fail(f.message);
  const double separation = (once - start.y.head(n)).lpNorm<Eigen::Infinity>();
  if (separation < kPeriodTwoSeparation * options.switch_offset) {
    return fail(
        fmt::format("the corrector returned to the period-1 gait (||P(z) - z|| = {:.2e} < {:.2e})",
                    separation, kPeriodTwoSeparation * options.switch_offset));
  }
  s.start = start.p;
  s.start_solve.termination = FixedPointTermination::kConverged;
  s.start_solve.z = start.y.head(n);
  s.start_solve.residual = start.residual;
  s.start_solve.iterations = start.iterations;
  s.start_solve.message = fmt::format(
      "branch switching: offset {:.1e} along the eigenvector of multiplier {:.6f}, "
      "||P(z) - z|| = {:.2e}, ||P(P(z)) - z|| = {:.2e}",
      options.switch_offset, mu, separation, start.residual);
  internal::ReportStart(options, start);
  internal::Leg fwd, back;
  back.message = "a switched branch is continued away from the bifurcation only";
  c2.RunLeg(start, +1, &fwd);
  internal::Assemble(c2, start, back, fwd, &s);
  s.seconds = internal::SecondsSince(t0);
  return s;
}

}  // namespace gaitcont
