// The file forms of the gait analyses (analysis/): JSON through the one serialisation layer
// (io/json.h: the number rule, key order, JsonText), the orbit diagram's CSV, and its figure.
#pragma once

#include <string>

#include "gaitcont/analysis/floor_step_limits.h"
#include "gaitcont/analysis/gait_sensitivity.h"
#include "gaitcont/analysis/lyapunov.h"
#include "gaitcont/analysis/orbit_diagram.h"
#include "gaitcont/io/figures.h"
#include "gaitcont/io/json.h"

namespace gaitcont {

// {ok, message, indicators, fixed_point, max_multiplier_abs, responses: [{disturbance, norm,
// steps, e: [[...], ...] (the first `e_steps` steps)}], map_evaluations}.
void to_json(OrderedJson& j, const SensitivityResult& s);
// {ok, message, exponents, largest, zero_directions, note, steps, z_end, map_evaluations};
// an exponent -infinity (a direction mapped to zero) is null, counted in zero_directions.
void to_json(OrderedJson& j, const LyapunovResult& l);
// {ok, height, bracketed, failed_height, failure, recovery_steps}; height and recovery_steps
// null when no height was recovered from (ok false, the reason in failure).
void to_json(OrderedJson& j, const FloorStepLimit& l);
// {parameter, first_period_doubling, columns: [{value, ok, message, period, states}]}.
void to_json(OrderedJson& j, const OrbitDiagram& d);

// The command line's --json files: {model, params, integrator, ...the result}.
std::string SensitivityJson(const ReturnMap& map, const SensitivityResult& s);
std::string LyapunovJson(const ReturnMap& map, const SectionVector& z0,
                         const LyapunovOptions& options, const LyapunovResult& l);
std::string FloorStepsJson(const ReturnMap& map, const SectionVector& z_star,
                           const FloorStepLimitOptions& options, const FloorStepLimits& l);
std::string OrbitDiagramJson(const ReturnMap& map, const OrbitDiagram& d);

// One row per kept state: `PARAM,k,ok,period,<section names...>`; a column whose walk failed
// is one row with k, the period and the states empty and ok = 0 (no numbers that look like a
// result).
std::string OrbitDiagramCsv(const ReturnMap& map, const OrbitDiagram& d);

// The orbit diagram as points: the section coordinate named `coordinate`, column `column`
// (1-based) of the CSV above, against the parameter, into `out` (.png or .svg). Returns the
// files written (the image, its gnuplot script).
std::vector<std::string> RenderOrbitDiagram(const std::string& csv, const std::string& parameter,
                                            const std::string& coordinate, int column,
                                            const std::string& out, const std::string& title,
                                            const FigureOptions& options);

}  // namespace gaitcont
