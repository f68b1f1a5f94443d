// gaitcont figures: the paper's figures and an animation of the gait; gaitcont plot: any CSV.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "common.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/continuation/bifurcation_curve.h"
#include "gaitcont/io/figures.h"
#include "gaitcont/io/parameter_settings.h"
#include "gaitcont/io/scan_figures.h"
#include "gaitcont/models.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/studies/fig10_figure.h"
#include "gaitcont/studies/fig10_study.h"
#include "gaitcont/studies/stability_figure.h"
#include "gaitcont/studies/stability_study.h"

namespace gaitcont::cli {

namespace {

void AddSizeOptions(CLI::App* sub, FigureOptions* o) {
  sub->add_option("--width", o->width, "Image width in pixels (100..8000)")
      ->check(IntegerIn(100, 8000))
      ->capture_default_str();
  sub->add_option("--height", o->height, "Image height in pixels (100..8000)")
      ->check(IntegerIn(100, 8000))
      ->capture_default_str();
}

// Fig. 10: the study's CSVs from `dir` (written by `study fig10`), or a fresh study whose
// CSVs are written to the output directory first.
std::vector<std::string> Fig10Files(const std::string& study_dir, const FigureOptions& fig) {
  namespace fs = std::filesystem;
  std::vector<std::string> csvs;
  std::vector<std::string> files;
  const auto sweeps = Fig10Options::DefaultSweeps();
  if (!study_dir.empty()) {
    for (const auto& s : sweeps) {
      const fs::path p = fs::path(study_dir) / ("fig10_" + s.parameter + ".csv");
      if (!fs::is_regular_file(p)) {
        throw std::invalid_argument(
            fmt::format("--study: '{}' has no {} (write it with `gaitcont study fig10 --out {}`)",
                        study_dir, p.filename().string(), study_dir));
      }
      csvs.push_back(p.string());
    }
  } else {
    fs::create_directories(fig.out_dir);
    for (const auto& s : sweeps) {
      csvs.push_back((fs::path(fig.out_dir) / ("fig10_" + s.parameter + ".csv")).string());
      CheckOutputPath(csvs.back(), "--out");
    }
    std::cerr << "figures fig10: running the parametric study (gaitcont study fig10)...\n";
    const Fig10Study study = RunFig10Study(Fig10Options{});
    for (std::size_t s = 0; s < study.sweeps.size(); ++s)
      WriteFileAtomically(csvs[s], Fig10Csv(study, s));
    files = csvs;
  }
  const auto images = RenderFig10(csvs, fig);
  files.insert(files.end(), images.begin(), images.end());
  return files;
}

// The stability region: the CSVs of `study stability --out DIR` from `study_dir`, or a fresh
// study (default planes) whose CSVs are written to the output directory first.
std::vector<std::string> StabilityFiles(const std::string& study_dir, const FigureOptions& fig) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  std::string dir = study_dir;
  if (dir.empty()) {
    fs::create_directories(fig.out_dir);
    dir = fig.out_dir;
    std::cerr << "figures stability: running the stability study (gaitcont study stability)...\n";
    auto map = MakeReturnMap(std::string(kDefaultModel));
    const StabilityStudy study = RunStabilityStudy(*map, StabilityStudyOptions{});
    if (!study.IsSolutionUsable()) throw std::runtime_error("the stability study did not complete");
    for (const auto& p : study.planes) {
      files.push_back((fs::path(dir) / StabilityScanFile(p.plane)).string());
      CheckOutputPath(files.back(), "--out");
      WriteFileAtomically(files.back(), p.scan_csv);
      for (std::size_t k = 0; k < p.curves.size(); ++k) {
        files.push_back(
            (fs::path(dir) / StabilityCurveFile(p.plane, p.curves[k], static_cast<int>(k + 1)))
                .string());
        CheckOutputPath(files.back(), "--out");
        WriteFileAtomically(files.back(), CurveCsv(p.curves[k], *map));
      }
    }
  }
  ScanFigureOptions so;
  so.out_dir = fig.out_dir;
  so.width = fig.width;
  so.height = fig.height;
  so.model = std::string(kDefaultModel);
  const auto images = RenderStabilityFigures(dir, so);
  files.insert(files.end(), images.begin(), images.end());
  return files;
}

}  // namespace

