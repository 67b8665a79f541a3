// synthetic.cpp — synthetic measured records (synthetic.hpp).
#include "vbi/diagnose/synthetic.hpp"

#include <fmt/format.h>

#include <cmath>
#include <random>

#include "vbi/compare/alignment.hpp"
#include "vbi/compare/channels.hpp"
#include "vbi/core/error.hpp"

namespace vbi {

void UseGaugeReadings(TimeHistory& h) {
  const HistoryLayout& lay = h.layout;
  for (std::size_t g = 0; g < lay.gauge_reading.size(); ++g) {
    const int c = lay.gauge_reading[g], d = lay.gauge_deflection.at(g);
    if (c < 0) continue;
    const std::size_t nc = static_cast<std::size_t>(h.ncols());
    for (std::size_t r = 0; r < static_cast<std::size_t>(h.nrows()); ++r)
      h.data[r * nc + static_cast<std::size_t>(d)] = h.data[r * nc + static_cast<std::size_t>(c)];
  }
}

std::string SyntheticCsv(const StudyModel& m, const RunOutcome& outcome, const SyntheticOptions& o) {
  const Crossing c = MakeCrossing(m, outcome.spec);
  const ModelChannels mc = ModelChannels::Of(c);
  TimeHistory h = outcome.history;
  UseGaugeReadings(h);
  const SimulatedSeries s = SimulatedChannels(h, mc, o.channels);
  if (s.t.empty()) throw InputError("synthetic record: the simulation has no samples");
  if (!(o.rate > 0)) throw InputError("synthetic record: the sample rate must be > 0");
  std::vector<double> tq;
  for (double t = std::max(o.t_begin, s.t.front()); t <= s.t.back(); t += 1.0 / o.rate) tq.push_back(t);
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<std::vector<double>> v;
  std::vector<double> scale;
  std::string text;
  for (const auto& h : o.header) text += "# " + h + "\n";
  text += "t_s";
  for (std::size_t k = 0; k < s.ids.size(); ++k) {
    const bool force = mc.Find(s.ids[k])->dim == dim::kForce;
    text += fmt::format(",{}[{}]", s.ids[k], force ? "kN" : "mm");
    scale.push_back(force ? 1e-3 : 1e3);
    v.push_back(ResampleLinear(s.t, s.values[k], tq));
  }
  text += "\n";
  for (std::size_t k = 0; k < v.size(); ++k) {
    double ss = 0;
    for (double x : v[k]) ss += x * x;
    const double rms = std::sqrt(ss / v[k].size());
    for (double& x : v[k]) x += o.noise * rms * normal(rng);
  }
  for (std::size_t i = 0; i < tq.size(); ++i) {
    text += fmt::format("{:.6f}", tq[i] + o.clock_offset);
    for (std::size_t k = 0; k < v.size(); ++k) text += fmt::format(",{:.7g}", v[k][i] * scale[k]);
    text += "\n";
  }
  return text;
}

}  // namespace vbi
