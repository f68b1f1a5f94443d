#include "gaitcont/continuation/gait_finder.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include "gait_homotopy.h"
#include "gaitcont/common/interrupt.h"
#include "gaitcont/continuation/branch.h"
#include "gaitcont/continuation/homotopy_map.h"

namespace gaitcont {

namespace {

using internal::Choices;
using internal::ChoiceValues;
using internal::Followed;
using internal::FollowPath;
using internal::HomotopyOptions;
using internal::IsLowerPeriod;
using internal::NumericValues;
using internal::Paths;
using internal::PeriodMap;
using internal::ReferenceSolve;
using internal::Restrict;
using internal::SolveReference;
using internal::Values;

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

class Finder {
 public:
  Finder(const ReturnMap& map, const GaitFinderOptions& options)
      : map_(map), o_(options), work_(PeriodMap(map, options.period)) {}

  GaitResult Run() {
    const FixedPointOptions& user = o_.gait.fixed_point;
    if (user.initial_guess) {
      Attempt(GaitStrategy::kGuess, "from the given guess", [&](std::string* why, std::string*) {
        return Solve(*user.initial_guess, false, why);
      });
      if (Done()) return Finish();
    }
    if (o_.homotopy) {
      if (o_.source) {
        const HomotopySource& src = *o_.source;
        Attempt(GaitStrategy::kHomotopy, "from " + src.name,
                [&](std::string* why, std::string* end) {
                  return Homotopy(Restrict(NumericValues(map_), src.values), src.values, src.z, why,
                                  end);
                });
        if (Done()) return Finish();
      }
      const Choices choices = ChoiceValues(map_);
      std::vector<ReferenceGait> refs;
      for (const auto& ref : o_.references ? map_.ReferenceGaits() : std::vector<ReferenceGait>{}) {
        if (ref.choices == choices || choices.empty()) refs.push_back(ref);
      }
      if (refs.empty() && o_.references && !map_.ReferenceGaits().empty()) {
        GaitAttempt a;
        a.strategy = GaitStrategy::kHomotopy;
        a.message = fmt::format("no reference gait of model {} has {}", map_.model_name(),
                                DescribeChoices(choices));
        result_.attempts.push_back(a);
      }
      for (const auto& ref : refs) {
        Attempt(GaitStrategy::kHomotopy, "from " + ref.name,
                [&](std::string* why, std::string* end) {
                  const ReferenceSolve rs = SolveReference(map_, ref, user);
                  evaluations_ += rs.map_evaluations;
                  if (!rs.ok) {
                    *why = rs.message;
                    return false;
                  }
                  return Homotopy(Restrict(NumericValues(map_), ref.values), ref.values, rs.z, why,
                                  end);
                });
        if (Done()) return Finish();
      }
    }
    if (o_.warmup) {
      Attempt(GaitStrategy::kWarmup, "walking from the default start",
              [&](std::string* why, std::string*) { return Walk(std::nullopt, why); });
      if (Done()) return Finish();
    }
    if (o_.multistart) {
      const SectionVector start = work_->DefaultStart();
      // Scaled default starts: slower and faster, shorter and longer steps.
      constexpr double kFactors[] = {0.8, 1.25, 0.6, 1.6};
      int k = 0;
      for (double f : kFactors) {
        ++k;
        Attempt(
            GaitStrategy::kMultiStart,
            fmt::format("start {} of {} (default start x {})", k, std::size(kFactors), f),
            [&](std::string* why, std::string*) { return Walk(SectionVector(f * start), why); });
        if (Done()) return Finish();
      }
    }
    return Finish();
  }

 private:
  static std::string DescribeChoices(const Choices& c) {
    std::string out;
    for (const auto& [n, v] : c) out += fmt::format("{}{} = {}", out.empty() ? "" : ", ", n, v);
    return out;
  }

  bool Done() const { return found_ && !o_.all_gaits; }

