// The simplest walking model of Garcia, Chatterjee, Ruina and Coleman [Garcia 1998, "The
// simplest walking model: stability, complexity, and scaling", J. Biomech. Eng. 120:281-288]:
// a point-mass hip and infinitesimal point-mass feet (beta = m/M -> 0) on legs of length l,
// walking down a slope gamma, as a hybrid model for the generic core
// (model/hybrid_model.h). The equations and signs are those recorded, and marked verified,
// in data/benchmarks/simplest_walker.yaml (identical in Bhounsule's simplestwalker.m and
// Horchler's simpwm.m; Garcia's own code uses theta2 = pi - phi).
//
// Nondimensional: time tau = t sqrt(g/l) (g = l = 1), rates in rad per unit tau. One
// parameter:
//   gamma   slope                                 gamma   rad     0.009  ([Garcia 1998])
//
// State x = [theta, thetadot, phi, phidot] (Bhounsule's [q1 u1 q2 u2]):
//   theta  the stance leg's angle from the slope NORMAL; the true vertical is at
//          theta = gamma. The walker moves downhill in the direction of decreasing theta
//          (theta > 0 just after heel strike, thetadot < 0);
//   phi    the angle from the stance leg to the swing leg (phi = 0: legs parallel), so the
//          swing leg's angle from the slope normal is theta - phi.
//   Stance (Garcia's Eqs. for beta -> 0; the hip mass is an inverted pendulum):
//     theta'' = sin(theta - gamma)
//     phi''   = sin(theta - gamma) + thetadot^2 sin(phi) - cos(theta - gamma) sin(phi)
//   Guard (heel strike): phi - 2 theta = 0, crossed with phi - 2 theta increasing, counted
//     only once the stance leg has passed the slope normal, theta < 0 (at the crossing
//     phi = 2 theta, so phi < 0 too: the swing leg is ahead). This ignores the mid-swing
//     scuffing of the swing foot near phi = 0 as Garcia does; Bhounsule's code arms the
//     event with phi < -0.05 instead, which selects the same root.
//   Reset (heel strike and the swap of the legs; with beta = 0 the new swing leg's rate is
//     slaved):
//     theta+ = -theta-,  thetadot+ = cos(2 theta-) thetadot-,  phi+ = -2 theta-,
//     phidot+ = cos(2 theta-) (1 - cos(2 theta-)) thetadot-.
//   Section: just after heel strike, where phi = 2 theta; the coordinates are
//     z = (theta, thetadot, phidot). Every post-strike state also has
//     phidot = (1 - cos 2theta) thetadot, so the 3x3 Jacobian of the return map has a
//     structural zero multiplier besides the two of Garcia's 2-D map (theta, thetadot);
//     Bhounsule's 4x4 map has two zeros.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/internal/eigen.h"
#include "gaitcont/model/drawing.h"
#include "gaitcont/model/hybrid_model.h"
#include "gaitcont/model/parameter.h"
#include "gaitcont/model/step_record.h"

namespace gaitcont {

struct SimplestWalkerParams {
  double gamma = 0.009;

  // Throws std::invalid_argument naming the field, its value and allowed range.
  void Validate() const;
  // Named access; throw std::invalid_argument on an unknown name (listing the known ones).
  double Get(std::string_view name) const;
  void Set(std::string_view name, double value);
  // The model has no string-valued parameters: both throw std::invalid_argument.
  std::string GetChoice(std::string_view name) const;
  void SetChoice(std::string_view name, std::string_view value);

