"""An independent implementation of the seed walker (torso biped with a bisecting hip
mechanism under the UVPDW law), written from the paper's equations without the toolkit's
code, to check the toolkit's return map and Table I gait (test_independent_biped.py).

What differs from the toolkit, on purpose:
- the stance dynamics in (theta1, theta2), theta3 = (theta1 + theta2)/2 + psi (Eq. 3), come
  from the bodies' positions: M = sum m J^T J + I e e^T, h = sum m J^T (Jdot qdot + g e_z)
  (the toolkit expands the closed forms of Eqs. 33-37 by hand);
- the control is Eq. 42 (u2 = 0) or Eq. 43 (u1 = 0), u = 2 M g tan(phi) Xdot_g / thetadot_H;
- the impact uses four coordinates (hip x, z, theta1, theta2) with the new stance foot's
  rolling contact as a 6 x 6 saddle-point system (the toolkit: nine coordinates);
- the integration is a plain Dormand-Prince 5(4) in numpy, the heel strike located by
  secant and bisection on exact re-steps.
Units SI; the section state z = (theta1, thetadot1, thetadot2) just after the heel strike,
theta2 = -theta1 (docs/model.md).
"""
import numpy as np

P = dict(m=5.0, m_T=5.0, I=0.001, I_T=0.001, a=0.5, b=0.5, l_T=0.3, R=0.3, psi=0.0,
         phi=0.01, g=9.81)


