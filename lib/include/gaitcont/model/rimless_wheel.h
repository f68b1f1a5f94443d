// The rimless (spoked) wheel rolling down a slope, the oldest benchmark of passive walking
// [Tedrake, "Underactuated Robotics", "The Rimless Wheel"; McGeer 1990; Coleman, Chatterjee,
// Ruina 1997], as a hybrid model for the generic core (model/hybrid_model.h). Sources and
// the published values it is checked against: data/benchmarks/rimless_wheel.yaml.
//
// Shorthand of the sources -> identifier here (units, default):
//   l       spoke length                          l       m       1.0
//   alpha   half inter-spoke angle, pi/n          alpha   rad     pi/8   (n = 8 spokes)
//   gamma   slope (downhill towards +x)           gamma   rad     0.08
//   g       gravitational acceleration            g       m/s^2   9.8
//   r       hub radius of gyration, I = m r^2     r       m       0      (our extension)
// The defaults are the parameters of Tedrake's phase-portrait figure (m = 1, l = 1, g = 9.8,
// alpha = pi/8, gamma = 0.08). The mass m drops out of every equation (energies are per unit
// mass). With r = 0 (all mass in the hub) the wheel is Tedrake's; r > 0 gives the
// distributed-inertia wheel of Bhounsule's rimlesswheel.m (r^2 = l^2/2 there).
//
// State x = [theta, thetadot]: theta is the stance spoke's angle from the slope NORMAL,
// positive when the hub is ahead (+x, downhill) of the contact point. Tedrake measures the
// same angle from the true vertical, theta_T = theta + gamma (the slope normal leans forward
// by gamma); Bhounsule's q is our theta.
//   Stance (a pendulum about the contact point):
//     theta'' = lambda^2 sin(theta + gamma),  lambda^2 = g l / (l^2 + r^2)
//     (Tedrake's theta_T'' = (g/l) sin theta_T for r = 0).
//   Guard: the next spoke touches the slope when theta = alpha, crossed upwards.
//   Reset (transfer of support; angular momentum about the new contact point conserved):
//     theta+ = theta- - 2 alpha (= -alpha),  thetadot+ = eta thetadot-,
//     eta = (r^2 + l^2 cos 2alpha) / (r^2 + l^2)   (= cos 2alpha for r = 0, Tedrake).
//   Section: just after impact, theta = -alpha; the coordinate is z = thetadot (rad/s).
//   Closed forms (rimless_wheel.yaml): z* = eta sqrt(4 lambda^2 sin(alpha) sin(gamma) /
//     (1 - eta^2)) (= cot(2 alpha) sqrt(4 (g/l) sin alpha sin gamma) for r = 0), multiplier
//     eta^2 (= cos^2 2alpha).
// A step fails (a reported outcome) when the wheel cannot vault over the stance spoke: it
// stops (thetadot = 0) and would roll back onto its rear spoke at theta = -alpha.
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/internal/eigen.h"
#include "gaitcont/model/drawing.h"
#include "gaitcont/model/hybrid_model.h"
#include "gaitcont/model/parameter.h"
#include "gaitcont/model/step_record.h"

namespace gaitcont {

struct RimlessWheelParams {
  double l = 1.0;
  double alpha = std::numbers::pi / 8;
  double gamma = 0.08;
  double g = 9.8;
  double r = 0.0;

  // lambda^2 = m g l / (I + m l^2) with I = m r^2: the stance pendulum's (g/l).
  double lambda_squared() const { return g * l / (l * l + r * r); }
  // thetadot+ / thetadot- at the transfer of support.
  double eta() const { return (r * r + l * l * std::cos(2 * alpha)) / (r * r + l * l); }

  // Throws std::invalid_argument naming the first bad field, its value and allowed range.
  void Validate() const;
  // Named access; throw std::invalid_argument on an unknown name (listing the known ones).
  double Get(std::string_view name) const;
  void Set(std::string_view name, double value);
  // The wheel has no string-valued parameters: both throw std::invalid_argument.
  std::string GetChoice(std::string_view name) const;
  void SetChoice(std::string_view name, std::string_view value);