  static const std::vector<ParameterInfo>& Info();
  static std::vector<ChoiceInfo> Choices() { return {}; }
};

// Garcia's small-slope asymptotics of the period-one gaits [Garcia 1998, Appendix A.2 and
// Fig. 3, via the transcriptions recorded in simplest_walker.yaml, status unverified]:
//   theta* = Theta0 gamma^(1/3) + Theta1 gamma,
//   thetadot* = a Theta0 gamma^(1/3) + (a Theta1 + c1) gamma.
// Used only as starting points of the solvers (their O(gamma) terms are off by ~1e-3,
// simplest_walker.yaml caution 2), never as test references.
struct SimplestWalkerAsymptotics {
  double theta0, theta1, a, c1;
  static constexpr SimplestWalkerAsymptotics LongPeriod() {  // the stable gait
    return {0.970956, -0.270837, -1.045203, 1.062895};
  }
  static constexpr SimplestWalkerAsymptotics ShortPeriod() {  // the unstable gait
    return {0.943976, -0.264561, -1.090331, 0.866610};
  }
  // The post-strike section state (theta, thetadot, phidot) the formula gives at `gamma`.
  Eigen::Vector3d SectionState(double gamma) const {
    const double c = std::cbrt(gamma);
    const double th = theta0 * c + theta1 * gamma;
    const double thd = a * theta0 * c + (a * theta1 + c1) * gamma;
    return {th, thd, (1.0 - std::cos(2 * th)) * thd};
  }
};

class SimplestWalker {
 public:
  using Params = SimplestWalkerParams;
  static constexpr const char* kName = "simplest_walker";
  static constexpr int kStateDim = 4;       // [theta thetadot phi phidot]
  static constexpr int kSectionDim = 3;     // z = [theta thetadot phidot], phi = 2 theta
  static constexpr int kQuadratureDim = 0;  // passive: no input work
  static constexpr int kNumFailures = 1;    // fall
  using State = Eigen::Matrix<double, kStateDim, 1>;
  using Section = Eigen::Matrix<double, kSectionDim, 1>;

  explicit SimplestWalker(const Params& params) : p_(params) { p_.Validate(); }

  static std::vector<std::string> SectionNames() { return {"theta", "thetadot", "phidot"}; }
  static std::string SectionDescription() {
    return "just after heel strike, phi = 2 theta: z = (theta [rad], thetadot [rad/tau], "
           "phidot [rad/tau]), theta the stance leg from the slope normal (theta > 0 after "
           "the strike, decreasing downhill), phi the swing leg relative to the stance leg, "
           "tau = t sqrt(g/l)";
  }
  static std::vector<std::string> TrajectoryColumns() {
    return {"theta", "thetadot", "phi", "phidot", "E", "x_hip", "z_hip"};
  }
  // Nondimensional (Garcia et al. 1998): angles in rad, time in sqrt(l/g).
  static std::vector<TrajectoryPanel> TrajectoryPanels() {
    return {{"leg angles", "angle [rad]", {"theta", "phi"}},
            {"angular velocities", "rate [1/sqrt(l/g)]", {"thetadot", "phidot"}},
            {"energy per unit hip mass", "E [m g l]", {"E"}}};
  }
  // One trajectory row (nondimensional, per unit hip mass); x_hip is the hip's absolute
  // progress down the slope, x_offset that of the stance foot, so E stays continuous.
  std::vector<double> TrajectoryRow(const State& x, double x_offset) const {
    const double E = Invariant(x) - std::sin(p_.gamma) * x_offset;
    return {x[0], x[1], x[2], x[3], E, ProgressCoordinate(x) + x_offset, std::cos(x[0])};
  }
  const Params& params() const { return p_; }

  template <class T>
  Eigen::Matrix<T, 4, 1> Flow(const Eigen::Matrix<T, 4, 1>& x) const {
    using std::cos;
    using std::sin;
    const T s = sin(x[0] - p_.gamma);
    const T sp = sin(x[2]);
    // theta'' = sin(theta - gamma);
    // phi'' = sin(theta - gamma) + thetadot^2 sin(phi) - cos(theta - gamma) sin(phi).
    return Eigen::Matrix<T, 4, 1>(x[1], s, x[3], s + x[1] * x[1] * sp - cos(x[0] - p_.gamma) * sp);
  }

  // Heel strike: the swing foot meets the slope where phi = 2 theta, crossed upwards.
  double Guard(const State& x) const { return x[2] - 2.0 * x[0]; }
  Eigen::Matrix<double, 1, 4> GuardGradient(const State&) const { return {-2.0, 0.0, 1.0, 0.0}; }
  // Counted only after the stance leg has passed the slope normal (theta < 0), which skips
  // the post-strike start (phi - 2 theta = 0 there) and the mid-swing scuffing near phi = 0.
  bool GuardArmed(const State& x) const { return x[0] < 0.0; }

