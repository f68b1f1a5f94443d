# Table I of [UVPDW] (Asano, "Underactuated virtual passive dynamic walking with an upper
# body"), as read back in docs/model.md; psi is not stated in the paper (0 here) and
# phi = 0.01 rad is the virtual slope of Fig. 8. Units: kg, m, kg m^2, rad, m/s^2.
model: torso_biped
m: 5.0        # leg mass
m_T: 5.0      # torso mass
I: 0.001      # leg inertia about its CoM
I_T: 0.001    # torso inertia about its CoM
a: 0.5        # foot tip to leg CoM
b: 0.5        # leg CoM to hip (l = a + b = 1.0)
l_T: 0.3      # hip to torso CoM
R: 0.3        # foot radius
psi: 0.0      # torso offset (Eq. 3)
phi: 0.01     # virtual slope (Eq. 41)
g: 9.81
control: uvpdw
