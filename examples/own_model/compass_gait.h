// The compass-gait biped of Goswami, Thuilot and Espiau (two legs of mass m with the mass
// a from the foot, a point mass m_H at the hip, a slope phi), written from the textbook
// equations: a model of the gaitcont::HybridModel concept compiled outside the library. The
// plugin (compass_gait_plugin.cc) registers it as "compass_gait"; the library's tests check
// it against the seed model in its compass-gait limit (tests/classic/compass_gait_test.cc).
//
// Coordinates (Goswami's, Spong's): q = [q_st, q_sw] from the TRUE vertical, counter-clockwise
// positive, the walker moving towards +x where the slope descends; the stance foot -> hip
// vector is l (-sin q_st, cos q_st). State [q_st, q_sw, qdot_st, qdot_sw]; the section just
// after impact, z = (q_st, qdot_st, qdot_sw) with q_sw = -q_st - 2 phi.
#pragma once

#include <gaitcont/model/hybrid_model.h>
#include <gaitcont/model/parameter.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace own_model {

using gaitcont::CheckParameter;
using gaitcont::ChoiceInfo;
using gaitcont::MonitorInfo;
using gaitcont::OutcomeKind;
using gaitcont::ParameterInfo;
using gaitcont::StepFigures;
using gaitcont::StepOutcome;

// The default slope: 3 degrees.
inline constexpr double kDefaultSlope = 3.0 * std::numbers::pi / 180;

struct CompassGaitParams {
  double m = 5.0, m_H = 10.0, a = 0.5, b = 0.5, phi = kDefaultSlope, g = 9.81;
  double l() const { return a + b; }
  void Validate() const {
    for (const auto& p : Info()) CheckParameter(p, Get(p.name));
  }
  double CompassGaitParams::*Field(std::string_view name) const {
    if (name == "m") return &CompassGaitParams::m;
    if (name == "m_H") return &CompassGaitParams::m_H;
    if (name == "a") return &CompassGaitParams::a;
    if (name == "b") return &CompassGaitParams::b;
    if (name == "phi") return &CompassGaitParams::phi;
    if (name == "g") return &CompassGaitParams::g;
    throw std::invalid_argument("unknown parameter " + std::string(name));
  }
  double Get(std::string_view name) const { return this->*Field(name); }
  void Set(std::string_view name, double v) { this->*Field(name) = v; }
  std::string GetChoice(std::string_view name) const {
    throw std::invalid_argument("no choice " + std::string(name));
  }
  void SetChoice(std::string_view name, std::string_view) {
    throw std::invalid_argument("no choice " + std::string(name));
  }
  static const std::vector<ParameterInfo>& Info() {
    static const std::vector<ParameterInfo> info = {
        {"m", "kg", "leg mass", 5.0, 0.0, INFINITY, false, true},
        {"m_H", "kg", "hip mass", 10.0, 0.0, INFINITY, true, true},
        {"a", "m", "foot to leg mass", 0.5, 0.0, INFINITY, false, true},
        {"b", "m", "leg mass to hip", 0.5, 0.0, INFINITY, false, true},
        {"phi", "rad", "slope", kDefaultSlope, 0.0, std::numbers::pi / 2, true, false},
        {"g", "m/s^2", "gravity", 9.81, 0.0, INFINITY, false, true},
    };
    return info;
  }
  static std::vector<ChoiceInfo> Choices() { return {}; }
};

class CompassGait {
 public:
  using Params = CompassGaitParams;
  static constexpr const char* kName = "compass_gait";
  static constexpr int kStateDim = 4;
  static constexpr int kSectionDim = 3;  // z = (q_st, qdot_st, qdot_sw), q_sw = -q_st - 2 phi
  static constexpr int kQuadratureDim = 0;
  static constexpr int kNumFailures = 1;
  using State = Eigen::Matrix<double, 4, 1>;
  using Section = Eigen::Matrix<double, 3, 1>;

  explicit CompassGait(const Params& p) : p_(p) { p_.Validate(); }
  const Params& params() const { return p_; }
  static std::vector<std::string> SectionNames() { return {"q_st", "qdot_st", "qdot_sw"}; }
  static std::string SectionDescription() { return "just after impact"; }
  static std::vector<std::string> TrajectoryColumns() { return {"q_st", "q_sw"}; }
  std::vector<double> TrajectoryRow(const State& x, double) const { return {x[0], x[1]}; }

