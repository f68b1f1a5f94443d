// The passive walker with knees [McGeer 1990, "Passive walking with knees", IEEE ICRA
// 1640-1645], in the point-foot form of [Hsu Chen 2007, "Passive dynamic walking with knees:
// a point foot model", MS thesis, MIT]: a hip point mass, two legs of a thigh and a shank
// each (point masses at their centres of mass, optional inertias about them), on a slope
// gamma. A two-phase hybrid model (model/hybrid_model.h, "Multi-phase steps"):
//   phase 0, free knee: the stance leg straight, the swing thigh and shank free at the knee
//     (three links), until the knee strike: the shank passes the thigh, q3 - q2 = 0 upwards;
//     plastic impact locking the knee (Reset(x, 0));
//   phase 1, locked knee: two links, until the heel strike: the swing foot reaches the slope
//     ahead of the stance foot; plastic impact, the legs swapped, the new swing leg's knee
//     unlocked (Reset(x, 1)).
// Both impacts keep the angular momenta that no impulse acts on [McGeer 1990; Hsu Chen
// 2007]: the knee strike that of the whole walker about the stance foot and of the swing leg
// about the hip; the heel strike that of the whole walker about the new contact and of the
// trailing (old stance) leg about the hip. With knee = locked a step is phase 1 alone: the
// compass gait [Goswami 1996] with a two-segment leg.
//
// Coordinates (SI): angles from the TRUE vertical, counter-clockwise positive, the walker
// moving towards +x where the slope descends (the compass gait's convention,
// data/benchmarks/compass_gait.yaml): q1 the stance leg, q2 the swing thigh, q3 the swing
// shank; e(q) = (-sin q, cos q) points from foot to hip along a leg at angle q. State
// x = [q1, q2, q3, q1', q2', q3'], one size in both phases: in phase 1 the shank is slaved to
// the thigh (q3 = q2, q3' = q2', kept by the flow, which gives both the same acceleration,
// and put there by the knee strike). A fixed size keeps the return map, its records and its
// Jacobians one shape; the slaved coordinates cost two extra components of the variational
// equations in phase 1 only.
//
// Each point mass i sits at p_i = sum_j r_ij e(q_j) (r constant), so the Lagrangian gives
//   sum_k [H_jk cos(q_j - q_k) + I_j delta_jk] q_k'' = -sum_k H_jk sin(q_j - q_k) q_k'^2
//                                                      + g G_j sin q_j,
// with H = sum_i m_i r_i r_i^T, G = sum_i m_i r_i and I_j the inertias turning with link j;
// an angular momentum about a point O = sum_j o_j e(q_j) is sum_k A_k q_k' with
//   A_k = sum_i m_i r_ik sum_j (r_ij - o_j) cos(q_j - q_k) + I_k (e(a) x e'(b) = cos(a - b)).
// Section: just after heel strike, z = (q1, q1', q2'), with q2 = q3 = -2 gamma - q1 (on the
// heel-strike guard) and q3' = q2' (the new swing leg leaves the ground straight).
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/internal/eigen.h"
#include "gaitcont/model/drawing.h"
#include "gaitcont/model/hybrid_model.h"
#include "gaitcont/model/parameter.h"
#include "gaitcont/model/step_record.h"

namespace gaitcont {

struct KneedWalkerParams {
  // Defaults: the point-foot parameter set reported for [Hsu Chen 2007] (kneed_walker.yaml:
  // not checked against the thesis here). c_t is measured from the hip (b2), c_s from the
  // knee (b1).
  double m_H = 0.5;          // hip mass [kg]
  double m_t = 0.5;          // thigh mass [kg]
  double m_s = 0.05;         // shank mass [kg]
  double I_t = 0.0;          // thigh inertia about its centre of mass [kg m^2]
  double I_s = 0.0;          // shank inertia about its centre of mass [kg m^2]
  double l_t = 0.5;          // thigh length [m]
  double l_s = 0.5;          // shank length [m]
  double c_t = 0.325;        // hip to thigh centre of mass [m]
  double c_s = 0.125;        // knee to shank centre of mass [m]
  double gamma = 0.0504;     // slope [rad]
  double g = 9.81;           // gravity [m/s^2]
  bool knee_locked = false;  // choice "knee": free (two phases) or locked (compass gait)

  double L() const { return l_t + l_s; }
  double total_mass() const { return m_H + 2 * (m_t + m_s); }

