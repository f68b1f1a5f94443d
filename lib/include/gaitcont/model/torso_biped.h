// The equations of the seed walker of [UVPDW], templated on the scalar type so that `double`
// and `ceres::Jet` flow through the same code (the exact Floquet multipliers differentiate it).
//
// Shorthand used in the paper -> identifier here:
//   theta = [theta1 theta2 theta3]   stance leg, swing leg, torso; from the vertical (slope
//                                    normal when gamma != 0), positive leaning forward (+x)
//   thetadot                          thd
//   theta_bar = [theta1 theta2]       the reduced coordinates of Eq. (25)
//   theta_H := theta1 - theta2        relative hip angle; thetadot_H its rate
//   M(theta), h(theta, thetadot)      MassMatrix, Bias                     Eq. (1)
//   M#, h#, S_bar u                   ReducedMassMatrix, ReducedBias       Eq. (29), (31)
//   X_g, Z_g, J_g                     CenterOfMass, CenterOfMassJacobian   Eqs. (32)-(39)
//   E = 1/2 thd^T M thd + P           Energy                               Eq. (20)
// State of the flow: x = [theta1 theta2 thetadot1 thetadot2]; theta3 follows from the BHM,
// theta3 = (theta1 + theta2)/2 + psi (Eq. 3), thetadot3 = (thetadot1 + thetadot2)/2 (Eq. 4).
//
// Where the derivation differs from the printed text (see docs/model.md):
//  - the CoM Jacobian is derived from Eqs. (33)-(34) rather than copied from Eq. (38), whose
//    `M R sin(theta1)` term has the wrong sign; tests check it against finite differences;
//  - gravity is written for a ground sloped by gamma (our extension): in the slope-aligned
//    frame (x down the slope, z along its normal) gravity is g (sin gamma, -cos gamma), so
//    P = M g (Z_g cos gamma - X_g sin gamma); gamma = 0 is the paper's level ground. The
//    slope normal leans forward by gamma, so a link's angle from the true vertical is
//    theta_i + gamma (docs/model.md).
#pragma once

#include <cmath>

#include "gaitcont/internal/eigen.h"
#include "gaitcont/internal/sincos.h"
#include "gaitcont/model/torso_biped_params.h"

