// The Ceres fixed-point solver asks the map for its Jacobian only where Ceres linearises:
// residual-only evaluations (every trial point) integrate P alone, not the variational
// equations.
#include <gtest/gtest.h>

#include <cmath>

#include "continuation/toy_maps.h"
#include "gaitcont/poincare/fixed_point.h"

namespace gaitcont {
namespace {

TEST(CeresFixedPointTest, ResidualOnlyCallsDoNotComputeTheJacobian) {
  int maps = 0, jacobians = 0;
  // P(z) = z - 0.5 (z^3 - 2): the fixed point z* = cbrt(2), reached in a few LM steps from 1.
  testing::ToyMap map(
      1,
      [&maps](const SectionVector& z, const testing::ToyParams&) {
        ++maps;
        SectionVector out(1);
        out[0] = z[0] - 0.5 * (z[0] * z[0] * z[0] - 2.0);
        return out;
      },
      [&jacobians](const SectionVector& z, const testing::ToyParams&) {
        ++jacobians;
        SectionMatrix j(1, 1);
        j(0, 0) = 1.0 - 1.5 * z[0] * z[0];
        return j;
      },
      {});
  FixedPointOptions o;
  o.solver = FixedPointSolverType::kCeres;
  o.jacobian = JacobianMethod::kExact;
  SectionVector z0(1);
  z0[0] = 1.0;
  o.initial_guess = z0;
  const FixedPointSummary s = FindFixedPoint(map, o);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  EXPECT_NEAR(s.z[0], std::cbrt(2.0), 1e-12);
  // The solver evaluates P itself at the start and at the end; every Ceres evaluation in
  // between runs the map once, and the Jacobian only at the linearisation points: strictly
  // fewer than the Ceres evaluations (measured 6 of 11; each of them computed it before).
  const int ceres_evaluations = maps - 2;
  EXPECT_GT(jacobians, 0);
  EXPECT_LT(jacobians, ceres_evaluations) << "maps " << maps << ", jacobians " << jacobians;
}

}  // namespace
}  // namespace gaitcont
