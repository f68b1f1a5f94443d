// Fig. 10 of [UVPDW]: walking speed against l_T, m_T and psi, one curve per foot radius R,
// drawn from the CSV files of the parametric study (studies/fig10_study.h,
// `gaitcont study fig10`): stable gaits solid, unstable ones dashed, the located bifurcations
// (fold, period doubling, Neimark-Sacker) and the physical ends of the branches (controller
// singularity, fall, no heel strike) marked, one legend entry per kind.
#pragma once

#include <string>
#include <vector>

#include "gaitcont/io/figures.h"

namespace gaitcont {

// The curves of one panel as read from a study CSV (branch_output.h's columns).
struct Fig10Curve {
  std::string label;  // e.g. "R=0.2"
  // Branch order; `stable` 1 or 0 for a gait, -1 for an event row (its located value).
  struct Point {
    double value = 0.0, speed = 0.0;
    int stable = 0;
    std::string event;  // empty for a gait
  };
  std::vector<Point> points;
};
struct Fig10PanelData {
  std::string parameter;  // the continued parameter (the CSV's `param` column)
  std::vector<Fig10Curve> curves;
};

// Reads a study CSV; throws std::invalid_argument naming the file and what is wrong.
Fig10PanelData ReadFig10Csv(const std::string& csv_path);

// Renders fig10_<param>.{dat,gp,svg,png} for each CSV and fig10.{gp,svg,png} with the panels
// side by side (FigureOptions' width and height are those of one panel). Returns the files.
std::vector<std::string> RenderFig10(const std::vector<std::string>& csv_paths,
                                     const FigureOptions& options);

}  // namespace gaitcont