class Biped:
    def __init__(self, **kw):
        p = dict(P); p.update(kw)
        self.__dict__.update(p)
        self.l = self.a + self.b
        self.M = self.m_T + 2 * self.m
        self.control = kw.get('control', 'uvpdw')

    # ---- kinematics in reduced coords: list of (mass, pos, J(2x2), bias(2)) and rotations
    def bodies(self, q, qd):
        th1, th2 = q; d1, d2 = qd
        R, a, b, l, lT = self.R, self.a, self.b, self.l, self.l_T
        s1, c1, s2, c2 = np.sin(th1), np.cos(th1), np.sin(th2), np.cos(th2)
        th3 = 0.5 * (th1 + th2) + self.psi; d3 = 0.5 * (d1 + d2)
        s3, c3 = np.sin(th3), np.cos(th3)
        p1 = np.array([R * th1 + (a - R) * s1, R + (a - R) * c1])
        J1 = np.array([[R + (a - R) * c1, 0.0], [-(a - R) * s1, 0.0]])
        b1 = np.array([-(a - R) * s1 * d1**2, -(a - R) * c1 * d1**2])
        pH = np.array([R * th1 + (l - R) * s1, R + (l - R) * c1])
        JH = np.array([[R + (l - R) * c1, 0.0], [-(l - R) * s1, 0.0]])
        bH = np.array([-(l - R) * s1 * d1**2, -(l - R) * c1 * d1**2])
        p2 = pH - b * np.array([s2, c2])
        J2 = JH + np.array([[0.0, -b * c2], [0.0, b * s2]])
        b2 = bH + b * np.array([s2, c2]) * d2**2
        p3 = pH + lT * np.array([s3, c3])
        J3 = JH + lT * np.array([[0.5 * c3, 0.5 * c3], [-0.5 * s3, -0.5 * s3]])
        b3 = bH - lT * np.array([s3, c3]) * d3**2
        trans = [(self.m, p1, J1, b1), (self.m, p2, J2, b2), (self.m_T, p3, J3, b3)]
        rots = [(self.I, np.array([1.0, 0.0])), (self.I, np.array([0.0, 1.0])),
                (self.I_T, np.array([0.5, 0.5]))]
        return trans, rots

    def mass_h(self, q, qd):
        trans, rots = self.bodies(q, qd)
        Mm = np.zeros((2, 2)); h = np.zeros(2)
        for m, p, J, bb in trans:
            Mm += m * J.T @ J
            h += m * J.T @ (bb + np.array([0.0, self.g]))
        for I, e in rots:
            Mm += I * np.outer(e, e)
        return Mm, h

    def com(self, q, qd):
        trans, _ = self.bodies(q, qd)
        X = sum(m * p for m, p, J, bb in trans) / self.M
        V = sum(m * J @ qd for m, p, J, bb in trans) / self.M
        return X, V

    def energy(self, q, qd):
        Mm, _ = self.mass_h(q, qd)
        X, V = self.com(q, qd)
        return 0.5 * qd @ Mm @ qd + self.M * self.g * X[1]

    def control_u(self, q, qd):
        X, V = self.com(q, qd)
        thdH = qd[0] - qd[1]
        uu = 2 * self.M * self.g * np.tan(self.phi) * V[0] / thdH
        if self.control == 'uvpdw':
            return uu, 0.0
        elif self.control == 'uvpdw_u2':
            return 0.0, -uu
        return 0.0, 0.0

    def rhs(self, t, x):
        # x = [th1, th2, d1, d2, work]
        q = x[0:2]; qd = x[2:4]
        Mm, h = self.mass_h(q, qd)
        u1, u2 = self.control_u(q, qd)
        Q = np.array([0.5 * (u1 - u2), -0.5 * (u1 - u2)])
        qdd = np.linalg.solve(Mm, Q - h)
        thdH = qd[0] - qd[1]
        pw = 0.5 * (abs(thdH * u1) + abs(thdH * u2))
        return np.array([qd[0], qd[1], qdd[0], qdd[1], pw])

    # ---- impact, floating base coords qe = (xH, zH, th1, th2)
    def impact(self, q, qd):
        th1, th2 = q; d1, d2 = qd
        R, b, l, lT = self.R, self.b, self.l, self.l_T
        s1, c1, s2, c2 = np.sin(th1), np.cos(th1), np.sin(th2), np.cos(th2)
        th3 = 0.5 * (th1 + th2) + self.psi
        s3, c3 = np.sin(th3), np.cos(th3)
        Jl1 = np.array([[1, 0, -b * c1, 0], [0, 1, b * s1, 0]])
        Jl2 = np.array([[1, 0, 0, -b * c2], [0, 1, 0, b * s2]])
        Jt = np.array([[1, 0, 0.5 * lT * c3, 0.5 * lT * c3], [0, 1, -0.5 * lT * s3, -0.5 * lT * s3]])
        Me = self.m * Jl1.T @ Jl1 + self.m * Jl2.T @ Jl2 + self.m_T * Jt.T @ Jt
        for I, e in [(self.I, [0, 0, 1, 0]), (self.I, [0, 0, 0, 1]), (self.I_T, [0, 0, .5, .5])]:
            e = np.array(e, float); Me += I * np.outer(e, e)
        qem = np.array([(R + (l - R) * c1) * d1, -(l - R) * s1 * d1, d1, d2])
        Jc = np.array([[1, 0, 0, -(l - R) * c2 - R], [0, 1, 0, (l - R) * s2]])
        A = np.zeros((6, 6)); A[:4, :4] = Me; A[:4, 4:] = -Jc.T; A[4:, :4] = Jc
        rhs = np.concatenate([Me @ qem, np.zeros(2)])
        sol = np.linalg.solve(A, rhs)
        qep = sol[:4]; lam = sol[4:]
        KEm = 0.5 * qem @ Me @ qem; KEp = 0.5 * qep @ Me @ qep
        # old stance foot-circle centre velocity after impact (leg 1 lifting?)
        C1dot = qep[:2] - (l - R) * np.array([c1, -s1]) * qep[2]
        info = dict(lam=lam, KEloss=KEm - KEp, C1dot=C1dot, qep=qep, qem=qem,
                    constraint=Jc @ qep)
        # relabel
        qn = np.array([th2, th1]); qdn = np.array([qep[3], qep[2]])
        return qn, qdn, info


# ---- Dormand-Prince 5(4)
C = np.array([0, 1/5, 3/10, 4/5, 8/9, 1, 1])
A = [[], [1/5], [3/40, 9/40], [44/45, -56/15, 32/9],
     [19372/6561, -25360/2187, 64448/6561, -212/729],
     [9017/3168, -355/33, 46732/5247, 49/176, -5103/18656],
     [35/384, 0, 500/1113, 125/192, -2187/6784, 11/84]]
