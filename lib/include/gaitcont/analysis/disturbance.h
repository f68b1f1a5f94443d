// Disturbances of a walking gait and the gait indicators measured on each step, as in Hobbelen
// and Wisse, "A disturbance rejection measure for limit cycle walkers: the gait sensitivity
// norm", IEEE T-RO 23(6), 2007 (Sec. III): a disturbance d_k acts on step k, the indicators
// e_k are figures of step k.
//
// Two kinds of disturbance, on any model:
//  - `floor`: the heel strike of the disturbed step lands on a floor d higher than the stance
//    foot's (d < 0: a step down), along the slope normal, in the model's length unit; needs
//    the model's floor-height hook (sim/floor_step.h);
//  - `push:NAME`: the section coordinate NAME (a rate, e.g. push:thetadot1) changed by d just
//    after the heel strike that starts the disturbed step (a push, an impulse at the strike).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

struct Disturbance {
  enum class Kind { kFloor, kPush };
  Kind kind = Kind::kFloor;
  int coordinate = -1;  // the pushed section coordinate (kPush)
  std::string name;     // "floor", "push:thetadot1"
};

// "floor" or "push:NAME" (NAME one of map.section_names()); throws std::invalid_argument
// naming `field` and the allowed values (and when the model has no floor-height hook).
Disturbance ParseDisturbance(const ReturnMap& map, std::string_view text,
                             std::string_view field = "disturbance");

// The gait indicators: figures of one step.
enum class Indicator { kStepTime, kStepLength, kSpeed };
std::string_view ToString(Indicator indicator);  // "step_time", "step_length", "speed"
// Throws std::invalid_argument naming `field` and the allowed names.
Indicator IndicatorFromString(std::string_view text, std::string_view field = "indicator");
double IndicatorValue(Indicator indicator, const StepRecord& step);

// A walk from the gait's section state z_star with disturbance `d` of size `amplitude` on
// step 0, then `steps` - 1 undisturbed steps. After a floor disturbance the state is off the
// section (the post-impact configuration is not the model's guard), so step 1 starts from the
// full state; from step 2 on every state is on the section again. Stops at a failed step
// (the last record's outcome says which). Honours stop requests (the last step's outcome is
// kInterrupted).
std::vector<StepRecord> DisturbedWalk(const ReturnMap& map, const SectionVector& z_star,
                                      const Disturbance& d, double amplitude, int steps);

}  // namespace gaitcont
