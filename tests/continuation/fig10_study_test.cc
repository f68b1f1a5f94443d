// The claims of [UVPDW] Section V-B about Fig. 10, checked on the computed study (default
// options: R = 0.1, 0.2, 0.3, 0.4 m; l_T in [0, 1] m, m_T in [0, 20] kg, psi in [-0.4, 0.4]
// rad). Where the computation disagrees with a claim, the test pins down the disagreement
// (docs/continuation.md gives the numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gaitcont/studies/fig10_study.h"

namespace gaitcont {
namespace {

constexpr std::size_t kLT = 0, kMT = 1, kPsi = 2;  // the default sweeps, in order
// UVPDW: p / (M g v) = tan(phi) wherever Xdot_g > 0 ([UVPDW] Sec. V-A); the branch's input
// work comes from central differences in p, second order in h ~ 1e-5 (branch.h).
constexpr double kSpecificResistanceTolerance = 1e-8;

class Fig10Test : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { study_ = new Fig10Study(RunFig10Study(Fig10Options{})); }
  static void TearDownTestSuite() { delete study_; }
  static const Fig10Study& study() { return *study_; }
  // The stable points of a branch in parameter order.
  static std::vector<const BranchPoint*> Stable(const BranchSummary& b) {
    std::vector<const BranchPoint*> out;
    const StableRange sr = StableRangeOf(b);
    for (const auto& p : b.points) {
      if (p.stable && p.parameter >= sr.lower && p.parameter <= sr.upper) out.push_back(&p);
    }
    std::sort(out.begin(), out.end(), [](const BranchPoint* a, const BranchPoint* c) {
      return a->parameter < c->parameter;
    });
    return out;
  }
  // Number of consecutive stable pairs whose speed rises (or falls) with the parameter, for
  // parameters in [lo, hi].
  static int Rising(const BranchSummary& b, double lo, double hi) {
    const auto s = Stable(b);
    int n = 0;
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (s[i - 1]->parameter >= lo && s[i]->parameter <= hi &&
          s[i]->figures.speed > s[i - 1]->figures.speed) {
        ++n;
      }
    }
    return n;
  }
  static int Falling(const BranchSummary& b, double lo, double hi) {
    const auto s = Stable(b);
    int n = 0;
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (s[i - 1]->parameter >= lo && s[i]->parameter <= hi &&
          s[i]->figures.speed < s[i - 1]->figures.speed) {
        ++n;
      }
    }
    return n;
  }
  // Speed at parameter p by linear interpolation between the stable points around it.
  static double SpeedAt(const BranchSummary& b, double p) {
    const auto s = Stable(b);
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (s[i - 1]->parameter <= p && p <= s[i]->parameter) {
        const double w = (p - s[i - 1]->parameter) / (s[i]->parameter - s[i - 1]->parameter);
        return (1 - w) * s[i - 1]->figures.speed + w * s[i]->figures.speed;
      }
    }
    return std::nan("");
  }
  static Fig10Study* study_;
};
Fig10Study* Fig10Test::study_ = nullptr;

TEST_F(Fig10Test, EveryBranchStartsStableWithFiftyPoints) {
  ASSERT_TRUE(study().IsSolutionUsable());
  ASSERT_EQ(study().branches.size(), 12u);
  for (const auto& b : study().branches) {
    EXPECT_GE(b.points.size(), 50u) << b.parameter << " " << b.label;
    EXPECT_TRUE(StableRangeOf(b).exists) << b.parameter << " " << b.label;
    for (const auto& p : b.points) ASSERT_FALSE(p.multipliers.empty());
  }
}

TEST_F(Fig10Test, SpecificResistanceIsHeldAtTanPhi) {
  for (const auto& b : study().branches) {
    for (const auto& p : Stable(b)) {
      EXPECT_NEAR(p->figures.specific_resistance, std::tan(0.01), kSpecificResistanceTolerance)
          << b.parameter << " = " << p->parameter << ", " << b.label;
    }
  }
}

// "the walking speed monotonically decreases as l_T increases"
TEST_F(Fig10Test, SpeedFallsWithTorsoLength) {
  for (std::size_t r = 1; r < study().foot_radii.size(); ++r) {  // R = 0.2, 0.3, 0.4
    const auto& b = study().branch(kLT, r);
    EXPECT_EQ(Rising(b, 0.0, 1.0), 0) << b.label;
    EXPECT_GT(Falling(b, 0.0, 1.0), 30) << b.label;
  }
  // Disagreement at R = 0.1: the speed first rises with l_T to an interior maximum, then
  // falls; the claim holds from l_T = 0.3 m (Table I) on.
  const auto& b = study().branch(kLT, 0);
  EXPECT_GT(Rising(b, 0.0, 0.3), 0);
  EXPECT_LT(SpeedAt(b, 0.0), SpeedAt(b, 0.15));
  EXPECT_EQ(Rising(b, 0.3, 1.0), 0);
}

