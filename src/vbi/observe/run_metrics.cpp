#include "vbi/observe/run_metrics.hpp"

#include <cmath>

#include <Eigen/SparseCholesky>

#include "vbi/core/error.hpp"

namespace vbi {

GaugeInfluence::GaugeInfluence(const Structure& b, const std::vector<double>& gauge_stations)
    : stations_(gauge_stations) {
  if (b.ndof() == 0 || gauge_stations.empty()) return;  // no girder, or nothing to read
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(b.K());
  if (ldlt.info() != Eigen::Success) throw SolverError("girder stiffness is singular");
  ShapeRow r;
  for (double xg : gauge_stations) {
    b.Shape(xg, 0.0, r);
    Eigen::VectorXd n = Eigen::VectorXd::Zero(b.ndof());
    for (int k = 0; k < r.size(); ++k) n(r.idx(k)) += r.N(k);
    influence_.push_back(ldlt.solve(n));
  }
}

double GaugeInfluence::At(std::size_t g, const ShapeRow& r) const {
  double infl = 0;
  for (int k = 0; k < r.size(); ++k) infl += r.N(k) * influence_[g](r.idx(k));
  return infl;
}

StaticCrawl::StaticCrawl(const Crossing& c, const GaugeInfluence* influence)
    : c_(c), influence_(influence), Ps_(c.vehicle->StaticTyreLoads()) {
  if (!influence_) {
    own_ = std::make_unique<GaugeInfluence>(*c.bridge, c.gauge_stations);
    influence_ = own_.get();
  }
  VBI_CHECK(influence_->stations() == c.gauge_stations, "static crawl: the influence is of other gauges");
}

std::vector<double> StaticCrawl::Deflections(double front) const {
  std::vector<double> out(influence_->size(), 0.0);
  ShapeRow r;
  const double L = c_.bridge->length();
  for (int i = 0; i < c_.vehicle->ntyres(); ++i) {
    const double x = front - c_.vehicle->tyres()[static_cast<std::size_t>(i)].point.x - c_.bridge_start;
    if (!(x > 0 && x < L)) continue;
    c_.bridge->Shape(x, c_.TyreOffset(i), r);
    for (std::size_t g = 0; g < out.size(); ++g) out[g] += c_.LoadFraction(i) * Ps_(i) * influence_->At(g, r);
  }
  return out;
}

RunMetrics ComputeRunMetrics(const Crossing& c, const TimeHistory& h, const GaugeInfluence* influence) {
  RunMetrics m;
  const int nt = c.vehicle->ntyres(), ng = static_cast<int>(c.gauge_names.size());
  const int nl = static_cast<int>(c.vehicle->links().size());
  const HistoryLayout& lay = h.layout;
  VBI_CHECK(lay.front_station >= 0 && static_cast<int>(lay.tyre_force.size()) == nt &&
                static_cast<int>(lay.gauge_deflection.size()) == ng &&
                static_cast<int>(lay.link_extension.size()) == nl,
            "run metrics: the history is not this crossing's");
  const Eigen::VectorXd Ps = c.vehicle->StaticTyreLoads();
  m.wheel_impact.assign(static_cast<std::size_t>(nt), -1.0);
  m.wheel_deck_impact.assign(static_cast<std::size_t>(nt), 0.0);
  m.gauge_peak.assign(static_cast<std::size_t>(ng), 0.0);
  m.gauge_static.assign(static_cast<std::size_t>(ng), 0.0);
  m.gauge_daf.assign(static_cast<std::size_t>(ng), NAN);
  StaticCrawl crawl(c, influence);
  const double L = c.bridge->length();
  for (int r = 0; r < h.nrows(); ++r) {
    const double front = h.at(r, lay.front_station);
    for (int i = 0; i < nt; ++i) {
      auto iu = static_cast<std::size_t>(i);
      const double P = h.at(r, lay.tyre_force[iu]);
      const double ratio = P / Ps(i);
      const double s = front - c.vehicle->tyres()[iu].point.x;
      m.wheel_impact[iu] = std::max(m.wheel_impact[iu], ratio - 1.0);
      // (a relative margin keeps ties, e.g. a left/right pair on one profile, on the first tyre)
      if (ratio > m.peak_wheel_force_ratio * (1 + 1e-12)) {
        m.peak_wheel_force_ratio = ratio;
        m.peak_wheel_force = P;
        m.peak_wheel = c.vehicle->tyres()[iu].name;
        m.peak_wheel_station = s;
      }
      const double xb = s - c.bridge_start;
      if (xb > 0 && xb < L) {
        m.wheel_deck_impact[iu] = std::max(m.wheel_deck_impact[iu], ratio - 1.0);
        m.peak_deck_force_ratio = std::max(m.peak_deck_force_ratio, ratio);
      }
    }
    const std::vector<double> st = crawl.Deflections(front);
    for (int g = 0; g < ng; ++g) {
      auto gu = static_cast<std::size_t>(g);
      const double d = h.at(r, lay.gauge_deflection[gu]);
      m.gauge_peak[gu] = std::max(m.gauge_peak[gu], d);
      m.gauge_static[gu] = std::max(m.gauge_static[gu], st[gu]);
      if (d > m.peak_deflection * (1 + 1e-12)) {
        m.peak_deflection = d;
        m.peak_gauge = c.gauge_names[gu];
      }
    }
    for (int l = 0; l < nl; ++l)
      m.peak_axle_frame = std::max(m.peak_axle_frame, std::abs(h.at(r, lay.link_extension[static_cast<std::size_t>(l)])));
  }
  for (int g = 0; g < ng; ++g) {
    auto gu = static_cast<std::size_t>(g);
    if (m.gauge_static[gu] > 0) m.gauge_daf[gu] = m.gauge_peak[gu] / m.gauge_static[gu];
  }
  return m;
}

}  // namespace vbi
