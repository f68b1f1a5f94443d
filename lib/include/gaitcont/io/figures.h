// Figures rendered headless with gnuplot (Debian's gnuplot-nox): the paper's Fig. 8 (angles,
// rates, hip torque, energy over steps of the periodic gait), Fig. 9 (the stick diagram of one
// step, equal scale on both axes), an animated GIF of the walker, and a plot of any CSV column
// against another. Each figure leaves its data file (.dat), its gnuplot script (.gp) and the
// images (.svg, .png) in the output directory; images are written under a temporary name and
// renamed, so a failed run leaves none half-written.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/poincare/gait.h"

namespace gaitcont {

struct FigureOptions {
  std::string out_dir = "figures";
  int width = 900;           // image width (px; the SVG's size too)
  int height = 600;          // image height
  int steps = 3;             // steps of the gait shown in Fig. 8 and the animation
  double sample_dt = 0.005;  // trajectory sampling (s)
  int stick_poses = 9;       // poses over one step in Fig. 9 (both ends included)
  double frame_dt = 0.04;    // time between animation frames (s); the GIF plays in real time
  std::string gnuplot = "gnuplot";
  // Fig. 10's combined figure: the panels side by side ("1x3") or one above the other ("3x1",
  // a column of a paper). Its text is 1.5 times the panels' in the wide layout, so that it
  // stays legible when the figure is shrunk to a page's width.
  std::string layout = "1x3";
  // Multiplies the font sizes (the terminals' 12 pt SVG and 10 pt PNG text).
  double font_scale = 1.0;

  bool IsValid(std::string* why) const;
};

// Fig. 8 of [UVPDW] over `steps` steps of the periodic gait from z_star. Returns the files.
std::vector<std::string> RenderFig8(const ReturnMap& map, const SectionVector& z_star,
                                    const FigureOptions& options);
// Whether the model draws a stick figure (ReturnMap::Draw at its default start is not
// empty): what Fig. 9 and the animation need.
bool DrawsStickFigure(const ReturnMap& map);
// Fig. 9: poses over one step from z_star, drawn at equal scale.
std::vector<std::string> RenderFig9(const ReturnMap& map, const SectionVector& z_star,
                                    const FigureOptions& options);
// An animated GIF of `steps` steps from z_star.
std::vector<std::string> RenderAnimation(const ReturnMap& map, const SectionVector& z_star,
                                         const FigureOptions& options);

// Plots columns `ys` of a CSV file (with a header row) against column `x` into `out`
// (.svg or .png). Rows whose values are empty (e.g. continuation event rows) are skipped.
// A column named `stable` in the file draws stable points solid and unstable ones dashed.
std::vector<std::string> RenderCsvPlot(const std::string& csv, const std::string& x,
                                       const std::vector<std::string>& ys, const std::string& out,
                                       const std::string& title, const FigureOptions& options);

// Runs gnuplot on a script; throws std::runtime_error with gnuplot's message on failure.
void RunGnuplot(const std::string& gnuplot, const std::string& script);

// Throws std::invalid_argument naming `option` unless `path` ends in .svg or .png (the
// terminals the figures have) and can be written (CheckOutputPath).
void CheckImagePath(const std::string& path, std::string_view option);

// The parameters as one line for titles, e.g. "m=5 m_T=5 ... phi=0.01".
std::string ParameterLine(const ReturnMap& map);

}  // namespace gaitcont