// "the walking speed monotonically decreases as m_T increases"
TEST_F(Fig10Test, SpeedFallsWithTorsoMass) {
  for (std::size_t r : {1u, 2u}) {  // R = 0.2, 0.3: over the whole stable range
    const auto& b = study().branch(kMT, r);
    EXPECT_EQ(Rising(b, 0.0, 20.0), 0) << b.label;
  }
  // From m_T = 3 kg on, for every R.
  for (std::size_t r = 0; r < study().foot_radii.size(); ++r) {
    const auto& b = study().branch(kMT, r);
    EXPECT_EQ(Rising(b, 3.0, 20.0), 0) << b.label;
    EXPECT_GT(Falling(b, 3.0, 20.0), 20) << b.label;
  }
  // Disagreements below 3 kg: at R = 0.1 the speed rises from m_T = 0 to a maximum near
  // 2 kg; at R = 0.4 it dips below 1 kg and recovers by about 3 kg.
  const auto& small = study().branch(kMT, 0);
  EXPECT_LT(SpeedAt(small, 0.0), SpeedAt(small, 2.0));
  const auto& large = study().branch(kMT, 3);
  EXPECT_GT(Rising(large, 0.0, 3.0), 0);
  EXPECT_LT(SpeedAt(large, 1.0), SpeedAt(large, 2.5));
}

// "the walking speed almost monotonically increases with psi"
TEST_F(Fig10Test, SpeedRisesWithTorsoOffset) {
  for (std::size_t r = 0; r < study().foot_radii.size(); ++r) {
    const auto& b = study().branch(kPsi, r);
    const StableRange sr = StableRangeOf(b);
    // Strictly rising up to 0.07 rad; the small fall next to the fold is the "almost".
    EXPECT_EQ(Falling(b, -0.4, 0.07), 0) << b.label;
    EXPECT_GT(sr.speed_at_upper, 2.0 * sr.speed_at_lower) << b.label;
    double v_max = 0.0;
    for (const auto* p : Stable(b)) v_max = std::max(v_max, p->figures.speed);
    EXPECT_LT(v_max - sr.speed_at_upper, 0.02 * v_max) << b.label;
  }
}

// "the larger the foot radius is, the faster the walking speed becomes"
TEST_F(Fig10Test, LargerFeetWalkFaster) {
  for (std::size_t s = 0; s < study().sweeps.size(); ++s) {
    // On a grid over the range where every R has a stable gait.
    double lo = -1e300, hi = 1e300;
    for (std::size_t r = 0; r < study().foot_radii.size(); ++r) {
      const auto stable = Stable(study().branch(s, r));
      lo = std::max(lo, stable.front()->parameter);
      hi = std::min(hi, stable.back()->parameter);
    }
    ASSERT_LT(lo, hi);
    for (int k = 0; k <= 20; ++k) {
      const double p = lo + (hi - lo) * (0.01 + 0.98 * k / 20.0);
      for (std::size_t r = 1; r < study().foot_radii.size(); ++r) {
        EXPECT_GT(SpeedAt(study().branch(s, r), p), SpeedAt(study().branch(s, r - 1), p))
            << study().sweeps[s].parameter << " = " << p << ", R = " << study().foot_radii[r];
      }
    }
  }
}

// "The results confirm that the stable range is wider in the case with large R"
TEST_F(Fig10Test, StableRangeIsWiderForLargerFeet) {
  for (std::size_t s = 0; s < study().sweeps.size(); ++s) {
    for (std::size_t r = 1; r < study().foot_radii.size(); ++r) {
      const StableRange a = StableRangeOf(study().branch(s, r - 1));
      const StableRange b = StableRangeOf(study().branch(s, r));
      EXPECT_GT(b.upper - b.lower, a.upper - a.lower)
          << study().sweeps[s].parameter << ", R = " << study().foot_radii[r];
      // Nested, not just wider.
      EXPECT_LE(b.lower, a.lower + 1e-12);
      EXPECT_GE(b.upper, a.upper - 1e-12);
    }
  }
}

// What ends the stable ranges (docs/continuation.md): a period doubling in l_T, the stall at
// the controller singularity in m_T and psi < 0 (the period grows past the 3 s step limit as
// min thetadot_H -> 0), a fold in psi > 0.
TEST_F(Fig10Test, WhatEndsTheStableRanges) {
  for (std::size_t r = 0; r < study().foot_radii.size(); ++r) {
    const StableRange lt = StableRangeOf(study().branch(kLT, r));
    EXPECT_EQ(lt.upper_end.rfind("period_doubling", 0), 0u) << lt.upper_end;
    EXPECT_EQ(lt.lower_end.rfind("interval end", 0), 0u) << lt.lower_end;
    const BranchSummary& mt = study().branch(kMT, r);
    const StableRange smt = StableRangeOf(mt);
    EXPECT_EQ(smt.upper_end.rfind("no_heel_strike", 0), 0u) << smt.upper_end;
    const BranchEvent& stall = mt.events.back();
    EXPECT_EQ(EventName(stall), "no_heel_strike");
    EXPECT_GT(stall.figures.period, 0.9 * Fig10Options{}.max_step_time);
    EXPECT_LT(stall.figures.monitor_min, 0.2 * mt.points.front().figures.monitor_min);
    const StableRange psi = StableRangeOf(study().branch(kPsi, r));
    EXPECT_EQ(psi.upper_end.rfind("fold", 0), 0u) << psi.upper_end;
    EXPECT_EQ(psi.lower_end.rfind("no_heel_strike", 0), 0u) << psi.lower_end;
  }
}

}  // namespace
}  // namespace gaitcont
