// The kneed passive walker's parameters, chain constants, energies and figures
// (model/kneed_walker.h).
#include "gaitcont/model/kneed_walker.h"

#include <fmt/format.h>

#include <limits>
#include <numbers>
#include <stdexcept>

namespace gaitcont {

namespace {

[[noreturn]] void Unknown(std::string_view name) {
  if (name == "knee") {
    throw std::invalid_argument(
        "parameter 'knee' is a choice (free or locked), not a number: it is set by name "
        "(--set knee=locked) and cannot be continued, scanned or optimised");
  }
  std::string known;
  for (const auto& p : KneedWalkerParams::Info()) known += (known.empty() ? "" : ", ") + p.name;
  throw std::invalid_argument(fmt::format(
      "unknown parameter '{}' for model kneed_walker: known are {}, knee", name, known));
}

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

const std::vector<ParameterInfo>& KneedWalkerParams::Info() {
  static const std::vector<ParameterInfo> info = {
      {.name = "m_H",
       .unit = "kg",
       .description = "hip point mass",
       .default_value = 0.5,
       .lower = 0.0,
       .upper = kInf},
      {.name = "m_t",
       .unit = "kg",
       .description = "thigh mass",
       .default_value = 0.5,
       .lower = 0.0,
       .upper = kInf},
      {.name = "m_s",
       .unit = "kg",
       .description = "shank mass",
       .default_value = 0.05,
       .lower = 0.0,
       .upper = kInf},
      {.name = "I_t",
       .unit = "kg m^2",
       .description = "thigh inertia about its centre of mass",
       .default_value = 0.0,
       .lower = 0.0,
       .upper = kInf,
       .required = false},
      {.name = "I_s",
       .unit = "kg m^2",
       .description = "shank inertia about its centre of mass",
       .default_value = 0.0,
       .lower = 0.0,
       .upper = kInf,
       .required = false},
      {.name = "l_t",
       .unit = "m",
       .description = "thigh length (hip to knee)",
       .default_value = 0.5,
       .lower = 0.0,
       .upper = kInf,
       .lower_inclusive = false},
      {.name = "l_s",
       .unit = "m",
       .description = "shank length (knee to foot)",
       .default_value = 0.5,
       .lower = 0.0,
       .upper = kInf,
       .lower_inclusive = false},
      {.name = "c_t",
       .unit = "m",
       .description = "hip to thigh centre of mass (at most l_t)",
       .default_value = 0.325,
       .lower = 0.0,
       .upper = kInf},
      {.name = "c_s",
       .unit = "m",
       .description = "knee to shank centre of mass (at most l_s)",
       .default_value = 0.125,
       .lower = 0.0,
       .upper = kInf},
      {.name = "gamma",
       .unit = "rad",
       .description = "slope, downhill",
       .default_value = 0.0504,
       .lower = -std::numbers::pi / 2,
       .upper = std::numbers::pi / 2,
       .lower_inclusive = false,
       .upper_inclusive = false},
      {.name = "g",
       .unit = "m/s^2",
       .description = "gravity",
       .default_value = 9.81,
       .lower = 0.0,
       .upper = kInf,
       .lower_inclusive = false},
  };
  return info;
}

std::vector<ChoiceInfo> KneedWalkerParams::Choices() {
  return {{"knee",
           "free: a step is the free-knee swing then the locked-knee swing; locked: the knee "
           "stays locked (the compass gait with two-segment legs)",
           {"free", "locked"}}};
}

void KneedWalkerParams::Validate() const {
  for (const auto& p : Info()) CheckParameter(p, Get(p.name));
  if (c_t > l_t) {
    throw std::invalid_argument(fmt::format("c_t = {} is out of range: 0 <= c_t <= l_t = {}",
                                            FormatDouble(c_t), FormatDouble(l_t)));
  }
  if (c_s > l_s) {
    throw std::invalid_argument(fmt::format("c_s = {} is out of range: 0 <= c_s <= l_s = {}",
                                            FormatDouble(c_s), FormatDouble(l_s)));
  }
  if (!(total_mass() > 0.0)) {
    throw std::invalid_argument("m_H + 2 (m_t + m_s) must be > 0: the walker has no mass");
  }
  // The locked swing leg about the hip and, with a free knee, the shank about the knee must
  // have inertia, or the mass matrix of their phase is singular.
  const double swing = m_t * c_t * c_t + I_t + m_s * (l_t + c_s) * (l_t + c_s) + I_s;
  if (!(swing > 0.0)) {
    throw std::invalid_argument(
        "the swing leg has no inertia about the hip (m_t c_t^2 + I_t + m_s (l_t + c_s)^2 + "
        "I_s = 0): give the legs mass");
  }
  if (!knee_locked && !(m_s * c_s * c_s + I_s > 0.0)) {
    throw std::invalid_argument(fmt::format(
        "with knee = free the shank needs inertia about the knee: m_s c_s^2 + I_s = {} must "
        "be > 0 (or set knee = locked)",
        FormatDouble(m_s * c_s * c_s + I_s)));
  }
}

double KneedWalkerParams::Get(std::string_view name) const {
  if (name == "m_H") return m_H;
  if (name == "m_t") return m_t;
  if (name == "m_s") return m_s;
  if (name == "I_t") return I_t;
  if (name == "I_s") return I_s;
  if (name == "l_t") return l_t;
  if (name == "l_s") return l_s;
  if (name == "c_t") return c_t;
  if (name == "c_s") return c_s;
  if (name == "gamma") return gamma;
  if (name == "g") return g;
  Unknown(name);
}

void KneedWalkerParams::Set(std::string_view name, double value) {
  double* field = nullptr;
  if (name == "m_H") field = &m_H;
  if (name == "m_t") field = &m_t;
  if (name == "m_s") field = &m_s;
  if (name == "I_t") field = &I_t;
  if (name == "I_s") field = &I_s;
  if (name == "l_t") field = &l_t;
  if (name == "l_s") field = &l_s;
  if (name == "c_t") field = &c_t;
  if (name == "c_s") field = &c_s;
  if (name == "gamma") field = &gamma;
  if (name == "g") field = &g;
  if (field == nullptr) Unknown(name);
  *field = value;
}

std::string KneedWalkerParams::GetChoice(std::string_view name) const {
  if (name != "knee") Unknown(name);
  return knee_locked ? "locked" : "free";
}

void KneedWalkerParams::SetChoice(std::string_view name, std::string_view value) {
  if (name != "knee") Unknown(name);
  if (value == "free") {
    knee_locked = false;
  } else if (value == "locked") {
    knee_locked = true;
  } else {
    throw std::invalid_argument(
        fmt::format("knee = '{}' is not allowed: known are free, locked", value));
  }
}

namespace kneed_walker {

std::array<Body, kNumBodies> Bodies(const KneedWalkerParams& p) {
  const double L = p.L();
  return {{
      {p.m_s, p.I_s, 0, {p.l_s - p.c_s, 0.0, 0.0}},  // stance shank
      {p.m_t, p.I_t, 0, {L - p.c_t, 0.0, 0.0}},      // stance thigh
      {p.m_H, 0.0, -1, {L, 0.0, 0.0}},               // hip
      {p.m_t, p.I_t, 1, {L, -p.c_t, 0.0}},           // swing thigh
      {p.m_s, p.I_s, 2, {L, -p.l_t, -p.c_s}},        // swing shank
  }};
}

Chain<3> FreeChain(const KneedWalkerParams& p) {
  Chain<3> c;
  c.H.setZero();
  c.I.setZero();
  c.G.setZero();
  for (const Body& b : Bodies(p)) {
    const Eigen::Vector3d r(b.r[0], b.r[1], b.r[2]);
    c.H += b.m * r * r.transpose();
    c.G += b.m * r;
    if (b.link >= 0) c.I[b.link] += b.inertia;
  }
  return c;
}

Chain<2> LockedChain(const KneedWalkerParams& p) {
  // The swing thigh and shank turn together: their coefficients add up on one link.
  Chain<2> c;
  c.H.setZero();
  c.I.setZero();
  c.G.setZero();
  for (const Body& b : Bodies(p)) {
    const Eigen::Vector2d r(b.r[0], b.r[1] + b.r[2]);
    c.H += b.m * r * r.transpose();
    c.G += b.m * r;
    if (b.link >= 0) c.I[std::min(b.link, 1)] += b.inertia;
  }
  return c;
}

}  // namespace kneed_walker

KneedWalker::KneedWalker(const Params& params) : p_(params) {
  p_.Validate();
  bodies_ = kneed_walker::Bodies(p_);
  free_ = kneed_walker::FreeChain(p_);
  locked_ = kneed_walker::LockedChain(p_);
}

double KneedWalker::KineticEnergy(const State& x) const {
  // T = q'^T M(q) q' / 2 with the free chain's M (the locked state is a free state with
  // q2 = q3, q2' = q3').
  double T = 0.0;
  for (int j = 0; j < 3; ++j) {
    T += 0.5 * free_.I[j] * x[3 + j] * x[3 + j];
    for (int k = 0; k < 3; ++k) {
      T += 0.5 * free_.H(j, k) * std::cos(x[j] - x[k]) * x[3 + j] * x[3 + k];
    }
  }
  return T;
}

double KneedWalker::PotentialEnergy(const State& x) const {
  // V = g sum_i m_i (height of i above the stance foot) = g sum_j G_j cos q_j.
  double V = 0.0;
  for (int j = 0; j < 3; ++j) V += p_.g * free_.G[j] * std::cos(x[j]);
  return V;
}

double KneedWalker::AngularMomentum(const State& x, std::initializer_list<int> which,
                                    const std::array<double, 3>& o) const {
  const Eigen::Vector3d q = x.head<3>();
  return kneed_walker::MomentumRow<double>(bodies_, which, o, q).dot(x.tail<3>());
}

double KneedWalker::ProgressCoordinate(const State& x) const {
  // e(q) . (cos gamma, -sin gamma) = -sin(q + gamma): distances down the slope.
  double s = 0.0;
  for (int j = 0; j < 3; ++j) s -= free_.G[j] * std::sin(x[j] + p_.gamma);
  return s / p_.total_mass();
}

double KneedWalker::SwingFootProgress(const State& x) const {
  return -p_.L() * std::sin(x[0] + p_.gamma) + p_.l_t * std::sin(x[1] + p_.gamma) +
         p_.l_s * std::sin(x[2] + p_.gamma);
}

KneedWalker::Section KneedWalker::DefaultStart() const {
  // A rough start near the default walker's gait (the values circulating with this parameter
  // set, unverified); walking from it reaches the gait of kneed_walker.yaml within the
  // warm-up (kneed_walker_test), whose z* differs from it by 2e-2 in q2dot.
  const double s = std::sqrt((p_.g / 9.81) / p_.L());
  return Section(0.1877, -1.1014 * s, -0.0399 * s);
}

StepFigures KneedWalker::Figures(const State& x_start, const State& x_minus,
                                 const State& x_plus) const {
  StepFigures f;
  f.step_length = ProgressCoordinate(x_minus) - ProgressCoordinate(x_start);
  f.contact_step_length = SwingFootProgress(x_minus);
  f.alpha = 0.5 * (x_minus[1] - x_minus[0]);
  // The configuration is the same on both sides of the strike: only the kinetic energy
  // changes (measured in the old stance foot's frame).
  f.energy_minus = Invariant(x_minus);
  f.energy_plus = f.energy_minus - KineticEnergy(x_minus) + KineticEnergy(x_plus);
  f.weight = p_.total_mass() * p_.g;
  return f;
}

}  // namespace gaitcont
