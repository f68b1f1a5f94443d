#include "gaitcont/studies/stability_study.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "csv_record.h"
#include "gaitcont/common/interrupt.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/model/parameter.h"
#include "gaitcont/scan/scan.h"

namespace gaitcont {

namespace {

// The ends where a branch's step starts to fail are located to this fraction of the
// interval: the period diverges there (the controller singularity), and bisecting the stall
// finely costs more than the rest of the branch (as in the Fig. 10 study).
constexpr double kEndTolerance = 1e-4;

const ParameterInfo* InfoOf(const std::vector<ParameterInfo>& infos, const std::string& name) {
  for (const auto& p : infos) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::string ParameterNames(const std::vector<ParameterInfo>& infos) {
  std::string s;
  for (const auto& p : infos) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

bool CheckAxis(const std::vector<ParameterInfo>& infos, const std::string& field,
               const std::string& name, double from, double to, int points, std::string* why) {
  const ParameterInfo* p = InfoOf(infos, name);
  if (p == nullptr) {
    *why = fmt::format("{}: '{}' is not a parameter of the model (allowed: {})", field, name,
                       ParameterNames(infos));
    return false;
  }
  if (!(from < to) || !p->Admits(from) || !p->Admits(to)) {
    *why = fmt::format("{}: {} from {} to {} is out of range: allowed from < to, both in {}", field,
                       name, FormatDouble(from), FormatDouble(to), p->RangeText());
    return false;
  }
  if (points < 2 || points > 1000) {
    *why = fmt::format("{}: {} grid points = {} is out of range: allowed 2..1000", field, name,
                       points);
    return false;
  }
  return true;
}

CurveKind KindOf(BranchEventType type) {
  switch (type) {
    case BranchEventType::kFold:
      return CurveKind::kFold;
    case BranchEventType::kPeriodDoubling:
      return CurveKind::kPeriodDoubling;
    default:
      return CurveKind::kNeimarkSacker;
  }
}

StabilityPlaneResult RunPlane(const ReturnMap& base, const StabilityPlane& plane,
                              const StabilityStudyOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto say = [&options](const std::string& s) {
    if (options.progress) options.progress(s);
  };
  StabilityPlaneResult r;
  r.plane = plane;

  // 1. The branch in p1 at the map's p2.
  say(fmt::format("stability {}: branch in {}", plane.Name(), plane.parameter));
  // Started where the gait finder finds the gait (the map's p1 when it lies in the interval,
  // else the nearer end), as `gaitcont continue` starts.
  ContinuationOptions co;
  co.label = plane.parameter;
  co.parameter = plane.parameter;
  co.from = plane.from;
  co.to = plane.to;
  co.start = DefaultBranchStart(base, plane.parameter, plane.from, plane.to);
  co.end_tolerance = kEndTolerance * (plane.to - plane.from);
  std::vector<BranchJob> jobs(1);
  jobs[0].label = co.label;
  jobs[0].options = co;
  UseGaitFinder(base, co, std::nullopt, &jobs);
  r.branch = std::move(RunBranches(base, jobs, 1).front());

  // 2. A curve through each bifurcation.
  for (const BranchEvent& e : r.branch.events) {
    if (!IsBifurcation(e.type) || !e.located || InterruptRequested()) continue;
    say(fmt::format("stability {}: {} curve from {} = {}", plane.Name(), ToString(e.type),
                    plane.parameter, FormatDouble(e.parameter)));
    CurveOptions cu;
    cu.kind = KindOf(e.type);
    cu.parameter = plane.parameter;
    cu.parameter2 = plane.parameter2;
    cu.from2 = plane.from2;
    cu.to2 = plane.to2;
    cu.min1 = plane.from;
    cu.max1 = plane.to;
    cu.max_step = std::max(plane.to2 - plane.from2, plane.to - plane.from) / 20;
    r.curves.push_back(ContinueBifurcationCurve(base, CurveStart{e.parameter, e.z}, cu));
  }

  // 3. The scan, p2 slow and p1 fast (warm started along p1, as the branch runs).
  say(fmt::format("stability {}: scan of {} x {} points", plane.Name(), plane.points2,
                  plane.points));
  ScanOptions so;
  so.grid.axes = {{plane.parameter2, plane.from2, plane.to2, plane.points2},
                  {plane.parameter, plane.from, plane.to, plane.points}};
  so.threads = options.threads;
  const ScanResult scan = RunScan(base, so);
  if (scan.complete) r.scan_csv = scan.csv;
  r.scan_points = so.grid.size();
  // Stable points: those whose `stable` field is 1.
  std::istringstream in(r.scan_csv);
  std::string line;
  int stable = -1;
  if (std::getline(in, line)) {
    const auto header = internal::SplitCsvRecord(line);
    const auto it = std::find(header.begin(), header.end(), "stable");
    if (it != header.end()) stable = static_cast<int>(it - header.begin());
  }
  while (stable >= 0 && std::getline(in, line)) {
    const auto fields = internal::SplitCsvRecord(line);
    if (static_cast<int>(fields.size()) > stable && fields[stable] == "1") ++r.stable_points;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

std::string StabilityPlane::Name() const { return parameter + "_" + parameter2; }

std::vector<StabilityPlane> StabilityStudyOptions::DefaultPlanes() {
  return {{.parameter = "psi",
           .from = -0.2,
           .to = 0.1,
           .points = 31,
           .parameter2 = "R",
           .from2 = 0.0,
           .to2 = 0.45,
           .points2 = 19},
          {.parameter = "l_T",
           .from = 0.0,
           .to = 1.2,
           .points = 31,
           .parameter2 = "R",
           .from2 = 0.0,
           .to2 = 0.45,
           .points2 = 19}};
}

bool StabilityStudyOptions::IsValid(const ReturnMap& map, std::string* why) const {
  if (planes.empty()) {
    *why = "planes: at least one plane is needed";
    return false;
  }
  const auto infos = map.parameter_info();
  for (const auto& p : planes) {
    if (!CheckAxis(infos, "plane", p.parameter, p.from, p.to, p.points, why)) return false;
    if (!CheckAxis(infos, "plane", p.parameter2, p.from2, p.to2, p.points2, why)) return false;
    if (p.parameter == p.parameter2) {
      *why = fmt::format("plane: the two parameters must differ (both {})", p.parameter);
      return false;
    }
    // The ends against the model's own constraints too (R < a + b, ...).
    for (const auto& [name, value] :
         {std::pair{p.parameter, p.from}, std::pair{p.parameter, p.to},
          std::pair{p.parameter2, p.from2}, std::pair{p.parameter2, p.to2}}) {
      try {
        map.Clone()->SetParameter(name, value);
      } catch (const std::invalid_argument& e) {
        *why = fmt::format("plane {}: {}", p.Name(), e.what());
        return false;
      }
    }
    const double p2 = map.GetParameter(p.parameter2);
    if (p2 < p.from2 || p2 > p.to2) {
      *why = fmt::format(
          "plane {}: the model's {} = {} must lie in [{}, {}] (the branch that starts the "
          "curves runs there)",
          p.Name(), p.parameter2, FormatDouble(p2), FormatDouble(p.from2), FormatDouble(p.to2));
      return false;
    }
  }
  if (!(max_step_time > 0 && std::isfinite(max_step_time))) {
    *why = fmt::format("max_step_time = {} is out of range: allowed > 0 (s)", max_step_time);
    return false;
  }
  if (threads < 0 || threads > 1024) {
    *why = fmt::format("threads = {} is out of range: allowed 0..1024", threads);
    return false;
  }
  return true;
}

bool StabilityStudy::IsSolutionUsable() const {
  if (interrupted || planes.empty()) return false;
  return std::all_of(planes.begin(), planes.end(),
                     [](const StabilityPlaneResult& p) { return !p.scan_csv.empty(); });
}

StabilityStudy RunStabilityStudy(const ReturnMap& map, const StabilityStudyOptions& options) {
  std::string why;
  if (!options.IsValid(map, &why)) throw std::invalid_argument("stability study: " + why);
  const auto t0 = std::chrono::steady_clock::now();
  StabilityStudy study;
  study.model = std::string(map.model_name());
  auto base = map.Clone();
  IntegratorOptions io = base->integrator();
  io.max_time = options.max_step_time;
  base->set_integrator(io);
  for (const auto& plane : options.planes) {
    if (InterruptRequested()) break;
    study.planes.push_back(RunPlane(*base, plane, options));
  }
  study.interrupted = InterruptRequested();
  study.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return study;
}

std::string StabilityScanFile(const StabilityPlane& plane) {
  return fmt::format("stability_{}_scan.csv", plane.Name());
}

std::string StabilityCurveFile(const StabilityPlane& plane, const CurveSummary& curve, int k) {
  return fmt::format("stability_{}_{}_{}.csv", plane.Name(), ToString(curve.kind), k);
}

std::string StabilityReport(const StabilityStudy& study) {
  std::string out = fmt::format("Stability region of model {}\n", study.model);
  for (const auto& p : study.planes) {
    const StabilityPlane& pl = p.plane;
    out += fmt::format(
        "\nplane ({}, {}): {} in [{}, {}], {} in [{}, {}]; scan {} x {}: {} of {} points "
        "stable; {:.2f} s\n",
        pl.parameter, pl.parameter2, pl.parameter, FormatDouble(pl.from), FormatDouble(pl.to),
        pl.parameter2, FormatDouble(pl.from2), FormatDouble(pl.to2), pl.points2, pl.points,
        p.stable_points, p.scan_points, p.seconds);
    out += "  branch   " + p.branch.BriefReport() + "\n";
    if (p.curves.empty()) out += "  no fold, period doubling or Neimark-Sacker on the branch\n";
    for (const auto& c : p.curves) out += "  curve    " + c.BriefReport() + "\n";
  }
  if (study.interrupted) out += "\ninterrupted\n";
  out += fmt::format("\n{:.2f} s\n", study.seconds);
  return out;
}

}  // namespace gaitcont