  template <class F>
  void Attempt(GaitStrategy strategy, std::string detail, F&& run) {
    if (InterruptRequested()) return;
    GaitAttempt a;
    a.strategy = strategy;
    a.detail = std::move(detail);
    const auto t0 = Clock::now();
    const long before = evaluations_;
    std::string why, end;
    try {
      a.found = run(&why, &end);
    } catch (const std::invalid_argument& e) {
      a.found = false;
      why = e.what();
    }
    a.message = std::move(why);
    if (!a.found) a.end = std::move(end);
    a.map_evaluations = evaluations_ - before;
    a.seconds = Since(t0);
    if (a.found) {
      // Distinct gaits only: 1e-7 in the section's units is five decades above the solver's
      // 1e-12 and far below the distance between coexisting gaits.
      bool known = false;
      for (const auto& s : solutions_) {
        known = known || (s.z - solved_.z).lpNorm<Eigen::Infinity>() < 1e-7;
      }
      if (known) {
        a.message += " (a gait found already)";
      } else {
        solutions_.push_back(solved_);
      }
    }
    found_ = found_ || a.found;
    result_.attempts.push_back(std::move(a));
  }

  // The requested solver at the target from z (a guess, or a homotopy's end point).
  bool Solve(const SectionVector& z, bool polish, std::string* why) {
    FixedPointOptions o = o_.gait.fixed_point;
    o.initial_guess = z;
    o.warmup_start.reset();
    return Accept(FindFixedPoint(*work_, o), polish ? "polishing at the target" : "", why);
  }

  bool Walk(const std::optional<SectionVector>& start, std::string* why) {
    FixedPointOptions o = o_.gait.fixed_point;
    o.initial_guess.reset();
    o.warmup_start = start;
    return Accept(FindFixedPoint(*work_, o), "", why);
  }

  bool Accept(FixedPointSummary s, const char* what, std::string* why) {
    evaluations_ += s.map_evaluations;
    if (!s.IsSolutionUsable()) {
      *why = fmt::format("{}{}{}", what, *what ? ": " : "", s.message);
      last_ = std::move(s);
      return false;
    }
    // The model's monitor (the forward rate a gait keeps positive: thetadot_H for the seed
    // walker) at ~0 over the step: the standstill that a branch approaches where the energy
    // input vanishes (phi -> 0), not a walking gait. Gaits at a branch's singular end keep
    // minima of 1e-4 and more (docs/continuation.md); 1e-9 is far below them. A monitor well
    // below 0 is a walker whose monitor is no forward rate (the passive compass-gait limit of
    // the seed walker swings its hip rate through negative values), not a standstill.
    if (s.record.ok() && std::abs(s.record.min_monitor) < 1e-9) {
      *why = fmt::format(
          "{}{}converged to a standstill, not a walking gait (the monitor's minimum "
          "over the step is {:.3g}, the edge of viability)",
          what, *what ? ": " : "", s.record.min_monitor);
      last_ = std::move(s);
      return false;
    }
    // A step that takes no time (below 1e-9 of the step-time limit, the map's own time
    // scale): the walker rolls or slides on without steps (a rimless wheel whose spokes
    // close up, alpha -> 0), a fixed point of the map but no gait.
    if (s.record.ok() && !(s.record.duration > 1e-9 * work_->integrator().max_time)) {
      *why = fmt::format(
          "{}{}converged to a degenerate gait, not a walking one: its step takes {:.3g} (below "
          "1e-9 of the step-time limit {})",
          what, *what ? ": " : "", s.record.duration, work_->integrator().max_time);
      last_ = std::move(s);
      return false;
    }
    if (o_.period > 1 && IsLowerPeriod(map_, s.z)) {
      *why = fmt::format("converged to a period-1 gait, not a period-{} one", o_.period);
      return false;
    }
    *why = s.message;
    solved_ = std::move(s);
    return true;
  }

  bool Homotopy(const Values& to, const Values& from, const SectionVector& z0, std::string* why,
                std::string* end) {
    if (from == to && o_.period == 1) {
      if (!Solve(z0, true, why)) return false;
      *why = "the parameters are the reference's; " + *why;
      return true;
    }
    std::string failures;
    for (const auto& path : Paths(from, to)) {
      const Followed f = o_.period == 1 ? FollowPath(map_, from, z0, path, o_)
                                        : FollowPeriodDoubled(from, z0, path);
      evaluations_ += f.map_evaluations;
      if (f.ok) {
        if (!Solve(f.z, true, why)) return false;
        *why = fmt::format("{}; {}", f.message, *why);
        return true;
      }
      failures += fmt::format("{}{}{}", failures.empty() ? "" : "; ",
                              path.size() > 1 ? "one parameter at a time: " : "", f.message);
      // The straight path's end names what lies between the start and the target.
      if (end->empty()) *end = f.end;
      if (InterruptRequested()) break;
    }
    *why = failures;
    return false;
  }