  template <class T>
  Eigen::Matrix<T, 4, 1> Reset(const Eigen::Matrix<T, 4, 1>& x_minus) const {
    using std::cos;
    const T c2 = cos(2.0 * x_minus[0]);
    // theta+ = -theta-, thetadot+ = cos 2theta- thetadot-, phi+ = -2 theta-,
    // phidot+ = cos 2theta- (1 - cos 2theta-) thetadot- (simplest_walker.yaml).
    return Eigen::Matrix<T, 4, 1>(-x_minus[0], c2 * x_minus[1], -2.0 * x_minus[0],
                                  c2 * (1.0 - c2) * x_minus[1]);
  }

  // Failure function, positive while the step may go on: the hip height above the slope,
  // cos theta, which reaches 0 when the stance leg falls flat (|theta| = pi/2).
  std::array<double, kNumFailures> FailureValues(const State& x) const { return {std::cos(x[0])}; }
  StepOutcome FailureOutcome(int) const { return StepOutcome::kFall; }
  const char* FailureText(int) const {
    return "the walker fell: the stance leg reached the slope (|theta| = pi/2)";
  }

  Eigen::Matrix<double, 0, 1> Integrands(const State&) const { return {}; }

  // The hip's energy per unit mass (nondimensional), conserved over a stance:
  // thetadot^2 / 2 + cos(theta - gamma). The feet carry no energy (beta = 0).
  double Invariant(const State& x) const { return 0.5 * x[1] * x[1] + std::cos(x[0] - p_.gamma); }
  // The monitored quantity (minimum over the stance reported): -thetadot, the forward rate of
  // the stance leg; it reaches 0 when the walker stalls and falls back.
  static constexpr MonitorInfo kMonitor{.name = "stance_rate",
                                        .symbol = "-thetadot",
                                        .unit = "rad/tau",
                                        .description = "the stance leg's forward rate -thetadot"};
  double Monitor(const State& x) const { return -x[1]; }
  // The hip's position down the slope from the stance foot (forward = decreasing theta).
  double ProgressCoordinate(const State& x) const { return -std::sin(x[0]); }

  State Embed(const Section& z) const { return State(z[0], z[1], 2.0 * z[0], z[2]); }
  Eigen::Matrix<double, 4, 3> EmbedJacobian() const {
    Eigen::Matrix<double, 4, 3> E;
    E << 1, 0, 0, 0, 1, 0, 2, 0, 0, 0, 0, 1;
    return E;
  }
  Section Project(const State& x) const { return Section(x[0], x[1], x[3]); }
  Eigen::Matrix<double, 3, 4> ProjectJacobian() const {
    Eigen::Matrix<double, 3, 4> P;
    P << 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1;
    return P;
  }

  // Garcia's long-period asymptotics at this slope: close to the stable gait for
  // 0 < gamma < 0.015 (within 1e-3 at gamma = 0.009).
  Section DefaultStart() const {
    return SimplestWalkerAsymptotics::LongPeriod().SectionState(p_.gamma);
  }

  StepFigures Figures(const State& x_start, const State& x_minus, const State& x_plus) const {
    StepFigures f;
    f.step_length = ProgressCoordinate(x_minus) - ProgressCoordinate(x_start);
    // The swing foot, hence the new contact point, lies sin(theta - phi) down the slope from
    // the hip (the swing leg's angle from the normal is theta - phi): -2 sin(theta-) ahead.
    f.contact_step_length = ProgressCoordinate(x_minus) + std::sin(x_minus[0] - x_minus[2]);
    f.alpha = -x_minus[0];  // half inter-leg angle at heel strike, phi-/2
    // Same configuration before and after the strike: only the kinetic energy changes.
    f.energy_minus = Invariant(x_minus);
    f.energy_plus = f.energy_minus - 0.5 * x_minus[1] * x_minus[1] + 0.5 * x_plus[1] * x_plus[1];
    f.weight = 1.0;  // M g in the nondimensional units
    return f;
  }

 private:
  Params p_;
};

static_assert(HybridModel<SimplestWalker>);

}  // namespace gaitcont