  // M(q) qdd + C(q, qd) qd = tau_g (compass_gait.yaml; Tedrake's M, C, tau_g).
  template <class T>
  Eigen::Matrix<T, 4, 1> Flow(const Eigen::Matrix<T, 4, 1>& x) const {
    using std::cos;
    using std::sin;
    const double m = p_.m, mH = p_.m_H, a = p_.a, b = p_.b, l = p_.l(), g = p_.g;
    const T c12 = cos(x[0] - x[1]), s12 = sin(x[0] - x[1]);
    Eigen::Matrix<T, 2, 2> M;
    M << T(m * a * a + (mH + m) * l * l), -m * l * b * c12, -m * l * b * c12, T(m * b * b);
    Eigen::Matrix<T, 2, 2> C;
    C << T(0.0), -m * l * b * s12 * x[3], m * l * b * s12 * x[2], T(0.0);
    const Eigen::Matrix<T, 2, 1> tau_g((mH * l + m * a + m * l) * g * sin(x[0]),
                                       -m * b * g * sin(x[1]));
    const Eigen::Matrix<T, 2, 1> qd(x[2], x[3]);
    const Eigen::Matrix<T, 2, 1> rhs = tau_g - C * qd;
    const T det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
    return Eigen::Matrix<T, 4, 1>(x[2], x[3], (M(1, 1) * rhs[0] - M(0, 1) * rhs[1]) / det,
                                  (M(0, 0) * rhs[1] - M(1, 0) * rhs[0]) / det);
  }

  // Impact when q_st + q_sw + 2 phi = 0 with the swing foot ahead (q_sw > q_st); the sum
  // decreases there, so the guard is its negative.
  double Guard(const State& x) const { return -(x[0] + x[1] + 2 * p_.phi); }
  Eigen::Matrix<double, 1, 4> GuardGradient(const State&) const { return {-1.0, -1.0, 0.0, 0.0}; }
  bool GuardArmed(const State& x) const { return x[1] > x[0]; }

  // The masses' positions and velocities, stance foot at the origin: stance-leg mass, hip,
  // swing-leg mass (m, m_H, m).
  template <class T>
  void Bodies(const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 2, 1> r[3],
              Eigen::Matrix<T, 2, 1> v[3]) const {
    using std::cos;
    using std::sin;
    const T s1 = sin(x[0]), c1 = cos(x[0]), s2 = sin(x[1]), c2 = cos(x[1]);
    r[0] = p_.a * Eigen::Matrix<T, 2, 1>(-s1, c1);
    v[0] = p_.a * x[2] * Eigen::Matrix<T, 2, 1>(-c1, -s1);
    r[1] = p_.l() * Eigen::Matrix<T, 2, 1>(-s1, c1);
    v[1] = p_.l() * x[2] * Eigen::Matrix<T, 2, 1>(-c1, -s1);
    r[2] = r[1] + p_.b * Eigen::Matrix<T, 2, 1>(s2, -c2);
    v[2] = v[1] + p_.b * x[3] * Eigen::Matrix<T, 2, 1>(c2, s2);
  }
  template <class T>
  static T Cross(const Eigen::Matrix<T, 2, 1>& u, const Eigen::Matrix<T, 2, 1>& w) {
    return u[0] * w[1] - u[1] * w[0];
  }
  // [angular momentum of the whole biped about `pivot`, of the swing-leg mass about the hip].
  template <class T>
  Eigen::Matrix<T, 2, 1> Momenta(const Eigen::Matrix<T, 4, 1>& x,
                                 const Eigen::Matrix<T, 2, 1>& pivot, bool stance_leg) const {
    Eigen::Matrix<T, 2, 1> r[3], v[3];
    Bodies(x, r, v);
    const double mass[3] = {p_.m, p_.m_H, p_.m};
    T L = T(0.0);
    for (int i = 0; i < 3; ++i) L += mass[i] * Cross<T>(r[i] - pivot, v[i]);
    const int leg = stance_leg ? 0 : 2;  // the leg whose momentum about the hip is kept
    return {L, p_.m * Cross<T>(r[leg] - r[1], v[leg])};
  }

