// What a model's monitor is: the quantity whose minimum over a stance every gait reports
// (the seed walker's hip rate thetadot_H, which its controller divides by).
#pragma once

#include <limits>
#include <string_view>

namespace gaitcont {

struct MonitorInfo {
  // An identifier: reports write the stance minimum as "<name>_min" (gait JSON, branch CSV,
  // Python dictionaries) and the optimiser's constraint as "min_<name>".
  std::string_view name = "monitor";
  std::string_view symbol = "monitor";  // for text and figure axes, e.g. "thetadot_H"
  std::string_view unit;                // e.g. "rad/s"; empty: dimensionless
  // The least stance minimum a usable gait keeps: the optimiser's default lower bound on it.
  // -infinity: the model asks for none.
  double threshold = -std::numeric_limits<double>::infinity();
  std::string_view description = "the model's monitor";
};

}  // namespace gaitcont
