// link_laws.hpp — the once-per-revolution radial force of a non-uniform wheel (a tyre-side
// force, added to the tyre law in coupling/tyre_contact.hpp). The nonlinear laws of the
// suspension links are objects: vehicle/link_law.hpp.
#pragma once

#include <cmath>

namespace vbi {

/// Once-per-revolution radial force variation of a wheel (report 108-1F ch. 7):
/// F_nu = A·cos(s/R + φ) with s the distance rolled since t = 0.
struct WheelNonuniformity {
  double amplitude = 0;       ///< A [N]; 0 = a uniform wheel
  double rolling_radius = 0;  ///< R [m]
  double phase = 0;           ///< φ [rad]
};

namespace law {

/// Radial force of a non-uniform wheel after rolling a distance s [m].
inline double NonuniformityForce(const WheelNonuniformity& w, double s) {
  if (w.amplitude == 0 || !(w.rolling_radius > 0)) return 0.0;
  return w.amplitude * std::cos(s / w.rolling_radius + w.phase);
}

}  // namespace law
}  // namespace vbi
