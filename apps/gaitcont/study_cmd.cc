// gaitcont study fig10: the parametric study of [UVPDW] Fig. 10 as CSV files; gaitcont study
// stability: the region of stable walking in two-parameter planes (scans and bifurcation
// curves) as CSV files.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "common.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/continuation/bifurcation_curve.h"
#include "gaitcont/io/parameter_settings.h"
#include "gaitcont/io/specs.h"
#include "gaitcont/models.h"
#include "gaitcont/studies/fig10_study.h"
#include "gaitcont/studies/stability_study.h"

namespace gaitcont::cli {

namespace {

// "R=0:0.45:19,psi=-0.2:0.1:31": p2 (drawn up) first, p1 (across) last, as a scan grid.
StabilityPlane ParsePlane(const std::string& spec) {
  const Grid g = ParseGrid(spec, "--plane");
  if (g.axes.size() != 2) {
    throw std::invalid_argument(
        fmt::format("--plane: '{}' has {} axes: a plane is P2=LO:HI:N,P1=LO:HI:N (2 axes)", spec,
                    g.axes.size()));
  }
  StabilityPlane p;
  p.parameter2 = g.axes[0].name;
  p.from2 = g.axes[0].lo;
  p.to2 = g.axes[0].hi;
  p.points2 = g.axes[0].n;
  p.parameter = g.axes[1].name;
  p.from = g.axes[1].lo;
  p.to = g.axes[1].hi;
  p.points = g.axes[1].n;
  return p;
}

int RunStability(const std::string& out, const std::vector<std::string>& plane_specs,
                 double max_step_time, int threads, bool quiet) {
  StabilityStudyOptions o;
  if (!plane_specs.empty()) {
    o.planes.clear();
    for (const auto& s : plane_specs) o.planes.push_back(ParsePlane(s));
  }
  o.max_step_time = max_step_time;
  o.threads = threads;
  auto map = MakeReturnMap(std::string(kDefaultModel));  // Table I
  std::string why;
  if (!o.IsValid(*map, &why)) {
    throw std::invalid_argument(NameOption(why, {{"max_step_time", "--max-step-time"},
                                                 {"threads", "--threads"},
                                                 {"plane", "--plane"},
                                                 {"planes", "--plane"}}));
  }
  MakeOutputDirectory(out, "--out");
  std::vector<std::string> scan_paths;
  for (const auto& p : o.planes) {
    scan_paths.push_back((std::filesystem::path(out) / StabilityScanFile(p)).string());
    CheckOutputPath(scan_paths.back(), "--out");
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (!quiet) {
    o.progress = [t0](const std::string& stage) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cerr << fmt::format("study {:.1f} s: {}\n", s, stage);
    };
  }
  const StabilityStudy study = RunStabilityStudy(*map, o);
  if (study.interrupted) return kExitNumericalFailure;  // main() reports the interrupt
  std::cout << StabilityReport(study);
  for (std::size_t i = 0; i < study.planes.size(); ++i) {
    const StabilityPlaneResult& p = study.planes[i];
    if (p.scan_csv.empty()) continue;
    WriteFileAtomically(scan_paths[i], p.scan_csv);
    std::cout << "wrote " << scan_paths[i] << "\n";
    for (std::size_t k = 0; k < p.curves.size(); ++k) {
      const std::string path = (std::filesystem::path(out) /
                                StabilityCurveFile(p.plane, p.curves[k], static_cast<int>(k + 1)))
                                   .string();
      CheckOutputPath(path, "--out");
      WriteFileAtomically(path, CurveCsv(p.curves[k], *map));
      std::cout << "wrote " << path << "\n";
    }
  }
  return study.IsSolutionUsable() ? kExitOk : kExitNumericalFailure;
}

}  // namespace

Command AddStudyCommand(CLI::App& app) {
  struct Args {
    std::string name, out = ".", radii;
    std::vector<std::string> planes;
    double step_scale = 1.0;
    int threads = 0;
    double max_step_time = Fig10Options{}.max_step_time;
    bool past_folds = false, quiet = false;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand(
      "study", "Run a study: fig10 (the paper's Fig. 10) or stability (the stable region)");
  sub->add_option("name", args->name,
                  "fig10 (speed against l_T, m_T, psi for four R) or stability (the region of "
                  "stable walking in the "
                  "(psi, R) and (l_T, R) planes: scans and bifurcation curves)")
      ->required();
  sub->add_option("--out", args->out,
                  "Directory for the CSVs (fig10_<param>.csv; stability_<plane>_scan.csv and "
                  "stability_<plane>_<fold|pd|ns>_<k>.csv)")
      ->capture_default_str();
  sub->add_option("--R", args->radii,
                  "fig10: foot radii, comma-separated (default 0.1,0.2,0.3,0.4)");
  sub->add_option("--plane", args->planes,
                  "stability: a plane P2=LO:HI:N,P1=LO:HI:N (P1 across, P2 up; repeatable; default "
                  "R=0:0.45:19,psi=-0.2:0.1:31 and R=0:0.45:19,l_T=0:1.2:31)");
  sub->add_option("--step-scale", args->step_scale,
                  "Multiplies the sweeps' steps (l_T 1/60 m, m_T 1/3 kg, psi 0.003 rad); "
                  "0.01..50")
      ->capture_default_str();
  sub->add_option("--max-step-time", args->max_step_time,
                  "A step that has not struck the ground after this long fails (s)")
      ->capture_default_str();
  sub->add_flag("--past-folds", args->past_folds, "Continue the branches past their folds");
  sub->add_option("--threads", args->threads, "Threads (0: the machine's cores)")
      ->capture_default_str();
  sub->add_flag("--quiet", args->quiet, "No progress on stderr");
  sub->footer(
      "Exit status: 0 done (fig10: every branch started; stability: every scan complete), 3 not, 2 "
      "bad input, "
      "130 interrupted.\nDraw the CSVs with `gaitcont figures fig10|stability --study DIR`.");
  return {sub, [args, sub]() {
            const Args& a = *args;
            if (a.name != "fig10" && a.name != "stability") {
              throw std::invalid_argument(
                  fmt::format("study '{}' is not allowed: fig10 or stability", a.name));
            }
            if (a.name == "stability") {
              if (sub->count("--R") > 0) throw std::invalid_argument("--R: only for fig10");
              if (a.step_scale != 1.0) throw std::invalid_argument("--step-scale: only for fig10");
              if (a.past_folds) throw std::invalid_argument("--past-folds: only for fig10");
              return RunStability(a.out, a.planes, a.max_step_time, a.threads, a.quiet);
            }
            if (!a.planes.empty()) throw std::invalid_argument("--plane: only for stability");
            Fig10Options o;
            if (sub->count("--R") > 0) o.foot_radii = ParseNumberList(a.radii, "--R");
            o.step_scale = a.step_scale;
            o.max_step_time = a.max_step_time;
            o.continue_past_folds = a.past_folds;
            o.threads = a.threads;
            std::string why;
            if (!o.IsValid(&why)) {
              throw std::invalid_argument(NameOption(why, {{"step_scale", "--step-scale"},
                                                           {"max_step_time", "--max-step-time"},
                                                           {"threads", "--threads"},
                                                           {"foot", "--R"}}));
            }
            MakeOutputDirectory(a.out, "--out");
            std::vector<std::string> paths;
            for (const auto& s : o.sweeps) {
              paths.push_back(
                  (std::filesystem::path(a.out) / ("fig10_" + s.parameter + ".csv")).string());
              CheckOutputPath(paths.back(), "--out");
            }
            const auto t0 = std::chrono::steady_clock::now();
            auto last = t0;
            if (!a.quiet) {
              o.progress = [&](const ContinuationProgress& p) {
                const auto now = std::chrono::steady_clock::now();
                if (now - last < std::chrono::milliseconds(500)) return;
                last = now;
                std::cerr << fmt::format("study fig10: {:.1f} s, branch {}: {} points\n",
                                         std::chrono::duration<double>(now - t0).count(), p.label,
                                         p.points);
              };
            }
            const Fig10Study study = RunFig10Study(o);
            std::cout << Fig10Report(study);
            for (std::size_t s = 0; s < study.sweeps.size(); ++s) {
              WriteFileAtomically(paths[s], Fig10Csv(study, s));
              std::cout << "wrote " << paths[s] << "\n";
            }
            return study.IsSolutionUsable() ? kExitOk : kExitNumericalFailure;
          }};
}

}  // namespace gaitcont::cli
