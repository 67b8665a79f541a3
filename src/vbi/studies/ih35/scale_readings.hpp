// scale_readings.hpp — what a wheel-load transducer reports (report 108-1F ch. 5–7): not the
// point force, but the average force while a tyre is FULLY on its platform — the tyre's
// contact length a inside the 18-in platform, i.e. the contact centre within
// [p + a/2, p + L_p − a/2] — and (ch. 7) the range of the predicted force over that time.
#pragma once

#include <string>
#include <vector>

#include "vbi/coupling/crossing.hpp"

namespace vbi {

/// A wheel-load transducer in one wheel path.
struct ScaleSpec {
  std::string name;          ///< "1L"
  std::string path;          ///< "left" | "right"
  double position = 0;       ///< station of the platform's leading edge [m]
  double platform = 0.4572;  ///< platform length in the direction of travel [m] (18 in)
  /// Platform dynamics (0 = a rigid platform: the transducer reads the tyre force). The load
  /// cells read y of  ÿ + 2ζω ẏ + ω² y = ω² F_on  (ω = 2π f_p: the platform mass on the cells'
  /// stiffness), F_on = the tyre force times the share of its contact length on the platform;
  /// y starts from rest when the contact reaches the platform (one-way: the platform's own
  /// deflection does not feed back to the tyre).
  double platform_frequency = 0;  ///< f_p [Hz]
  double platform_damping = 0;    ///< ζ [-]
};

/// One tyre's passage over one scale.
struct ScaleReading {
  std::string scale, tyre;
  int samples = 0;       ///< recorded times with the tyre fully on the platform
  double mean = 0;         ///< what the transducer reports [N]
  double min = 0;          ///< predicted range over the platform [N]
  double max = 0;
  double static_load = 0;  ///< the tyre's static load [N]
};

/// Readings of every scale for every tyre of its wheel path, from a recorded history (with the
/// platform's dynamics when the scale has them: the range and mean are then of y).
/// `contact_length` a [m] is the tyre contact length (the experiment's tyre envelope).
/// A passage with no recorded sample fully on the platform (a too coarse output step) is an
/// InputError naming the scale and the step needed.
std::vector<ScaleReading> ReadScales(const Crossing& c, const TimeHistory& h,
                                     const std::vector<ScaleSpec>& scales, double contact_length);

}  // namespace vbi