  // Throws std::invalid_argument naming the field, its value and allowed range; also when
  // the free-knee phase would be singular (no shank inertia about the knee).
  void Validate() const;
  double Get(std::string_view name) const;
  void Set(std::string_view name, double value);
  std::string GetChoice(std::string_view name) const;
  void SetChoice(std::string_view name, std::string_view value);

  static const std::vector<ParameterInfo>& Info();
  static std::vector<ChoiceInfo> Choices();
};

namespace kneed_walker {

// A point mass of the three-link chain: its mass, the inertia turning with it, the link that
// turns it (-1: none) and its position coefficients r (p = sum_j r_j e(q_j)).
struct Body {
  double m, inertia;
  int link;
  std::array<double, 3> r;
};
// The five bodies: stance shank, stance thigh, hip, swing thigh, swing shank.
inline constexpr int kNumBodies = 5;
std::array<Body, kNumBodies> Bodies(const KneedWalkerParams& p);

// The constants of the equations of motion of a chain of K links.
template <int K>
struct Chain {
  Eigen::Matrix<double, K, K> H;  // sum_i m_i r_i r_i^T
  Eigen::Matrix<double, K, 1> I;  // inertia turning with each link
  Eigen::Matrix<double, K, 1> G;  // sum_i m_i r_i
};
Chain<3> FreeChain(const KneedWalkerParams& p);    // stance leg, swing thigh, swing shank
Chain<2> LockedChain(const KneedWalkerParams& p);  // stance leg, swing leg

// q'' of a chain: M(q) q'' = -sum_k H_jk sin(q_j - q_k) q_k'^2 + g G_j sin q_j (header).
template <class T, int K>
Eigen::Matrix<T, K, 1> Accelerations(const Chain<K>& c, double g, const Eigen::Matrix<T, K, 1>& q,
                                     const Eigen::Matrix<T, K, 1>& qd) {
  using std::cos;
  using std::sin;
  Eigen::Matrix<T, K, K> M;
  Eigen::Matrix<T, K, 1> rhs;
  for (int j = 0; j < K; ++j) {
    rhs[j] = T(g * c.G[j]) * sin(q[j]);
    for (int k = 0; k < K; ++k) {
      if (k == j) {
        M(j, k) = T(c.H(j, j) + c.I[j]);
      } else {
        const T d = q[j] - q[k];
        M(j, k) = c.H(j, k) * cos(d);
        rhs[j] -= c.H(j, k) * sin(d) * qd[k] * qd[k];
      }
    }
  }
  // Fixed-size 2x2 and 3x3: Eigen inverts by cofactors (no pivoting, fine on Jets); M is
  // symmetric positive definite wherever Validate admits the parameters.
  return M.inverse() * rhs;
}

// The row A with (angular momentum of `bodies` about O) = A q', O = sum_j o_j e(q_j).
template <class T>
Eigen::Matrix<T, 1, 3> MomentumRow(const std::array<Body, kNumBodies>& bodies,
                                   std::initializer_list<int> which, const std::array<double, 3>& o,
                                   const Eigen::Matrix<T, 3, 1>& q) {
  using std::cos;
  Eigen::Matrix<T, 1, 3> A = Eigen::Matrix<T, 1, 3>::Zero();
  for (int i : which) {
    const Body& b = bodies[i];
    for (int k = 0; k < 3; ++k) {
      if (b.r[k] == 0.0) continue;
      for (int j = 0; j < 3; ++j) {
        const double rj = b.r[j] - o[j];
        if (rj != 0.0) A[k] += (b.m * b.r[k] * rj) * cos(q[j] - q[k]);
      }
    }
    if (b.link >= 0) A[b.link] += T(b.inertia);
  }
  return A;
}

}  // namespace kneed_walker

class KneedWalker {
 public:
  using Params = KneedWalkerParams;
  static constexpr const char* kName = "kneed_walker";
  static constexpr int kStateDim = 6;       // [q1 q2 q3 q1' q2' q3']
  static constexpr int kSectionDim = 3;     // z = [q1 q1' q2'] just after heel strike
  static constexpr int kQuadratureDim = 0;  // passive
  static constexpr int kNumFailures = 1;    // fall
  static constexpr int kNumPhases = 2;      // free knee, locked knee
  static constexpr int kFreeKnee = 0;
  static constexpr int kLockedKnee = 1;
  using State = Eigen::Matrix<double, kStateDim, 1>;
  using Section = Eigen::Matrix<double, kSectionDim, 1>;

  explicit KneedWalker(const Params& params);
  const Params& params() const { return p_; }

