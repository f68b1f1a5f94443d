// Parameters of the seed walker of [UVPDW]: a planar biped with semicircular feet and a torso
// held by a bisecting hip mechanism (BHM).
//
// Shorthand used in the paper -> field here (units, default from Table I of [UVPDW] unless
// noted):
//   m    leg mass                        m       kg      5.0
//   m_T  torso mass                      m_T     kg      5.0
//   I    leg inertia about its own CoM   I       kg m^2  0.001
//   I_T  torso inertia about its CoM     I_T     kg m^2  0.001
//   a    foot tip -> leg CoM             a       m       0.5
//   b    leg CoM -> hip                  b       m       0.5   (l = a + b = 1.0)
//   l_T  hip -> torso CoM                l_T     m       0.3
//   R    foot radius                     R       m       0.3
//   psi  torso offset angle, Eq. (3)     psi     rad     0     (not stated in the paper)
//   phi  virtual slope, Eq. (41)         phi     rad     0.01  (Fig. 8)
//   g    gravity                         g       m/s^2   9.81
//   gamma ground slope (downhill +x)     gamma   rad     0     (our extension; 0 = level)
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/model/parameter.h"

namespace gaitcont {

// The hip-torque law, chosen by the parameter `control`.
enum class Control {
  kUvpdw,    // u2 = 0, u1 = 2 M g tan(phi) Xdot_g / thetadot_H   (Eq. 42)
  kUvpdwU2,  // u1 = 0, u2 = -2 M g tan(phi) Xdot_g / thetadot_H  (Eq. 43)
  kPassive,  // u1 = u2 = 0
};
std::string_view ToString(Control control);
// Throws std::invalid_argument naming the allowed values.
Control ControlFromString(std::string_view name);

struct TorsoBipedParams {
  double m = 5.0;
  double m_T = 5.0;
  double I = 0.001;
  double I_T = 0.001;
  double a = 0.5;
  double b = 0.5;
  double l_T = 0.3;
  double R = 0.3;
  double psi = 0.0;
  double phi = 0.01;
  double g = 9.81;
  double gamma = 0.0;
  Control control = Control::kUvpdw;

  double l() const { return a + b; }                 // leg length
  double total_mass() const { return m_T + 2 * m; }  // M := m_T + 2m

  // Throws std::invalid_argument naming the first bad field, its value and allowed range.
  void Validate() const;

  // Named access for files, `--set`, continuation. Throw std::invalid_argument on an unknown
  // name (listing the known ones).
  double Get(std::string_view name) const;
  void Set(std::string_view name, double value);

  // The string-valued parameters (here only `control`).
  std::string GetChoice(std::string_view name) const;
  void SetChoice(std::string_view name, std::string_view value);

  // The numeric parameters, in the order of the table above.
  static const std::vector<ParameterInfo>& Info();
  static const ChoiceInfo& ControlInfo();
  static std::vector<ChoiceInfo> Choices() { return {ControlInfo()}; }
};

}  // namespace gaitcont
