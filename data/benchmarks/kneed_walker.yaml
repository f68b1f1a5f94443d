# Kneed passive walker (McGeer 1990; point-foot form of Hsu Chen 2007) -- reference values.
# Status vocabulary: see README.md (verified / unverified / reproduced / derived).
# IMPORTANT: neither source could be read here (no copy offline). No number below is
# published: every value is `reproduced` by gaitcont itself (model/kneed_walker.h), and the
# default parameter set is only `unverified` in its attribution.
model: kneed_walker

sources:
  mcgeer1990_knees:
    citation: 'T. McGeer, "Passive walking with knees", Proc. IEEE ICRA 1990, pp. 1640-1645.'
    read_here: "not available offline: no digits read"
  hsuchen2007_thesis:
    citation: >-
      V. F. Hsu Chen, "Passive dynamic walking with knees: a point foot model", MS thesis,
      Massachusetts Institute of Technology, 2007.
    read_here: "not available offline: no digits read"

conventions:
  parameters: >-
    Hip point mass m_H; each leg a thigh (length l_t, point mass m_t at c_t below the hip,
    inertia I_t about it) and a shank (length l_s, point mass m_s at c_s below the knee,
    inertia I_s). In Hsu Chen's naming c_t = b2, c_s = b1, l_t - c_t = a2, l_s - c_s = a1.
  default_set: {m_H: 0.5, m_t: 0.5, m_s: 0.05, I_t: 0.0, I_s: 0.0, l_t: 0.5, l_s: 0.5,
                c_t: 0.325, c_s: 0.125, gamma: 0.0504, g: 9.81}
  default_set_status: >-
    unverified: the point-foot parameter set commonly attributed to Hsu Chen 2007
    (a1 = 0.375, b1 = 0.125, a2 = 0.175, b2 = 0.325, m_H = 0.5, m_t = 0.5, m_s = 0.05,
    slope 0.0504 rad), recalled, not read in the thesis. g = 9.81 is our choice.
  angles: >-
    From the TRUE vertical, counter-clockwise positive, walking towards +x where the slope
    descends (compass_gait.yaml's convention): q1 stance leg, q2 swing thigh, q3 swing shank.
    State [q1, q2, q3, q1dot, q2dot, q3dot].
  step: >-
    Phase 0 (free knee, three links) until the knee strike q3 - q2 = 0 (upwards), plastic:
    whole walker about the stance foot and swing leg about the hip keep their angular
    momenta. Phase 1 (locked knee, two links) until the heel strike, swing foot on the
    slope ahead (q1 + q2 = -2 gamma with q2 = q3), plastic: whole walker about the new
    contact and trailing leg about the hip keep their angular momenta; legs swapped, the new
    swing leg's knee unlocked. Foot scuffing in phase 0 is not checked.
  poincare_section: >-
    Just after heel strike: z = (q1, q1dot, q2dot), with q2 = q3 = -2 gamma - q1 and
    q3dot = q2dot.
  units: "rad, rad/s, s, J (SI)"

values:
  - name: default_gait_reproduced
    parameters: default_set
    section: [0.1881854603, -1.1095873312, -0.0571481063]
    step_period_s: 0.5643281659
    half_interleg_angle_rad: 0.2385854603
    step_length_com_m: 0.472656785801
    energy_lost_knee_strike_J: 0.016392665676
    energy_lost_heel_strike_J: 0.357357630354
    potential_energy_released_J: 0.373750296030
    multipliers:
      - {re: 0.3525737384, im: 0.5522114551}   # |mu| = 0.655168476 (stable)
      - {re: 0.3525737384, im: -0.5522114551}
      - {re: 0.1438226741, im: 0.0}
    digits: 10
    status: reproduced
    method: >-
      gaitcont kneed_walker, DOP853 at rtol 1e-12, atol 1e-14, event location on the dense
      output; Newton with the exact Jacobian to ||P(z) - z|| <= 1e-12, walked from the
      model's DefaultStart(). Multipliers exact (variational equations, saltation at both
      guards, the two reset Jacobians chained); Ridders' differences agree to 2.2e-12 in DP,
      central differences to 1.9e-8 (tests/classic/kneed_walker_test.cc). Energy balance
      knee + heel = released to 8.6e-14 relative.

  - name: locked_knee_is_the_compass_gait
    parameters: {m_H: 10.0, m_t: 5.0, m_s: 0.0, l_t: 0.5, l_s: 0.5, c_t: 0.5, c_s: 0.0,
                 gamma_deg: 3.0, g: 9.81, knee: locked}
    compares_with: "compass_gait.yaml fixed_point_3deg_reproduced (post/pre-impact states, T, alpha, one-step multipliers)"
    agreement: "states to 4.1e-11, multipliers to 3.8e-7 (the 6 printed decimals)"
    status: reproduced
