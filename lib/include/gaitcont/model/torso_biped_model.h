// The seed walker of [UVPDW] as a hybrid model: the stance flow of the reduced model
// (Eq. 29), the heel-strike guard, the impact (Eqs. 10-19) with relabelling, the Poincare
// section just after heel strike, and the failure checks. It implements the interface that
// sim/hybrid_step.h and the return map expect (documented in model/hybrid_model.h).
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "gaitcont/model/drawing.h"
#include "gaitcont/model/hybrid_model.h"
#include "gaitcont/model/step_record.h"
#include "gaitcont/model/torso_biped.h"
#include "gaitcont/model/torso_biped_impact.h"

namespace gaitcont {

class TorsoBiped {
 public:
  using Params = TorsoBipedParams;
  static constexpr const char* kName = "torso_biped";
  static constexpr int kStateDim = 4;       // [theta1 theta2 thetadot1 thetadot2]
  static constexpr int kSectionDim = 3;     // z = [theta1 thetadot1 thetadot2], theta2 = -theta1
  static constexpr int kQuadratureDim = 1;  // input work, Eq. (23)
  static constexpr int kNumFailures = 2;    // fall, controller singularity
  using State = Eigen::Matrix<double, kStateDim, 1>;
  using Section = Eigen::Matrix<double, kSectionDim, 1>;

  explicit TorsoBiped(const Params& params) : p_(params), k_((p_.Validate(), p_)) {}

  static std::vector<std::string> SectionNames() { return {"theta1", "thetadot1", "thetadot2"}; }
  static std::string SectionDescription() {
    return "just after heel strike, theta2 = -theta1: z = (theta1 [rad], thetadot1 [rad/s], "
           "thetadot2 [rad/s]), theta1 < 0 the new stance leg behind the vertical";
  }
  static std::vector<std::string> TrajectoryColumns() {
    return {"theta1", "theta2", "theta3", "dtheta1", "dtheta2", "dtheta3",
            "u1",     "u2",     "E",      "Xg",      "Zg"};
  }
  // Fig. 8's panels: absolute angles, their rates, the hip torques u1 (stance) and u2 (swing),
  // and the mechanical energy of Eq. 41.
  static std::vector<TrajectoryPanel> TrajectoryPanels() {
    return {{"angular positions", "angle [rad]", {"theta1", "theta2", "theta3"}},
            {"angular velocities", "rate [rad/s]", {"dtheta1", "dtheta2", "dtheta3"}},
            {"hip torques", "torque [N m]", {"u1", "u2"}},
            {"mechanical energy", "E [J]", {"E"}}};
  }
  // One trajectory row; x_offset is the stance frame's origin along the ground, so Xg is the
  // walker's absolute progress and E stays continuous on a slope.
  std::vector<double> TrajectoryRow(const State& x, double x_offset) const {
    const Eigen::Vector2d u = torso_biped::HipTorques<double>(p_, x);
    const Eigen::Vector2d r = torso_biped::CenterOfMass<double>(p_, x[0], x[1]);
    const double E =
        torso_biped::Energy<double>(p_, x) - p_.total_mass() * p_.g * std::sin(p_.gamma) * x_offset;
    return {x[0],
            x[1],
            torso_biped::TorsoAngle<double>(p_, x[0], x[1]),
            x[2],
            x[3],
            (x[2] + x[3]) / 2,
            u[0],
            u[1],
            E,
            r[0] + x_offset,
            r[1]};
  }
  const Params& params() const { return p_; }

  template <class T>
  Eigen::Matrix<T, 4, 1> Flow(const Eigen::Matrix<T, 4, 1>& x) const {
    return torso_biped::StanceFlow<T>(k_, x);
  }

  // Heel strike (docs/model.md): theta1 + theta2 crosses 0 upwards after mid-stance.
  double Guard(const State& x) const { return x[0] + x[1]; }
  Eigen::Matrix<double, 1, 4> GuardGradient(const State&) const { return {1.0, 1.0, 0.0, 0.0}; }
  // The root theta1 = -theta2 counts only after mid-stance, the legs apart (theta_H > 0);
  // theta1 = theta2 (scuffing at mid-stance) is ignored as in the paper.
  bool GuardArmed(const State& x) const { return x[0] > 0.0 && x[0] - x[1] > 0.0; }
  // The floor-height hook (sim/floor_step.h): the height of the swing foot's lowest point
  // above the stance foot's ground line, along the slope normal. Both foot-circle centres are
  // (l - R)(cos theta_i) below the hip, the stance one R above its ground: the swing foot's
  // lowest point is (l - R)(cos theta1 - cos theta2) high, zero on the guard theta1 = -theta2.
  double SwingFootHeight(const State& x) const {
    return (p_.l() - p_.R) * (std::cos(x[0]) - std::cos(x[1]));
  }
  Eigen::Matrix<double, 1, 4> SwingFootHeightGradient(const State& x) const {
    const double lR = p_.l() - p_.R;
    return {-lR * std::sin(x[0]), lR * std::sin(x[1]), 0.0, 0.0};
  }