  // The numeric parameters, in the order of the table above.
  static const std::vector<ParameterInfo>& Info();
  static std::vector<ChoiceInfo> Choices() { return {}; }
};

class RimlessWheel {
 public:
  using Params = RimlessWheelParams;
  static constexpr const char* kName = "rimless_wheel";
  static constexpr int kStateDim = 2;       // [theta thetadot]
  static constexpr int kSectionDim = 1;     // z = [thetadot], theta = -alpha
  static constexpr int kQuadratureDim = 0;  // passive: no input work
  static constexpr int kNumFailures = 1;    // stopped before vaulting over the stance spoke
  using State = Eigen::Matrix<double, kStateDim, 1>;
  using Section = Eigen::Matrix<double, kSectionDim, 1>;

  explicit RimlessWheel(const Params& params) : p_(params) { p_.Validate(); }

  static std::vector<std::string> SectionNames() { return {"thetadot"}; }
  static std::string SectionDescription() {
    return "just after impact, theta = -alpha: z = (thetadot [rad/s]), the new stance spoke's "
           "rate, angles from the slope normal, positive rolling downhill";
  }
  static std::vector<std::string> TrajectoryColumns() {
    return {"theta", "thetadot", "E", "x_hub", "z_hub"};
  }
  static std::vector<TrajectoryPanel> TrajectoryPanels() {
    return {{"stance angle", "angle [rad]", {"theta"}},
            {"angular velocity", "rate [rad/s]", {"thetadot"}},
            {"mechanical energy per unit mass", "E [J/kg]", {"E"}}};
  }
  // One trajectory row; x_offset is the stance frame's origin along the slope, so x_hub is
  // the absolute progress and E (per unit mass) stays continuous over the steps.
  std::vector<double> TrajectoryRow(const State& x, double x_offset) const {
    const double E = Invariant(x) - p_.g * std::sin(p_.gamma) * x_offset;
    return {x[0], x[1], E, p_.l * std::sin(x[0]) + x_offset, p_.l * std::cos(x[0])};
  }
  const Params& params() const { return p_; }

  template <class T>
  Eigen::Matrix<T, 2, 1> Flow(const Eigen::Matrix<T, 2, 1>& x) const {
    using std::sin;
    // theta'' = lambda^2 sin(theta + gamma) (Tedrake's theta_T'' = (g/l) sin theta_T).
    return Eigen::Matrix<T, 2, 1>(x[1], p_.lambda_squared() * sin(x[0] + p_.gamma));
  }

  // The next spoke touches the slope at theta = alpha (crossed upwards, rolling forward).
  double Guard(const State& x) const { return x[0] - p_.alpha; }
  Eigen::Matrix<double, 1, 2> GuardGradient(const State&) const { return {1.0, 0.0}; }
  // theta = alpha is the only root of the guard inside a step: a wheel that does not reach it
  // stops first, which the failure function catches.
  bool GuardArmed(const State&) const { return true; }
  // The floor-height hook (sim/floor_step.h): the next spoke's tip, at theta - 2 alpha from the
  // slope normal, above the stance spoke's ground line: l (cos theta - cos(theta - 2 alpha)),
  // zero on the guard theta = alpha. The reset holds wherever the next spoke lands: the spokes
  // stay 2 alpha apart, so the transfer of support is the same on any floor.
  double SwingFootHeight(const State& x) const {
    return p_.l * (std::cos(x[0]) - std::cos(x[0] - 2 * p_.alpha));
  }
  Eigen::Matrix<double, 1, 2> SwingFootHeightGradient(const State& x) const {
    return {p_.l * (-std::sin(x[0]) + std::sin(x[0] - 2 * p_.alpha)), 0.0};
  }

  template <class T>
  Eigen::Matrix<T, 2, 1> Reset(const Eigen::Matrix<T, 2, 1>& x_minus) const {
    // Transfer of support to the next spoke: theta -> theta - 2 alpha, and the angular
    // momentum about the new contact point, (I + m l^2 cos 2alpha) thetadot-, is kept
    // (Tedrake, "Foot Collision"; eta of rimless_wheel.yaml).
    return Eigen::Matrix<T, 2, 1>(x_minus[0] - 2 * p_.alpha, p_.eta() * x_minus[1]);
  }

