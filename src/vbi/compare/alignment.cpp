// alignment.cpp — offset fit and resampling (alignment.hpp).
#include "vbi/compare/alignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "vbi/compare/fft.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

double Median(std::vector<double> v) {
  VBI_CHECK(!v.empty(), "median of nothing");
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

double MedianStep(const std::vector<double>& t) {
  std::vector<double> d(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) d[i - 1] = t[i] - t[i - 1];
  return Median(d);
}

// Zero mean, unit standard deviation; false if the signal is constant.
bool Normalise(std::vector<double>& v) {
  const double n = double(v.size());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0;
  for (double& x : v) {
    x -= mean;
    ss += x * x;
  }
  const double sd = std::sqrt(ss / n);
  if (!(sd > 0)) return false;
  for (double& x : v) x /= sd;
  return true;
}

// Where each query point falls on x: the index j of the first x greater than it (as
// std::upper_bound) and its weight, found by one walk when the queries increase (a binary search
// where they do not). At(y, i) equals InterpolateLinear(x, y, xq[i]) bit for bit.
struct Stencil {
  std::vector<std::size_t> j;  // 0: outside [x0, x_end] (NaN); x.size(): at x_end
  std::vector<double> w;
  std::size_t n = 0;

  static Stencil Of(const std::vector<double>& x, const std::vector<double>& xq) {
    Stencil st;
    st.n = x.size();
    st.j.assign(xq.size(), 0);
    st.w.assign(xq.size(), 0.0);
    if (x.empty()) return st;
    std::size_t k = 0;
    double prev = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < xq.size(); ++i) {
      const double q = xq[i];
      if (std::isnan(q) || q < x.front() || q > x.back()) continue;
      if (q < prev) {
        k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), q) - x.begin());
      } else {
        while (k < x.size() && x[k] <= q) ++k;
      }
      prev = q;
      st.j[i] = k;
      if (k < x.size()) st.w[i] = (q - x[k - 1]) / (x[k] - x[k - 1]);
    }
    return st;
  }
  double At(const std::vector<double>& y, std::size_t i) const {
    const std::size_t k = j[i];
    if (k == 0) return NAN;
    if (k == n) return y.back();
    return y[k - 1] + w[i] * (y[k] - y[k - 1]);
  }
};

// Normalised channel pairs for the correlation.
struct NormPair {
  std::vector<double> m;  // on the measured times
  std::vector<double> s;  // on the simulated times
};

std::vector<NormPair> NormalisedPairs(const MeasuredData& m, const SimulatedSeries& s) {
  std::vector<NormPair> out;
  for (const MeasuredChannel& c : m.channels) {
    const int k = s.Index(c.id);
    if (k < 0) throw InputError(fmt::format("channel {} is not in the simulation", c.id));
    NormPair p{c.values, s.values[static_cast<std::size_t>(k)]};
    if (Normalise(p.m) && Normalise(p.s)) out.push_back(std::move(p));
  }
  return out;
}

// Exact objective: mean over channels of the Pearson correlation of m(t_i) and s(t_i + τ) over
// the samples inside the simulated span. Unlike the plain correlation sum (the coarse stage)
// it is not biased when the measured window cuts a signal: it is the least-squares fit of
// m ≈ a + b s(t + τ), maximal at the true offset for noise-free data.
double Objective(const std::vector<NormPair>& pairs, const std::vector<double>& tm,
                 const std::vector<double>& ts, double tau) {
  std::vector<double> tq(tm.size());
  for (std::size_t i = 0; i < tm.size(); ++i) tq[i] = tm[i] + tau;
  const Stencil st = Stencil::Of(ts, tq);  // one stencil for every channel
  double sum = 0;
  for (const NormPair& p : pairs) {
    double n = 0, sm = 0, ss = 0, smm = 0, sss = 0, sms = 0;
    for (std::size_t i = 0; i < tm.size(); ++i) {
      const double v = st.At(p.s, i);
      if (std::isnan(v)) continue;
      const double m = p.m[i];
      n += 1;
      sm += m;
      ss += v;
      smm += m * m;
      sss += v * v;
      sms += m * v;
    }
    if (n < 3) continue;
    const double vm = smm - sm * sm / n, vs = sss - ss * ss / n;
    if (vm > 0 && vs > 0) sum += (sms - sm * ss / n) / std::sqrt(vm * vs);
  }
  return sum / double(pairs.size());
}

}  // namespace