  template <class T>
  Eigen::Matrix<T, 4, 1> Reset(const Eigen::Matrix<T, 4, 1>& x_minus) const {
    return torso_biped::Impact<T>(p_, x_minus);
  }

  // The torso parameters of the paper's design question: the torso's mechanism angle and the
  // foot radius, at fixed tan(phi).
  static std::vector<DesignVariable> DesignVariables() {
    return {{"psi", -0.3, 0.3}, {"R", 0.0, 0.5}};
  }

  // Failure functions, each positive while the step may go on.
  //  0: fall: the hip height above the stance foot-circle centre, (l-R) cos theta1, reaches 0
  //     (equivalently |theta1| reaches pi/2);
  //  1: controller singularity: thetadot_H reaches 0 (only under a UVPDW law, Eq. 42).
  std::array<double, kNumFailures> FailureValues(const State& x) const {
    const double hip = std::cos(x[0]);
    const double sing = p_.control == Control::kPassive ? 1.0 : x[2] - x[3];
    return {hip, sing};
  }
  StepOutcome FailureOutcome(int k) const {
    return k == 0 ? StepOutcome::kFall : StepOutcome::kControllerSingularity;
  }
  const char* FailureText(int k) const {
    return k == 0 ? "the hip came down to the foot-circle height (|theta1| = pi/2)"
                  : "thetadot_H reached 0, where the UVPDW law (Eq. 42) is singular";
  }

  // The flow and the integrand of Eq. (23) from one evaluation (what the simulation calls).
  State FlowWithIntegrands(const State& x, Eigen::Matrix<double, 1, 1>* q) const {
    return torso_biped::StanceFlow<double>(k_, x, &(*q)[0]);
  }

  // Integrand of Eq. (23): (|thetadot_H u1| + |thetadot_H u2|) / 2.
  Eigen::Matrix<double, 1, 1> Integrands(const State& x) const {
    const Eigen::Vector2d u = torso_biped::HipTorques<double>(p_, x);
    const double thH_dot = x[2] - x[3];
    return Eigen::Matrix<double, 1, 1>((std::abs(thH_dot * u[0]) + std::abs(thH_dot * u[1])) / 2);
  }

  // Conserved over a stance: E under u = 0, E - M g tan(phi) X_g under UVPDW (Eq. 41).
  double Invariant(const State& x) const { return torso_biped::StanceInvariant(k_, x); }
  // The monitored quantity whose minimum over the stance is reported: thetadot_H. The UVPDW
  // torque grows as 1 / thetadot_H (Eq. 42); a usable gait keeps it at or above 0.05 rad/s,
  // about half the Table I value (0.108 rad/s).
  static constexpr MonitorInfo kMonitor{.name = "thetaH_dot",
                                        .symbol = "thetadot_H",
                                        .unit = "rad/s",
                                        .threshold = 0.05,
                                        .description =
                                            "hip angular rate thetadot_1 - thetadot_2, "
                                            "where the UVPDW law divides"};
  double Monitor(const State& x) const { return x[2] - x[3]; }
  // X_g in the stance frame (Eq. 33).
  double ProgressCoordinate(const State& x) const {
    return torso_biped::CenterOfMass<double>(p_, x[0], x[1])[0];
  }