  int FirstPhase() const { return p_.knee_locked ? kLockedKnee : kFreeKnee; }
  static const char* PhaseName(int phase) {
    return phase == kFreeKnee ? "free knee (until knee strike)" : "locked knee (until heel strike)";
  }

  static std::vector<std::string> SectionNames() { return {"q1", "q1dot", "q2dot"}; }
  static std::string SectionDescription() {
    return "just after heel strike: z = (q1 [rad], q1dot [rad/s], q2dot [rad/s]), q1 the "
           "stance leg from the true vertical (counter-clockwise, decreasing as the walker "
           "moves downhill), q2dot the new swing leg's rate (thigh and shank together); "
           "q2 = q3 = -2 gamma - q1";
  }
  static std::vector<std::string> TrajectoryColumns() {
    return {"q1", "q2", "q3", "q1dot", "q2dot", "q3dot", "E", "x_com"};
  }
  static std::vector<TrajectoryPanel> TrajectoryPanels() {
    return {{"link angles", "angle [rad]", {"q1", "q2", "q3"}},
            {"angular velocities", "rate [rad/s]", {"q1dot", "q2dot", "q3dot"}},
            {"mechanical energy", "E [J]", {"E"}}};
  }
  // E is continuous over the steps (x_offset the stance foot's distance down the slope);
  // x_com the centre of mass's absolute progress down the slope.
  std::vector<double> TrajectoryRow(const State& x, double x_offset) const {
    const double E = Invariant(x) - p_.total_mass() * p_.g * std::sin(p_.gamma) * x_offset;
    return {x[0], x[1], x[2], x[3], x[4], x[5], E, ProgressCoordinate(x) + x_offset};
  }

  template <class T>
  Eigen::Matrix<T, 6, 1> Flow(const Eigen::Matrix<T, 6, 1>& x, int phase) const {
    Eigen::Matrix<T, 6, 1> dx;
    dx << x[3], x[4], x[5], T(0.0), T(0.0), T(0.0);
    if (phase == kFreeKnee) {
      dx.template tail<3>() = kneed_walker::Accelerations<T, 3>(free_, p_.g, x.template head<3>(),
                                                                x.template tail<3>());
    } else {
      // Locked: the swing leg at the thigh's angle and rate; the shank follows it.
      const Eigen::Matrix<T, 2, 1> q(x[0], x[1]), qd(x[3], x[4]);
      const Eigen::Matrix<T, 2, 1> a = kneed_walker::Accelerations<T, 2>(locked_, p_.g, q, qd);
      dx[3] = a[0];
      dx[4] = a[1];
      dx[5] = a[1];
    }
    return dx;
  }

  // Phase 0: the knee straightens, q3 - q2 crossing 0 upwards (the shank passing the thigh).
  // Phase 1: the swing foot, at L e(q1) - l_t e(q2) - l_s e(q3), reaches the slope: minus its
  // height above it, l_t cos(q2 + gamma) + l_s cos(q3 + gamma) - L cos(q1 + gamma).
  double Guard(const State& x, int phase) const {
    if (phase == kFreeKnee) return x[2] - x[1];
    return p_.l_t * std::cos(x[1] + p_.gamma) + p_.l_s * std::cos(x[2] + p_.gamma) -
           p_.L() * std::cos(x[0] + p_.gamma);
  }
  Eigen::Matrix<double, 1, 6> GuardGradient(const State& x, int phase) const {
    Eigen::Matrix<double, 1, 6> d = Eigen::Matrix<double, 1, 6>::Zero();
    if (phase == kFreeKnee) {
      d[1] = -1.0;
      d[2] = 1.0;
    } else {
      d[0] = p_.L() * std::sin(x[0] + p_.gamma);
      d[1] = -p_.l_t * std::sin(x[1] + p_.gamma);
      d[2] = -p_.l_s * std::sin(x[2] + p_.gamma);
    }
    return d;
  }
  // The knee strike counts wherever the knee straightens; the heel strike only with the
  // swing leg ahead (q2 > q1), which skips the scuffing crossing at legs together.
  bool GuardArmed(const State& x, int phase) const { return phase == kFreeKnee || x[1] > x[0]; }
  // The floor-height hook (sim/floor_step.h): the swing foot's height above the slope, minus
  // the heel-strike guard. The heel strike's reset holds anywhere the knee is locked: it
  // balances the angular momenta about the swing foot and the hip wherever they are.
  double SwingFootHeight(const State& x) const { return -Guard(x, kLockedKnee); }
  Eigen::Matrix<double, 1, 6> SwingFootHeightGradient(const State& x) const {
    return -GuardGradient(x, kLockedKnee);
  }