double InterpolateLinear(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (x.empty() || xq < x.front() || xq > x.back() || std::isnan(xq)) return NAN;
  const auto it = std::upper_bound(x.begin(), x.end(), xq);
  if (it == x.end()) return y.back();
  const std::size_t j = static_cast<std::size_t>(it - x.begin());
  if (j == 0) return y.front();
  const double w = (xq - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + w * (y[j] - y[j - 1]);
}

std::vector<double> ResampleLinear(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<double>& xq) {
  const Stencil st = Stencil::Of(x, xq);
  std::vector<double> out(xq.size());
  for (std::size_t i = 0; i < xq.size(); ++i) out[i] = st.At(y, i);
  return out;
}

std::string ToString(OffsetSource s) {
  switch (s) {
    case OffsetSource::kPosition: return "position";
    case OffsetSource::kCrossCorrelation: return "cross-correlation";
    case OffsetSource::kGiven: return "given";
  }
  return "?";
}

std::string Alignment::Describe() const {
  std::string s = fmt::format("time offset {:.6g} s (t_sim = t_measured + offset) from {}", offset,
                              ToString(source));
  if (source == OffsetSource::kPosition)
    s += fmt::format(" (spread {:.3g} ms)", position_spread * 1e3);
  if (source == OffsetSource::kCrossCorrelation)
    s += fmt::format(" (mean channel correlation {:.3f})", correlation);
  s += fmt::format("; {} measured samples compared, {} before and {} after the simulated span "
                   "dropped", kept, dropped_before, dropped_after);
  return s;
}

int AlignedSignals::Index(std::string_view id) const {
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i] == id) return static_cast<int>(i);
  return -1;
}