Command AddFiguresCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    std::string which = "all";
    std::string guess, study, scan_csv;
    FigureOptions fig;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand("figures",
                                 "Render Fig. 8 (trajectories), Fig. 9 (stick diagram), Fig. 10 "
                                 "(parametric study) and an animated GIF");
  args->model.Add(sub);
  sub->add_option("which", args->which,
                  "fig8, fig9, fig10, animation, all (fig10: torso_biped only), stability (the "
                  "stable region "
                  "of torso_biped), or scan (heat maps of --csv)")
      ->check(CLI::IsMember({"fig8", "fig9", "fig10", "animation", "all", "stability", "scan"}))
      ->capture_default_str();
  sub->add_option("--out", args->fig.out_dir, "Output directory")->capture_default_str();
  sub->add_option("--steps", args->fig.steps, "Steps shown in Fig. 8 and the animation (1..100)")
      ->check(IntegerIn(1, 100))
      ->capture_default_str();
  sub->add_option("--guess", args->guess, "Initial guess of the fixed point (as for `gait`)")
      ->check(SectionStateText());
  sub->add_option("--study", args->study,
                  "fig10, stability: draw the CSVs of `study fig10|stability --out DIR` from DIR "
                  "instead of running "
                  "the study");
  sub->add_option("--csv", args->scan_csv, "scan: the CSV of `gaitcont scan` to draw as heat maps");
  AddSizeOptions(sub, &args->fig);
  sub->add_option(
         "--layout", args->fig.layout,
         "fig10: the combined figure's panels side by side (1x3) or one above the other (3x1)")
      ->check(CLI::IsMember({"1x3", "3x1"}))
      ->capture_default_str();
  sub->footer(
      "Needs gnuplot (Debian gnuplot-nox). Exit status: 0 figures written, 3 no gait, 2 bad "
      "input.");
  return {
      sub, [args, sub]() {
        const Args& a = *args;
        std::string why;
        if (!a.fig.IsValid(&why)) throw std::invalid_argument("--" + why);
        CheckFiles(*sub, {{"--csv", a.scan_csv, FileUse::kInput},
                          {"--study", a.study, FileUse::kInput},
                          {"--params", a.model.params_file, FileUse::kInput}});
        if (a.which == "scan" || !a.scan_csv.empty()) {
          if (a.which != "scan") throw std::invalid_argument("--csv: only for `figures scan`");
          if (a.scan_csv.empty())
            throw std::invalid_argument("--csv: `figures scan` needs the scan's CSV");
          ScanFigureOptions so;
          so.out_dir = a.fig.out_dir;
          so.width = a.fig.width;
          so.height = a.fig.height;
          so.model = a.model.model.empty() ? std::string(kDefaultModel) : a.model.model;
          for (const auto& f : RenderScanFigures(a.scan_csv, so))
            std::cout << "wrote " << f << "\n";
          return kExitOk;
        }
        auto map = a.model.Build();
        const bool seed = map->model_name() == kDefaultModel;
        if (a.which == "fig10" && !seed) {
          throw std::invalid_argument(
              fmt::format("fig10: the parametric study is of the torso_biped model, not '{}'",
                          map->model_name()));
        }
        if (!a.study.empty() && a.which != "fig10" && a.which != "all" && a.which != "stability") {
          throw std::invalid_argument("--study: only for fig10, stability (or all)");
        }
        if (a.which == "stability") {
          if (!seed) {
            throw std::invalid_argument(
                fmt::format("stability: the study's planes are of the torso_biped model, not '{}'",
                            map->model_name()));
          }
          for (const auto& f : StabilityFiles(a.study, a.fig)) std::cout << "wrote " << f << "\n";
          return kExitOk;
        }
        std::vector<std::string> files;
        auto add = [&files](std::vector<std::string> f) {
          files.insert(files.end(), f.begin(), f.end());
        };
        if (a.which == "fig10") {
          add(Fig10Files(a.study, a.fig));
          for (const auto& f : files) std::cout << "wrote " << f << "\n";
          return kExitOk;
        }
        // Fig. 9 and the animation draw the model's stick figure: refused before any work for
        // a model that draws none, left out of `all`.
        const bool draws = DrawsStickFigure(*map);
        if (!draws && (a.which == "fig9" || a.which == "animation")) {
          throw std::invalid_argument(
              fmt::format("{}: model {} draws no stick figure (it has no Draw(x, x_offset))",
                          a.which, map->model_name()));
        }
        if (!draws && a.which == "all") {
          std::cerr << fmt::format(
              "figures all: model {} draws no stick figure: fig9 and the animation are left "
              "out\n",
              map->model_name());
        }
        GaitOptions go;
        go.floquet_exact = false;
        if (!a.guess.empty()) go.fixed_point.initial_guess = ParseSection(a.guess, *map, "--guess");
        const GaitResult g = SolveGait(*map, go);
        if (!g.converged) {
          std::cout << "No periodic gait to draw: " << g.fixed_point.message << "\n";
          return kExitNumericalFailure;
        }
        if (a.which == "fig8" || a.which == "all") add(RenderFig8(*map, g.fixed_point.z, a.fig));
        if (a.which == "fig9" || (a.which == "all" && draws))
          add(RenderFig9(*map, g.fixed_point.z, a.fig));
        if (a.which == "animation" || (a.which == "all" && draws))
          add(RenderAnimation(*map, g.fixed_point.z, a.fig));
        if (a.which == "all" && seed) add(Fig10Files(a.study, a.fig));
        for (const auto& f : files) std::cout << "wrote " << f << "\n";
        return kExitOk;
      }};
}

