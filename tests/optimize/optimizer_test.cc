// The NLopt engine on functions with known optima, its handling of
// undefined points, evaluator failures and bad input, and the warm-start cache.
#include "gaitcont/optimize/optimizer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "gaitcont/io/specs.h"
#include "gaitcont/models.h"
#include "gaitcont/optimize/fixed_point_cache.h"
#include "gaitcont/optimize/gait_optimizer.h"

namespace gaitcont {
namespace {

using ::testing::HasSubstr;

// COBYLA stops when its trust radius falls below xtol (1e-6 of the bound width, 4e-6 on
// [-2, 2]); its iterate then lies within a few radii of the optimum. 1e-4 allows 25 radii.
constexpr double kPointTolerance = 1e-4;
// The objectives below have gradient norm <= 2 near their optima, so a point within
// kPointTolerance has an objective within 2 kPointTolerance; the constrained optimum is
// approached from the feasible side only, where the deficit is first order in the distance.
constexpr double kObjectiveTolerance = 2 * kPointTolerance;

const std::vector<OptimizationAlgorithm> kAll = {
    OptimizationAlgorithm::kCobyla, OptimizationAlgorithm::kDirectL, OptimizationAlgorithm::kMlsl,
    OptimizationAlgorithm::kIsres};

// Maximise x + y on the unit disc inside [-2, 2]^2: optimum (1, 1)/sqrt(2), value sqrt(2),
// with the constraint active.
OptimizationProblem DiscProblem() {
  OptimizationProblem p;
  p.variables = {{"x", -2.0, 2.0}, {"y", -2.0, 2.0}};
  p.start = {0.0, 0.0};
  p.constraint_names = {"disc"};
  p.infeasible_value = -10.0;  // below every feasible x + y (>= -2 sqrt(2))
  p.evaluate = [](const std::vector<double>& x) {
    PointEvaluation e;
    e.defined = true;
    e.objective = x[0] + x[1];
    e.constraints = {x[0] * x[0] + x[1] * x[1] - 1.0};
    return e;
  };
  return p;
}

class AllAlgorithms : public ::testing::TestWithParam<OptimizationAlgorithm> {};

TEST_P(AllAlgorithms, FindsTheConstrainedOptimumOfALinearObjectiveOnADisc) {
  OptimizerOptions o;
  o.algorithm = GetParam();
  const OptimizerSummary s = Maximize(DiscProblem(), o);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  const double r = 1.0 / std::sqrt(2.0);
  EXPECT_NEAR(s.best_x[0], r, kPointTolerance) << s.FullReport();
  EXPECT_NEAR(s.best_x[1], r, kPointTolerance) << s.FullReport();
  EXPECT_NEAR(s.best_objective, std::sqrt(2.0), kObjectiveTolerance);
  // The reported best point is feasible exactly, whatever tolerance NLopt allowed itself.
  ASSERT_EQ(s.best_constraints.size(), 1u);
  EXPECT_LE(s.best_constraints[0], 0.0);
  EXPECT_LE(s.best_x[0] * s.best_x[0] + s.best_x[1] * s.best_x[1], 1.0);
}

TEST_P(AllAlgorithms, FindsAnInteriorOptimumWithAnInactiveConstraint) {
  // Maximise -(x - 0.3)^2 - 2 (y + 0.2)^2 subject to x <= 0.9: optimum (0.3, -0.2), value 0.
  OptimizationProblem p;
  p.variables = {{"x", -1.0, 1.0}, {"y", -1.0, 1.0}};
  p.start = {-0.5, 0.5};
  p.constraint_names = {"x_max"};
  p.infeasible_value = -100.0;
  p.evaluate = [](const std::vector<double>& x) {
    PointEvaluation e;
    e.defined = true;
    e.objective = -(x[0] - 0.3) * (x[0] - 0.3) - 2 * (x[1] + 0.2) * (x[1] + 0.2);
    e.constraints = {x[0] - 0.9};
    return e;
  };
  OptimizerOptions o;
  o.algorithm = GetParam();
  const OptimizerSummary s = Maximize(p, o);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  EXPECT_NEAR(s.best_x[0], 0.3, kPointTolerance) << s.FullReport();
  EXPECT_NEAR(s.best_x[1], -0.2, kPointTolerance) << s.FullReport();
}

TEST_P(AllAlgorithms, UndefinedPointsAreInfeasibleNotFatal) {
  // The disc problem with no value at all for y > 0.9 or x < -1.5 (like "no gait there"),
  // and NaN (which must never reach NLopt) for x > 1.5.
  OptimizationProblem p = DiscProblem();
  const PointEvaluator inner = p.evaluate;
  p.evaluate = [inner](const std::vector<double>& x) {
    if (x[1] > 0.9 || x[0] < -1.5) {
      PointEvaluation e;
      e.note = "no value here";
      return e;
    }
    PointEvaluation e = inner(x);
    if (x[0] > 1.5) e.objective = std::nan("");
    return e;
  };
  OptimizerOptions o;
  o.algorithm = GetParam();
  const OptimizerSummary s = Maximize(p, o);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  EXPECT_NEAR(s.best_x[0], 1.0 / std::sqrt(2.0), kPointTolerance) << s.FullReport();
  EXPECT_NEAR(s.best_x[1], 1.0 / std::sqrt(2.0), kPointTolerance) << s.FullReport();
  if (IsGlobal(GetParam())) {
    // A global search over the box visits the regions without a value.
    EXPECT_GT(s.undefined_evaluations, 0) << s.FullReport();
  }
  EXPECT_TRUE(std::isfinite(s.best_objective));
}

INSTANTIATE_TEST_SUITE_P(Optimizer, AllAlgorithms, ::testing::ValuesIn(kAll),
                         [](const auto& test_param) {
                           std::string n(ToString(test_param.param));
                           for (char& c : n) {
                             if (c == '-') c = '_';
                           }
                           return n;
                         });

// Two bumps on [-1, 1]^2: a broad one of height 0.5 at (-0.5, -0.5), where the local search
// starts, and a narrow one of height 1 at (0.7, 0.7).
OptimizationProblem TwoBumps() {
  OptimizationProblem p;
  p.variables = {{"x", -1.0, 1.0}, {"y", -1.0, 1.0}};
  p.start = {-0.5, -0.5};
  p.infeasible_value = -1.0;
  p.evaluate = [](const std::vector<double>& x) {
    auto sq = [](double v) { return v * v; };
    PointEvaluation e;
    e.defined = true;
    e.objective = std::exp(-(sq(x[0] - 0.7) + sq(x[1] - 0.7)) / 0.02) +
                  0.5 * std::exp(-(sq(x[0] + 0.5) + sq(x[1] + 0.5)) / 0.3);
    return e;
  };
  return p;
}

TEST(OptimizerTest, GlobalAlgorithmsFindTheNarrowGlobalMaximumTheLocalOneMisses) {
  OptimizerOptions o;
  o.algorithm = OptimizationAlgorithm::kCobyla;
  const OptimizerSummary local = Maximize(TwoBumps(), o);
  ASSERT_TRUE(local.IsSolutionUsable());
  EXPECT_NEAR(local.best_x[0], -0.5, 1e-2) << local.FullReport();
  EXPECT_LT(local.best_objective, 0.6);
  for (auto a : {OptimizationAlgorithm::kDirectL, OptimizationAlgorithm::kMlsl,
                 OptimizationAlgorithm::kIsres}) {
    o.algorithm = a;
    const OptimizerSummary s = Maximize(TwoBumps(), o);
    ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
    EXPECT_NEAR(s.best_x[0], 0.7, kPointTolerance) << s.FullReport();
    EXPECT_NEAR(s.best_x[1], 0.7, kPointTolerance) << s.FullReport();
    EXPECT_GT(s.best_objective, 1.0);
  }
}

TEST(OptimizerTest, SameSeedSameResultForTheStochasticAlgorithms) {
  for (auto a : {OptimizationAlgorithm::kMlsl, OptimizationAlgorithm::kIsres}) {
    OptimizerOptions o;
    o.algorithm = a;
    o.polish = false;  // compare the stochastic phase itself
    std::vector<std::vector<double>> visited[2];
    for (int run = 0; run < 2; ++run) {
      OptimizationProblem p = TwoBumps();
      const PointEvaluator inner = p.evaluate;
      p.evaluate = [&visited, run, inner](const std::vector<double>& x) {
        visited[run].push_back(x);
        return inner(x);
      };
      (void)Maximize(p, o);
    }
    ASSERT_GT(visited[0].size(), 10u);
    EXPECT_EQ(visited[0], visited[1]) << ToString(a);  // bit for bit, every point
    // ... and for isres the seed is what fixes them: another seed visits other points.
    // (mlsl samples a Sobol sequence: deterministic whatever the seed.)
    if (a != OptimizationAlgorithm::kIsres) continue;
    o.seed += 1;
    std::vector<std::vector<double>> other;
    OptimizationProblem p = TwoBumps();
    const PointEvaluator inner = p.evaluate;
    p.evaluate = [&other, inner](const std::vector<double>& x) {
      other.push_back(x);
      return inner(x);
    };
    (void)Maximize(p, o);
    EXPECT_NE(other, visited[0]) << ToString(a);
  }
}

TEST(OptimizerTest, NoFeasiblePointIsReportedNotThrown) {
  OptimizationProblem p = DiscProblem();
  p.evaluate = [](const std::vector<double>& x) {
    PointEvaluation e;
    e.defined = true;
    e.objective = x[0];
    e.constraints = {1.0 + x[1] * x[1]};  // never <= 0
    return e;
  };
  for (auto a : kAll) {
    OptimizerOptions o;
    o.algorithm = a;
    o.max_global_evaluations = 100;
    const OptimizerSummary s = Maximize(p, o);
    EXPECT_FALSE(s.IsSolutionUsable());
    EXPECT_EQ(s.termination, OptimizerTermination::kNoFeasiblePoint) << s.FullReport();
    EXPECT_TRUE(s.best_x.empty());
    EXPECT_GT(s.evaluations, 0);
    EXPECT_THAT(s.message, HasSubstr("feasible"));
  }
}

TEST(OptimizerTest, AnEvaluatorExceptionStopsTheRunAndIsReported) {
  for (auto a : kAll) {
    OptimizationProblem p = DiscProblem();
    const PointEvaluator inner = p.evaluate;
    int calls = 0;
    p.evaluate = [&calls, inner](const std::vector<double>& x) {
      if (++calls == 7) throw std::runtime_error("sensor on fire");
      return inner(x);
    };
    OptimizerOptions o;
    o.algorithm = a;
    OptimizerSummary s;
    ASSERT_NO_THROW(s = Maximize(p, o));
    EXPECT_EQ(s.termination, OptimizerTermination::kEvaluationError) << s.FullReport();
    EXPECT_THAT(s.message, HasSubstr("sensor on fire"));
    EXPECT_FALSE(s.IsSolutionUsable());
    EXPECT_EQ(calls, 7) << "no evaluation after the failure";
    EXPECT_EQ(s.evaluations, 6);
    EXPECT_TRUE(s.feasible_found) << "the start (0, 0) is feasible";
  }
}

TEST(OptimizerTest, TheStartIsEvaluatedFirstAndExactly) {
  OptimizationProblem p = DiscProblem();
  p.start = {0.1234567890123, -0.3};
  std::vector<std::vector<double>> seen;
  const PointEvaluator inner = p.evaluate;
  p.evaluate = [&seen, inner](const std::vector<double>& x) {
    seen.push_back(x);
    return inner(x);
  };
  OptimizerOptions o;
  o.algorithm = OptimizationAlgorithm::kCobyla;
  const OptimizerSummary s = Maximize(p, o);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front(), p.start);  // bit for bit, not through the [0, 1] scaling
  EXPECT_EQ(static_cast<long>(seen.size()), s.evaluations);
  // COBYLA asks for objective and constraints in separate calls: served once.
  EXPECT_GT(s.repeated_points, 0);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_NE(seen[i], seen[i - 1]);
}

TEST(OptimizerTest, EveryPointEvaluatedLiesInTheBox) {
  for (auto a : kAll) {
    OptimizationProblem p = DiscProblem();
    p.variables = {{"x", -0.2, 0.6}, {"y", 0.1, 2.0}};
    p.start = {0.0, 0.5};
    bool inside = true;
    const PointEvaluator inner = p.evaluate;
    p.evaluate = [&inside, inner](const std::vector<double>& x) {
      inside = inside && x[0] >= -0.2 && x[0] <= 0.6 && x[1] >= 0.1 && x[1] <= 2.0;
      return inner(x);
    };
    OptimizerOptions o;
    o.algorithm = a;
    const OptimizerSummary s = Maximize(p, o);
    EXPECT_TRUE(inside) << ToString(a);
    ASSERT_TRUE(s.IsSolutionUsable());
    // The optimum sits on the bound x = 0.6 and the circle: y = sqrt(1 - 0.36) = 0.8.
    EXPECT_NEAR(s.best_x[0], 0.6, kPointTolerance) << s.FullReport();
    EXPECT_NEAR(s.best_x[1], 0.8, kPointTolerance) << s.FullReport();
  }
}

TEST(OptimizerTest, TimeLimitIsReported) {
  OptimizationProblem p = DiscProblem();
  const PointEvaluator inner = p.evaluate;
  p.evaluate = [inner](const std::vector<double>& x) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return inner(x);
  };
  OptimizerOptions o;
  o.algorithm = OptimizationAlgorithm::kDirectL;
  o.max_seconds = 0.1;
  const OptimizerSummary s = Maximize(p, o);
  EXPECT_EQ(s.termination, OptimizerTermination::kMaxTime) << s.FullReport();
  EXPECT_TRUE(s.IsSolutionUsable());  // the start was feasible
  // 0.1 s at >= 5 ms per point: at most ~20 evaluations, far fewer than the 300 allowed.
  EXPECT_LT(s.evaluations, 60);
}

