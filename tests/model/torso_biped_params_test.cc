// Parameters of the seed walker (model/torso_biped_params.h): every bad value is refused with
// a message naming the field and its allowed range; the degenerate values the model admits
// are accepted and simulate; named access refuses unknown names by name.

#include "gaitcont/model/torso_biped_params.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

#include "gaitcont/model/torso_biped.h"
#include "gaitcont/model/torso_biped_model.h"
#include "gaitcont/sim/hybrid_step.h"
#include "model/test_util.h"

namespace gaitcont {
namespace {

using test_util::InvalidArgumentMessage;
using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct BadValue {
  std::string field;
  double value;
  std::string range;  // as the message must state it
};

// The inadmissible values: m <= 0, m_T < 0, I < 0, a <= 0, R >= l, |psi| >= pi/2, phi < 0,
// phi >= pi/2, g <= 0, and the other fields' bounds, plus NaN and inf everywhere.
std::vector<BadValue> BadValues() {
  std::vector<BadValue> v = {
      {"m", 0.0, "m > 0"},
      {"m", -1.0, "m > 0"},
      {"m_T", -0.1, "m_T >= 0"},
      {"I", -1e-6, "I >= 0"},
      {"I_T", -1e-6, "I_T >= 0"},
      {"a", 0.0, "a > 0"},
      {"a", -0.5, "a > 0"},
      {"b", 0.0, "b > 0"},
      {"l_T", -0.1, "l_T >= 0"},
      {"R", -0.1, "R >= 0"},
      {"R", 1.0, "l = a + b"},
      {"R", 2.0, "l = a + b"},
      {"psi", std::numbers::pi / 2, "|psi| < pi/2"},
      {"psi", -std::numbers::pi / 2, "|psi| < pi/2"},
      {"psi", 2.0, "|psi| < pi/2"},
      {"phi", -0.01, "0 <= phi < pi/2"},
      {"phi", std::numbers::pi / 2, "0 <= phi < pi/2"},
      {"phi", 2.0, "0 <= phi < pi/2"},
      {"g", 0.0, "g > 0"},
      {"g", -9.81, "g > 0"},
      {"gamma", std::numbers::pi / 2, "|gamma| < pi/2"},
      {"gamma", -std::numbers::pi / 2, "|gamma| < pi/2"},
  };
  for (const auto& info : TorsoBipedParams::Info()) {
    for (const double x : {kNaN, kInf, -kInf}) v.push_back({info.name, x, info.RangeText()});
  }
  return v;
}

TEST(TorsoBipedParams, DefaultsAreTableIAndValid) {
  const TorsoBipedParams p;
  EXPECT_NO_THROW(p.Validate());
  EXPECT_EQ(p.m, 5.0);
  EXPECT_EQ(p.m_T, 5.0);
  EXPECT_EQ(p.I, 0.001);
  EXPECT_EQ(p.I_T, 0.001);
  EXPECT_EQ(p.a, 0.5);
  EXPECT_EQ(p.b, 0.5);
  EXPECT_EQ(p.l_T, 0.3);
  EXPECT_EQ(p.R, 0.3);
  EXPECT_EQ(p.psi, 0.0);
  EXPECT_EQ(p.phi, 0.01);
  EXPECT_EQ(p.g, 9.81);
  EXPECT_EQ(p.gamma, 0.0);
  EXPECT_EQ(p.control, Control::kUvpdw);
  EXPECT_EQ(p.l(), 1.0);
  EXPECT_EQ(p.total_mass(), 15.0);
}

// Info lists every field once, with the struct's defaults, and Get/Set reach each field.
TEST(TorsoBipedParams, InfoMatchesTheStruct) {
  const TorsoBipedParams p;
  std::set<std::string> names;
  for (const auto& info : TorsoBipedParams::Info()) {
    EXPECT_TRUE(names.insert(info.name).second) << "twice: " << info.name;
    EXPECT_EQ(p.Get(info.name), info.default_value) << info.name;
    EXPECT_TRUE(info.Admits(info.default_value)) << info.name;
    TorsoBipedParams q;
    q.Set(info.name, info.default_value + 0.125);
    EXPECT_EQ(q.Get(info.name), info.default_value + 0.125) << info.name;
  }
  EXPECT_EQ(names, (std::set<std::string>{"m", "m_T", "I", "I_T", "a", "b", "l_T", "R", "psi",
                                          "phi", "g", "gamma"}));
  EXPECT_EQ(TorsoBipedParams::ControlInfo().values.front(), "uvpdw");
}

// Every bad value is refused, by Validate and by the model's constructor, with a message that
// names the field, quotes the value and states the allowed range.
TEST(TorsoBipedParams, BadValuesAreRefusedNamingFieldAndRange) {
  for (const BadValue& bad : BadValues()) {
    TorsoBipedParams p;
    p.Set(bad.field, bad.value);
    const std::string what = bad.field + " = " + FormatDouble(bad.value);
    const std::string msg = InvalidArgumentMessage([&] { p.Validate(); });
    EXPECT_THAT(msg, HasSubstr("parameter " + bad.field + " = " + FormatDouble(bad.value))) << what;
    EXPECT_THAT(msg, HasSubstr(bad.range)) << what;
    EXPECT_THAT(InvalidArgumentMessage([&] { TorsoBiped model(p); }), HasSubstr(bad.field)) << what;
  }
}

// The bound just inside each open range is admitted (the checks are not off by one).
TEST(TorsoBipedParams, ValuesJustInsideTheBoundsAreAccepted) {
  for (const auto& [field, value] :
       std::vector<std::pair<std::string, double>>{{"m", 1e-9},
                                                   {"a", 1e-9},
                                                   {"b", 1e-9},
                                                   {"g", 1e-9},
                                                   {"R", 0.999999},
                                                   {"psi", std::numbers::pi / 2 - 1e-9},
                                                   {"psi", -std::numbers::pi / 2 + 1e-9},
                                                   {"phi", 0.0},
                                                   {"phi", std::numbers::pi / 2 - 1e-9},
                                                   {"gamma", -std::numbers::pi / 2 + 1e-9}}) {
    TorsoBipedParams p;
    p.Set(field, value);
    EXPECT_NO_THROW(p.Validate()) << field << " = " << value;
  }
}

// R < l is checked on the final set: R = 0.9 is fine with l = 1, refused when b shrinks.
TEST(TorsoBipedParams, FootRadiusIsCheckedAgainstTheLegLength) {
  TorsoBipedParams p;
  p.R = 0.9;
  EXPECT_NO_THROW(p.Validate());
  p.b = 0.3;
  const std::string msg = InvalidArgumentMessage([&] { p.Validate(); });
  EXPECT_THAT(msg, HasSubstr("parameter R = 0.9"));
  EXPECT_THAT(msg, HasSubstr("R < l = a + b = 0.8"));
}

// The degenerate values are admitted, the model builds, its reduced mass matrix stays
// positive definite and a passive step conserves energy (so the equations hold there too).
TEST(TorsoBipedParams, DegenerateValuesAreAccepted) {
  for (const auto& [field, value] : std::vector<std::pair<std::string, double>>{
           {"I", 0.0}, {"I_T", 0.0}, {"l_T", 0.0}, {"m_T", 0.0}, {"R", 0.0}, {"phi", 0.0}}) {
    TorsoBipedParams p;
    p.Set(field, value);
    p.control = Control::kPassive;
    ASSERT_NO_THROW(p.Validate()) << field;
    const TorsoBiped model(p);
    const Eigen::Matrix2d Mr = torso_biped::ReducedMassMatrix<double>(
        torso_biped::MassMatrix<double>(p, Eigen::Vector3d(0.2, -0.2, 0.0)));
    EXPECT_GT(Mr.determinant(), 0.0) << field;
    EXPECT_GT(Mr(0, 0), 0.0) << field;
    StepExtras extras;
    extras.track_invariant = true;
    const StepRecord r =
        SimulateStep(model, model.Embed(model.DefaultStart()), IntegratorOptions{}, extras);
    EXPECT_TRUE(r.ok()) << field << ": " << r.message;
    EXPECT_LE(r.invariant_drift, 1e-10) << field;  // the energy bound of the stance tests
  }
  // All at once.
  TorsoBipedParams p;
  p.I = p.I_T = p.l_T = p.m_T = p.R = 0.0;
  EXPECT_NO_THROW(TorsoBiped{p});
}

// Get/Set/GetChoice/SetChoice of an unknown name throw naming it (and the known names).
TEST(TorsoBipedParams, UnknownNamesAreRefusedByName) {
  TorsoBipedParams p;
  for (const std::string name : {"mass", "M", "theta", "", "m_t", "control"}) {
    EXPECT_THAT(InvalidArgumentMessage([&] { (void)p.Get(name); }), HasSubstr("'" + name + "'"));
    EXPECT_THAT(InvalidArgumentMessage([&] { p.Set(name, 1.0); }), HasSubstr("'" + name + "'"));
  }
  EXPECT_THAT(InvalidArgumentMessage([&] { (void)p.Get("mass"); }), HasSubstr("known are m, m_T"));
  EXPECT_THAT(InvalidArgumentMessage([&] { (void)p.GetChoice("law"); }), HasSubstr("'law'"));
  EXPECT_THAT(InvalidArgumentMessage([&] { p.SetChoice("law", "uvpdw"); }), HasSubstr("'law'"));
  const std::string msg = InvalidArgumentMessage([&] { p.SetChoice("control", "foo"); });
  EXPECT_THAT(msg, HasSubstr("control"));
  EXPECT_THAT(msg, HasSubstr("'foo'"));
  EXPECT_THAT(msg, HasSubstr("uvpdw, uvpdw_u2, passive"));
  for (const Control c : {Control::kUvpdw, Control::kUvpdwU2, Control::kPassive}) {
    p.SetChoice("control", ToString(c));
    EXPECT_EQ(p.control, c);
    EXPECT_EQ(p.GetChoice("control"), ToString(c));
  }
}

}  // namespace
}  // namespace gaitcont