B5 = np.array([35/384, 0, 500/1113, 125/192, -2187/6784, 11/84, 0])
B4 = np.array([5179/57600, 0, 7571/16695, 393/640, -92097/339200, 187/2100, 1/40])


def dp_step(f, t, x, h, k0=None):
    k = [None] * 7
    k[0] = f(t, x) if k0 is None else k0
    for i in range(1, 7):
        xi = x + h * sum(A[i][j] * k[j] for j in range(i))
        k[i] = f(t + C[i] * h, xi)
    x5 = x + h * sum(B5[i] * k[i] for i in range(7))
    x4 = x + h * sum(B4[i] * k[i] for i in range(7))
    return x5, x5 - x4, k


def step_map(bp, z, rtol=1e-12, atol=1e-13, tmax=10.0, record=False):
    """One step from section state z=(th1, d1, d2) (th2=-th1). Returns dict."""
    x = np.array([z[0], -z[0], z[1], z[2], 0.0])
    f = bp.rhs
    X0, _ = bp.com(x[:2], x[2:4])
    inv0 = bp.energy(x[:2], x[2:4]) - bp.M * bp.g * np.tan(bp.phi) * X0[0]
    t = 0.0; h = 1e-3; inv_drift = 0.0; thdH_min = x[2] - x[3]; traj = [(t, x.copy())]
    gprev = x[0] + x[1]
    nacc = 0
    while t < tmax:
        xn, err, k = dp_step(f, t, x, h)
        sc = atol + rtol * np.maximum(abs(x), abs(xn))
        en = np.sqrt(np.mean((err[:4] / sc[:4])**2))
        if en > 1.0:
            h *= max(0.2, 0.9 * en**-0.2); continue
        gn = xn[0] + xn[1]
        if gprev < 0 and gn >= 0 and xn[0] > 0:
            # locate: secant/bisection on dt using exact re-steps from (t, x)
            lo, hi = 0.0, h; glo, ghi = gprev, gn
            for _ in range(100):
                dt = hi - ghi * (hi - lo) / (ghi - glo)
                if not (lo < dt < hi):
                    dt = 0.5 * (lo + hi)
                xm, _, _ = dp_step(f, t, x, dt, k0=k[0])
                gm = xm[0] + xm[1]
                if gm < 0: lo, glo = dt, gm
                else: hi, ghi = dt, gm
                if abs(gm) < 1e-15 or hi - lo < 1e-15:
                    break
            t += dt; x = xm
            break
        t += h; x = xn; gprev = gn; nacc += 1
        thdH_min = min(thdH_min, x[2] - x[3])
        if x[2] - x[3] <= 0:
            raise RuntimeError('singularity thdH<=0 at t=%g' % t)
        Xg, _ = bp.com(x[:2], x[2:4])
        inv = bp.energy(x[:2], x[2:4]) - bp.M * bp.g * np.tan(bp.phi) * Xg[0]
        inv_drift = max(inv_drift, abs(inv - inv0))
        if record: traj.append((t, x.copy()))
        h *= min(5.0, 0.9 * max(en, 1e-10)**-0.2)
    else:
        raise RuntimeError('no heel strike')
    Xg1, _ = bp.com(x[:2], x[2:4])
    inv = bp.energy(x[:2], x[2:4]) - bp.M * bp.g * np.tan(bp.phi) * Xg1[0]
    inv_drift = max(inv_drift, abs(inv - inv0))
    qn, qdn, info = bp.impact(x[:2], x[2:4])
    zn = np.array([qn[0], qdn[0], qdn[1]])
    return dict(z=zn, T=t, pre=x, dXg=Xg1[0] - X0[0], work=x[4], inv_drift=inv_drift,
                thdH_min=min(thdH_min, x[2] - x[3]), impact=info, nsteps=nacc,
                guard_res=x[0] + x[1], traj=traj if record else None)