namespace gaitcont::torso_biped {

template <class T>
using Vec2 = Eigen::Matrix<T, 2, 1>;
template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Vec4 = Eigen::Matrix<T, 4, 1>;
template <class T>
using Mat2 = Eigen::Matrix<T, 2, 2>;
template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

// theta3 from the BHM, Eq. (3).
template <class T>
T TorsoAngle(const TorsoBipedParams& p, const T& th1, const T& th2) {
  return (th1 + th2) / 2.0 + p.psi;
}

// Full 3x3 mass matrix M(theta) of Eq. (1), from the Lagrangian of the positions
// stance-leg CoM (R th1 + (a-R) s1, R + (a-R) c1), hip H = (R th1 + (l-R) s1, R + (l-R) c1),
// swing-leg CoM H - b (s2, c2), torso CoM H + l_T (s3, c3).
template <class T>
Mat3<T> MassMatrix(const TorsoBipedParams& p, const Vec3<T>& th) {
  using std::cos;
  const double m = p.m, mT = p.m_T, R = p.R, aR = p.a - p.R, lR = p.l() - p.R;
  const T c1 = cos(th[0]), c2 = cos(th[1]), c3 = cos(th[2]);
  Mat3<T> M;
  M(0, 0) = m * (aR * aR + R * R + 2.0 * R * aR * c1) + p.I +
            (m + mT) * (lR * lR + R * R + 2.0 * R * lR * c1);
  M(0, 1) = -m * p.b * (R * c2 + lR * cos(th[0] - th[1]));
  M(0, 2) = mT * p.l_T * (R * c3 + lR * cos(th[0] - th[2]));
  M(1, 1) = T(m * p.b * p.b + p.I);
  M(1, 2) = T(0.0);
  M(2, 2) = T(mT * p.l_T * p.l_T + p.I_T);
  M(1, 0) = M(0, 1);
  M(2, 0) = M(0, 2);
  M(2, 1) = M(1, 2);
  return M;
}

// Total CoM [X_g, Z_g] of Eqs. (33)-(34), with the BHM's theta3 given explicitly.
template <class T>
Vec2<T> CenterOfMass3(const TorsoBipedParams& p, const Vec3<T>& th) {
  using std::cos;
  using std::sin;
  const double Mt = p.total_mass();
  const double K = p.m * (p.a - p.R) + (p.m + p.m_T) * (p.l() - p.R);
  const double mb = p.m * p.b, mTlT = p.m_T * p.l_T;
  Vec2<T> r;
  r[0] = (Mt * p.R * th[0] + K * sin(th[0]) - mb * sin(th[1]) + mTlT * sin(th[2])) / Mt;
  r[1] = (Mt * p.R + K * cos(th[0]) - mb * cos(th[1]) + mTlT * cos(th[2])) / Mt;
  return r;
}

// d[X_g, Z_g]/d theta (2x3), derived from Eqs. (33)-(34).
template <class T>
Eigen::Matrix<T, 2, 3> CenterOfMassJacobian3(const TorsoBipedParams& p, const Vec3<T>& th) {
  using std::cos;
  using std::sin;
  const double Mt = p.total_mass();
  const double K = p.m * (p.a - p.R) + (p.m + p.m_T) * (p.l() - p.R);
  const double mb = p.m * p.b, mTlT = p.m_T * p.l_T;
  Eigen::Matrix<T, 2, 3> J;
  J(0, 0) = (Mt * p.R + K * cos(th[0])) / Mt;
  J(0, 1) = -mb * cos(th[1]) / Mt;
  J(0, 2) = mTlT * cos(th[2]) / Mt;
  J(1, 0) = -K * sin(th[0]) / Mt;
  J(1, 1) = mb * sin(th[1]) / Mt;
  J(1, 2) = -mTlT * sin(th[2]) / Mt;
  return J;
}

// Bias vector h(theta, thetadot) = C(theta, thetadot) thetadot + dP/dtheta of Eq. (1), with
// P = M g (Z_g cos gamma - X_g sin gamma).
template <class T>
Vec3<T> Bias(const TorsoBipedParams& p, const Vec3<T>& th, const Vec3<T>& thd) {
  using std::cos;
  using std::sin;
  const double R = p.R, lR = p.l() - p.R, mb = p.m * p.b, mTlT = p.m_T * p.l_T;
  const double K = p.m * (p.a - p.R) + (p.m + p.m_T) * (p.l() - p.R);
  const T s1 = sin(th[0]), s2 = sin(th[1]), s3 = sin(th[2]);
  const T s12 = sin(th[0] - th[1]), s13 = sin(th[0] - th[2]);
  const T w1 = thd[0] * thd[0], w2 = thd[1] * thd[1], w3 = thd[2] * thd[2];
  Vec3<T> h;
  // Christoffel terms (docs/model.md, checked there symbolically and here by energy).
  h[0] = -R * K * s1 * w1 + mb * (R * s2 - lR * s12) * w2 + mTlT * (lR * s13 - R * s3) * w3;
  h[1] = mb * lR * s12 * w1;
  h[2] = -mTlT * lR * s13 * w1;
  // Gravity: dP/dtheta = M g (cos gamma dZ_g/dtheta - sin gamma dX_g/dtheta).
  const Eigen::Matrix<T, 2, 3> J = CenterOfMassJacobian3(p, th);
  const double Mg = p.total_mass() * p.g;
  const double cg = std::cos(p.gamma), sg = std::sin(p.gamma);
  for (int i = 0; i < 3; ++i) h[i] += Mg * (cg * J(1, i) - sg * J(0, i));
  return h;
}

// Potential energy P(theta) of Eq. (20), on the sloped ground.
template <class T>
T Potential(const TorsoBipedParams& p, const Vec3<T>& th) {
  const Vec2<T> r = CenterOfMass3(p, th);
  return p.total_mass() * p.g * (std::cos(p.gamma) * r[1] - std::sin(p.gamma) * r[0]);
}

// Lifts the reduced state to the full coordinates (Eqs. 3-4).
template <class T>
void FullCoordinates(const TorsoBipedParams& p, const Vec4<T>& x, Vec3<T>* th, Vec3<T>* thd) {
  *th << x[0], x[1], TorsoAngle(p, x[0], x[1]);
  *thd << x[2], x[3], (x[2] + x[3]) / 2.0;
}

// CoM of the reduced model and its Jacobian J_g (Eqs. 32-39), theta3 from the BHM.
template <class T>
Vec2<T> CenterOfMass(const TorsoBipedParams& p, const T& th1, const T& th2) {
  Vec3<T> th(th1, th2, TorsoAngle(p, th1, th2));
  return CenterOfMass3(p, th);
}
template <class T>
Mat2<T> CenterOfMassJacobian(const TorsoBipedParams& p, const T& th1, const T& th2) {
  Vec3<T> th(th1, th2, TorsoAngle(p, th1, th2));
  const Eigen::Matrix<T, 2, 3> J3 = CenterOfMassJacobian3(p, th);
  Mat2<T> J;  // J_g = J3 T with T of Eq. (25)
  J.col(0) = J3.col(0) + 0.5 * J3.col(2);
  J.col(1) = J3.col(1) + 0.5 * J3.col(2);
  return J;
}

// Hip torques [u1, u2] of the chosen law (Eqs. 42-43). The law is singular at
// thetadot_H = 0; the simulation stops a step before it gets there (a reported failure).
template <class T>
Vec2<T> HipTorques(const TorsoBipedParams& p, const Vec4<T>& x) {
  Vec2<T> u(T(0.0), T(0.0));
  if (p.control == Control::kPassive) return u;
  const Mat2<T> J = CenterOfMassJacobian(p, x[0], x[1]);
  const T xg_dot = J(0, 0) * x[2] + J(0, 1) * x[3];
  const T thH_dot = x[2] - x[3];
  const T u_eq42 = 2.0 * p.total_mass() * p.g * std::tan(p.phi) * xg_dot / thH_dot;  // Eq. (42)
  if (p.control == Control::kUvpdw) {
    u[0] = u_eq42;
  } else {
    u[1] = -u_eq42;  // Eq. (43)
  }
  return u;
}

// Reduced mass matrix M# = T^T M T (Eq. 29) and bias h# = T^T h (Eq. 28), T of Eq. (25).
template <class T>
Mat2<T> ReducedMassMatrix(const Mat3<T>& M) {
  Mat2<T> Mr;
  Mr(0, 0) = M(0, 0) + M(0, 2) + 0.25 * M(2, 2);
  Mr(0, 1) = M(0, 1) + 0.5 * (M(0, 2) + M(1, 2)) + 0.25 * M(2, 2);
  Mr(1, 1) = M(1, 1) + M(1, 2) + 0.25 * M(2, 2);
  Mr(1, 0) = Mr(0, 1);
  return Mr;
}
template <class T>
Vec2<T> ReducedBias(const Vec3<T>& h) {
  return Vec2<T>(h[0] + 0.5 * h[2], h[1] + 0.5 * h[2]);
}

// The reduced model of Eq. (29): [thetaddot1, thetaddot2] for state x and torques u,
// M# thetaddot_bar = S_bar u - h#, with S_bar u = [1/2, -1/2] (u1 - u2) (Eq. 31).
template <class T>
Vec2<T> ReducedAcceleration(const TorsoBipedParams& p, const Vec4<T>& x, const Vec2<T>& u) {
  Vec3<T> th, thd;
  FullCoordinates(p, x, &th, &thd);
  const Mat2<T> Mr = ReducedMassMatrix<T>(MassMatrix(p, th));
  const Vec2<T> hr = ReducedBias<T>(Bias(p, th, thd));
  const T du = 0.5 * (u[0] - u[1]);
  const Vec2<T> rhs(du - hr[0], -du - hr[1]);
  // 2x2 solve by Cramer's rule: M# is symmetric positive definite for admitted parameters.
  const T det = Mr(0, 0) * Mr(1, 1) - Mr(0, 1) * Mr(0, 1);
  return Vec2<T>((Mr(1, 1) * rhs[0] - Mr(0, 1) * rhs[1]) / det,
                 (Mr(0, 0) * rhs[1] - Mr(0, 1) * rhs[0]) / det);
}

// The vector field of the stance phase, dx/dt for x = [th1 th2 thd1 thd2], composed from the
// readable pieces above. The simulation uses the equivalent StanceFlow below (one evaluation
// of every sine and cosine); tests check that the two agree to round-off.
template <class T>
Vec4<T> StanceFlowReference(const TorsoBipedParams& p, const Vec4<T>& x) {
  const Vec2<T> acc = ReducedAcceleration(p, x, HipTorques(p, x));
  return Vec4<T>(x[2], x[3], acc[0], acc[1]);
}

// Kinetic energy 1/2 thd^T M thd (Eq. 20) for the reduced state.
template <class T>
T KineticEnergy(const TorsoBipedParams& p, const Vec4<T>& x) {
  Vec3<T> th, thd;
  FullCoordinates(p, x, &th, &thd);
  return 0.5 * thd.dot(MassMatrix(p, th) * thd);
}

// Constants of the stance flow, computed once per parameter set.
struct StanceConstants {
  explicit StanceConstants(const TorsoBipedParams& p)
      : R(p.R),
        lR(p.l() - p.R),
        psi(p.psi),
        K(p.m * (p.a - p.R) + (p.m + p.m_T) * (p.l() - p.R)),
        Mt(p.total_mass()),
        mb(p.m * p.b),
        mTlT(p.m_T * p.l_T) {
    const double aR = p.a - p.R;
    // M11 = A0 + A1 cos(th1) (MassMatrix), A1 = 2 R K.
    A0 = p.m * (aR * aR + R * R) + p.I + (p.m + p.m_T) * (lR * lR + R * R);
    A1 = 2.0 * R * K;
    M22 = mb * p.b + p.I;
    M33 = mTlT * p.l_T + p.I_T;
    g_cos = p.g * std::cos(p.gamma);
    g_sin = p.g * std::sin(p.gamma);
    // (u1 - u2) / 2 = g tan(phi) (M Xdot_g) / thetadot_H under either UVPDW law (Eqs. 42-43).
    control_gain = p.control == Control::kPassive ? 0.0 : p.g * std::tan(p.phi);
    sin_psi = std::sin(psi);
    cos_psi = std::cos(psi);
  }
  double R, lR, psi, K, Mt, mb, mTlT, A0, A1, M22, M33, g_cos, g_sin, control_gain;
  double sin_psi = 0.0, cos_psi = 1.0;
};

// The sines and cosines of the stance's angles and of their differences, from two sincos: of
// the half angles, which give theta1 and theta2 by the double angle and
// theta3 = (theta1 + theta2)/2 + psi (Eq. 3) by the sum of the half angles turned by the
// constant psi. |theta_i| < pi/2 keeps each formula well conditioned (the half angles within
// pi/4, where internal::SinCos is an inlined kernel); the results agree with sin/cos of the
// angles to a few ulp.
template <class T>
struct StanceAngles {
  StanceAngles(const StanceConstants& k, const T& th1, const T& th2) {
    T sa, ca, sb, cb;
    internal::SinCos(T(0.5 * th1), &sa, &ca);
    internal::SinCos(T(0.5 * th2), &sb, &cb);
    s1 = 2.0 * sa * ca, c1 = (ca - sa) * (ca + sa);
    s2 = 2.0 * sb * cb, c2 = (cb - sb) * (cb + sb);
    const T sh = sa * cb + ca * sb, ch = ca * cb - sa * sb;  // of (theta1 + theta2)/2
    s3 = sh * k.cos_psi + ch * k.sin_psi, c3 = ch * k.cos_psi - sh * k.sin_psi;
    c12 = c1 * c2 + s1 * s2, s12 = s1 * c2 - c1 * s2;
    c13 = c1 * c3 + s1 * s3, s13 = s1 * c3 - c1 * s3;
  }
  // The mass matrix's first row (MassMatrix; M22, M33 and M23 = 0 are constants).
  T M11(const StanceConstants& k) const { return k.A0 + k.A1 * c1; }
  T M12(const StanceConstants& k) const { return -k.mb * (k.R * c2 + k.lR * c12); }
  T M13(const StanceConstants& k) const { return k.mTlT * (k.R * c3 + k.lR * c13); }
  T s1, c1, s2, c2, s3, c3, s12, c12, s13, c13;
};

// The stance flow of Eq. (29) with each trigonometric function evaluated once: the same
// equations as StanceFlowReference (M, h, J_g of Eqs. 1, 33-37, the law of Eq. 42/43, and
// M# = T^T M T, h# = T^T h), expanded by hand for speed (docs/performance.md).
// If `input_power` is given it receives the integrand of Eq. (23),
// (|thetadot_H u1| + |thetadot_H u2|) / 2 = g tan(phi) |M Xdot_g| under either law.
template <class T>
Vec4<T> StanceFlow(const StanceConstants& k, const Vec4<T>& x, T* input_power = nullptr) {
  const StanceAngles<T> a(k, x[0], x[1]);
  const T &s1 = a.s1, &c1 = a.c1, &s2 = a.s2, &c2 = a.c2, &s3 = a.s3, &c3 = a.c3;
  const T &s12 = a.s12, &s13 = a.s13;
  const T w1 = x[2] * x[2], w2 = x[3] * x[3];
  const T w3h = 0.5 * (x[2] + x[3]);  // Eq. (4)
  const T w3 = w3h * w3h;
  // Mass matrix entries (MassMatrix) and M# = T^T M T (Eq. 29).
  const T M11 = a.M11(k), M12 = a.M12(k), M13 = a.M13(k);
  const T Mr11 = M11 + M13 + 0.25 * k.M33;
  const T Mr12 = M12 + 0.5 * M13 + 0.25 * k.M33;
  const T Mr22 = T(k.M22 + 0.25 * k.M33);
  // M times the CoM Jacobian rows (Eqs. 33-34 differentiated), for gravity and control.
  const T JX1 = k.Mt * k.R + k.K * c1, JX2 = -k.mb * c2, JX3 = k.mTlT * c3;
  const T JZ1 = -k.K * s1, JZ2 = k.mb * s2, JZ3 = -k.mTlT * s3;
  // h (Bias): Christoffel terms plus dP/dtheta on the slope.
  const T h1 = -k.R * k.K * s1 * w1 + k.mb * (k.R * s2 - k.lR * s12) * w2 +
               k.mTlT * (k.lR * s13 - k.R * s3) * w3 + (k.g_cos * JZ1 - k.g_sin * JX1);
  const T h2 = k.mb * k.lR * s12 * w1 + (k.g_cos * JZ2 - k.g_sin * JX2);
  const T h3 = -k.mTlT * k.lR * s13 * w1 + (k.g_cos * JZ3 - k.g_sin * JX3);
  // Control (Eqs. 31, 42): S_bar u = [1/2, -1/2] (u1 - u2), (u1 - u2)/2 = du.
  const T MXg_dot = (JX1 + 0.5 * JX3) * x[2] + (JX2 + 0.5 * JX3) * x[3];
  const T du = k.control_gain == 0.0 ? T(0.0) : k.control_gain * MXg_dot / (x[2] - x[3]);
  if (input_power != nullptr) {
    using std::abs;
    *input_power = k.control_gain * abs(MXg_dot);
  }
  const T r1 = du - (h1 + 0.5 * h3);
  const T r2 = -du - (h2 + 0.5 * h3);
  const T det = Mr11 * Mr22 - Mr12 * Mr12;
  return Vec4<T>(x[2], x[3], (Mr22 * r1 - Mr12 * r2) / det, (Mr11 * r2 - Mr12 * r1) / det);
}

// The stance's invariant from the same two sincos as StanceFlow: the mechanical energy of
// Eq. (20), E = 1/2 thd^T M thd + P, less the work of the law, M g tan(phi) X_g (Eq. 41;
// control_gain is 0 for the passive walker). Tests check it against Energy and CenterOfMass.
inline double StanceInvariant(const StanceConstants& k, const Vec4<double>& x) {
  const StanceAngles<double> a(k, x[0], x[1]);
  const double w3h = 0.5 * (x[2] + x[3]);  // Eq. (4)
  const double M11 = a.M11(k), M12 = a.M12(k), M13 = a.M13(k);
  const double kinetic = 0.5 * (M11 * x[2] * x[2] + k.M22 * x[3] * x[3] + k.M33 * w3h * w3h) +
                         (M12 * x[3] + M13 * w3h) * x[2];
  // M X_g and M Z_g (Eqs. 33-34).
  const double MXg = k.Mt * k.R * x[0] + k.K * a.s1 - k.mb * a.s2 + k.mTlT * a.s3;
  const double MZg = k.Mt * k.R + k.K * a.c1 - k.mb * a.c2 + k.mTlT * a.c3;
  return kinetic + (k.g_cos * MZg - k.g_sin * MXg) - k.control_gain * MXg;
}

// Mechanical energy of Eq. (20) for the reduced state.
template <class T>
T Energy(const TorsoBipedParams& p, const Vec4<T>& x) {
  Vec3<T> th, thd;
  FullCoordinates(p, x, &th, &thd);
  return 0.5 * thd.dot(MassMatrix(p, th) * thd) + Potential(p, th);
}

// Hip position H (slope frame), with the stance foot rolling from the origin O.
template <class T>
Vec2<T> HipPosition(const TorsoBipedParams& p, const T& th1) {
  using std::cos;
  using std::sin;
  return Vec2<T>(p.R * th1 + (p.l() - p.R) * sin(th1), p.R + (p.l() - p.R) * cos(th1));
}

}  // namespace gaitcont::torso_biped