  // Period 2: the period-1 gait followed along the path until a period doubling, then the
  // period-2 branch born there followed to the end of the path (straight paths only).
  Followed FollowPeriodDoubled(const Values& from, const SectionVector& z0,
                               const std::vector<Values>& path) {
    Followed out;
    if (o_.period != 2 || path.size() != 1) {
      out.message =
          o_.period != 2 ? "homotopy to period-k gaits needs k = 2" : "not tried for period 2";
      return out;
    }
    HomotopyReturnMap h(map_.Clone(), from, path.back());
    const ContinuationOptions co = HomotopyOptions(z0, o_);
    const BranchSummary b = ContinueBranch(h, co);
    out.map_evaluations += b.map_evaluations + b.jacobian_evaluations;
    const auto doublings = b.EventsOf(BranchEventType::kPeriodDoubling);
    if (doublings.empty()) {
      out.message = "no period doubling on the period-1 branch from the reference";
      return out;
    }
    std::string failures;
    for (const BranchEvent* e : doublings) {
      if (!e->located) continue;
      const BranchSummary b2 = ContinuePeriodDoubled(h, *e, co);
      out.map_evaluations += b2.map_evaluations + b2.jacobian_evaluations;
      // The period-2 branch may stop a hair short of lambda = 1 (its corrector stepping past
      // the path's end); its last point within 1e-3 of the end is a close guess for the
      // solver that polishes it at the target (a failed polish fails the attempt).
      if (!b2.points.empty() && b2.points.back().parameter >= 1.0 - 1e-3) {
        out.ok = true;
        out.z = b2.points.back().z;
        out.message = fmt::format("switched to the period-2 branch at the period doubling at {}",
                                  h.DescribeAt(e->parameter));
        return out;
      }
      failures +=
          fmt::format("{}the period-2 branch from {} ends ({}): {}", failures.empty() ? "" : "; ",
                      h.DescribeAt(e->parameter), ToString(b2.termination), b2.message);
    }
    out.message = failures.empty() ? "no located period doubling on the way" : failures;
    return out;
  }

  GaitResult Finish() {
    GaitResult g;
    if (found_) {
      g = CompleteGait(*work_, solutions_.front(), o_.gait);
      for (std::size_t i = 1; i < solutions_.size(); ++i) {
        g.other_gaits.push_back(CompleteGait(*work_, solutions_[i], o_.gait));
        g.other_gaits.back().period = o_.period;
      }
    } else {
      // No gait: the summary keeps the reason but no point that could be read as one.
      const FixedPointTermination termination = last_termination();
      g.fixed_point = std::move(last_);
      g.fixed_point.termination = termination;
      g.fixed_point.message = "no gait found";
      g.fixed_point.z = SectionVector();
      g.fixed_point.initial = SectionVector();
      g.fixed_point.residual = std::numeric_limits<double>::quiet_NaN();
      g.fixed_point.residual_history.clear();
      g.fixed_point.record = StepRecord{};
      g.converged = false;
    }
    g.fixed_point.map_evaluations = evaluations_;
    g.period = o_.period;
    g.attempts = std::move(result_.attempts);
    if (!found_) g.fixed_point.message = GaitSearchSummary(g);
    return g;
  }

  FixedPointTermination last_termination() const {
    return last_.termination == FixedPointTermination::kConverged
               ? FixedPointTermination::kNoProgress
               : last_.termination;
  }

  const ReturnMap& map_;
  const GaitFinderOptions& o_;
  std::unique_ptr<ReturnMap> work_;
  GaitResult result_;
  FixedPointSummary solved_, last_;
  std::vector<FixedPointSummary> solutions_;  // distinct gaits found, in order
  bool found_ = false;
  long evaluations_ = 0;
};

}  // namespace

bool GaitFinderOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (period < 1 || period > 8)
    return fail(fmt::format("period = {} is out of range: allowed 1..8", period));
  if (max_homotopy_points < 2 || max_homotopy_points > 100000)
    return fail(fmt::format("max_homotopy_points = {} is out of range: allowed 2..100000",
                            max_homotopy_points));
  if (!(homotopy_max_step >= 1e-4 && homotopy_max_step <= 1.0)) {
    return fail(
        fmt::format("homotopy_max_step = {} is out of range: allowed 1e-4..1", homotopy_max_step));
  }
  if (!(homotopy_end_tolerance >= 1e-10 && homotopy_end_tolerance <= 0.5)) {
    return fail(fmt::format("homotopy_end_tolerance = {} is out of range: allowed 1e-10..0.5",
                            homotopy_end_tolerance));
  }
  std::string inner;
  if (!gait.fixed_point.IsValid(&inner)) return fail("fixed_point: " + inner);
  if (source && source->z.size() == 0) return fail("source: the fixed point is empty");
  return true;
}

