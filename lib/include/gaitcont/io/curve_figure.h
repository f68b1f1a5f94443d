// The figure of a two-parameter bifurcation curve (continuation/bifurcation_curve.h): the curve
// in the (p1, p2) plane, its codimension-two points marked and labelled, and the walking speed
// along it against p2 beside it. Axes carry the parameters' symbols and units.
//
// Files in options.out_dir: curve_<kind>_<p1>_<p2>.{dat,gp,svg,png}. Images are written under
// temporary names and renamed once gnuplot succeeded.
#pragma once

#include <string>
#include <vector>

#include "gaitcont/continuation/bifurcation_curve.h"
#include "gaitcont/io/figures.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

// Renders the curve; returns the files written. Throws std::invalid_argument for bad options
// or a curve without points, std::runtime_error when gnuplot fails.
std::vector<std::string> RenderCurveFigure(const CurveSummary& curve, const ReturnMap& map,
                                           const FigureOptions& options);

}  // namespace gaitcont
