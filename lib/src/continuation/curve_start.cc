// Where a two-parameter curve starts (continuation/bifurcation_curve.h): a located
// one-parameter event, or the gait at a given value of the first parameter.
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "gaitcont/continuation/bifurcation_curve.h"
#include "gaitcont/continuation/branch.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/model/parameter.h"

namespace gaitcont {

std::optional<CurveStart> LocateCurveStart(const ReturnMap& map, CurveKind kind,
                                           const std::string& parameter, double from, double to,
                                           std::optional<double> start_at, std::string* why) {
  (void)map.GetParameter(parameter);  // throws naming the known parameters
  if (start_at) {
    auto there = map.Clone();
    there->SetParameter(parameter, *start_at);  // throws naming the range
    GaitFinderOptions fo;
    fo.gait.floquet_fd = false;
    const GaitResult g = FindGait(*there, fo);
    if (!g.converged) {
      *why = fmt::format("no gait at {} = {}: {}", parameter, FormatDouble(*start_at),
                         g.fixed_point.message);
      return std::nullopt;
    }
    return CurveStart{*start_at, g.fixed_point.z};
  }
  ContinuationOptions o;
  o.parameter = parameter;
  o.from = from;
  o.to = to;
  if (std::isfinite(from) && std::isfinite(to))
    o.start = DefaultBranchStart(map, parameter, from, to);
  o.stop_at = {EventTypeOf(kind)};
  std::string bad;
  if (!o.IsValid(&bad)) throw std::invalid_argument(bad);
  BranchJob job;
  job.label = parameter;
  job.options = o;
  std::vector<BranchJob> jobs{job};
  UseGaitFinder(map, o, std::nullopt, &jobs);
  const std::vector<BranchSummary> branches = RunBranches(map, jobs, 1);
  for (const BranchSummary& b : branches) {
    for (const BranchEvent* e : b.EventsOf(EventTypeOf(kind))) {
      if (e->z.size() == map.dim()) return CurveStart{e->parameter, e->z};
    }
  }
  const BranchSummary& b = branches.front();
  *why = fmt::format("no {} on the branch in {} over [{}, {}]: {}", ToString(EventTypeOf(kind)),
                     parameter, FormatDouble(from), FormatDouble(to),
                     b.IsSolutionUsable() ? b.BriefReport() : b.message);
  return std::nullopt;
}

}  // namespace gaitcont
