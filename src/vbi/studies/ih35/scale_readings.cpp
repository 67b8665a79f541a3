#include "vbi/studies/ih35/scale_readings.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "vbi/core/error.hpp"
#include "vbi/coupling/gauge_instrument.hpp"
#include "vbi/core/units.hpp"

namespace vbi {

std::vector<ScaleReading> ReadScales(const Crossing& c, const TimeHistory& h,
                                     const std::vector<ScaleSpec>& scales, double a) {
  std::vector<ScaleReading> out;
  const int cf = h.layout.front_station, ct = h.layout.time;
  VBI_CHECK(cf >= 0 && ct >= 0, "scale readings: a history without time and station");
  const auto& tyres = c.vehicle->tyres();
  for (const auto& sc : scales) {
    const double lo = sc.position + a / 2, hi = sc.position + sc.platform - a / 2;
    if (!(hi > lo))
      throw InputError(fmt::format("scale {}: the platform ({:.1f} in) is shorter than the tyre "
                                   "contact length ({:.1f} in)", sc.name, sc.platform / unit::kInch,
                                   a / unit::kInch));
    for (std::size_t i = 0; i < tyres.size(); ++i) {
      if (tyres[i].path != sc.path) continue;
      const int col = h.layout.tyre_force.at(i);
      ScaleReading r;
      r.scale = sc.name;
      r.tyre = tyres[i].name;
      r.static_load = tyres[i].static_load;
      r.min = INFINITY;
      r.max = -INFINITY;
      double sum = 0;
      // A dynamic platform: its reading from rest when the contact reaches the platform.
      std::optional<GaugeInstrument> cell;
      if (sc.platform_frequency > 0) {
        GaugeInstrumentSpec g;
        g.natural_frequency = sc.platform_frequency;
        g.damping_ratio = sc.platform_damping;
        cell.emplace(g);
      }
      bool on = false;
      double t_prev = 0;
      for (int row = 0; row < h.nrows(); ++row) {
        const double s = h.at(row, cf) - tyres[i].point.x;
        double p = h.at(row, col);
        if (cell) {
          // Share of the contact length [s − a/2, s + a/2] on the platform.
          const double share = a > 0 ? std::clamp((std::min(s + a / 2, sc.position + sc.platform) -
                                                   std::max(s - a / 2, sc.position)) / a, 0.0, 1.0)
                                     : (s >= sc.position && s <= sc.position + sc.platform ? 1.0 : 0.0);
          if (on && s - a / 2 > sc.position + sc.platform) break;  // off the platform
          const double t = h.at(row, ct);
          if (!on && share > 0) {
            cell->Start(0.0);
            on = true;
          } else if (!on) {
            t_prev = t;
            continue;
          }
          p = cell->Advance(t - t_prev, share * p);
          t_prev = t;
        }
        if (s < lo || s > hi) continue;
        sum += p;
        r.min = std::min(r.min, p);
        r.max = std::max(r.max, p);
        ++r.samples;
      }
      if (r.samples == 0)
        throw InputError(fmt::format("scale {}: no recorded sample of tyre {} fully on the platform "
                                     "(window {:.1f} in): record more often (solver.output_every)",
                                     sc.name, tyres[i].name, (hi - lo) / unit::kInch));
      r.mean = sum / r.samples;
      out.push_back(r);
    }
  }
  return out;
}

}  // namespace vbi
