// The JSON forms of the library's results, in one place: a `to_json` per result type (found
// by nlohmann-json through argument-dependent lookup, so `OrderedJson j = gait_figures;`
// works), views that pair a result with the return map it needs, and the writers of the
// command line's --json files built from them. The Python module builds its result objects
// from the same values (python/src/common.cc), so the two carry the same fields and numbers.
//
// One rule for numbers everywhere: a finite double is written as it is (the shortest form that
// reads back to the same double), anything else as null. NaN and infinities never reach the
// output; a quantity that does not exist (no gait) is null and the reason is given beside it.
// Objects keep their keys in the order written (nlohmann::ordered_json).
//
// Only the forward declarations of nlohmann-json are included here: the full header is
// costly to compile and needed only where values are built or read (the .cc files).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

#include "gaitcont/continuation/bifurcation_curve.h"
#include "gaitcont/continuation/branch.h"
#include "gaitcont/io/report.h"
#include "gaitcont/optimize/gait_optimizer.h"
#include "gaitcont/poincare/fixed_point.h"
#include "gaitcont/poincare/floquet.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/poincare/return_map.h"
#include "gaitcont/poincare/walk.h"
#include "gaitcont/sim/integrator_options.h"

namespace gaitcont {

using OrderedJson = nlohmann::ordered_json;

// ---- Building blocks ----------------------------------------------------------------------

// The number rule: `v` when finite, else null.
OrderedJson JsonNumber(double v);
// Arrays of numbers under the number rule.
OrderedJson JsonArray(const SectionVector& v);
OrderedJson JsonArray(const std::vector<double>& v);
// The map's parameters as {name: value}: the numeric ones (number rule), then the choices
// (strings), in the model's order.
OrderedJson JsonParams(const ReturnMap& map);
// `j` as written to a file: two-space indentation and a final newline.
std::string JsonText(const OrderedJson& j);
// The map's monitor: {name, symbol, unit, threshold, description}.
OrderedJson JsonMonitor(const ReturnMap& map);
// `j` with its monitor keys named for the map's monitor, at any depth: the building blocks
// write "monitor_min" (the stance minimum) and "min_monitor" (the optimiser's bound), the
// files say "<name>_min" and "min_<name>" (the seed walker: thetaH_dot_min, min_thetaH_dot).
OrderedJson WithMonitorNames(const OrderedJson& j, const ReturnMap& map);

// ---- One form per result type -------------------------------------------------------------

// {re, im, abs}.
void to_json(OrderedJson& j, const Multiplier& m);
// The multipliers, largest modulus first (an empty array when none were computed).
void to_json(OrderedJson& j, const FloquetResult& f);
// {period, step_length, speed, specific_resistance, alpha, monitor_min}: the figures of a
// branch point (a file names monitor_min for the model's monitor: WithMonitorNames).
void to_json(OrderedJson& j, const GaitFigures& f);
// {converged, message}: how a solve ended (a branch's start_solve).
void to_json(OrderedJson& j, const FixedPointSummary& s);
// {strategy, detail, found, message, map_evaluations}: one strategy of the gait finder.
void to_json(OrderedJson& j, const GaitAttempt& a);
// A gait without its map (one of a gait report's other_gaits): {fixed_point, residual,
// period, speed, step_length, multipliers, max_multiplier_abs, stable}; the point and the
// numbers are null unless it converged.
void to_json(OrderedJson& j, const GaitResult& g);
// {method, rtol, atol}.
void to_json(OrderedJson& j, const IntegratorOptions& o);
// One step of a walk: {outcome, [message], z_before, z_after, period, [step_length,
// contact_step_length, speed, input_work, specific_resistance, energy_before_impact,
// energy_after_impact, alpha], invariant_drift, monitor_min, rhs_evaluations}; the
// bracketed keys are present for a completed step only, the message for a failed one.
void to_json(OrderedJson& j, const StepRecord& r);
// {completed, total_time, steps}.
void to_json(OrderedJson& j, const WalkResult& w);
// {name, nlopt_algorithm, nlopt_result, evaluations} (no timings: same input, same bytes).
void to_json(OrderedJson& j, const OptimizerPhase& p);
// {value, z, figures, multipliers, max_multiplier_abs, stable, residual, arclength,
// corrector_iterations}.
void to_json(OrderedJson& j, const BranchPoint& p);
// {event, value, bracket, located, after_point, [z, figures, multipliers, stable] when the
// event carries a gait, [critical, test_value] for a bifurcation or [termination, outcome]
// for an end, message}.
void to_json(OrderedJson& j, const BranchEvent& e);
// {label, settings, steps, origin, parameter, from, to, start, start_solve, termination,
// message, backward_termination, backward_message, points, events, map_evaluations,
// jacobian_evaluations, rejected_steps} (no timings).
void to_json(OrderedJson& j, const BranchSummary& b);
// The optimisation without the map's parameters: {model, vars, bounds, algorithm, seed,
// margin, min_<monitor>, usable, termination, message, optimum, speed, ..., phases, notes}
// (GaitOptimizationView for the whole report).
void to_json(OrderedJson& j, const GaitOptimizationSummary& s);

// One point of a two-parameter curve: {p1, p2, z, multipliers, critical, speed, period,
// step_length, arclength, label}.
void to_json(OrderedJson& j, const CurvePoint& p);
// {kind, parameter, parameter2, termination, message, backward, forward, points,
// map_evaluations} (no timings).
void to_json(OrderedJson& j, const CurveSummary& c);

// ---- Results with the map they were computed on (the command line's files) -----------------

// `gaitcont gait --json`: the model and its parameters, the fixed point, figures,
// multipliers, the solver's account and the gait finder's attempts.
struct GaitView {
  const ReturnMap& map;
  const GaitResult& gait;
  const GaitRunInfo& info;
};
void to_json(OrderedJson& j, const GaitView& v);

// `gaitcont simulate --json`: the model, its parameters and the initial state, then the walk.
struct WalkView {
  const ReturnMap& map;
  const SectionVector& initial;
  const WalkResult& walk;
};
void to_json(OrderedJson& j, const WalkView& v);

// `gaitcont continue --json`: the run's options echoed, the model and its parameters, and
// every branch in full.
struct BranchesView {
  const ReturnMap& map;
  const std::vector<BranchSummary>& branches;
  const ContinuationOptions& options;
};
void to_json(OrderedJson& j, const BranchesView& v);

// `gaitcont optimize --json`: the optimisation, then the parameters held fixed and the
// integrator.
struct GaitOptimizationView {
  const ReturnMap& map;
  const GaitOptimizationSummary& summary;
};
void to_json(OrderedJson& j, const GaitOptimizationView& v);

// The views as file text (JsonText).
std::string GaitReportJson(const ReturnMap& map, const GaitResult& gait, const GaitRunInfo& info);
std::string WalkReportJson(const ReturnMap& map, const SectionVector& z0, const WalkResult& walk);
std::string BranchesJson(const std::vector<BranchSummary>& branches, const ReturnMap& map,
                         const ContinuationOptions& options);
std::string GaitOptimizationReportJson(const ReturnMap& map, const GaitOptimizationSummary& s);

// `gaitcont curve --json`: the model, its parameters, the curve.
std::string CurveJson(const CurveSummary& curve, const ReturnMap& map);

}  // namespace gaitcont
