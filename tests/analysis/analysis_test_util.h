// The gaits the analysis tests run on: Table I of [UVPDW] and the compass gait.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "gaitcont/models.h"
#include "gaitcont/poincare/gait.h"

namespace gaitcont::analysis_test {

// Table I (the registry's defaults) at a tight integration tolerance.
inline std::unique_ptr<ReturnMap> TableOne(double rtol = 1e-12) {
  auto map = MakeReturnMap("torso_biped");
  IntegratorOptions io = map->integrator();
  io.rtol = rtol;
  io.atol = rtol * 1e-2;
  map->set_integrator(io);
  return map;
}

// The compass gait (data/params/compass_gait.yaml) on a slope gamma.
inline std::unique_ptr<ReturnMap> CompassGait(double gamma) {
  auto map = MakeReturnMap("torso_biped");
  map->SetParameters({{"m", 5.0},
                      {"m_T", 10.0},
                      {"I", 0.0},
                      {"I_T", 0.0},
                      {"a", 0.5},
                      {"b", 0.5},
                      {"l_T", 0.0},
                      {"R", 0.0},
                      {"gamma", gamma}},
                     {{"control", "passive"}});
  return map;
}

// The compass gait's fixed point at 3 deg in the seed model's section (data/benchmarks/
// compass_gait.yaml, fixed_point_3deg_reproduced at g = 9.81, converted by theta = -q - gamma,
// thetadot = -qdot).
inline SectionVector CompassGaitStart() {
  SectionVector z(3);
  z << -(0.2186688029 + 0.05235987755982989), 1.0923835899, 0.3773739489;
  return z;
}

// The compass gait's period-1 gait at the map's slope: Newton from the 3 deg gait, the slope
// raised in steps of at most 0.2 deg (each gait the next one's guess); stable or not.
inline GaitResult CompassGaitAt(const ReturnMap& map) {
  const double target = map.GetParameter("gamma");
  auto work = map.Clone();
  double gamma = 0.05235987755982989;
  GaitOptions o;
  o.fixed_point.initial_guess = CompassGaitStart();
  for (;;) {
    work->SetParameter("gamma", gamma);
    GaitResult g = SolveGait(*work, o);
    EXPECT_TRUE(g.converged) << gamma << ": " << g.fixed_point.FullReport();
    if (!g.converged || gamma == target) return g;
    o.fixed_point.initial_guess = g.fixed_point.z;
    const double step = 0.2 * 3.14159265358979 / 180;
    gamma = std::abs(target - gamma) <= step ? target : gamma + (target > gamma ? step : -step);
  }
}

// The fixed point with its exact multipliers.
inline GaitResult SolveOrDie(const ReturnMap& map) {
  GaitOptions o;
  GaitResult g = SolveGait(map, o);
  EXPECT_TRUE(g.converged) << g.fixed_point.FullReport();
  return g;
}

}  // namespace gaitcont::analysis_test
