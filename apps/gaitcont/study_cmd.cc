// gaitcont study fig10: the parametric study of [UVPDW] Fig. 10 as CSV files.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "common.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/io/parameter_settings.h"
#include "gaitcont/studies/fig10_study.h"

namespace gaitcont::cli {

Command AddStudyCommand(CLI::App& app) {
  struct Args {
    std::string name, out = ".", radii;
    double step_scale = 1.0;
    int threads = 0;
    double max_step_time = Fig10Options{}.max_step_time;
    bool past_folds = false, quiet = false;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand("study", "Reproduce a study of the paper (fig10)");
  sub->add_option("name", args->name, "The study: fig10 (speed against l_T, m_T, psi for four R)")
      ->required();
  sub->add_option("--out", args->out, "Directory for fig10_l_T.csv, fig10_m_T.csv, fig10_psi.csv")
      ->capture_default_str();
  sub->add_option("--R", args->radii, "Foot radii, comma-separated (default 0.1,0.2,0.3,0.4)");
  sub->add_option("--step-scale", args->step_scale,
                  "Multiplies the sweeps' steps (l_T 1/60 m, m_T 1/3 kg, psi 0.003 rad)")
      ->capture_default_str();
  sub->add_option("--max-step-time", args->max_step_time,
                  "A step that has not struck the ground after this long fails (s)")
      ->capture_default_str();
  sub->add_flag("--past-folds", args->past_folds, "Continue the branches past their folds");
  sub->add_option("--threads", args->threads, "Threads (0: the machine's cores)")
      ->capture_default_str();
  sub->add_flag("--quiet", args->quiet, "No progress on stderr");
  sub->footer("Exit status: 0 every branch started, 3 one did not, 2 bad input.");
  return {sub, [args]() {
            const Args& a = *args;
            if (a.name != "fig10") {
              throw std::invalid_argument(
                  fmt::format("study '{}' is not allowed: the one study is fig10", a.name));
            }
            Fig10Options o;
            if (!a.radii.empty()) o.foot_radii = ParseNumberList(a.radii, "--R");
            o.step_scale = a.step_scale;
            o.max_step_time = a.max_step_time;
            o.continue_past_folds = a.past_folds;
            o.threads = a.threads;
            std::string why;
            if (!o.IsValid(&why)) throw std::invalid_argument(why);
            // A missing directory is made when its parent exists (as `scan --figures`).
            if (!std::filesystem::exists(a.out)) {
              std::error_code ec;
              std::filesystem::path dir = std::filesystem::path(a.out).lexically_normal();
              if (dir.filename().empty()) dir = dir.parent_path();  // "study/" -> "study"
              const std::filesystem::path parent = dir.parent_path();
              if (parent.empty() || std::filesystem::is_directory(parent)) {
                std::filesystem::create_directory(a.out, ec);
              }
            }
            if (!std::filesystem::is_directory(a.out)) {
              throw std::invalid_argument(
                  fmt::format("--out: '{}' is not a directory (nor one that can be made)", a.out));
            }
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
