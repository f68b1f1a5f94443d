// Heat maps of a scan CSV (scan/scan.h) rendered headless with gnuplot: for a gait scan the
// speed and the largest |Floquet multiplier|, for a basin scan the steps to the gait; each
// with the stability boundary marked (gait: between stable and unstable-or-failed neighbours,
// i.e. where |mu|max crosses 1 or the gait ends; basin: the edge of the basin, between points
// that reach the gait and points that do not). Points without a value (failed) are left white
// and marked with a grey dot (a gait scan) or with a marker per failure (a basin scan: a
// fall, the controller singularity, no heel strike, not arrived).
//
// The grid must have two axes of at least two values each: the first axis is drawn up (y),
// the second, the grid's fastest, across (x). Axis labels carry the units of the model's
// parameters (gait) or section coordinates (basin).
//
// Colours: the speed on a perceptually uniform scale (viridis), the largest |multiplier| on a
// diverging scale centred at 1 (blue stable, red unstable, white at the boundary), the stable
// region (gait) green on grey. Curves given in the options (e.g. bifurcation curves,
// continuation/bifurcation_curve.h) are drawn over every map.
//
// Files, for CSV `DIR/NAME.csv` and out_dir OUT: OUT/NAME_speed.{svg,png},
// OUT/NAME_max_multiplier.{svg,png} and OUT/NAME_stable_region.{svg,png} (gait) or
// OUT/NAME_steps.{svg,png} (basin), with the data (.dat) and gnuplot scripts (.gp) beside
// them. Images are written under temporary names and renamed once gnuplot succeeded.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace gaitcont {

// A curve drawn over the maps, in the grid's coordinates (x: the second axis, y: the first).
struct ScanFigureCurve {
  std::string title;  // the legend entry, shown as it is
  std::vector<std::pair<double, double>> points;
  std::string colour = "black";  // a gnuplot colour name or "#rrggbb"
};

struct ScanFigureOptions {
  std::string out_dir = "figures";
  int width = 900;   // image width (px; the SVG's size too)
  int height = 700;  // image height
  // The model whose parameter (and section) units label the axes.
  std::string model = "torso_biped";
  // Colour range of the |mu|max map: [0, this] (larger values saturate). 2 shows the
  // boundary at 1 in the middle of the scale.
  double max_multiplier_range = 2.0;
  std::string gnuplot = "gnuplot";
  // Basin maps: the gait's section point z* (all its coordinates, in the model's section
  // order) marked on the map, and the coordinates not on the axes named with the value they
  // are held at. Empty: not shown.
  std::vector<std::pair<std::string, double>> gait_point;
  // The maps' titles: "<title> in the (x, y) plane: <map>" (default: "<map> (<CSV's name>)").
  std::string title;
  std::vector<ScanFigureCurve> curves;

  bool IsValid(std::string* why) const;
};

// Renders the heat maps of the scan CSV `csv_path`; returns the image files (svg, png).
// Throws std::invalid_argument for a file that is not a two-axis scan CSV or bad options,
// std::runtime_error when gnuplot fails.
std::vector<std::string> RenderScanFigures(const std::string& csv_path,
                                           const ScanFigureOptions& options);

}  // namespace gaitcont