void SetGaitStrategies(const std::vector<std::string>& names, std::string_view field,
                       std::string_view guess_field, GaitFinderOptions* o) {
  if (names.empty()) throw std::invalid_argument(fmt::format("{}: the list is empty", field));
  o->homotopy = o->warmup = o->multistart = false;
  bool guess = false;
  for (const auto& name : names) {
    if (name == "guess") {
      guess = true;
    } else if (name == "homotopy") {
      o->homotopy = true;
    } else if (name == "warmup") {
      o->warmup = true;
    } else if (name == "multistart") {
      o->multistart = true;
    } else {
      throw std::invalid_argument(fmt::format(
          "{}: '{}' is not allowed: a subset of guess, homotopy, warmup, multistart", field, name));
    }
  }
  if (!guess) o->gait.fixed_point.initial_guess.reset();
  if (!o->homotopy && !o->warmup && !o->multistart && !o->gait.fixed_point.initial_guess) {
    throw std::invalid_argument(fmt::format(
        "{}: 'guess' alone needs {} (the initial guess it solves from); allowed: {} with it, "
        "or homotopy, warmup or multistart in the list",
        field, guess_field, guess_field));
  }
}

GaitResult FindGait(const ReturnMap& map, const GaitFinderOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("gait finder options: " + why);
  const auto& guess = options.gait.fixed_point.initial_guess;
  if (guess && guess->size() != map.dim()) {
    throw std::invalid_argument(fmt::format("initial guess has {} entries; model {} needs {}",
                                            guess->size(), map.model_name(), map.dim()));
  }
  if (options.source && options.source->z.size() != map.dim()) {
    throw std::invalid_argument(fmt::format("homotopy source has {} entries; model {} needs {}",
                                            options.source->z.size(), map.model_name(), map.dim()));
  }
  const auto t0 = Clock::now();
  Finder finder(map, options);
  GaitResult g = finder.Run();
  g.fixed_point.seconds = Since(t0);
  return g;
}

std::string GaitSearchSummary(const GaitResult& g) {
  std::string out;
  for (const auto& a : g.attempts) {
    out += fmt::format("{}{}{}{}: {}", out.empty() ? "" : "; ", ToString(a.strategy),
                       a.detail.empty() ? "" : " ", a.detail,
                       a.found ? "found (" + a.message + ")" : a.message);
  }
  return out;
}

double DefaultBranchStart(const ReturnMap& map, const std::string& parameter, double from,
                          double to) {
  const double own = map.GetParameter(parameter);
  return std::clamp(own, std::min(from, to), std::max(from, to));
}

StartSearch StartSearchOf(const GaitResult& result) {
  StartSearch s;
  if (result.converged) {
    s.z = result.fixed_point.z;
  } else {
    s.why = result.fixed_point.message;
  }
  s.map_evaluations = result.fixed_point.map_evaluations;
  return s;
}

void UseGaitFinder(const ReturnMap& map, const ContinuationOptions& options,
                   const std::optional<SectionVector>& guess, std::vector<BranchJob>* jobs) {
  auto base = map.Clone();
  base->SetParameter(options.parameter, options.start);
  GaitFinderOptions fo;
  fo.gait.fixed_point = options.start_solver;
  fo.gait.fixed_point.initial_guess = guess;
  fo.gait.floquet_exact = fo.gait.floquet_fd = false;
  const GaitResult base_gait = FindGait(*base, fo);
  std::optional<HomotopySource> source;
  if (base_gait.converged) {
    HomotopySource src;
    src.name = fmt::format("the parameter set's gait at {} = {}", options.parameter,
                           FormatDouble(options.start));
    src.values = NumericValues(*base);
    src.z = base_gait.fixed_point.z;
    source = std::move(src);
  }
  for (auto& job : *jobs) {
    job.find_start = [fo, source](const ReturnMap& m) {
      GaitFinderOptions f = fo;
      f.source = source;
      return StartSearchOf(FindGait(m, f));
    };
  }
}

}  // namespace gaitcont
