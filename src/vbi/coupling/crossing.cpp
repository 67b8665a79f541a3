#include "vbi/coupling/crossing.hpp"

#include <cmath>

#include <fmt/format.h>

#include "vbi/core/error.hpp"
#include "vbi/core/units.hpp"
#include "vbi/coupling/tyre_contact.hpp"

namespace vbi {

Coupling ParseCoupling(const std::string& s) {
  if (s == "coupled") return Coupling::kCoupled;
  if (s == "one-way") return Coupling::kOneWay;
  if (s == "forces-only") return Coupling::kForcesOnly;
  throw InputError(fmt::format("coupling \"{}\": must be coupled, one-way or forces-only", s));
}

std::string ToString(Coupling c) {
  switch (c) {
    case Coupling::kCoupled: return "coupled";
    case Coupling::kOneWay: return "one-way";
    case Coupling::kForcesOnly: return "forces-only";
  }
  return "?";
}

double Crossing::TyreStation(int i, double t) const {
  return front_start + speed * t - vehicle->tyres()[static_cast<std::size_t>(i)].point.x;
}

const RoadProfile& Crossing::PathOf(int i) const {
  return vehicle->tyres()[static_cast<std::size_t>(i)].path == "left" ? *left : *right;
}

void Crossing::Validate() const {
  VBI_CHECK(vehicle && bridge && left && right, "crossing is incomplete");
  if (!(speed > 0) || !std::isfinite(speed))
    throw InputError(fmt::format("speed {} m/s: must be > 0", speed));
  if (!(duration > 0)) throw InputError("duration: must be > 0");
  for (int i = 0; i < vehicle->ntyres() && bridge->length() > 0; ++i)
    if (TyreStation(i, 0.0) > bridge_start)
      throw InputError(fmt::format(
          "tyre {} starts on the deck (station {:.2f} ft > deck start {:.2f} ft): start the "
          "vehicle on the approach", vehicle->tyres()[static_cast<std::size_t>(i)].name,
          TyreStation(i, 0.0) / unit::kFoot, bridge_start / unit::kFoot));
  if (!(load_fraction > 0 && load_fraction <= 1))
    throw InputError(fmt::format("girder load fraction {}: must be in (0, 1]", load_fraction));
  if (!tyre_load_fraction.empty() && tyre_load_fraction.size() != static_cast<std::size_t>(vehicle->ntyres()))
    throw InputError(fmt::format("{} tyre load fractions for {} tyres", tyre_load_fraction.size(), vehicle->ntyres()));
  for (double a : tyre_load_fraction)
    if (!(a > 0 && a <= 1)) throw InputError(fmt::format("tyre load fraction {}: must be in (0, 1]", a));
  for (double g : gauge_stations)
    if (g < 0 || g > bridge->length())
      throw InputError(fmt::format("gauge station {:.2f} ft is off the deck (0 to {:.2f} ft)",
                                   g / unit::kFoot, bridge->length() / unit::kFoot));
}

double Crossing::TyreOffset(int i) const {
  return lateral_offset + vehicle->tyres()[static_cast<std::size_t>(i)].point.y;
}

std::pair<double, double> Crossing::RolledStations() const {
  double first = 0.0, last = 0.0;  // tyre stations behind the first axle: min and max
  for (int i = 0; i < vehicle->ntyres(); ++i) {
    const double x = vehicle->tyres()[static_cast<std::size_t>(i)].point.x;
    if (i == 0 || x < first) first = x;
    if (i == 0 || x > last) last = x;
  }
  return {front_start - last, front_start + speed * duration - first};
}

InitialVehicleState InitialState(const Crossing& c) {
  const VehicleModel& v = *c.vehicle;
  const int nt = v.ntyres();
  InitialVehicleState s{Eigen::VectorXd::Zero(v.ndof()), v.StaticTyreLoads()};
  Eigen::VectorXd z0(nt), kt(nt);
  for (int i = 0; i < nt; ++i) {
    double slope = 0.0;
    c.PathOf(i).Evaluate(c.TyreStation(i, 0.0), z0(i), slope);
    kt(i) = v.tyres()[static_cast<std::size_t>(i)].stiffness;
  }
  if ((z0.array() == 0.0).all()) return s;  // level: the static position itself, bit for bit
  const Eigen::MatrixXd& B = v.B();
  const Eigen::MatrixXd Kg = v.K() + B.transpose() * kt.asDiagonal() * B;
  const Eigen::LLT<Eigen::MatrixXd> llt(Kg);
  if (llt.info() != Eigen::Success)
    throw SolverError("vehicle: stiffness on its tyres is not positive definite (initial state)");
  s.u = llt.solve(B.transpose() * kt.cwiseProduct(z0));
  s.P += kt.cwiseProduct(z0 - B * s.u);
  return s;
}

CrossingRecorder::CrossingRecorder(const Crossing& c) : c_(c) {
  HistoryLayout& lay = h_.layout;
  lay.time = h_.Add("t", OutQty::kTime);
  lay.front_station = h_.Add("front_station", OutQty::kStation);
  for (const auto& t : c.vehicle->tyres()) lay.tyre_force.push_back(h_.Add("W" + t.name + "_force", OutQty::kForce));
  for (const auto& g : c.gauge_names) lay.gauge_deflection.push_back(h_.Add(g + "_defl", OutQty::kDisplacement));
  for (const auto& l : c.vehicle->links())  // axle–frame: + = extension
    lay.link_extension.push_back(h_.Add("S" + l.name + "_" + l.kind, OutQty::kDisplacement));
  // Nonlinear link laws: force (+ = pulls the link together) and state; non-uniform wheels.
  for (const auto& law : c.vehicle->link_laws()) {
    const std::string& ln = c.vehicle->links()[static_cast<std::size_t>(law.link)].name;
    lay.law_force.push_back(h_.Add("S" + ln + "_" + std::string(law.law->channel()), OutQty::kForce));
    // coulomb: 0 stick, ±1 slip direction; leaf: ±1 branch; a bump stop has none
    lay.law_state.push_back(law.law->has_state() ? h_.Add("S" + ln + "_slip", OutQty::kNone) : -1);
  }
  for (const auto& t : c.vehicle->tyres())
    lay.wheel_nonuniformity.push_back(
        t.nonuniformity.amplitude != 0 ? h_.Add("W" + t.name + "_nonuniformity", OutQty::kForce) : -1);
  // Gauge instruments: readings after the channels above, so that none of them moves.
  VBI_CHECK(c.gauge_instruments.empty() || c.gauge_instruments.size() == c.gauge_names.size(),
            "recorder: one instrument entry per gauge");
  lay.gauge_reading.assign(c.gauge_names.size(), -1);
  for (std::size_t g = 0; g < c.gauge_instruments.size(); ++g)
    if (c.gauge_instruments[g]) {
      lay.gauge_reading[g] = h_.Add(c.gauge_names[g] + "_reading", OutQty::kDisplacement);
      instrument_gauge_.push_back(g);
      instruments_.emplace_back(*c.gauge_instruments[g]);
    }
  // Responses (after everything else).
  resp_ = c.responses;
  if (resp_) {
    lay.first_response = h_.ncols();
    std::vector<ResponseSection> gs;
    for (std::size_t g = 0; g < c.gauge_names.size(); ++g) gs.push_back({c.gauge_names[g], c.gauge_stations[g]});
    for (const auto& sec : resp_->sections()) gs.push_back(sec);  // gauges, then sections
    gauge_resp_ = c.bridge->Responses(gs);
    VBI_CHECK(gauge_resp_ != nullptr, "recorder: responses asked of a structure without them");
    for (const auto& g : c.gauge_names) {
      h_.Add(g + "_moment", OutQty::kMoment);
      h_.Add(g + "_shear", OutQty::kLargeForce);
      h_.Add(g + "_accel", OutQty::kAcceleration);
    }
    for (int i = 0; i < static_cast<int>(resp_->sections().size()); ++i) {
      const std::string& n = resp_->sections()[static_cast<std::size_t>(i)].name;
      h_.Add(n + "_defl", OutQty::kDisplacement);
      h_.Add(n + "_moment", OutQty::kMoment);
      if (resp_->at_interior_support(i)) {
        h_.Add(n + "_shear_left", OutQty::kLargeForce);
        h_.Add(n + "_shear_right", OutQty::kLargeForce);
      } else {
        h_.Add(n + "_shear", OutQty::kLargeForce);
      }
      h_.Add(n + "_accel", OutQty::kAcceleration);
    }
    for (const auto& n : resp_->support_names()) h_.Add(n + "_reaction", OutQty::kLargeForce);
    Ps_ = c.vehicle->StaticTyreLoads();
  }
  defl_.resize(c.gauge_stations.size());
  gauge_rows_.resize(c.gauge_stations.size());
  for (std::size_t g = 0; g < c.gauge_stations.size(); ++g)
    c.bridge->Shape(c.gauge_stations[g], 0.0, gauge_rows_[g]);
}

void CrossingRecorder::Record(double t, const Eigen::VectorXd& P, const Eigen::VectorXd& u,
                              const Eigen::VectorXd& w, const Eigen::VectorXd& law_forces,
                              const Eigen::VectorXd& law_states, const Eigen::VectorXd& wheel_forces,
                              const Eigen::VectorXd& wdot, const Eigen::VectorXd& wddot) {
  auto& d = h_.data;
  d.push_back(t);
  d.push_back(c_.front_start + c_.speed * t);
  for (int i = 0; i < P.size(); ++i) d.push_back(P(i));
  for (std::size_t g = 0; g < gauge_rows_.size(); ++g) {
    const ShapeRow& row = gauge_rows_[g];
    double defl = 0;
    for (int k = 0; k < row.size(); ++k) defl += row.N(k) * w(row.idx(k));
    defl_[g] = defl;
    d.push_back(defl);
  }
  const Eigen::MatrixXd& L = c_.vehicle->LinkRows();
  for (int l = 0; l < L.rows(); ++l) d.push_back(L.row(l).dot(u));
  const auto& laws = c_.vehicle->link_laws();
  VBI_CHECK(law_forces.size() == static_cast<Eigen::Index>(laws.size()) &&
                law_states.size() == law_forces.size(),
            "recorder: one force and state per link law");
  for (std::size_t j = 0; j < laws.size(); ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    d.push_back(law_forces(jj));
    if (laws[j].law->has_state()) d.push_back(law_states(jj));
  }
  const auto& tyres = c_.vehicle->tyres();
  for (std::size_t i = 0; i < tyres.size(); ++i)
    if (tyres[i].nonuniformity.amplitude != 0) {
      VBI_CHECK(wheel_forces.size() == static_cast<Eigen::Index>(tyres.size()), "recorder: wheel forces");
      d.push_back(wheel_forces(static_cast<Eigen::Index>(i)));
    }
  // Gauge readings: the first row starts each instrument at rest at its static reading.
  const bool first = rows_++ == 0;
  for (std::size_t j = 0; j < instruments_.size(); ++j) {
    const double wg = defl_[instrument_gauge_[j]];
    const double y = first ? instruments_[j].Start(wg) : instruments_[j].Advance(t - t_prev_, wg);
    d.push_back(y);
  }
  t_prev_ = t;
  if (!resp_) return;
  // The forces the girder carries now (as the integrators load it).
  VBI_CHECK(wdot.size() == w.size() && wddot.size() == w.size(),
            "recorder: responses need the girder velocity and acceleration");
  loads_.clear();
  const double deck = c_.bridge->length();
  for (int i = 0; i < P.size(); ++i) {
    const double x = c_.TyreStation(i, t) - c_.bridge_start;
    if (!contact::OnDeck(x, deck)) continue;
    loads_.push_back({x, c_.LoadFraction(i) * contact::GirderForce(c_.coupling, P(i), Ps_(i))});
  }
  gauge_resp_->Dynamic(w, wdot, wddot, loads_, svals_);
  const std::size_t ng = c_.gauge_names.size();
  for (std::size_t g = 0; g < ng; ++g) {
    d.push_back(svals_.moment[g]);
    d.push_back(svals_.shear_right[g]);
    d.push_back(svals_.acceleration[g]);
  }
  for (int i = static_cast<int>(ng); i < static_cast<int>(svals_.moment.size()); ++i) {
    const auto iu = static_cast<std::size_t>(i);
    d.push_back(svals_.deflection[iu]);
    d.push_back(svals_.moment[iu]);
    if (gauge_resp_->at_interior_support(i)) {
      d.push_back(svals_.shear_left[iu]);
      d.push_back(svals_.shear_right[iu]);
    } else {
      d.push_back(gauge_resp_->at_deck_end(i) ? svals_.shear_left[iu] : svals_.shear_right[iu]);
    }
    d.push_back(svals_.acceleration[iu]);
  }
  for (double R : svals_.reaction) d.push_back(R);
}

}  // namespace vbi