TEST(OptimizerTest, BadInputThrowsNamingTheField) {
  auto expect_throw = [](OptimizationProblem p, OptimizerOptions o, const std::string& word) {
    try {
      (void)Maximize(p, o);
      ADD_FAILURE() << "no exception; expected one naming " << word;
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(word));
    }
  };
  OptimizerOptions o;
  OptimizationProblem p = DiscProblem();
  p.variables[1] = {"y", 1.0, 1.0};
  expect_throw(p, o, "bounds of y");
  p = DiscProblem();
  p.variables[0].upper = std::numeric_limits<double>::infinity();
  expect_throw(p, o, "bounds of x");
  p = DiscProblem();
  p.start = {0.0, 3.0};
  expect_throw(p, o, "start: y = 3");
  p.start = {0.0};
  expect_throw(p, o, "start: 1 values given for 2 variables");
  p = DiscProblem();
  p.variables.clear();
  expect_throw(p, o, "variables");
  p = DiscProblem();
  p.evaluate = nullptr;
  expect_throw(p, o, "evaluate");
  auto with = [](auto modify) {
    OptimizerOptions bad;
    modify(bad);
    return bad;
  };
  expect_throw(DiscProblem(), with([](auto& b) { b.xtol = 0.0; }), "xtol");
  expect_throw(DiscProblem(), with([](auto& b) { b.max_global_evaluations = 0; }),
               "max_global_evaluations");
  expect_throw(DiscProblem(), with([](auto& b) { b.initial_step = 2.0; }), "initial_step");
  expect_throw(DiscProblem(), with([](auto& b) { b.max_seconds = -1.0; }), "max_seconds");
}

