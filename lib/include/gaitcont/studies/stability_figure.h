// Figures of a stability study (studies/stability_study.h) from the CSV files that
// `gaitcont study stability --out DIR` writes: for each plane, the scan's heat maps (speed,
// largest |Floquet multiplier| on a scale diverging at 1, the stable region shaded) with the
// plane's fold, period-doubling and Neimark-Sacker curves drawn over them
// (io/scan_figures.h).
#pragma once

#include <string>
#include <vector>

#include "gaitcont/io/scan_figures.h"

namespace gaitcont {

// The planes whose scan `study_dir` holds (stability_<plane>_scan.csv), and each plane's
// curve files (stability_<plane>_<fold|pd|ns>_<k>.csv), sorted by name.
struct StabilityFiles {
  std::string plane;  // e.g. "psi_R"
  std::string scan_csv;
  std::vector<std::string> curve_csvs;
};
std::vector<StabilityFiles> FindStabilityFiles(const std::string& study_dir);

// Renders the maps of every plane in `study_dir` into options.out_dir; returns the images.
// Throws std::invalid_argument when the directory holds no plane or a file is malformed.
std::vector<std::string> RenderStabilityFigures(const std::string& study_dir,
                                                const ScanFigureOptions& options);

}  // namespace gaitcont
