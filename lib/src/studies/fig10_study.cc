#include "gaitcont/studies/fig10_study.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitcont/continuation/branch_output.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/models.h"

namespace gaitcont {

std::vector<StudySweep> Fig10Options::DefaultSweeps() {
  return {{"l_T", 0.0, 1.0, 0.3, 1.0 / 60},
          {"m_T", 0.0, 20.0, 5.0, 1.0 / 3},
          {"psi", -0.4, 0.4, 0.0, 0.003}};
}

bool Fig10Options::IsValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (foot_radii.empty()) return fail("foot_radii must list at least one radius");
  for (std::size_t i = 0; i < foot_radii.size(); ++i) {
    const double r = foot_radii[i];
    // R < l = a + b = 1 m (Table I) is the model's own bound; checked again by the model.
    if (!(r >= 0.0 && r < 1.0)) {
      return fail(fmt::format("foot radius R = {} is out of range: allowed 0 <= R < 1 (m)",
                              FormatDouble(r)));
    }
    // Each radius once: a repeated one would compute and print its branches twice.
    if (std::find(foot_radii.begin(), foot_radii.begin() + i, r) != foot_radii.begin() + i) {
      return fail(fmt::format("foot radius R = {} is given twice", FormatDouble(r)));
    }
  }
  if (sweeps.empty()) return fail("sweeps must list at least one parameter");
  for (const auto& s : sweeps) {
    if (s.parameter == "R") return fail("a sweep cannot vary R: R is the family parameter");
    if (!(std::isfinite(s.from) && std::isfinite(s.to) && s.from < s.to)) {
      return fail(fmt::format("sweep {}: from = {} must be below to = {}", s.parameter,
                              FormatDouble(s.from), FormatDouble(s.to)));
    }
    if (!(s.step > 0 && s.step <= s.to - s.from)) {
      return fail(fmt::format("sweep {}: step = {} is out of range: allowed 0 < step <= {}",
                              s.parameter, FormatDouble(s.step), FormatDouble(s.to - s.from)));
    }
    if (!(s.start >= s.from && s.start <= s.to)) {
      return fail(fmt::format("sweep {}: start = {} is out of range: allowed {} <= start <= {}",
                              s.parameter, FormatDouble(s.start), FormatDouble(s.from),
                              FormatDouble(s.to)));
    }
  }
  // Above 50 the first step of the psi sweep (0.003 x 100 = 0.3 rad of its 0.8) can land on
  // the unstable branch beyond the fold at R = 0.3; below 0.01 the branches' 5000 points
  // each way no longer cross the sweeps (0.01: 6400-8600 points in all, measured).
  if (!(step_scale >= 0.01 && step_scale <= 50)) {
    return fail(
        fmt::format("step_scale = {} is out of range: allowed 0.01..50", FormatDouble(step_scale)));
  }
  if (!(max_step_time > 0 && std::isfinite(max_step_time))) {
    return fail(fmt::format("max_step_time = {} is out of range: allowed > 0 (s)", max_step_time));
  }
  if (threads < 0 || threads > 1024) {
    return fail(fmt::format("threads = {} is out of range: allowed 0..1024", threads));
  }
  return true;
}

bool Fig10Study::IsSolutionUsable() const {
  if (branches.empty()) return false;
  for (const auto& b : branches) {
    if (!b.IsSolutionUsable()) return false;
  }
  return true;
}

namespace {

// Physical ends located to 1e-7 of the sweep's interval: far finer than the distance from
// the 3 s step limit to the stall itself.
constexpr double kEndTolerance = 1e-7;
// (A std::string rather than a literal: assigning "R" trips g++ 12's false -Wrestrict.)
const std::string kFootRadius = "R";

std::string Describe(const BranchEvent& e) {
  if (IsBifurcation(e.type)) return fmt::format("{} at {:.6g}", ToString(e.type), e.parameter);
  switch (e.termination) {
    case BranchTermination::kReachedFrom:
    case BranchTermination::kReachedTo:
      return fmt::format("interval end {:.6g}", e.parameter);
    case BranchTermination::kStopEvent:
      return fmt::format("stop at {:.6g}", e.parameter);
    default:
      return fmt::format("{} at {:.6g}", EventName(e), e.parameter);
  }
}

}  // namespace