  // Failure function, positive while the step may go on: thetadot. A wheel that stops before
  // the next spoke touches does so uphill of the vertical (sin(theta + gamma) < 0 there) and
  // rolls back onto its rear spoke at theta = -alpha (a backward step): it was too slow to
  // vault over the stance spoke. A start with thetadot <= 0 has failed at once.
  std::array<double, kNumFailures> FailureValues(const State& x) const { return {x[1]}; }
  // The wheel's own way of failing: it does not fall, it stops and rolls back.
  static constexpr OutcomeKind kRollsBack{
      "rolls_back", true, "the wheel stopped before the next spoke touched and rolls back"};
  StepOutcome FailureOutcome(int) const { return StepOutcome(kRollsBack); }
  const char* FailureText(int) const {
    return "the wheel stopped (thetadot = 0) before the next spoke touched and rolls back onto "
           "its rear spoke: too slow to vault over the stance spoke";
  }

  Eigen::Matrix<double, 0, 1> Integrands(const State&) const { return {}; }

  // Energy per unit mass, conserved over a stance:
  // E = (l^2 + r^2) thetadot^2 / 2 + g l cos(theta + gamma).
  double Invariant(const State& x) const {
    return 0.5 * (p_.l * p_.l + p_.r * p_.r) * x[1] * x[1] +
           p_.g * p_.l * std::cos(x[0] + p_.gamma);
  }
  // The monitored quantity (minimum over the stance reported): thetadot, the rolling rate.
  static constexpr MonitorInfo kMonitor{.name = "theta_dot",
                                        .symbol = "thetadot",
                                        .unit = "rad/s",
                                        .description = "the wheel's rolling rate"};
  // The half spoke angle pi/n at the default slope: fewer spokes roll faster, and lose more
  // energy at each collision.
  static std::vector<DesignVariable> DesignVariables() { return {{"alpha", 0.2, 0.45}}; }
  double Monitor(const State& x) const { return x[1]; }
  // The hub's position along the slope in the stance frame (contact point at 0).
  double ProgressCoordinate(const State& x) const { return p_.l * std::sin(x[0]); }

  State Embed(const Section& z) const { return State(-p_.alpha, z[0]); }
  Eigen::Matrix<double, 2, 1> EmbedJacobian() const { return {0.0, 1.0}; }
  Section Project(const State& x) const { return Section(x[1]); }
  Eigen::Matrix<double, 1, 2> ProjectJacobian() const { return {0.0, 1.0}; }

  // A start above the vault threshold omega_1 = lambda sqrt(2 (1 - cos(alpha - gamma))) <=
  // sqrt(2) lambda (|alpha - gamma| <= pi/2 for the admitted downhill slopes); the return map
  // is increasing, so walking from above the rolling fixed point approaches it monotonically.
  Section DefaultStart() const { return Section(1.5 * std::sqrt(p_.lambda_squared())); }

  StepFigures Figures(const State& x_start, const State& x_minus, const State& x_plus) const {
    StepFigures f;
    f.step_length = ProgressCoordinate(x_minus) - ProgressCoordinate(x_start);
    f.contact_step_length = 2 * p_.l * std::sin(p_.alpha);
    f.alpha = x_minus[0];
    // The configuration does not move at impact: the energy after it is the energy before it
    // less the kinetic energy the impact took (same frame).
    const double k = 0.5 * (p_.l * p_.l + p_.r * p_.r);
    f.energy_minus = Invariant(x_minus);
    f.energy_plus = f.energy_minus - k * x_minus[1] * x_minus[1] + k * x_plus[1] * x_plus[1];
    f.weight = p_.g;  // per unit mass
    return f;
  }

 private:
  Params p_;
};

static_assert(HybridModel<RimlessWheel>);

}  // namespace gaitcont
