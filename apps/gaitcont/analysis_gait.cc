#include "analysis_gait.h"

#include <fmt/format.h>

#include <iostream>

#include "common.h"
#include "gaitcont/continuation/gait_finder.h"

namespace gaitcont::cli {

GaitResult FindAnalysisGait(const ReturnMap& map, const std::string& guess, const char* command) {
  GaitFinderOptions fo;
  if (!guess.empty()) fo.gait.fixed_point.initial_guess = ParseSection(guess, map, "--guess");
  GaitResult g = FindGait(map, fo);
  if (!g.converged) {
    std::cout << fmt::format("{}: no gait was found at these parameters\n{}\n", command,
                             GaitSearchSummary(g));
  }
  return g;
}

}  // namespace gaitcont::cli
