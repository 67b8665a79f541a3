// class_equations_support.hpp — helpers shared by the class{1..5}_equations tests: the random
// draws, exact unit constants, the file-data structures of one suspension corner, and
// look-ups into an assembled VehicleModel, and the comparisons and checks the class tests
// share. Header-only; every tolerance is the caller's.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/bridge/fe_girder.hpp"
#include "vbi/core/config.hpp"
#include "vbi/core/units.hpp"
#include "vbi/coupling/crossing.hpp"
#include "vbi/integrate/newmark_crossing.hpp"
#include "vbi/vehicle/vehicle_file.hpp"
#include "vbi/vehicle/vehicle_model.hpp"
#include "verification/support/crossing_setup.hpp"

namespace vbi::test {

// Exact unit definitions (NIST), independent of src/vbi/core/units.hpp.
inline constexpr double kIn = 0.0254, kFt = 0.3048, kLbm = 0.45359237;
inline constexpr double kG = 9.80665, kLbf = kLbm * kG;

// Uniform in [a, b) from the raw mt19937 stream (its output is fixed by the standard; the
// std:: distributions are not, so this keeps the draws the same on every library).
class Draw {
 public:
  explicit Draw(std::uint32_t seed) : gen_(seed) {}
  double operator()(double a, double b) { return a + (b - a) * ((gen_() + 0.5) / 4294967296.0); }
  bool Coin() { return gen_() & 1u; }

 private:
  std::mt19937 gen_;
};

// One suspension corner of the file, in the file's units.
struct CornerData {
  double ks_lbfin, kt_lbfin;
  int tyres_per_side;
  bool cs_is_ratio, ct_is_ratio;
  double cs, ct;  // percent of critical, or lbf*s/in
};

inline CornerData RandomCorner(Draw& d) {
  CornerData c;
  c.ks_lbfin = d(300.0, 8000.0);
  c.kt_lbfin = d(2000.0, 10000.0);
  c.tyres_per_side = d.Coin() ? 2 : 1;
  c.cs_is_ratio = d.Coin();
  c.ct_is_ratio = d.Coin();
  c.cs = c.cs_is_ratio ? d(1.0, 30.0) : d(2.0, 60.0);
  c.ct = c.ct_is_ratio ? d(0.5, 10.0) : d(0.5, 20.0);
  return c;
}

// A damping entry of the file: a percent of critical or lbf*s/in.
inline std::string Damping(bool ratio, double value) {
  return ratio ? fmt::format("{:.17g} %", value) : fmt::format("{:.17g} lbf*s/in", value);
}

inline std::string CornerToml(const CornerData& c) {
  return fmt::format(R"(suspension_stiffness = "{:.17g} lbf/in"
suspension_damping = "{}"
tyre_stiffness = "{:.17g} lbf/in"
tyres_per_side = {}
tyre_damping = "{}"
)",
                     c.ks_lbfin, Damping(c.cs_is_ratio, c.cs), c.kt_lbfin, c.tyres_per_side,
                     Damping(c.ct_is_ratio, c.ct));
}

// The damping coefficient [SI] of a file entry: a ratio (percent of critical of stiffness k
// on mass m) or lbf*s/in.
inline double Coefficient(bool ratio, double value, double k, double m) {
  return ratio ? value / 100 * 2 * std::sqrt(k * m) : value * kLbf / kIn;
}