StableRange StableRangeOf(const BranchSummary& b) {
  StableRange r;
  const int n = static_cast<int>(b.points.size());
  int start = -1;
  for (int i = 0; i < n; ++i) {
    if (b.points[i].arclength == 0.0) start = i;
  }
  if (start < 0 || !b.points[start].stable) return r;
  int lo = start, hi = start;
  while (lo > 0 && b.points[lo - 1].stable) --lo;
  while (hi + 1 < n && b.points[hi + 1].stable) ++hi;
  // Each end of the run: the first event beyond it (located, so a sharper bound than the
  // last stable point), else the last stable point.
  struct End {
    double parameter, speed;
    std::string text;
  };
  auto end_beyond = [&](int point, int after) -> End {
    for (const auto& e : b.events) {
      if (e.after_point != after) continue;
      const bool gait = !e.multipliers.empty();
      return {e.parameter, gait ? e.figures.speed : b.points[point].figures.speed, Describe(e)};
    }
    return {b.points[point].parameter, b.points[point].figures.speed, "unstable beyond"};
  };
  // Events before points[lo] have after_point lo - 1; the last event of that group is the
  // one nearest the run.
  End first{b.points[lo].parameter, b.points[lo].figures.speed, "unstable beyond"};
  for (const auto& e : b.events) {
    if (e.after_point == lo - 1) {
      first = {e.parameter, !e.multipliers.empty() ? e.figures.speed : b.points[lo].figures.speed,
               Describe(e)};
    }
  }
  End last = end_beyond(hi, hi);
  if (first.parameter > last.parameter) std::swap(first, last);
  r.exists = true;
  r.lower = first.parameter;
  r.upper = last.parameter;
  r.speed_at_lower = first.speed;
  r.speed_at_upper = last.speed;
  r.lower_end = first.text;
  r.upper_end = last.text;
  return r;
}

Fig10Study RunFig10Study(const Fig10Options& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("fig10 options: " + why);
  const auto t0 = std::chrono::steady_clock::now();
  Fig10Study study;
  study.foot_radii = options.foot_radii;
  study.sweeps = options.sweeps;
  auto map = MakeReturnMap("torso_biped");  // Table I (model/torso_biped_params.h)
  IntegratorOptions io = map->integrator();
  io.max_time = options.max_step_time;
  map->set_integrator(io);
  const double r0 = map->GetParameter(kFootRadius);

  // The starting gait for each R: continued in R from Table I's gait.
  const FixedPointSummary table1 = FindFixedPoint(*map, ContinuationOptions::DefaultStartSolver());
  std::vector<BranchJob> start_jobs;
  std::vector<int> start_job_of(options.foot_radii.size(), -1);
  for (std::size_t i = 0; i < options.foot_radii.size(); ++i) {
    const double r = options.foot_radii[i];
    if (r == r0 || !table1.IsSolutionUsable()) continue;
    BranchJob job;
    job.label = fmt::format("R: {} -> {}", FormatDouble(r0), FormatDouble(r));
    job.options.parameter = kFootRadius;
    job.options.from = r0;
    job.options.to = r;
    job.options.max_step = std::abs(r - r0) / 4;
    job.options.detect_bifurcations = false;
    job.options.stop_at = {BranchEventType::kFold};
    job.options.start_solver.initial_guess = table1.z;
    start_job_of[i] = static_cast<int>(start_jobs.size());
    start_jobs.push_back(std::move(job));
  }
  study.start_branches = RunBranches(*map, start_jobs, options.threads);

  std::vector<BranchJob> jobs;
  for (const auto& sweep : options.sweeps) {
    for (std::size_t i = 0; i < options.foot_radii.size(); ++i) {
      const double r = options.foot_radii[i];
      BranchJob job;
      job.label = fmt::format("R={}", FormatDouble(r));
      job.settings = {{kFootRadius, r}};
      ContinuationOptions& o = job.options;
      o.label = job.label;
      o.parameter = sweep.parameter;
      o.from = sweep.from;
      o.to = sweep.to;
      o.start = sweep.start;
      o.max_step = std::min(sweep.step * options.step_scale, sweep.to - sweep.from);
      o.initial_step = o.max_step;
      if (!options.continue_past_folds) o.stop_at = {BranchEventType::kFold};
      // The stalls at the ends are located only as finely as the 3 s step limit makes sense
      // of (the period diverges there); bifurcations keep the default 1e-10.
      o.end_tolerance = kEndTolerance * (sweep.to - sweep.from);
      if (r == r0 && table1.IsSolutionUsable()) {
        o.start_solver.initial_guess = table1.z;
      } else if (start_job_of[i] >= 0) {
        const BranchSummary& sb = study.start_branches[start_job_of[i]];
        if (sb.termination == BranchTermination::kReachedTo) {
          o.start_solver.initial_guess = sb.points.back().z;
        }
      }
      if (!o.start_solver.initial_guess) {
        // No start from Table I's R branch: the gait finder (homotopy from the references,
        // walking, multi-start).
        job.find_start = [](const ReturnMap& m) {
          GaitFinderOptions fo;
          fo.gait.fixed_point = ContinuationOptions::DefaultStartSolver();
          fo.gait.floquet_exact = fo.gait.floquet_fd = false;
          return StartSearchOf(FindGait(m, fo));
        };
      }
      jobs.push_back(std::move(job));
    }
  }
  study.branches = RunBranches(*map, jobs, options.threads, options.progress);
  study.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return study;
}

