// What a model tells the figures about itself: the shapes it draws for stick diagrams and
// animations (in its own length unit, the slope frame's x along the ground and z along its
// normal), and how its trajectory columns group into the panels of a time-history figure.
#pragma once

#include <string>
#include <vector>

namespace gaitcont {

struct Shape {
  enum class Kind { kLine, kCircle, kPoint };
  Kind kind = Kind::kLine;
  double x0 = 0.0, z0 = 0.0;  // line start, circle centre, point
  double x1 = 0.0, z1 = 0.0;  // line end
  double radius = 0.0;        // circle
  double arc_from = 0.0;      // arc of the circle drawn, degrees counter-clockwise from +x
  double arc_to = 360.0;
  std::string role;  // "stance_leg", "swing_leg", "torso", "foot", "hip", ...
};

// One panel of a trajectory figure (Fig. 8 of the paper for the seed walker): trajectory
// columns of one quantity drawn against time.
struct TrajectoryPanel {
  std::string title;                 // e.g. "angular positions"
  std::string ylabel;                // the quantity with its unit, e.g. "angle [rad]"
  std::vector<std::string> columns;  // names from the model's TrajectoryColumns()
};

}  // namespace gaitcont