Command AddPlotCommand(CLI::App& app) {
  struct Args {
    std::string csv, x, y, out, title;
    FigureOptions fig;
  };
  auto args = std::make_shared<Args>();
  auto* sub =
      app.add_subcommand("plot", "Plot columns of a `simulate`, `continue` or `study` CSV file");
  sub->add_option("csv", args->csv, "The CSV file (header row of column names)")->required();
  sub->add_option("--x", args->x, "Column on the x axis")->required();
  sub->add_option("--y", args->y, "Column(s) on the y axis, comma-separated")->required();
  sub->add_option("--out", args->out, "Output image, .svg or .png")->required();
  sub->add_option("--title", args->title, "Title (default: the file name)");
  AddSizeOptions(sub, &args->fig);
  sub->footer(
      "A `stable` column draws stable points solid and unstable ones dashed. Needs gnuplot.");
  return {sub, [args, sub]() {
            const Args& a = *args;
            std::string why;
            if (!a.fig.IsValid(&why)) throw std::invalid_argument("--" + why);
            CheckFiles(*sub, {{"csv", a.csv, FileUse::kInput}, {"--out", a.out, FileUse::kOutput}});
            std::vector<std::string> ys;
            std::size_t start = 0;
            for (;;) {
              const std::size_t c = a.y.find(',', start);
              ys.push_back(a.y.substr(start, c - start));
              if (c == std::string::npos) break;
              start = c + 1;
            }
            const auto files =
                RenderCsvPlot(a.csv, a.x, ys, a.out, a.title.empty() ? a.csv : a.title, a.fig);
            std::cout << "wrote " << files.front() << "\n";
            return kExitOk;
          }};
}

}  // namespace gaitcont::cli