TEST(OptimizerTest, AlgorithmNamesRoundTrip) {
  for (auto a : kAll) EXPECT_EQ(OptimizationAlgorithmFromString(ToString(a)), a);
  try {
    (void)OptimizationAlgorithmFromString("simplex");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'simplex'"));
    EXPECT_THAT(e.what(), HasSubstr("cobyla, direct-l, mlsl, isres"));
  }
  EXPECT_FALSE(IsGlobal(OptimizationAlgorithm::kCobyla));
  EXPECT_TRUE(IsGlobal(OptimizationAlgorithm::kDirectL));
}

// --- the warm-start cache ---

SectionVector Z(double a) {
  SectionVector z(3);
  z << a, 2 * a, 3 * a;
  return z;
}

TEST(FixedPointCacheTest, ReturnsTheNearestEntry) {
  FixedPointCache c(8);
  EXPECT_EQ(c.Nearest({0.0, 0.0}), nullptr);
  c.Insert({0.0, 0.0}, Z(1));
  c.Insert({1.0, 0.0}, Z(2));
  c.Insert({0.0, 1.0}, Z(3));
  ASSERT_NE(c.Nearest({0.9, 0.2}), nullptr);
  EXPECT_EQ(c.Nearest({0.9, 0.2})->z, Z(2));
  EXPECT_EQ(c.Nearest({0.1, 0.6})->z, Z(3));
  EXPECT_EQ(c.Nearest({-5.0, -5.0})->z, Z(1));
  EXPECT_EQ(c.Nearest({1.0, 2.0, 3.0}), nullptr);  // no entry of that dimension
}

