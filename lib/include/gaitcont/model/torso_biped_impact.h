// The heel strike of the seed walker: the inelastic impact of Eqs. (10)-(19) of [UVPDW],
// followed by the relabelling of the legs (the swing leg becomes the stance leg).
//
// Extended coordinates q = [x1 z1 th1  x2 z2 th2  x3 z3 th3] (Eq. 10): for leg i, (x_i, z_i)
// is the centre of its foot circle; (x3, z3) is the hip and th3 the torso. Mbar is block
// diagonal, each body's mass matrix written at its reference point (the paper never gives
// Mbar; this is our choice, documented in docs/model.md). The seven rows of J_I are those
// of Eq. (19) (its 4th row is garbled in the text): hips coincide (Eqs. 12-15), leg 2 rolls
// (Eqs. 16-17), the BHM holds (Eq. 18).
#pragma once

#include <cmath>

#include "gaitcont/internal/eigen.h"
#include "gaitcont/model/torso_biped.h"

namespace gaitcont::torso_biped {

template <class T>
using Vec9 = Eigen::Matrix<T, 9, 1>;
template <class T>
using Mat9 = Eigen::Matrix<T, 9, 9>;

// Mbar(q) of Eq. (10): block diagonal, legs at their foot-circle centres (CoM a - R up the
// leg), torso at the hip (CoM l_T up the torso).
template <class T>
Mat9<T> ExtendedMassMatrix(const TorsoBipedParams& p, const Vec3<T>& th) {
  using std::cos;
  using std::sin;
  Mat9<T> Mb = Mat9<T>::Zero();
  auto block = [&Mb](int k, double mass, double d, double inertia, const T& angle) {
    const T c = cos(angle), s = sin(angle);
    Mb(k, k) = T(mass);
    Mb(k + 1, k + 1) = T(mass);
    Mb(k, k + 2) = Mb(k + 2, k) = mass * d * c;
    Mb(k + 1, k + 2) = Mb(k + 2, k + 1) = -mass * d * s;
    Mb(k + 2, k + 2) = T(mass * d * d + inertia);
  };
  block(0, p.m, p.a - p.R, p.I, th[0]);
  block(3, p.m, p.a - p.R, p.I, th[1]);
  block(6, p.m_T, p.l_T, p.I_T, th[2]);
  return Mb;
}

// J_I(q) of Eq. (19), 7 x 9.
template <class T>
Eigen::Matrix<T, 7, 9> ImpactConstraintJacobian(const TorsoBipedParams& p, const Vec3<T>& th) {
  using std::cos;
  using std::sin;
  const double lR = p.l() - p.R;
  Eigen::Matrix<T, 7, 9> J = Eigen::Matrix<T, 7, 9>::Zero();
  J(0, 0) = T(1.0);
  J(0, 2) = lR * cos(th[0]);
  J(0, 6) = T(-1.0);  // Eq. (12)
  J(1, 1) = T(1.0);
  J(1, 2) = -lR * sin(th[0]);
  J(1, 7) = T(-1.0);  // Eq. (13)
  J(2, 3) = T(1.0);
  J(2, 5) = lR * cos(th[1]);
  J(2, 6) = T(-1.0);  // Eq. (14)
  J(3, 4) = T(1.0);
  J(3, 5) = -lR * sin(th[1]);
  J(3, 7) = T(-1.0);  // Eq. (15)
  J(4, 3) = T(1.0);
  J(4, 5) = T(-p.R);  // Eq. (16)
  J(5, 4) = T(1.0);   // Eq. (17)
  J(6, 2) = T(1.0);
  J(6, 5) = T(1.0);
  J(6, 8) = T(-2.0);  // Eq. (18)
  return J;
}

// qdot = G [thd1, thd2] when leg `rolling` (0 or 1) rolls on the ground, the hips coincide and
// the BHM holds: a basis of the velocities that satisfy those constraints.
template <class T>
Eigen::Matrix<T, 9, 2> ExtendedVelocityMap(const TorsoBipedParams& p, const Vec3<T>& th,
                                           int rolling) {
  using std::cos;
  using std::sin;
  const double lR = p.l() - p.R;
  Eigen::Matrix<T, 9, 2> G = Eigen::Matrix<T, 9, 2>::Zero();
  const int r = rolling, f = 1 - rolling;  // rolling and free leg
  // Rolling foot centre: (R thd_r, 0).
  G(3 * r, r) = T(p.R);
  // Hip = rolling centre + (l-R)(sin th_r, cos th_r).
  G(6, r) = p.R + lR * cos(th[r]);
  G(7, r) = -lR * sin(th[r]);
  // Free foot centre = hip - (l-R)(sin th_f, cos th_f).
  G(3 * f, r) = G(6, r);
  G(3 * f + 1, r) = G(7, r);
  G(3 * f, f) = -lR * cos(th[f]);
  G(3 * f + 1, f) = lR * sin(th[f]);
  // Leg angles and the BHM torso, Eq. (4).
  G(2, 0) = T(1.0);
  G(5, 1) = T(1.0);
  G(8, 0) = T(0.5);
  G(8, 1) = T(0.5);
  return G;
}

// Swaps the legs: the new stance leg is the old swing leg.
template <class T>
Vec4<T> Relabel(const Vec4<T>& x) {
  return Vec4<T>(x[1], x[0], x[3], x[2]);
}

// Eqs. (10)-(11) as printed: the saddle-point system
//   [Mbar  J_I^T] [qdot+   ]   [Mbar qdot-]
//   [J_I   0    ] [lambda_I] = [0         ]
// solved by LU, with qdot- from the stance kinematics (leg 1 rolling). Returns the
// post-impact state *before* relabelling, [th1 th2 thd1+ thd2+], and optionally qdot+.
template <class T>
Vec4<T> ImpactSaddlePoint(const TorsoBipedParams& p, const Vec4<T>& x_minus,
                          Vec9<T>* qdot_plus = nullptr) {
  Vec3<T> th, thd;
  FullCoordinates(p, x_minus, &th, &thd);
  const Mat9<T> Mb = ExtendedMassMatrix(p, th);
  const Eigen::Matrix<T, 7, 9> J = ImpactConstraintJacobian(p, th);
  const Vec9<T> qd_minus = ExtendedVelocityMap(p, th, 0) * Vec2<T>(x_minus[2], x_minus[3]);
  Eigen::Matrix<T, 16, 16> A = Eigen::Matrix<T, 16, 16>::Zero();
  A.template topLeftCorner<9, 9>() = Mb;
  A.template topRightCorner<9, 7>() = J.transpose();
  A.template bottomLeftCorner<7, 9>() = J;
  Eigen::Matrix<T, 16, 1> rhs = Eigen::Matrix<T, 16, 1>::Zero();
  rhs.template head<9>() = Mb * qd_minus;
  const Eigen::Matrix<T, 16, 1> sol = A.fullPivLu().solve(rhs);
  if (qdot_plus != nullptr) *qdot_plus = sol.template head<9>();
  return Vec4<T>(x_minus[0], x_minus[1], sol[2], sol[5]);
}

// The same impact in the constraint's null space, the form the simulation uses: with
// qdot+ = G2 v (leg 2 rolling) and qdot- = G1 thd-, Eq. (10) premultiplied by G2^T (which
// annihilates J_I^T, Eq. 11) is the 2x2 system
//   (G2^T Mbar G2) v = (G2^T Mbar G1) thd-.
// Returns the relabelled post-impact state [th2 th1 v2 v1].
template <class T>
Vec4<T> Impact(const TorsoBipedParams& p, const Vec4<T>& x_minus) {
  Vec3<T> th, thd;
  FullCoordinates(p, x_minus, &th, &thd);
  const Mat9<T> Mb = ExtendedMassMatrix(p, th);
  const Eigen::Matrix<T, 9, 2> G1 = ExtendedVelocityMap(p, th, 0);
  const Eigen::Matrix<T, 9, 2> G2 = ExtendedVelocityMap(p, th, 1);
  const Eigen::Matrix<T, 2, 9> G2tM = G2.transpose() * Mb;
  const Mat2<T> A = G2tM * G2;
  const Vec2<T> rhs = G2tM * (G1 * Vec2<T>(x_minus[2], x_minus[3]));
  const T det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
  const T v1 = (A(1, 1) * rhs[0] - A(0, 1) * rhs[1]) / det;
  const T v2 = (A(0, 0) * rhs[1] - A(1, 0) * rhs[0]) / det;
  return Relabel(Vec4<T>(x_minus[0], x_minus[1], v1, v2));
}

}  // namespace gaitcont::torso_biped