  template <class T>
  Eigen::Matrix<T, 6, 1> Reset(const Eigen::Matrix<T, 6, 1>& x, int phase) const {
    return phase == kFreeKnee ? KneeStrike(x) : HeelStrike(x);
  }

  // Failure: the hip's height above the slope, L cos(q1 + gamma), reaching 0 (a fall).
  std::array<double, kNumFailures> FailureValues(const State& x) const {
    return {p_.L() * std::cos(x[0] + p_.gamma)};
  }
  StepOutcome FailureOutcome(int) const { return StepOutcome::kFall; }
  const char* FailureText(int) const {
    return "the walker fell: the hip reached the slope (|q1 + gamma| = pi/2)";
  }
  Eigen::Matrix<double, 0, 1> Integrands(const State&) const { return {}; }

  // The mechanical energy in the stance foot's frame (conserved in each phase; the knee
  // strike and the heel strike take kinetic energy).
  double Invariant(const State& x) const { return KineticEnergy(x) + PotentialEnergy(x); }
  double KineticEnergy(const State& x) const;
  double PotentialEnergy(const State& x) const;
  // The angular momentum about O = sum_j o_j e(q_j) of the bodies `which` (0 stance shank,
  // 1 stance thigh, 2 hip, 3 swing thigh, 4 swing shank), for the impact checks.
  double AngularMomentum(const State& x, std::initializer_list<int> which,
                         const std::array<double, 3>& o) const;
  // The swing foot's coefficients o (O = the swing foot).
  std::array<double, 3> SwingFoot() const { return {p_.L(), -p_.l_t, -p_.l_s}; }
  std::array<double, 3> Hip() const { return {p_.L(), 0.0, 0.0}; }

  // The stick figure in the slope's frame (x down the slope, z along its normal; the stance
  // foot at x_offset): the straight stance leg, the swing thigh and shank, the hip and the
  // knee. A point at angle q and distance l from its base lies l (-sin(q + gamma),
  // cos(q + gamma)) from it, as in ProgressCoordinate.
  std::vector<Shape> Draw(const State& x, double x_offset) const {
    auto along = [this](double q, double l) {
      return std::array<double, 2>{-l * std::sin(q + p_.gamma), l * std::cos(q + p_.gamma)};
    };
    const auto h = along(x[0], p_.L());
    const double hx = x_offset + h[0], hz = h[1];
    const auto t = along(x[1], p_.l_t);
    const double kx = hx - t[0], kz = hz - t[1];
    const auto sh = along(x[2], p_.l_s);
    const double fx = kx - sh[0], fz = kz - sh[1];
    return {{Shape::Kind::kLine, x_offset, 0.0, hx, hz, 0.0, 0.0, 360.0, "stance_leg"},
            {Shape::Kind::kLine, hx, hz, kx, kz, 0.0, 0.0, 360.0, "swing_thigh"},
            {Shape::Kind::kLine, kx, kz, fx, fz, 0.0, 0.0, 360.0, "swing_shank"},
            {Shape::Kind::kPoint, hx, hz, 0, 0, 0, 0, 360, "hip"},
            {Shape::Kind::kPoint, kx, kz, 0, 0, 0, 0, 360, "knee"}};
  }

  // The monitor: -q1', the stance leg's forward rate (0 when the walker stalls).
  static constexpr MonitorInfo kMonitor{.name = "stance_rate",
                                        .symbol = "-q1'",
                                        .unit = "rad/s",
                                        .description = "the stance leg's forward rate -q1'"};
  double Monitor(const State& x) const { return -x[3]; }
  // The centre of mass's distance down the slope from the stance foot:
  // -sum_j G_j sin(q_j + gamma) / m_total.
  double ProgressCoordinate(const State& x) const;
  // The swing foot's distance down the slope from the stance foot.
  double SwingFootProgress(const State& x) const;

  State Embed(const Section& z) const {
    const double q2 = -2.0 * p_.gamma - z[0];
    State x;
    x << z[0], q2, q2, z[1], z[2], z[2];
    return x;
  }
  Eigen::Matrix<double, 6, 3> EmbedJacobian() const {
    Eigen::Matrix<double, 6, 3> E;
    E << 1, 0, 0, -1, 0, 0, -1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1;
    return E;
  }
  Section Project(const State& x) const { return Section(x[0], x[3], x[4]); }
  Eigen::Matrix<double, 3, 6> ProjectJacobian() const {
    Eigen::Matrix<double, 3, 6> P = Eigen::Matrix<double, 3, 6>::Zero();
    P(0, 0) = P(1, 3) = P(2, 4) = 1.0;
    return P;
  }