// |a_ij − r_ij| <= tol · s_ij with s_ij = max(|r_ij|, √|r_ii r_jj|) for a square matrix (the
// natural scale of an entry of a symmetric semi-definite matrix); where that is zero, the
// largest entry of r sets the scale.
inline ::testing::AssertionResult MatrixNear(const Eigen::MatrixXd& a, const Eigen::MatrixXd& r,
                                             double tol) {
  if (a.rows() != r.rows() || a.cols() != r.cols())
    return ::testing::AssertionFailure() << "size " << a.rows() << "x" << a.cols() << " vs "
                                         << r.rows() << "x" << r.cols();
  const double big = r.cwiseAbs().maxCoeff();
  std::string bad;
  for (int i = 0; i < r.rows(); ++i)
    for (int j = 0; j < r.cols(); ++j) {
      double s = std::abs(r(i, j));
      if (r.rows() == r.cols()) s = std::max(s, std::sqrt(std::abs(r(i, i) * r(j, j))));
      if (s == 0) s = big;
      if (!(std::abs(a(i, j) - r(i, j)) <= tol * s))
        bad += fmt::format("  ({}, {}): ours {:.17g}, report {:.17g}\n", i, j, a(i, j), r(i, j));
    }
  if (bad.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "entries off by more than " << tol << ":\n" << bad;
}

inline int DofIndex(const VehicleModel& v, const std::string& name) {
  for (int k = 0; k < v.ndof(); ++k)
    if (v.dof_names()[static_cast<std::size_t>(k)] == name) return k;
  ADD_FAILURE() << "no coordinate " << name;
  return 0;
}

inline int TyreIndex(const VehicleModel& v, const std::string& name) {
  for (int i = 0; i < v.ntyres(); ++i)
    if (v.tyres()[static_cast<std::size_t>(i)].name == name) return i;
  ADD_FAILURE() << "no tyre " << name;
  return 0;
}

inline int LinkIndex(const VehicleModel& v, const std::string& name) {
  for (std::size_t l = 0; l < v.links().size(); ++l)
    if (v.links()[l].name == name) return static_cast<int>(l);
  ADD_FAILURE() << "no link " << name;
  return 0;
}

// Reads a vehicle from TOML text; `source` names it in error messages.
inline VehicleModel ReadVehicleToml(const std::string& toml, const std::string& source) {
  ConfigDocument doc = ConfigDocument::Parse(toml, source);
  VehicleModel v = ReadVehicle(doc.Root());
  doc.Finish();
  return v;
}

// ---------------------------------------------------------------------------------------------
// Comparisons of an assembled vehicle with a class test's ReportMatrices r (fields M, K, C, L,
// B, Kt, Ct, G, Db, Dc in the report's coordinates) through q_report = T u.

// Our M, K, C against the report's; `springs` names what K and C hold ("suspension", …).
template <class Report>
void CompareMassStiffnessDamping(const VehicleModel& v, const Report& r, const Eigen::MatrixXd& T,
                                 const std::string& springs, double tol) {
  EXPECT_TRUE(MatrixNear(v.M(), T.transpose() * r.M * T, tol)) << "M";
  EXPECT_TRUE(MatrixNear(v.K(), T.transpose() * r.K * T, tol)) << "K (" << springs << ")";
  EXPECT_TRUE(MatrixNear(v.C(), T.transpose() * r.C * T, tol)) << "C (" << springs << ")";
}

// Our suspension links' extension rows against the report's D − Y rows (row c of r.L is
// links[c]).
template <class Report, std::size_t N>
void CompareLinkRows(const VehicleModel& v, const Report& r, const Eigen::MatrixXd& T,
                     const char* const (&links)[N], double tol) {
  for (std::size_t c = 0; c < N; ++c) {
    const int l = LinkIndex(v, links[c]);
    EXPECT_TRUE(MatrixNear(v.LinkRows().row(l), r.L.row(static_cast<Eigen::Index>(c)) * T, tol))
        << links[c];
  }
}

// Our fifth wheel: its ends are the report's D_b (on the tractor) and D_c (on the trailer),
// its extension D_b − D_c.
template <class Report>
void CompareHitchRows(const VehicleModel& v, const Report& r, const Eigen::MatrixXd& T, double tol) {
  const Link& hitch = v.links()[static_cast<std::size_t>(LinkIndex(v, "fifth_wheel"))];
  EXPECT_TRUE(MatrixNear(v.PointRow(hitch.a), r.Db * T, tol)) << "kingpin on the tractor";
  EXPECT_TRUE(MatrixNear(v.PointRow(hitch.b), r.Dc * T, tol)) << "kingpin on the trailer";
  EXPECT_TRUE(MatrixNear(v.LinkRows().row(LinkIndex(v, "fifth_wheel")), (r.Db - r.Dc) * T, tol));
}

// Tyres: rows of B are the report's tyre points (row i of r.B is tyres[i]); Bᵀ diag(kt) B,
// Bᵀ diag(ct) B and Bᵀ diag(kt) are the tyre terms and the road input of the equations.
template <class Report, std::size_t N>
void CompareTyreTerms(const VehicleModel& v, const Report& r, const Eigen::MatrixXd& T,
                      const char* const (&tyres)[N], double tol) {
  const int n = static_cast<int>(N);
  Eigen::MatrixXd B(n, v.ndof());
  Eigen::VectorXd kt(n), ct(n);
  for (int i = 0; i < n; ++i) {
    const int k = TyreIndex(v, tyres[i]);
    B.row(i) = v.B().row(k);
    kt[i] = v.tyres()[static_cast<std::size_t>(k)].stiffness;
    ct[i] = v.tyres()[static_cast<std::size_t>(k)].damping;
  }
  EXPECT_TRUE(MatrixNear(B, r.B * T, tol)) << "tyre points";
  EXPECT_TRUE(MatrixNear(B.transpose() * kt.asDiagonal() * B, T.transpose() * r.Kt * T, tol)) << "Kt";
  EXPECT_TRUE(MatrixNear(B.transpose() * ct.asDiagonal() * B, T.transpose() * r.Ct * T, tol)) << "Ct";
  EXPECT_TRUE(MatrixNear(B.transpose() * kt.asDiagonal(), T.transpose() * r.G, tol)) << "G";
}

// ---------------------------------------------------------------------------------------------
// Checks of random vehicles and of the shipped templates.

// For each geometry in turn, `draws` vehicles make(draw, g): `ndof` natural frequencies, each
// finite and positive.
template <class Geometry, class Make>
void CheckNaturalFrequencies(Draw& draw, std::initializer_list<Geometry> geometries, int draws,
                             int ndof, Make make) {
  for (Geometry g : geometries) {
    for (int n = 0; n < draws; ++n) {
      const VehicleModel v = make(draw, g);
      const Eigen::VectorXd f = v.NaturalFrequenciesHz();
      ASSERT_EQ(f.size(), ndof);
      for (int i = 0; i < f.size(); ++i) {
        EXPECT_TRUE(std::isfinite(f(i))) << "geometry " << static_cast<int>(g) << " draw " << n;
        EXPECT_GT(f(i), 0.0) << "geometry " << static_cast<int>(g) << " draw " << n << " mode " << i;
      }
    }
  }
}

// The wheel loads [N] of a vehicle file, read back from the file: per [[axle]] right then
// left, then per [[tandem]] each of its two axles right then left. Tyre names are the axle's
// name + "R"/"L".
inline std::vector<std::pair<std::string, double>> FileWheelLoads(const std::string& path) {
  ConfigDocument doc = ConfigDocument::Load(path);
  std::vector<std::pair<std::string, double>> file;  // tyre name, load [N]
  for (const ConfigTable& a : doc.Root().Tables("axle")) {
    const std::string n = a.String("name");
    file.push_back({n + "R", a.Quantity("static_load_right", dim::kForce)});
    file.push_back({n + "L", a.Quantity("static_load_left", dim::kForce)});
  }
  for (const ConfigTable& t : doc.Root().Tables("tandem")) {
    const std::vector<std::string> n = t.StringArray("axles");
    const std::vector<double> r = t.QuantityArray("static_loads_right", dim::kForce);
    const std::vector<double> l = t.QuantityArray("static_loads_left", dim::kForce);
    for (std::size_t k = 0; k < 2; ++k) {
      file.push_back({n[k] + "R", r[k]});
      file.push_back({n[k] + "L", l[k]});
    }
  }
  return file;
}

// Each tyre's static load is the file's (to static_tol relative); returns the largest
// |P_solved / P_file − 1| of the stiffness-solved loads P = −kt·(B q_sag).
inline double WorstSolvedSplit(const VehicleModel& v,
                               const std::vector<std::pair<std::string, double>>& file,
                               double static_tol) {
  double worst = 0;
  for (const auto& [name, w] : file) {
    const int k = TyreIndex(v, name);
    const Tyre& t = v.tyres()[static_cast<std::size_t>(k)];
    EXPECT_NEAR(t.static_load, w, static_tol * w) << name;
    worst = std::max(worst, std::abs(-t.stiffness * v.B().row(k).dot(v.static_sag()) / w - 1));
  }
  return worst;
}

// Frequencies > 0, and a 1-s run at 30 mph on a flat road (the bridge never reached) keeps
// every tyre force at its static value to flat_tol relative.
inline void CheckStandsStillOnAFlatRoad(const VehicleModel& v, double flat_tol) {
  const Eigen::VectorXd f = v.NaturalFrequenciesHz();
  for (int i = 0; i < f.size(); ++i) EXPECT_GT(f(i), 0.0) << "mode " << i;

  const BridgeSpec spec = LoadBridgeFile(VBI_SOURCE_DIR "/bridges/brushy_creek.toml");
  const FeGirder bridge(spec);
  const FlatRoad road;
  const double speed = 30.0 * unit::kMph, duration = 1.0;
  const double bridge_start = 2.0 * speed * duration + 100.0;  // never reached
  const Crossing c = BaseCrossing(v, bridge, road, speed, bridge_start, duration);
  NewmarkOptions o;
  o.dt = 5e-4;
  const TimeHistory h = RunNewmark(c, o, nullptr);
  double drift = 0;
  for (int i = 0; i < v.ntyres(); ++i) {
    const Tyre& t = v.tyres()[static_cast<std::size_t>(i)];
    const int col = h.layout.tyre_force.at(static_cast<std::size_t>(i));
    const double ps = t.static_load;
    for (int row = 0; row < h.nrows(); ++row) drift = std::max(drift, std::abs(h.at(row, col) / ps - 1));
  }
  EXPECT_LT(drift, flat_tol);
}

}  // namespace vbi::test