  // The stick figure at state x (Fig. 9): legs from their foot-circle centres to the hip,
  // the semicircular feet, the torso from the hip to its CoM, the hip.
  std::vector<Shape> Draw(const State& x, double x_offset) const {
    using std::cos;
    using std::sin;
    const double lR = p_.l() - p_.R;
    const Eigen::Vector2d c1(p_.R * x[0] + x_offset, p_.R);
    const Eigen::Vector2d hip = c1 + lR * Eigen::Vector2d(sin(x[0]), cos(x[0]));
    const Eigen::Vector2d c2 = hip - lR * Eigen::Vector2d(sin(x[1]), cos(x[1]));
    const double th3 = torso_biped::TorsoAngle<double>(p_, x[0], x[1]);
    const Eigen::Vector2d torso = hip + p_.l_T * Eigen::Vector2d(sin(th3), cos(th3));
    std::vector<Shape> out;
    auto line = [&out](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const char* role) {
      out.push_back({Shape::Kind::kLine, a[0], a[1], b[0], b[1], 0.0, 0.0, 360.0, role});
    };
    // Each leg is drawn to its tip (R below the foot-circle centre along the leg).
    line(c1 - p_.R * Eigen::Vector2d(sin(x[0]), cos(x[0])), hip, "stance_leg");
    line(c2 - p_.R * Eigen::Vector2d(sin(x[1]), cos(x[1])), hip, "swing_leg");
    if (p_.R > 0) {
      // The semicircular feet: the half circle on the tip's side of the leg.
      auto foot = [&](const Eigen::Vector2d& c, double th, const char* role) {
        const double down = std::atan2(-std::cos(th), -std::sin(th)) * 180.0 / std::numbers::pi;
        out.push_back(
            {Shape::Kind::kCircle, c[0], c[1], 0, 0, p_.R, down - 90.0, down + 90.0, role});
      };
      foot(c1, x[0], "stance_foot");
      foot(c2, x[1], "swing_foot");
    }
    if (p_.l_T > 0) line(hip, torso, "torso");
    out.push_back({Shape::Kind::kPoint, torso[0], torso[1], 0, 0, 0, 0, 360, "torso_com"});
    out.push_back({Shape::Kind::kPoint, hip[0], hip[1], 0, 0, 0, 0, 360, "hip"});
    return out;
  }

  State Embed(const Section& z) const { return State(z[0], -z[0], z[1], z[2]); }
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

  // A start from which the Table I walker settles onto its gait (found by simulation;
  // used when no guess is given).
  // Rates in the walker's own time unit sqrt(l / g) (so that the start suits any g and leg
  // length): at Table I (l = 1 m, g = 9.81 m/s^2) exactly (-0.2, 1.0, -0.9).
  Section DefaultStart() const {
    const double s = std::sqrt((p_.g / 9.81) / p_.l());
    return Section(-0.2, 1.0 * s, -0.9 * s);
  }

  // The reference gaits the gait finder starts from (poincare/reference_gait.h): Table I under
  // each hip-torque law, and the passive walker on a slope of phi (the virtual slope of the
  // UVPDW law made real). Each is found by walking from DefaultStart().
  struct Reference {
    const char* name;
    Params params;
    std::optional<Section> guess;
  };
  static std::vector<Reference> References() {
    Params table1;
    Params u2 = table1;
    u2.control = Control::kUvpdwU2;
    Params passive = table1;
    passive.control = Control::kPassive;
    passive.gamma = table1.phi;
    return {{"Table I", table1, std::nullopt},
            {"Table I, uvpdw_u2", u2, std::nullopt},
            {"Table I, passive on a slope of phi", passive, std::nullopt}};
  }

  StepFigures Figures(const State& x_start, const State& x_minus, const State& x_plus) const {
    StepFigures f;
    f.step_length = ProgressCoordinate(x_minus) - ProgressCoordinate(x_start);
    const double lR = p_.l() - p_.R;
    // Contact point at the start, R th1(0); the new contact under the old swing foot.
    f.contact_step_length =
        p_.R * (x_minus[0] - x_start[0]) + lR * (std::sin(x_minus[0]) - std::sin(x_minus[1]));
    f.alpha = x_minus[0];
    // The configuration does not change at impact, only the velocities (and the frame's
    // origin, which matters for the slope's potential): the energy just after impact is the
    // energy before it less the kinetic energy the impact took.
    f.energy_minus = torso_biped::Energy<double>(p_, x_minus);
    f.energy_plus = f.energy_minus - torso_biped::KineticEnergy<double>(p_, x_minus) +
                    torso_biped::KineticEnergy<double>(p_, x_plus);
    f.weight = p_.total_mass() * p_.g;
    return f;
  }

 private:
  Params p_;
  torso_biped::StanceConstants k_;
};

static_assert(HybridModel<TorsoBiped>);

}  // namespace gaitcont
