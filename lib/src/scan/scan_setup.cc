#include "gaitcont/scan/scan_setup.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "gaitcont/common/csv_number.h"
#include "gaitcont/common/interrupt.h"
#include "gaitcont/continuation/gait_finder.h"

namespace gaitcont {

namespace {

std::vector<std::pair<std::string, double>> Settings(const Grid& grid,
                                                     const std::vector<double>& x) {
  std::vector<std::pair<std::string, double>> s;
  for (std::size_t k = 0; k < grid.axes.size(); ++k) s.emplace_back(grid.axes[k].name, x[k]);
  return s;
}

std::string GaitFailure(const GaitResult& g) {
  const FixedPointSummary& f = g.fixed_point;
  if (!g.converged && !g.attempts.empty()) {
    // The gait finder: what ended the first homotopy that located an end (the branch of the
    // neighbour or the reference stops before this cell: a fold, or a physical end), else
    // no gait found by any strategy.
    for (const auto& a : g.attempts) {
      if (!a.end.empty()) return a.end == "fold" ? "beyond_fold" : a.end;
    }
    return "no_gait_found";
  }
  if (!g.converged) {
    if ((f.termination == FixedPointTermination::kStepFailed ||
         f.termination == FixedPointTermination::kWarmupFailed) &&
        !f.record.ok()) {
      return std::string(ToString(f.record.outcome));
    }
    return std::string(ToString(f.termination));
  }
  if (!g.record.ok()) return std::string(ToString(g.record.outcome));
  const FloquetResult* fl = g.floquet();
  if (fl == nullptr || !fl->ok) return "floquet_failed";
  return "ok";
}

// A gait cell at grid index `index`, the work map set to its parameters; status
// invalid_parameters (and false) when the model refuses the set.
bool StartCell(const Grid& grid, ReturnMap* work, long index, ScanPoint* p) {
  p->index = index;
  p->coordinates = grid.Point(index);
  try {
    work->SetParameters(Settings(grid, p->coordinates), {});
  } catch (const std::invalid_argument&) {
    p->status = "invalid_parameters";
    return false;
  }
  return true;
}

// The cell's status and, when it has a gait, the gait's numbers; `from` (optional) is the
// solved cell it was reached from.
void FinishCell(const GaitResult& g, const ScanPoint* from, ScanPoint* p) {
  p->status = GaitFailure(g);
  p->iterations = g.fixed_point.iterations;
  if (!p->ok()) return;
  p->z = g.fixed_point.z;
  p->residual = g.fixed_point.residual;
  p->figures = g.figures;
  p->max_multiplier_abs = g.max_multiplier_abs();
  p->stable = g.stable();
  if (g.floquet_exact && g.floquet_exact->ok) p->dp = g.floquet_exact->jacobian;
  if (from != nullptr) p->step_change = (p->z - from->z).lpNorm<Eigen::Infinity>();
}

}  // namespace

ScanSetup::ScanSetup(const ReturnMap& map, const ScanOptions& options)
    : options_(options), map_(map.Clone()) {
  options_.progress = nullptr;
  // DP to ~1e-10 rather than ~1e-11 for a fifth less work: the sensitivities ride on the
  // state's steps (IntegratorOptions::sensitivity_error_control).
  IntegratorOptions io = map_->integrator();
  io.sensitivity_error_control = false;
  map_->set_integrator(io);
  // The CSV has no invariant drift and no refined monitor minimum: no extra step per gait.
  options_.gait.record_extras = false;
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument(why);
  const Grid& g = options_.grid;
  if (options_.kind == ScanKind::kGait) {
    const auto info = map_->parameter_info();
    for (const auto& a : g.axes) {
      const auto it = std::find_if(info.begin(), info.end(),
                                   [&](const ParameterInfo& p) { return p.name == a.name; });
      if (it == info.end()) {
        std::string names;
        for (const auto& p : info) {
          if (!names.empty()) names += ", ";
          names += p.name;
        }
        throw std::invalid_argument(
            fmt::format("--grid: '{}' is not a parameter of model {}: allowed {}", a.name,
                        map_->model_name(), names));
      }
      // Each end of each axis on its own must be admitted (ranges such as R >= 0); whether
      // a combination is (R < a + b) is the point's business: invalid_parameters.
      for (double v : {a.lo, a.hi}) {
        auto m = map_->Clone();
        try {
          m->SetParameter(a.name, v);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(fmt::format("--grid: axis {}: {}", a.name, e.what()));
        }
      }
    }
    return;
  }
  // Basin: the axes are section coordinates.
  const auto names = map_->section_names();
  std::string list;
  for (const auto& n : names) {
    if (!list.empty()) list += ", ";
    list += n;
  }
  for (const auto& a : g.axes) {
    const auto it = std::find(names.begin(), names.end(), a.name);
    if (it == names.end()) {
      throw std::invalid_argument(
          fmt::format("--grid: '{}' is not a section coordinate of model {}: allowed {}", a.name,
                      map_->model_name(), list));
    }
    section_axis_.push_back(static_cast<int>(it - names.begin()));
  }
  GaitFinderOptions fo;
  fo.gait = options_.gait;
  const GaitResult gr = FindGait(*map_, fo);
  const std::string f = GaitFailure(gr);
  if (f != "ok") {
    failure_ = fmt::format("no gait at the model's parameters ({}): {}", f, gr.fixed_point.message);
    return;
  }
  z_star_ = gr.fixed_point.z;
}

std::string ScanSetup::Signature() const {
  const ReturnMap& m = *map_;
  std::string s = fmt::format("kind={}\nmodel={}\ngrid={}\n", ToString(options_.kind),
                              m.model_name(), grid().Spec());
  for (const auto& p : m.parameter_info())
    s += fmt::format("{}={}\n", p.name, CsvNumber(m.GetParameter(p.name)));
  for (const auto& c : m.choice_info()) s += fmt::format("{}={}\n", c.name, m.GetChoice(c.name));
  const IntegratorOptions& io = m.integrator();
  s += fmt::format("integrator={} rtol={} atol={} max_time={} event_tol={}", ToString(io.method),
                   io.rtol, io.atol, io.max_time, io.event_time_tolerance);
  // Named only when off, so that checkpoints written before the switch existed still resume.
  if (!io.anticipate_failures) s += " anticipate_failures=0";
  // How the steps are made (other last digits otherwise): signed so that no checkpoint of
  // another step control is resumed into this one.
  if (!io.sensitivity_error_control) s += " sensitivity_error_control=0";
  if (io.method == IntegrationMethod::kDop853) s += " step_control=predictive";
  if (io.method == IntegrationMethod::kDop853 && io.stiff_switching) s += " stiff=extrapolation8";
  s += " record=solver_step predictor=quadratic";
  s += '\n';
  const FixedPointOptions& f = options_.gait.fixed_point;
  s += fmt::format(
      "solver={} jacobian={} warmup={} warmup_tol={} max_iter={} residual_tol={} fd_step={} "
      "floquet_exact={} floquet_fd={} warm_start={} all_gaits={}\n",
      ToString(f.solver), ToString(f.jacobian), f.warmup_steps, f.warmup_tolerance,
      f.max_iterations, f.residual_tolerance, f.fd_relative_step, options_.gait.floquet_exact,
      options_.gait.floquet_fd, options_.warm_start, options_.all_gaits);
  if (f.initial_guess) s += fmt::format("guess={}\n", fmt::join(*f.initial_guess, ","));
  if (options_.kind == ScanKind::kBasin) {
    s += fmt::format("max_steps={} tol={}\n", options_.max_steps, options_.tolerance);
  }
  return s;
}

std::uint64_t ScanSetup::SignatureHash() const { return Fnv1a64(Signature()); }

bool ScanSetup::WarmStart(ReturnMap* work, const ScanPoint& previous, Behind behind,
                          GaitResult* out, ScanPoint* p) const {
  // Newton from the previous cell's gait, Broyden from its exact DP
  // (FixedPointOptions::initial_jacobian).
  const auto has_dp = [&](const ScanPoint& c) {
    return c.dp.rows() == work->dim() && c.dp.allFinite();
  };
  GaitOptions go = options_.gait;
  go.fixed_point.initial_guess = previous.z;
  if (has_dp(previous)) go.fixed_point.initial_jacobian = previous.dp;
  GaitResult g;
  if (const ScanPoint* b1 = behind.one) {
    // z* and DP extrapolated along the line, equally spaced cells: through two (the secant)
    // to second order in the grid spacing, through three (the quadratic) to third, where the
    // previous cell's are first order. On the 61 x 51 psi x R map: 6 maps a cell from the
    // previous cell, 3.9 from the secant; the quadratic then takes the map's Broyden
    // iterations from 6260 to 4501 (docs/performance.md).
    const ScanPoint* b2 = behind.two;
    GaitOptions predicted = go;
    if (b2 != nullptr) {
      predicted.fixed_point.initial_guess = SectionVector(3.0 * previous.z - 3.0 * b1->z + b2->z);
    } else {
      predicted.fixed_point.initial_guess = SectionVector(2.0 * previous.z - b1->z);
    }
    if (b2 != nullptr && has_dp(previous) && has_dp(*b1) && has_dp(*b2)) {
      predicted.fixed_point.initial_jacobian =
          SectionMatrix(3.0 * previous.dp - 3.0 * b1->dp + b2->dp);
    } else if (has_dp(previous) && has_dp(*b1)) {
      predicted.fixed_point.initial_jacobian = SectionMatrix(2.0 * previous.dp - b1->dp);
    }
    g = SolveGait(*work, predicted);
  }
  if (behind.one == nullptr || GaitFailure(g) != "ok") g = SolveGait(*work, go);
  p->warm_start = GaitFailure(g) == "ok";
  if (!p->warm_start) return false;
  // Newton from a neighbour can land on another gait where two coexist (near a fold): a
  // change of stability, or a jump of z* much larger than the previous cell's, is checked
  // by following the neighbour's gait to this cell (homotopy), which stays on its branch.
  const double jump = (g.fixed_point.z - previous.z).lpNorm<Eigen::Infinity>();
  const bool suspicious = g.stable() != previous.stable ||
                          (previous.step_change > 0 && jump > 4.0 * previous.step_change);
  p->found_by = "warm_start";
  if (suspicious) {
    GaitFinderOptions fo;
    fo.gait = options_.gait;
    fo.gait.fixed_point.initial_guess.reset();
    fo.warmup = fo.multistart = false;
    fo.source = Source(*work, previous);
    fo.references = false;  // only the neighbour's branch
    fo.max_homotopy_points = 60;
    GaitResult h = FindGait(*work, fo);
    if (h.converged) {
      if ((h.fixed_point.z - g.fixed_point.z).lpNorm<Eigen::Infinity>() > 1e-6) g = std::move(h);
      p->found_by = "homotopy";
    } else {
      p->branch_switch = true;  // the neighbour's branch does not reach this cell
    }
  }
  *out = std::move(g);
  return true;
}

ScanPoint ScanSetup::SolveGaitPoint(ReturnMap* work, long index, const ScanPoint* previous,
                                    Behind behind, bool* interrupted) const {
  ScanPoint p;
  if (!StartCell(grid(), work, index, &p)) return p;
  const bool have_previous = previous != nullptr && previous->ok() && options_.warm_start;
  GaitResult g;
  const bool solved = have_previous && WarmStart(work, *previous, behind, &g, &p);
  if (!solved) {
    // Cold, first pass: walking from the model's default start (and the multi-start). The
    // homotopies come in the second pass (FollowToPoint), from the nearest solved cell.
    GaitFinderOptions fo;
    fo.gait = options_.gait;
    fo.homotopy = false;
    g = FindGait(*work, fo);
    if (const GaitAttempt* by = g.found_by()) {
      p.found_by = std::string(ToString(by->strategy));
      // Found, but not from the previous cell's gait: maybe another branch.
      p.branch_switch = have_previous;
    }
  }
  if (options_.all_gaits && !InterruptRequested()) {
    // Every strategy, and the cell's gait (found above) counted with the ones they find.
    GaitFinderOptions fo;
    fo.gait = options_.gait;
    fo.all_gaits = true;
    if (have_previous) fo.source = Source(*work, *previous);
    const GaitResult all = FindGait(*work, fo);
    std::vector<const GaitResult*> found;
    if (all.converged) found.push_back(&all);
    for (const auto& o : all.other_gaits) found.push_back(&o);
    const bool have = GaitFailure(g) == "ok";
    p.gaits = have ? 1 : 0;
    for (const GaitResult* f : found) {
      if (have && (f->fixed_point.z - g.fixed_point.z).lpNorm<Eigen::Infinity>() < 1e-7) continue;
      ++p.gaits;
      p.other_gaits +=
          fmt::format("{}{}/{}/{}", p.other_gaits.empty() ? "" : ";", CsvNumber(f->figures.speed),
                      CsvNumber(f->max_multiplier_abs()), f->stable() ? 1 : 0);
    }
    if (!have && all.converged) g = all;  // the finder's first gait is the cell's
  }
  if (InterruptRequested()) {
    *interrupted = true;
    return p;
  }
  FinishCell(g, have_previous ? previous : nullptr, &p);
  return p;
}

HomotopySource ScanSetup::Source(const ReturnMap& work, const ScanPoint& point) const {
  HomotopySource src;
  auto at = work.Clone();
  at->SetParameters(Settings(grid(), point.coordinates), {});
  for (const auto& info : at->parameter_info()) {
    src.values.emplace_back(info.name, at->GetParameter(info.name));
  }
  std::string name;
  for (std::size_t k = 0; k < grid().axes.size(); ++k) {
    name += fmt::format("{}{} = {}", k ? ", " : "", grid().axes[k].name,
                        FormatDouble(point.coordinates[k]));
  }
  src.name = "the neighbouring cell " + name;
  src.z = point.z;
  return src;
}

ScanPoint ScanSetup::FollowToPoint(ReturnMap* work, long index, const ScanPoint* source,
                                   bool* end_located) const {
  ScanPoint p;
  *end_located = false;
  if (!StartCell(grid(), work, index, &p)) return p;
  GaitFinderOptions fo;
  fo.gait = options_.gait;
  fo.warmup = fo.multistart = false;  // walked in the first pass
  if (source != nullptr) {
    fo.source = Source(*work, *source);
    fo.references = false;  // the solved cell's branch only
    // Whether the neighbour's branch reaches this cell is all the scan needs: where it ends
    // on the way, no cell beyond has a gait on it, and locating that end finely (bisecting
    // stiff steps next to the controller singularity) would cost more than the whole line.
    fo.homotopy_end_tolerance = 0.05;
    fo.homotopy_max_step = 0.5;  // a short path: half of it per step (docs/performance.md)
  }
  const GaitResult g = FindGait(*work, fo);
  for (const auto& a : g.attempts) *end_located = *end_located || !a.end.empty();
  FinishCell(g, source, &p);
  if (p.ok()) p.found_by = "homotopy";
  return p;
}

// A line in two passes. First, in order, each cell by Newton from the previous solved cell,
// else by walking (the cheap strategies). Second, each cell left without a gait, nearest to a
// solved cell first: Newton from that cell's gait, else the gait followed to it by homotopy
// (a line without a solved cell: the gait finder from the model's references). Where the branch
// followed from a solved cell ends before a cell (a fold, a physical end), every cell farther along
// the line on that side lies on the same ray from the solved cell and shares that end: it is not
// followed again. Each line is computed alone, so the CSV does not depend on threads or ranks.
std::vector<ScanPoint> ScanSetup::SolveGaitLine(ReturnMap* work, long line,
                                                bool* interrupted) const {
  const int n = grid().line_length();
  std::vector<ScanPoint> out;
  out.reserve(n);
  std::optional<ScanPoint> previous;  // the line's last solved cell
  for (int i = 0; i < n; ++i) {
    // The cells behind this one extrapolated from: those with gaits, each reached from the
    // one before it by Newton (the same branch). `out` is reserved: no reallocation.
    const auto same_branch = [&](int k) {
      return out[k].ok() && out[k - 1].ok() && out[k].warm_start && !out[k].branch_switch;
    };
    Behind behind;
    if (i >= 2 && same_branch(i - 1)) {
      behind.one = &out[i - 2];
      if (i >= 3 && same_branch(i - 2)) behind.two = &out[i - 3];
    }
    out.push_back(
        SolveGaitPoint(work, line * n + i, previous ? &*previous : nullptr, behind, interrupted));
    if (*interrupted) return {};
    if (out.back().ok()) previous = out.back();
  }
  if (!options_.warm_start) return out;
  std::vector<bool> tried(n, false);
  // (source cell, side) -> the status of the end its branch reaches on that side.
  std::map<std::pair<int, int>, std::string> ends;
  for (;;) {
    // The untried cell without a gait nearest to a solved one (ties: the lower index).
    int best = -1, best_source = -1, best_distance = n + 1;
    for (int i = 0; i < n; ++i) {
      if (out[i].ok() || tried[i]) continue;
      int source = -1, distance = n + 1;
      for (int j = 0; j < n; ++j) {
        if (out[j].ok() && std::abs(i - j) < distance) {
          distance = std::abs(i - j);
          source = j;
        }
      }
      if (distance < best_distance) {
        best = i;
        best_source = source;
        best_distance = distance;
      }
    }
    if (best < 0) break;
    tried[best] = true;
    const ScanPoint first_pass = out[best];
    const int side = best_source < 0 ? 0 : (best > best_source ? 1 : -1);
    if (const auto it = ends.find({best_source, side}); best_source >= 0 && it != ends.end()) {
      out[best].status = it->second;  // beyond the end already located on this side
      continue;
    }
    // Newton from the solved neighbour first, as in the first pass (a few maps where the
    // homotopy takes tens); the homotopy where that fails.
    ScanPoint p;
    bool warm = false;
    if (best_source >= 0 && StartCell(grid(), work, line * n + best, &p)) {
      GaitResult g;
      if (WarmStart(work, out[best_source], {}, &g, &p)) {
        FinishCell(g, &out[best_source], &p);
        warm = p.ok();
      }
    }
    bool end_located = false;
    if (!warm) {
      p = FollowToPoint(work, line * n + best, best_source >= 0 ? &out[best_source] : nullptr,
                        &end_located);
    }
    if (InterruptRequested()) {
      *interrupted = true;
      return {};
    }
    if (p.ok() || end_located || p.status == "invalid_parameters") {
      p.iterations = p.ok() ? p.iterations : first_pass.iterations;
      out[best] = std::move(p);
      if (end_located && best_source >= 0) ends[{best_source, side}] = out[best].status;
    } else {
      out[best].status = "no_gait_found";
    }
  }
  return out;
}

std::vector<ScanPoint> ScanSetup::SolveLine(ReturnMap* work, long line, bool* interrupted) const {
  *interrupted = false;
  if (options_.kind == ScanKind::kGait) return SolveGaitLine(work, line, interrupted);
  std::vector<ScanPoint> out;
  const int n = grid().line_length();
  out.reserve(n);
  for (int i = 0; i < n; ++i) {
    out.push_back(WalkBasinPoint(*work, line * n + i, interrupted));
    if (*interrupted) return {};
  }
  return out;
}

}  // namespace gaitcont
