// GAITCONT_DEMAND: a broken invariant throws InternalError naming the condition, the place and
// the detail; a kept one costs nothing, its detail never built.
#include <gtest/gtest.h>

#include <string>

#include "gaitcont/common/demand.h"

namespace gaitcont {
namespace {

TEST(DemandTest, AKeptInvariantDoesNotBuildItsDetail) {
  int built = 0;
  auto detail = [&built] {
    ++built;
    return std::string("never");
  };
  EXPECT_NO_THROW(GAITCONT_DEMAND(1 + 1 == 2, detail()));
  EXPECT_NO_THROW(GAITCONT_DEMAND(true));
  EXPECT_EQ(built, 0);
}

TEST(DemandTest, ABrokenInvariantNamesConditionPlaceAndDetail) {
  const int rows = 3;
  try {
    GAITCONT_DEMAND(rows == 4, "rows = " + std::to_string(rows));
    FAIL() << "did not throw";
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("internal error: rows == 4 failed at "), std::string::npos) << what;
    EXPECT_NE(what.find("demand_test.cc:"), std::string::npos) << what;
    EXPECT_NE(what.find(": rows = 3"), std::string::npos) << what;
  }
  EXPECT_THROW(GAITCONT_DEMAND(false), std::logic_error);
}

}  // namespace
}  // namespace gaitcont
