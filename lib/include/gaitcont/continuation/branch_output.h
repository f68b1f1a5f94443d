// Branches as text a person reads and CSV a spreadsheet reads (the JSON a program parses is
// written by io/json.h).
//
// CSV: one row per branch point and one per event, in branch order (an event's row sits
// between the points it lies between; the two ends of a branch are events too). Columns:
//   branch              index of the branch in the run (0, 1, ...)
//   label               e.g. "R=0.2", "R=0.2/period2@0.0150884"
//   for_param, for_value  the family parameter of --for and its value (empty without one)
//   steps               walker steps per iteration of the map (1; 2 on a period-2 branch)
//   param, value        the continued parameter's name and value
//   event               empty for a point; fold, period_doubling, neimark_sacker,
//                       singularity, fall, no_heel_strike or end for an event
//   speed, period, step_length, specific_resistance   the gait's figures (over `steps` steps)
//   max_multiplier_abs, stable   the largest |multiplier| and whether all are inside 1
//   <section names>     the fixed point z*
//   mu<k>_re, mu<k>_im  the multipliers, largest modulus first
//   monitor_min         the minimum of the model's monitor over the stance (seed: thetadot_H)
//   residual, arclength, bracket   ||P(z) - z||, signed arclength, event bracket
//   termination, message           for the ends: why (BranchTermination) and the details
// Numbers are written in the shortest form that reads back to the same double; a value that
// does not exist (no gait at a failed start) is an empty field, never NaN.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/continuation/branch.h"

namespace gaitcont {

// `map` supplies the section names.
std::string BranchesCsv(const std::vector<BranchSummary>& branches, const ReturnMap& map);
// One BriefReport line per branch, then each branch's report and its table (BranchTable).
std::string BranchesText(const std::vector<BranchSummary>& branches, int every = 1);

// The table of a branch, as AUTO prints one: a row per point and per event in branch order,
//   PT   the row's number along the branch (its row among the branch's rows of the CSV)
//   TY   the label of a special point: LP fold, PD period doubling, NS Neimark-Sacker, EP an
//        end of the branch; empty for a regular point
//   the parameter, speed, period, max |mu| and stability (stable / unstable), and for a
//   special point what it is: an end's reason (reached_to, fold, no_heel_strike, fall,
//   singularity, degenerate_gait, ...), a bifurcation's critical multiplier.
// Only every `every`-th regular point is printed (and the last); special points always.
std::string BranchTable(const BranchSummary& branch, int every = 1);
// The label of an event in the table (LP, PD, NS, EP).
std::string_view TableLabel(const BranchEvent& event);

}  // namespace gaitcont