std::string Fig10Csv(const Fig10Study& study, std::size_t sweep) {
  if (sweep >= study.sweeps.size()) {
    throw std::invalid_argument(fmt::format("sweep index {} is out of range: the study has {}",
                                            sweep, study.sweeps.size()));
  }
  std::vector<BranchSummary> list;
  for (std::size_t r = 0; r < study.foot_radii.size(); ++r) list.push_back(study.branch(sweep, r));
  const auto map = MakeReturnMap("torso_biped");
  return BranchesCsv(list, *map);
}

std::string Fig10Report(const Fig10Study& study) {
  std::string out = fmt::format(
      "Fig. 10 of [UVPDW]: walking speed against the torso parameters for {} foot radii\n"
      "(Table I otherwise, tan(phi) = 0.01; {} branches, {:.3f} s)\n",
      study.foot_radii.size(), study.branches.size(), study.seconds);
  for (std::size_t s = 0; s < study.sweeps.size(); ++s) {
    const StudySweep& sw = study.sweeps[s];
    out += fmt::format("\n{} in [{}, {}], started at {}\n", sw.parameter, FormatDouble(sw.from),
                       FormatDouble(sw.to), FormatDouble(sw.start));
    // The rows first, so that each column is as wide as its widest entry.
    std::vector<std::vector<std::string>> rows = {
        {"R", "points", "v(start)", "stable from (end)", "stable to (end)", "v(from)", "v(to)"}};
    std::vector<std::string> notes;  // a row that is a sentence rather than columns
    for (std::size_t r = 0; r < study.foot_radii.size(); ++r) {
      const BranchSummary& b = study.branch(s, r);
      const std::string radius = FormatDouble(study.foot_radii[r]);
      if (!b.IsSolutionUsable()) {
        rows.push_back({radius});
        notes.push_back("no gait at the start: " + b.message);
        continue;
      }
      double v_start = 0.0;
      for (const auto& p : b.points) {
        if (p.arclength == 0.0) v_start = p.figures.speed;
      }
      const StableRange sr = StableRangeOf(b);
      if (!sr.exists) {
        rows.push_back(
            {radius, fmt::format("{}", b.points.size()), fmt::format("{:.5f}", v_start)});
        notes.push_back("the start gait is unstable");
        continue;
      }
      rows.push_back({radius, fmt::format("{}", b.points.size()), fmt::format("{:.5f}", v_start),
                      fmt::format("{:.6g} ({})", sr.lower, sr.lower_end),
                      fmt::format("{:.6g} ({})", sr.upper, sr.upper_end),
                      fmt::format("{:.5f}", sr.speed_at_lower),
                      fmt::format("{:.5f}", sr.speed_at_upper)});
      notes.emplace_back();
    }
    std::vector<std::size_t> width(7, 0);
    for (const auto& row : rows) {
      for (std::size_t k = 0; k < row.size(); ++k) width[k] = std::max(width[k], row[k].size());
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& row = rows[i];
      std::string line = "  ";
      for (std::size_t k = 0; k < row.size(); ++k) {
        // The radius left-aligned, the numbers and ranges right-aligned.
        line += k == 0 ? fmt::format("{:<{}}", row[k], width[k])
                       : fmt::format(" {:>{}}", row[k], width[k]);
      }
      if (i > 0 && !notes[i - 1].empty()) line += "  " + notes[i - 1];
      out += line + "\n";
    }
  }
  return out;
}

}  // namespace gaitcont