TEST(FixedPointCacheTest, ReplacesTheOldestWhenFullAndTiesGoToTheNewest) {
  FixedPointCache c(2);
  c.Insert({0.0}, Z(1));
  c.Insert({1.0}, Z(2));
  c.Insert({2.0}, Z(3));  // evicts {0}
  EXPECT_EQ(c.size(), 2);
  EXPECT_EQ(c.Nearest({-1.0})->z, Z(2));
  // {0.5} and {1.5} are equally near to 1.0 ... the newer one wins.
  FixedPointCache t(4);
  t.Insert({0.5}, Z(4));
  t.Insert({1.5}, Z(5));
  EXPECT_EQ(t.Nearest({1.0})->z, Z(5));
  t.Insert({0.5}, Z(6));  // same point: replaced and now the newest
  EXPECT_EQ(t.size(), 2);
  EXPECT_EQ(t.Nearest({1.0})->z, Z(6));
  EXPECT_THROW(FixedPointCache(0), std::invalid_argument);
}

// --- command-line forms of the variables ---

TEST(OptimizationVariablesTest, ParsesNamesAndBounds) {
  EXPECT_EQ(ParseNameList("psi,R", "--vars"), (std::vector<std::string>{"psi", "R"}));
  EXPECT_EQ(ParseNameList(" l_T , m_T ", "--vars"), (std::vector<std::string>{"l_T", "m_T"}));
  EXPECT_THROW(ParseNameList("psi,,R", "--vars"), std::invalid_argument);
  EXPECT_THROW(ParseNameList("psi,psi", "--vars"), std::invalid_argument);
  const auto b = ParseBounds("psi=-0.3:0.3, R=0:0.5", "--bounds");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].name, "psi");
  EXPECT_EQ(b[0].lower, -0.3);
  EXPECT_EQ(b[0].upper, 0.3);
  EXPECT_EQ(b[1].name, "R");
  EXPECT_EQ(b[1].lower, 0.0);
  EXPECT_EQ(b[1].upper, 0.5);
  for (const char* bad :
       {"psi", "psi=0.3", "psi=a:1", "psi=0.3:-0.3", "=0:1", "psi=0:1,psi=0:2", "psi=0:nan"}) {
    try {
      (void)ParseBounds(bad, "--bounds");
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr("--bounds")) << bad;
    }
  }
}

