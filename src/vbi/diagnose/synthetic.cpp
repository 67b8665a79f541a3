// synthetic.cpp — synthetic measured records (synthetic.hpp).
#include "vbi/diagnose/synthetic.hpp"

#include <fmt/format.h>

#include <cmath>
#include <random>
#include <set>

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

void CheckSyntheticOptions(const StudyModel& m, const RunSpec& run, const SyntheticOptions& o) {
  const Crossing crossing = MakeCrossing(m, run);
  const double duration = crossing.duration;
  const long long max_mb = m.experiment.solver.max_history_mb;
  auto within = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!within(o.noise, 0, kMaxSyntheticNoise))
    throw InputError(fmt::format("--noise {}: must be a finite number from 0 to {:g} (noise / channel RMS)", o.noise, kMaxSyntheticNoise));
  if (!within(o.rate, 0, kMaxSyntheticRate) || !(o.rate > 0))
    throw InputError(fmt::format("--rate {} Hz: must be > 0 and at most {:g} Hz (times are written to 1 us)", o.rate, kMaxSyntheticRate));
  if (!within(o.clock_offset, -kMaxSyntheticClock, kMaxSyntheticClock))
    throw InputError(fmt::format("--offset {} s: must be finite, from -{:g} to {:g} s (so that the times keep 1 us)",
                                 o.clock_offset, kMaxSyntheticClock, kMaxSyntheticClock));
  if (!within(o.t_begin, -kMaxSyntheticClock, kMaxSyntheticClock))
    throw InputError(fmt::format("--t-begin {} s: must be finite, from -{:g} to {:g} s", o.t_begin, kMaxSyntheticClock, kMaxSyntheticClock));
  if (o.channels.empty()) throw InputError("--channels: no channel listed; give channel ids, e.g. G1,G2,S1");
  std::set<std::string> seen;
  for (const auto& c : o.channels) {
    if (c.empty()) throw InputError("--channels: an empty channel id; give channel ids, e.g. G1,G2,S1");
    if (!seen.insert(c).second) throw InputError(fmt::format("--channels: {} is listed twice (every column once)", c));
  }
  const ModelChannels mc = ModelChannels::Of(crossing);
  for (const auto& c : o.channels)
    if (!mc.Find(c))
      throw InputError(fmt::format("--channels: channel \"{}\" is not one of this model's: {}", c, mc.ListIds()));
  const double first = std::max(o.t_begin, 0.0);
  const double rows = first <= duration ? std::floor((duration - first) * o.rate) + 1 : 0;
  if (first > duration)
    throw InputError(fmt::format("--t-begin {} s: after the end of the run ({:.6g} s): the record would have no sample",
                                 o.t_begin, duration));
  if (rows < 2)
    throw InputError(fmt::format("--rate {} Hz: {} sample over the run's {:.6g} s from t = {:g} s; a record needs at "
                                 "least 2 (a rate of at least {:.3g} Hz)", o.rate, rows, duration - first, first,
                                 1.0 / (duration - first)));
  // About 11 characters per time and 14 per value, and the values held while writing.
  const double bytes = rows * (11.0 + 14.0 * static_cast<double>(o.channels.size())) * 2;
  if (!(bytes <= static_cast<double>(max_mb) * 1024 * 1024))
    throw InputError(fmt::format("--rate {} Hz: the record of {:.3g} rows x {} channels would take about {:.3g} MiB, "
                                 "more than the limit [solver] max_history_mb = {}: use a lower --rate, or raise "
                                 "the limit (--set experiment.solver.max_history_mb=N)",
                                 o.rate, rows, o.channels.size(), bytes / (1024.0 * 1024.0), max_mb));
}

std::string SyntheticCsv(const StudyModel& m, const RunOutcome& outcome, const SyntheticOptions& o) {
  CheckSyntheticOptions(m, outcome.spec, o);
  const Crossing c = MakeCrossing(m, outcome.spec);
  const ModelChannels mc = ModelChannels::Of(c);
  TimeHistory h = outcome.history;
  UseGaugeReadings(h);
  const SimulatedSeries s = SimulatedChannels(h, mc, o.channels);
  if (s.t.empty()) throw InputError("synthetic record: the simulation has no samples");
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