  // Plastic impact at the swing foot F: conserved are (i) the biped's angular momentum about
  // F and (ii) the pre-impact stance leg's angular momentum about the hip (the impulse on it
  // acts at the hip); then the legs swap: q_st+ = q_sw-, q_sw+ = q_st-.
  template <class T>
  Eigen::Matrix<T, 4, 1> Reset(const Eigen::Matrix<T, 4, 1>& x) const {
    using std::cos;
    using std::sin;
    Eigen::Matrix<T, 2, 1> r[3], v[3];
    Bodies(x, r, v);
    const Eigen::Matrix<T, 2, 1> F = r[1] + p_.l() * Eigen::Matrix<T, 2, 1>(sin(x[1]), -cos(x[1]));
    const Eigen::Matrix<T, 2, 1> before = Momenta<T>(x, F, /*stance_leg=*/true);
    // After: the old swing leg stands on F (origin of its frame); the old stance leg swings.
    // Both momenta are linear in the rates: columns from unit rates.
    const Eigen::Matrix<T, 2, 1> zero(T(0.0), T(0.0));
    Eigen::Matrix<T, 2, 2> A;
    for (int j = 0; j < 2; ++j) {
      Eigen::Matrix<T, 4, 1> xp(x[1], x[0], T(j == 0 ? 1.0 : 0.0), T(j == 1 ? 1.0 : 0.0));
      A.col(j) = Momenta<T>(xp, zero, /*stance_leg=*/false);
    }
    const T det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
    return Eigen::Matrix<T, 4, 1>(x[1], x[0], (A(1, 1) * before[0] - A(0, 1) * before[1]) / det,
                                  (A(0, 0) * before[1] - A(1, 0) * before[0]) / det);
  }

  // The model's own failure kind: gaitcont names it in every report without knowing it.
  static constexpr OutcomeKind kLegDown{"leg_down", true, "the stance leg came down to the slope"};
  std::array<double, 1> FailureValues(const State& x) const { return {std::cos(x[0] + p_.phi)}; }
  StepOutcome FailureOutcome(int) const { return StepOutcome(kLegDown); }
  const char* FailureText(int) const { return "the stance leg reached the slope"; }
  Eigen::Matrix<double, 0, 1> Integrands(const State&) const { return {}; }
  double Invariant(const State&) const { return 0.0; }
  // The monitor: the stance leg's forward rate, whose minimum every gait reports as
  // stance_rate_min.
  static constexpr MonitorInfo kMonitor{.name = "stance_rate",
                                        .symbol = "-theta1dot",
                                        .unit = "rad/s",
                                        .description = "the stance leg's forward rate"};
  double Monitor(const State& x) const { return -x[2]; }
  double ProgressCoordinate(const State& x) const { return -p_.l() * std::sin(x[0]); }
  State Embed(const Section& z) const { return State(z[0], -z[0] - 2 * p_.phi, z[1], z[2]); }
  Eigen::Matrix<double, 4, 3> EmbedJacobian() const {
    Eigen::Matrix<double, 4, 3> E;
    E << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, 0, 1;
    return E;
  }
  Section Project(const State& x) const { return Section(x[0], x[2], x[3]); }
  Eigen::Matrix<double, 3, 4> ProjectJacobian() const {
    Eigen::Matrix<double, 3, 4> P;
    P << 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
    return P;
  }
  Section DefaultStart() const { return Section(0.2, -1.0, -0.4); }
  // The step's figures: the centre of mass's progress over the stance, the distance between
  // the feet at impact, the half inter-leg angle, the energy before and after the impact
  // (the positions do not jump, so both in the pre-impact frame).
  StepFigures Figures(const State& x_start, const State& x_minus, const State& x_plus) const {
    StepFigures f;
    f.step_length = CentreOfMassX(x_minus) - CentreOfMassX(x_start);
    f.contact_step_length = p_.l() * (std::sin(x_minus[1]) - std::sin(x_minus[0]));
    f.alpha = (x_minus[1] - x_minus[0]) / 2;
    f.energy_minus = KineticEnergy(x_minus) + PotentialEnergy(x_minus);
    f.energy_plus = KineticEnergy(x_plus) + PotentialEnergy(x_minus);
    f.weight = (2 * p_.m + p_.m_H) * p_.g;
    return f;
  }
  double CentreOfMassX(const State& x) const {
    Eigen::Matrix<double, 2, 1> r[3], v[3];
    Bodies(x, r, v);
    return (p_.m * (r[0][0] + r[2][0]) + p_.m_H * r[1][0]) / (2 * p_.m + p_.m_H);
  }
  double KineticEnergy(const State& x) const {
    Eigen::Matrix<double, 2, 1> r[3], v[3];
    Bodies(x, r, v);
    return 0.5 * (p_.m * (v[0].squaredNorm() + v[2].squaredNorm()) + p_.m_H * v[1].squaredNorm());
  }
  double PotentialEnergy(const State& x) const {
    Eigen::Matrix<double, 2, 1> r[3], v[3];
    Bodies(x, r, v);
    return p_.g * (p_.m * (r[0][1] + r[2][1]) + p_.m_H * r[1][1]);
  }

 private:
  Params p_;
};

static_assert(gaitcont::HybridModel<CompassGait>);

}  // namespace own_model
