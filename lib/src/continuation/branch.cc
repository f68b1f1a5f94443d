// One branch: ContinueBranch (the first gait, then a leg toward `to` and one toward `from`),
// the summary assembled from the legs, the parts of a summary that the other drivers share,
// and the summary's reports. The continuation itself is class Continuer (continuer.h).
#include "gaitcont/continuation/branch.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "continuer.h"
#include "gaitcont/continuation/iterated_return_map.h"

namespace gaitcont {

std::string_view EventName(const BranchEvent& e) {
  return e.type == BranchEventType::kPhysicalEnd ? e.outcome.name() : ToString(e.type);
}

std::string_view ToString(BranchTermination t) {
  switch (t) {
    case BranchTermination::kReachedTo:
      return "reached_to";
    case BranchTermination::kReachedFrom:
      return "reached_from";
    case BranchTermination::kStopEvent:
      return "stop_event";
    case BranchTermination::kPhysicalEnd:
      return "physical_end";
    case BranchTermination::kStepFailed:
      return "step_failed";
    case BranchTermination::kStepTooSmall:
      return "step_too_small";
    case BranchTermination::kTurningPoint:
      return "fold";
    case BranchTermination::kDegenerateGait:
      return "degenerate_gait";
    case BranchTermination::kMaxPoints:
      return "max_points";
    case BranchTermination::kStartFailed:
      return "start_failed";
    case BranchTermination::kSwitchFailed:
      return "switch_failed";
    case BranchTermination::kNotRun:
      return "not_run";
  }
  return "unknown";
}

std::vector<const BranchEvent*> BranchSummary::EventsOf(BranchEventType type) const {
  std::vector<const BranchEvent*> out;
  for (const auto& e : events) {
    if (e.type == type) out.push_back(&e);
  }
  return out;
}

bool BranchSummary::CoveredRange(double* lo, double* hi) const {
  bool any = false;
  auto take = [&](double p) {
    *lo = any ? std::min(*lo, p) : p;
    *hi = any ? std::max(*hi, p) : p;
    any = true;
  };
  for (const auto& p : points) take(p.parameter);
  // A fold is the extreme of p between its two points.
  for (const auto& e : events) {
    if (e.z.size() > 0 && !e.multipliers.empty()) take(e.parameter);
  }
  return any;
}

std::string BranchSummary::BriefReport() const {
  double lo = 0.0, hi = 0.0;
  const std::string covered = CoveredRange(&lo, &hi)
                                  ? fmt::format("{} from {:.6g} to {:.6g}", parameter, lo, hi)
                                  : fmt::format("no gait in {}", parameter);
  std::string out =
      fmt::format("branch {}{}: {} points, {} (interval [{}, {}])", label,
                  period > 1 ? fmt::format(" (period {})", period) : "", points.size(), covered,
                  FormatDouble(std::min(from, to)), FormatDouble(std::max(from, to)));
  int stable = 0;
  for (const auto& p : points) stable += p.stable ? 1 : 0;
  out += fmt::format(", {} stable", stable);
  for (const auto& e : events) {
    if (IsBifurcation(e.type)) {
      out += fmt::format("; {} at {} = {:.10g}", ToString(e.type), parameter, e.parameter);
    }
  }
  out += fmt::format("; ends: {} / {}; {:.3f} s", EndName(backward_termination, true),
                     EndName(termination, false), seconds);
  return out;
}

// The name of one end of the branch: the event type of a physical end (the outcome a
// researcher reads: singularity, fall, no_heel_strike), else the termination.
std::string BranchSummary::EndName(BranchTermination t, bool backward) const {
  if (t != BranchTermination::kPhysicalEnd) return std::string(ToString(t));
  // The physical end event of that leg: the first event (backward) or the last.
  const BranchEvent* end = nullptr;
  for (const auto& e : events) {
    if (e.termination != BranchTermination::kPhysicalEnd) continue;
    if (end == nullptr || !backward) end = &e;
  }
  return end == nullptr ? std::string(ToString(t)) : std::string(EventName(*end));
}

std::string BranchSummary::FullReport() const {
  std::string out =
      fmt::format("Branch {} (period {}) in {} from {} to {}, method {}\n", label, period,
                  parameter, FormatDouble(from), FormatDouble(to), ToString(method));
  double lo = 0.0, hi = 0.0;
  if (CoveredRange(&lo, &hi)) {
    out += fmt::format("  covers        {} = {} .. {}\n", parameter, FormatDouble(lo),
                       FormatDouble(hi));
  }
  if (!origin.empty()) out += "  origin        " + origin + "\n";
  for (const auto& [name, value] : settings) {
    out += fmt::format("  setting       {} = {}\n", name, FormatDouble(value));
  }
  // A start with no solve (no gait to start from) has no solver summary to show.
  out += fmt::format("  start         {} = {}: {}\n", parameter, FormatDouble(start),
                     start_solve.map_evaluations > 0 ? start_solve.BriefReport()
                                                     : std::string("no gait to start from"));
  out += fmt::format("  points        {} ({} rejected steps)\n", points.size(), rejected_steps);
  for (const auto& e : events) {
    out += fmt::format("  {:<15} {} = {:.12g} (bracket {:.1e}){}{}\n", EventName(e), parameter,
                       e.parameter, e.bracket,
                       IsBifurcation(e.type) ? fmt::format(", critical multiplier {:+.6f} {:+.6f}i",
                                                           e.critical.re, e.critical.im)
                                             : "",
                       e.message.empty() ? "" : ": " + e.message);
  }
  out += fmt::format("  toward to     {}{}\n", ToString(termination),
                     message.empty() ? "" : ": " + message);
  out += fmt::format("  toward from   {}{}\n", ToString(backward_termination),
                     backward_message.empty() ? "" : ": " + backward_message);
  out += fmt::format("  evaluations   {} of P, {} of P with DP{}; {:.3f} s\n", map_evaluations,
                     jacobian_evaluations,
                     start_search_evaluations > 0
                         ? fmt::format(", {} in the search for the start", start_search_evaluations)
                         : "",
                     seconds);
  return out;
}

namespace internal {

namespace {

BranchPoint ToBranchPoint(const Point& pt, GaitFigures figures, int n) {
  BranchPoint b;
  b.parameter = pt.p;
  b.z = pt.y.head(n);
  b.figures = figures;
  b.multipliers = pt.multipliers;
  b.max_multiplier_abs = pt.multipliers.empty() ? 0.0 : pt.multipliers.front().abs;
  b.stable = b.max_multiplier_abs < 1.0;
  b.residual = pt.residual;
  b.arclength = pt.arclength;
  b.corrector_iterations = pt.iterations;
  return b;
}

}  // namespace

BranchSummary NewSummary(const ContinuationOptions& o) {
  BranchSummary s;
  s.label = o.label;
  s.parameter = o.parameter;
  s.from = o.from;
  s.to = o.to;
  s.start = std::isnan(o.start) ? o.from : o.start;
  s.method = o.method;
  return s;
}

void EndAtStart(BranchSummary* s, BranchTermination t, double p, std::string message) {
  s->termination = t;
  s->message = std::move(message);
  BranchEvent e;
  e.type = BranchEventType::kEnd;
  e.parameter = p;
  e.termination = t;
  e.message = s->message;
  s->events.push_back(std::move(e));
}

void ReportStart(const ContinuationOptions& o, const Point& start) {
  if (!o.progress) return;
  ContinuationProgress pr;
  pr.label = o.label;
  pr.points = 1;
  pr.parameter = start.p;
  pr.max_multiplier_abs = start.multipliers.front().abs;
  pr.stable = pr.max_multiplier_abs < 1.0;
  const GaitFigures f = FiguresOf(start.record);
  pr.speed = f.speed;
  pr.period = f.period;
  o.progress(pr);
}

void Assemble(Continuer& c, const Point& start, const Leg& back, const Leg& fwd, BranchSummary* s) {
  const int nb = static_cast<int>(back.points.size());
  // Backward events: leg position k lies between leg points k-1 and k (k = 0: the start);
  // merged, leg point j (start = 0) has index nb - j.
  for (auto it = back.events.rbegin(); it != back.events.rend(); ++it) {
    BranchEvent e = it->event;
    e.after_point = nb - it->position;
    s->events.push_back(std::move(e));
  }
  // Figures at every point, in branch order (with refine_figures one plain evaluation each).
  for (int j = nb - 1; j >= 0; --j) {
    s->points.push_back(ToBranchPoint(back.points[j], c.Figures(back.points[j]), c.n()));
  }
  s->points.push_back(ToBranchPoint(start, c.Figures(start), c.n()));
  for (const auto& p : fwd.points) s->points.push_back(ToBranchPoint(p, c.Figures(p), c.n()));
  for (const auto& le : fwd.events) {
    BranchEvent e = le.event;
    e.after_point = nb + le.position - 1;
    s->events.push_back(std::move(e));
  }
  s->termination = fwd.termination;
  s->message = fwd.message;
  s->backward_termination = back.termination;
  s->backward_message = back.message;
}

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace internal

BranchSummary ContinueBranch(const ReturnMap& map, const ContinuationOptions& options) {
  using internal::Continuer;
  using internal::Point;
  internal::CheckAgainstMap(map, options);
  const auto t0 = internal::Clock::now();
  BranchSummary s = internal::NewSummary(options);
  s.period = MapIterations(map);
  Continuer c(map, options, &s);
  Point start;
  if (!c.Start(s.start, &start)) {
    internal::EndAtStart(&s, BranchTermination::kStartFailed, s.start,
                         fmt::format("no gait at {} = {}: {}", options.parameter,
                                     FormatDouble(s.start), s.start_solve.message));
    s.seconds = internal::SecondsSince(t0);
    return s;
  }
  internal::ReportStart(options, start);
  const double dir = options.to > options.from ? 1.0 : -1.0;
  auto oriented = [&](double sign) {
    Point p = start;
    if (p.tangent[c.n()] * sign * dir < 0) p.tangent = -p.tangent;
    // Re-run the tests with this orientation (the fold test is the tangent's p-component).
    p.tests[internal::kTestFold] = p.tangent[c.n()];
    return p;
  };
  internal::Leg fwd, back;
  if (s.start != options.to) c.RunLeg(oriented(+1.0), +1, &fwd);
  if (s.start != options.from) c.RunLeg(oriented(-1.0), -1, &back);
  internal::Assemble(c, start, back, fwd, &s);
  s.seconds = internal::SecondsSince(t0);
  return s;
}

}  // namespace gaitcont