TEST(OptimizationVariablesTest, ResolvesDefaultsAndRefusesWhatIsMissing) {
  const auto map = MakeReturnMap("torso_biped");
  const auto v = ResolveVariables(*map, {"R", "psi"}, ParseBounds("psi=-0.1:0.2", "--bounds"));
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].name, "R");    // in the order of the names
  EXPECT_EQ(v[0].upper, 0.5);   // the default
  EXPECT_EQ(v[1].lower, -0.1);  // given
  EXPECT_THROW(ResolveVariables(*map, {"l_T"}, {}), std::invalid_argument);  // no default
  // No names: the model's design variables, in its order.
  const auto d = ResolveVariables(*map, {}, {});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].name, "psi");
  EXPECT_EQ(d[1].name, "R");
  // A model that proposes none: every name needs its bounds.
  const auto wheel = MakeReturnMap("simplest_walker");
  try {
    (void)ResolveVariables(*wheel, {"gamma"}, {}, "--vars", "--bounds");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("--bounds: no bounds for 'gamma'"));
    EXPECT_THAT(e.what(), HasSubstr("simplest_walker proposes bounds for none"));
  }
  // ... and no names at all is refused naming the names' field.
  try {
    (void)ResolveVariables(*wheel, {}, {}, "--vars", "--bounds");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("--vars: none given, and simplest_walker proposes no design variables"));
  }
  try {
    (void)ResolveVariables(*map, {"psi"}, ParseBounds("R=0:0.4", "--bounds"), "--vars", "--bounds");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'R' is not among the optimised variables"));
  }
}

TEST(OptimizationVariablesTest, BoundsMustBeAdmissibleForTheModel) {
  auto map = MakeReturnMap("torso_biped");
  EXPECT_NO_THROW(CheckVariables(*map, DesignVariablesOf(*map)));
  auto expect_refused = [&](std::vector<OptimizationVariable> vars, const std::string& word) {
    try {
      CheckVariables(*map, vars, "--bounds");
      ADD_FAILURE() << "accepted; expected an error with " << word;
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr("--bounds"));
      EXPECT_THAT(e.what(), HasSubstr(word));
    }
  };
  expect_refused({{"R", 0.0, 1.0}}, "a + b");  // R < a + b = 1
  expect_refused({{"R", -0.1, 0.5}}, "lower bound of R");
  expect_refused({{"phi", 0.0, 2.0}}, "upper bound of phi");
  expect_refused({{"psy", 0.0, 0.1}}, "one of m, m_T");
  expect_refused({{"control", 0.0, 1.0}}, "'control' is not a numeric parameter");
  expect_refused({{"psi", 0.0, 0.1}, {"psi", 0.0, 0.2}}, "named twice");
  expect_refused({{"psi", 0.1, 0.1}}, "lower < upper");
}

}  // namespace
}  // namespace gaitcont
