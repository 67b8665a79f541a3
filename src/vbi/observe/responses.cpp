// responses.cpp — peaks, static crawl and DAF of the response columns of a run.
#include "vbi/observe/responses.hpp"

#include <cmath>
#include <limits>

#include "vbi/core/error.hpp"
#include "vbi/coupling/tyre_contact.hpp"

namespace vbi {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One tracked quantity: a history column, and how to read its static value.
struct Track {
  std::string response, location;
  int col = -1;
  // static value: which vector (0 defl, 1 moment, 2 shear_left, 3 shear_right, 4 reaction, -1 none)
  int kind = -1;
  std::size_t index = 0;
  double dmax = -INFINITY, dmin = INFINITY, smax = -INFINITY, smin = INFINITY;
};
}  // namespace

const std::vector<std::string>& ResponseNames() {
  static const std::vector<std::string> n = {"deflection", "moment", "shear", "reaction", "acceleration"};
  return n;
}

OutQty ResponseQuantity(const std::string& r) {
  if (r == "deflection") return OutQty::kDisplacement;
  if (r == "moment") return OutQty::kMoment;
  if (r == "acceleration") return OutQty::kAcceleration;
  return OutQty::kLargeForce;
}

const ResponsePeak* ResponseMetrics::Governing(const std::string& response) const {
  const ResponsePeak* best = nullptr;
  for (const auto& p : peaks) {
    if (p.response != response || !std::isfinite(p.peak_dynamic)) continue;
    if (!best || std::abs(p.peak_dynamic) > std::abs(best->peak_dynamic) * (1 + 1e-12)) best = &p;
  }
  return best;
}

const ResponsePeak* ResponseMetrics::GoverningStatic(const std::string& response) const {
  const ResponsePeak* best = nullptr;
  for (const auto& p : peaks) {
    if (p.response != response) continue;
    const double v = response == "acceleration" ? std::abs(p.peak_dynamic) : std::abs(p.peak_static);
    const double b = !best ? -1 : response == "acceleration" ? std::abs(best->peak_dynamic)
                                                            : std::abs(best->peak_static);
    if (v > b * (1 + 1e-12)) best = &p;
  }
  return best;
}

const ResponsePeak* ResponseMetrics::Find(const std::string& response, const std::string& location) const {
  for (const auto& p : peaks)
    if (p.response == response && p.location == location) return &p;
  return nullptr;
}

ResponseMetrics ComputeResponseMetrics(const Crossing& c, const TimeHistory& h) {
  VBI_CHECK(c.responses != nullptr, "ComputeResponseMetrics needs a crossing with responses");
  // Locations as the recorder has them: gauges, then the model's sections.
  std::vector<ResponseSection> locs;
  for (std::size_t g = 0; g < c.gauge_names.size(); ++g) locs.push_back({c.gauge_names[g], c.gauge_stations[g]});
  for (const auto& s : c.responses->sections()) locs.push_back(s);
  const std::unique_ptr<GirderResponses> recovery = c.bridge->Responses(locs);
  VBI_CHECK(recovery != nullptr, "ComputeResponseMetrics: the structure recovers no section forces");
  const GirderResponses& rec = *recovery;
  const std::size_t ng = c.gauge_names.size();

  std::vector<Track> tr;
  auto add = [&](const std::string& resp, const std::string& loc, const std::string& stem,
                 int kind, std::size_t idx) {
    Track t{resp, loc, h.Find(stem), kind, idx};
    if (t.col < 0) throw SolverError("response channel " + stem + " missing from the run history");
    tr.push_back(t);
  };
  for (std::size_t i = 0; i < locs.size(); ++i) {
    const std::string& n = locs[i].name;
    const int ii = static_cast<int>(i);
    // (a support has no deflection, an end support no moment: nothing to amplify there)
    const bool support = i >= ng && (rec.at_interior_support(ii) || rec.at_deck_start(ii) || rec.at_deck_end(ii));
    if (!support) add("deflection", n, n + "_defl", 0, i);
    if (!(i >= ng && (rec.at_deck_start(ii) || rec.at_deck_end(ii))))
      add("moment", n, n + "_moment", 1, i);
    if (i < ng) {
      add("shear", n, n + "_shear", 3, i);
    } else if (rec.at_interior_support(ii)) {
      add("shear", n + " left", n + "_shear_left", 2, i);
      add("shear", n + " right", n + "_shear_right", 3, i);
    } else {
      add("shear", n, n + "_shear", rec.at_deck_end(ii) ? 2 : 3, i);
    }
    add("acceleration", n, n + "_accel", -1, i);
  }
  for (std::size_t k = 0; k < rec.support_names().size(); ++k) {
    const std::string& n = rec.support_names()[k];
    add("reaction", n, n + "_reaction", 4, k);
  }

  const Eigen::VectorXd Ps = c.vehicle->StaticTyreLoads();
  const double L = c.bridge->length();
  std::vector<PointForce> loads;
  GirderResponseValues sv;
  const int cf = h.layout.front_station;
  VBI_CHECK(cf >= 0, "history without the front station");
  for (int r = 0; r < h.nrows(); ++r) {
    const double front = h.at(r, cf);
    loads.clear();
    for (int i = 0; i < c.vehicle->ntyres(); ++i) {
      const double x = front - c.vehicle->tyres()[static_cast<std::size_t>(i)].point.x - c.bridge_start;
      if (contact::OnDeck(x, L)) loads.push_back({x, c.LoadFraction(i) * Ps(i)});
    }
    rec.Static(loads, sv);
    for (Track& t : tr) {
      const double d = h.at(r, t.col);
      t.dmax = std::max(t.dmax, d);
      t.dmin = std::min(t.dmin, d);
      double s = 0;
      switch (t.kind) {
        case 0: s = sv.deflection[t.index]; break;
        case 1: s = sv.moment[t.index]; break;
        case 2: s = sv.shear_left[t.index]; break;
        case 3: s = sv.shear_right[t.index]; break;
        case 4: s = sv.reaction[t.index]; break;
        default: s = 0;
      }
      t.smax = std::max(t.smax, s);
      t.smin = std::min(t.smin, s);
    }
  }
  ResponseMetrics m;
  for (const Track& t : tr) {
    ResponsePeak p{t.response, t.location, ResponseQuantity(t.response)};
    p.station = t.kind == 4 ? rec.support_stations()[t.index] : locs[t.index].station;
    p.dynamic_max = t.dmax;
    p.dynamic_min = t.dmin;
    p.static_max = t.kind < 0 ? 0.0 : t.smax;
    p.static_min = t.kind < 0 ? 0.0 : t.smin;
    if (h.nrows() == 0) {
      p.peak_dynamic = p.peak_static = p.daf = kNaN;
      p.dynamic_max = p.dynamic_min = p.static_max = p.static_min = kNaN;
    } else if (t.kind < 0) {
      p.peak_dynamic = std::abs(t.dmin) > std::abs(t.dmax) ? t.dmin : t.dmax;
      p.peak_static = 0;
      p.daf = kNaN;
    } else {
      const double sign = std::abs(t.smin) > std::abs(t.smax) ? -1.0 : 1.0;
      p.peak_static = sign > 0 ? t.smax : t.smin;
      p.peak_dynamic = sign > 0 ? t.dmax : t.dmin;
      p.daf = p.peak_static != 0 ? p.peak_dynamic / p.peak_static : kNaN;
    }
    m.peaks.push_back(p);
  }
  return m;
}

}  // namespace vbi