  // A start from which the default walker settles onto its gait by walking, rates scaled
  // with sqrt(g / L) from the default's (g = 9.81 m/s^2, L = 1 m).
  Section DefaultStart() const;

  // The reference gait the gait finder starts from: the default parameters.
  struct Reference {
    const char* name;
    Params params;
    std::optional<Section> guess;
  };
  static std::vector<Reference> References() {
    return {{"Hsu Chen 2007 point-foot parameters", Params{}, std::nullopt}};
  }

  StepFigures Figures(const State& x_start, const State& x_minus, const State& x_plus) const;

 private:
  template <class T>
  Eigen::Matrix<T, 6, 1> KneeStrike(const Eigen::Matrix<T, 6, 1>& x) const;
  template <class T>
  Eigen::Matrix<T, 6, 1> HeelStrike(const Eigen::Matrix<T, 6, 1>& x) const;

  Params p_;
  std::array<kneed_walker::Body, kneed_walker::kNumBodies> bodies_;
  kneed_walker::Chain<3> free_;
  kneed_walker::Chain<2> locked_;
};

// Knee strike: q unchanged; (q1', w) with q2' = q3' = w from the two balances
//   A_all(q) [q1', w, w] = A_all(q) q'-    (all bodies about the stance foot, o = 0),
//   A_sw(q) [q1', w, w] = A_sw(q) q'-      (swing thigh and shank about the hip).
template <class T>
Eigen::Matrix<T, 6, 1> KneedWalker::KneeStrike(const Eigen::Matrix<T, 6, 1>& x) const {
  using kneed_walker::MomentumRow;
  const Eigen::Matrix<T, 3, 1> q = x.template head<3>(), qd = x.template tail<3>();
  const Eigen::Matrix<T, 1, 3> a = MomentumRow<T>(bodies_, {0, 1, 2, 3, 4}, {0, 0, 0}, q);
  const Eigen::Matrix<T, 1, 3> b = MomentumRow<T>(bodies_, {3, 4}, Hip(), q);
  const T ha = a.dot(qd), hb = b.dot(qd);
  const T a0 = a[0], a1 = a[1] + a[2], b0 = b[0], b1 = b[1] + b[2];
  const T det = a0 * b1 - a1 * b0;
  const T u = (ha * b1 - a1 * hb) / det, w = (a0 * hb - ha * b0) / det;
  Eigen::Matrix<T, 6, 1> out;
  out << x[0], x[1], x[2], u, w, w;
  return out;
}

// Heel strike: the legs swap, q+ = (q2-, q1-, q1-), and (q1'+, w) with q2'+ = q3'+ = w from
//   A_all(q+) [q1', w, w] = A_all^-(q-) q'-  (all bodies about the new contact),
//   A_sw(q+) [q1', w, w] = A_st^-(q-) q'-    (the trailing leg about the hip),
// the pre-impact rows about the swing foot and, for the old stance leg, about the hip.
template <class T>
Eigen::Matrix<T, 6, 1> KneedWalker::HeelStrike(const Eigen::Matrix<T, 6, 1>& x) const {
  using kneed_walker::MomentumRow;
  const Eigen::Matrix<T, 3, 1> q = x.template head<3>(), qd = x.template tail<3>();
  const T ha = MomentumRow<T>(bodies_, {0, 1, 2, 3, 4}, SwingFoot(), q).dot(qd);
  const T hb = MomentumRow<T>(bodies_, {0, 1}, Hip(), q).dot(qd);
  const Eigen::Matrix<T, 3, 1> qp(x[1], x[0], x[0]);
  const Eigen::Matrix<T, 1, 3> a = MomentumRow<T>(bodies_, {0, 1, 2, 3, 4}, {0, 0, 0}, qp);
  const Eigen::Matrix<T, 1, 3> b = MomentumRow<T>(bodies_, {3, 4}, Hip(), qp);
  const T a0 = a[0], a1 = a[1] + a[2], b0 = b[0], b1 = b[1] + b[2];
  const T det = a0 * b1 - a1 * b0;
  const T u = (ha * b1 - a1 * hb) / det, w = (a0 * hb - ha * b0) / det;
  Eigen::Matrix<T, 6, 1> out;
  out << qp[0], qp[1], qp[2], u, w, w;
  return out;
}

static_assert(CheckModel<KneedWalker>());

}  // namespace gaitcont