double FitTimeOffset(const MeasuredData& m, const SimulatedSeries& s, double min_overlap,
                     double* correlation) {
  if (s.t.size() < 2 || m.t.size() < 2)
    throw InputError("time offset fit: the measured and simulated records need 2 samples each");
  const std::vector<NormPair> pairs = NormalisedPairs(m, s);
  if (pairs.empty())
    throw InputError(fmt::format("{}: every measured channel is constant (or the simulated one "
                                 "is): no time offset can be fitted; give the offset or a "
                                 "front_station column", m.file));

  // Both clocks from their own first sample: an epoch clock (t ~ 1.7e9 s, resolution 2e-7 s)
  // then costs no resolution in the offset, and the searches below work on small numbers.
  const double m0 = m.t.front(), s0 = s.t.front();
  std::vector<double> mt(m.t), st(s.t);
  for (double& t : mt) t -= m0;
  for (double& t : st) t -= s0;

  // Coarse: both records on uniform grids of step h, linear cross-correlation by FFT.
  const double span = std::max(mt.back(), st.back());
  const double h = std::max(MedianStep(mt), span / 262144.0);  // at most ~2^18 grid points
  const auto grid = [h](double t0, double t1) {
    std::vector<double> g(static_cast<std::size_t>(std::floor((t1 - t0) / h + 1e-6)) + 1);
    for (std::size_t k = 0; k < g.size(); ++k) g[k] = std::min(t0 + double(k) * h, t1);
    return g;
  };
  const std::vector<double> um = grid(0.0, mt.back()), us = grid(0.0, st.back());
  const std::size_t Nm = um.size(), Ns = us.size(), N = FftSize(Nm + Ns);
  std::vector<double> total(N, 0.0);
  for (const NormPair& p : pairs) {
    std::vector<double> a = ResampleLinear(mt, p.m, um), b = ResampleLinear(st, p.s, us);
    a.resize(N, 0.0);
    b.resize(N, 0.0);
    const std::vector<double> r = CrossCorrelate(a, b);
    for (std::size_t j = 0; j < N; ++j) total[j] += r[j];
  }
  // Lag j (grid steps of the simulation ahead of the measurement): τ = t_s0 + j h − t_m0.
  const long need = static_cast<long>(std::ceil(min_overlap * double(std::min(Nm, Ns))));
  const auto overlap = [&](long j) {
    return std::min<long>(long(Nm), long(Ns) - j) - std::max<long>(0, -j);
  };
  const auto value = [&](long j) { return total[static_cast<std::size_t>(j >= 0 ? j : long(N) + j)]; };
  long best = 0;
  double best_v = -INFINITY;
  for (long j = -(long(Nm) - 1); j <= long(Ns) - 1; ++j) {
    if (overlap(j) < need) continue;
    if (value(j) > best_v) {
      best_v = value(j);
      best = j;
    }
  }
  if (!std::isfinite(best_v))
    throw InputError(fmt::format("{}: the measured and simulated records cannot overlap by {:.0f} %; "
                                 "give the offset or a front_station column", m.file,
                                 min_overlap * 100));
  double frac = 0;  // parabola through the best three grid values
  if (overlap(best - 1) >= need && overlap(best + 1) >= need) {
    const double y0 = value(best - 1), y1 = value(best), y2 = value(best + 1);
    const double den = y0 - 2 * y1 + y2;
    if (den < 0) frac = std::clamp(0.5 * (y0 - y2) / den, -0.5, 0.5);
  }
  const double tau_grid = (double(best) + frac) * h;  // on the re-based clocks

  // Fine: golden-section search of the exact objective within ±kFineSteps h (the coarse sum is
  // biased by up to a few steps where the measured window cuts a signal), to 1e-4 h: 24
  // iterations; bounded, and stopped where rounding no longer shrinks the interval.
  constexpr double kFineSteps = 4;
  const double phi = (std::sqrt(5.0) - 1) / 2;
  double a = tau_grid - kFineSteps * h, b = tau_grid + kFineSteps * h;
  double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
  double f1 = Objective(pairs, mt, st, x1), f2 = Objective(pairs, mt, st, x2);
  for (int iter = 0; iter < 100 && b - a > 1e-4 * h; ++iter) {
    const double width = b - a;
    if (f1 > f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - phi * (b - a);
      f1 = Objective(pairs, mt, st, x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + phi * (b - a);
      f2 = Objective(pairs, mt, st, x2);
    }
    if (!(b - a < width)) break;  // no progress: the resolution of the clocks is reached
  }
  const double tau = 0.5 * (a + b);
  if (correlation) *correlation = Objective(pairs, mt, st, tau);
  return tau + (s0 - m0);  // t_sim = t_measured + offset on the files' own clocks
}

AlignedSignals Align(const MeasuredData& m, const SimulatedSeries& s, const AlignOptions& o) {
  AlignedSignals out;
  Alignment& al = out.alignment;
  if (o.offset) {
    al.offset = *o.offset;
    al.source = OffsetSource::kGiven;
  } else if (o.use_position && m.front_station) {
    // Locate each measured station on the simulated one (monotone: speed > 0).
    std::vector<double> d;
    for (std::size_t i = 0; i < m.t.size(); ++i) {
      const double ts = InterpolateLinear(s.front_station, s.t, (*m.front_station)[i]);
      if (!std::isnan(ts)) d.push_back(ts - m.t[i]);
    }
    if (d.empty())
      throw InputError(fmt::format("{}: no measured front_station lies on the simulated route "
                                   "({:.2f} to {:.2f} m)", m.file, s.front_station.front(),
                                   s.front_station.back()));
    al.offset = std::accumulate(d.begin(), d.end(), 0.0) / double(d.size());
    al.position_spread = 0;
    for (double x : d) al.position_spread = std::max(al.position_spread, std::abs(x - al.offset));
    al.source = OffsetSource::kPosition;
  } else {
    al.offset = FitTimeOffset(m, s, o.min_overlap, &al.correlation);
    al.source = OffsetSource::kCrossCorrelation;
  }

  // Resample onto the measured times inside the simulated span.
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < m.t.size(); ++i) {
    const double ts = m.t[i] + al.offset;
    if (ts < s.t.front()) ++al.dropped_before;
    else if (ts > s.t.back()) ++al.dropped_after;
    else keep.push_back(i);
  }
  al.kept = static_cast<int>(keep.size());
  if (keep.empty())
    throw InputError(fmt::format("{}: with the time offset {:.6g} s ({}), no measured sample lies "
                                 "in the simulated span {:.6g} to {:.6g} s", m.file, al.offset,
                                 ToString(al.source), s.t.front(), s.t.back()));
  for (std::size_t i : keep) {
    out.t.push_back(m.t[i]);
    out.t_sim.push_back(m.t[i] + al.offset);
  }
  out.front_station = ResampleLinear(s.t, s.front_station, out.t_sim);
  if (al.source == OffsetSource::kCrossCorrelation && std::isnan(al.correlation)) al.correlation = 0;
  for (const MeasuredChannel& c : m.channels) {
    const int k = s.Index(c.id);
    if (k < 0) throw InputError(fmt::format("channel {} is not in the simulation", c.id));
    out.ids.push_back(c.id);
    out.kinds.push_back(c.kind);
    std::vector<double> mv;
    for (std::size_t i : keep) mv.push_back(c.values[i]);
    out.measured.push_back(std::move(mv));
    out.simulated.push_back(ResampleLinear(s.t, s.values[static_cast<std::size_t>(k)], out.t_sim));
  }
  out.sim = s;
  return out;
}

AlignedSignals AlignToHistory(const MeasuredData& m, const TimeHistory& h,
                              const ModelChannels& model, const AlignOptions& o) {
  return Align(m, SimulatedChannels(h, model, m.ids()), o);
}

}  // namespace vbi
