# The compass-gait biped of Goswami, Thuilot and Espiau (data/benchmarks/compass_gait.yaml:
# m = 5 kg, m_H = 10 kg, a = b = 0.5 m) as the seed model's limit (tests/classic/
# compass_gait_test.cc): point feet (R = 0), no leg or torso inertia, a point torso of mass
# m_H at the hip (l_T = 0), no hip torque (control: passive), on a slope gamma = 3 deg.
# Its period-1 gait is stable up to the first period doubling at gamma = 4.39 deg.
model: torso_biped
m: 5.0
m_T: 10.0
I: 0.0
I_T: 0.0
a: 0.5
b: 0.5
l_T: 0.0
R: 0.0
psi: 0.0
phi: 0.01     # unused under control: passive
g: 9.81
gamma: 0.05235987755982989   # 3 deg
control: passive
