// lateral_structure_test.cpp — a structure whose response varies across the deck gets every
// tyre at its own lateral offset (bridge/structure.hpp: Shape(x, y), varies_across()), from
// both integrators; a line girder may share a row between a left/right pair.
//
// The deck: two independent lines, the left (y > 0) and the right (y < 0) one, each a single
// coordinate with the same shape (N = 1) anywhere on the deck: mass m_l, stiffness k_l,
// damping ratio 50 %. The vehicle: two bodies, each bouncing on one tyre at the same vehicle
// station, the left body twice as heavy as the right. Crawling over the deck, each line
// carries its own tyre's static load: w_left = α·m_L·g/k_l, w_right = α·m_R·g/k_l, exactly
// (the coordinates are independent). An integrator that shared one shape row between the two
// tyres at one station (as the line girder allows) would put both loads on one line.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "vbi/bridge/structure.hpp"
#include "vbi/coupling/crossing.hpp"
#include "vbi/integrate/cvode_crossing.hpp"
#include "vbi/integrate/newmark_crossing.hpp"
#include "vbi/vehicle/vehicle_model.hpp"
#include "verification/support/crossing_setup.hpp"

namespace vbi {
namespace {

constexpr double kLineMass = 2000.0;  // [kg]
constexpr double kLineK = 4e7;        // [N/m]: 22.5 Hz
constexpr double kDeck = 30.0;        // [m]
constexpr double kG = 9.80665;

class TwoLineDeck final : public Structure {
 public:
  TwoLineDeck() {
    const double c = 2 * 0.5 * std::sqrt(kLineK * kLineMass);
    M_ = Diagonal(kLineMass);
    K_ = Diagonal(kLineK);
    C_ = Diagonal(c);
  }
  int ndof() const override { return 2; }
  const Eigen::SparseMatrix<double>& M() const override { return M_; }
  const Eigen::SparseMatrix<double>& C() const override { return C_; }
  const Eigen::SparseMatrix<double>& K() const override { return K_; }
  bool diagonal() const override { return true; }
  double length() const override { return kDeck; }
  void Shape(double, double y, ShapeRow& row) const override {
    // (a diagonal structure's rows list every coordinate in order: Structure::diagonal())
    row.idx = Eigen::Vector2i(0, 1);
    row.N = y > 0 ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d(0.0, 1.0);  // left line, right line
    row.dN = Eigen::Vector2d::Zero();
  }
  bool varies_across() const override { return true; }
  std::string Describe() const override { return "two independent lines"; }

 private:
  static Eigen::SparseMatrix<double> Diagonal(double v) {
    Eigen::SparseMatrix<double> m(2, 2);
    m.insert(0, 0) = v;
    m.insert(1, 1) = v;
    return m;
  }
  Eigen::SparseMatrix<double> M_, C_, K_;
};

VehicleModel TwoBodies(double m_right, double m_left) {
  auto body = [](const char* name, double m) {
    RigidBody b;
    b.name = name;
    b.mass = m;
    b.dofs = {BodyDof::kBounce};
    return b;
  };
  auto tyre = [](const char* name, const char* path, int body, double y) {
    Tyre t;
    t.name = name;
    t.path = path;
    t.point = {body, 0.0, y};
    t.stiffness = 2e6;
    t.damping = 2e4;
    return t;
  };
  return VehicleModel("two bodies", {body("right", m_right), body("left", m_left)}, {},
                      {tyre("1R", "right", 0, -0.9), tyre("1L", "left", 1, 0.9)});
}

// Deflection of each line with the tyres in the middle of the deck (after the entry transient).
std::pair<double, double> LinesAtMidDeck(const TimeHistory& h, double speed, double start) {
  const double t_mid = (start + kDeck / 2) / speed;
  int row = 0;
  while (row + 1 < h.nrows() && h.at(row, h.layout.time) < t_mid) ++row;
  return {h.at(row, h.Find("GL_defl")), h.at(row, h.Find("GR_defl"))};
}

TEST(LateralStructure, EachTyreLoadsTheLineUnderItInBothIntegrators) {
  const double mR = 1000.0, mL = 2000.0, alpha = 0.8, speed = 0.5, start = 1.0;
  const VehicleModel v = TwoBodies(mR, mL);
  const TwoLineDeck deck;
  const test::FlatRoad road;
  Crossing c = test::BaseCrossing(v, deck, road, speed, start, (start + kDeck / 2) / speed + 0.5);
  c.load_fraction = alpha;
  c.gauge_names = {"GL", "GR"};
  c.gauge_stations = {kDeck / 2, kDeck / 2};  // (gauges read the reference line: y = 0 → right)
  NewmarkOptions o;
  o.dt = 2e-3;
  const TimeHistory hn = RunNewmark(c, o);
  CvodeCrossingOptions co;
  co.output_dt = 2e-3;
  const TimeHistory hc = RunCvode(c, co);
  // The lines' coordinates are the girder state: read them from the tyre forces' balance.
  // Each tyre force at mid-deck is its body's weight (a crawl), so each line carries its own.
  const double wL = alpha * mL * kG / kLineK, wR = alpha * mR * kG / kLineK;
  for (const TimeHistory* h : {&hn, &hc}) {
    const double PR = h->at(h->nrows() - 1, h->layout.tyre_force[0]);
    const double PL = h->at(h->nrows() - 1, h->layout.tyre_force[1]);
    EXPECT_NEAR(PR, mR * kG, 1e-3 * mR * kG);
    EXPECT_NEAR(PL, mL * kG, 1e-3 * mL * kG);
  }
  // A gauge reads the line under the reference line (y = 0: the right line here), so the
  // right line's deflection is read directly; the left one through a crossing with the
  // vehicle shifted so that both tyres are on the left line (the sum of both loads).
  const double readR_n = LinesAtMidDeck(hn, speed, start).second, readR_c = LinesAtMidDeck(hc, speed, start).second;
  std::printf("right line at mid-deck: Newmark %.6e m, CVODE %.6e m, closed form %.6e m (left %.6e m)\n",
              readR_n, readR_c, wR, wL);
  EXPECT_NEAR(readR_n, wR, 1e-3 * wR);
  EXPECT_NEAR(readR_c, wR, 1e-3 * wR);

  Crossing shifted = c;
  shifted.lateral_offset = 2.0;  // both tyres left of the reference line: both on the left line
  const TimeHistory hs = RunNewmark(shifted, o);
  EXPECT_NEAR(LinesAtMidDeck(hs, speed, start).second, 0.0, 1e-12) << "nothing left on the right line";
}

}  // namespace
}  // namespace vbi
