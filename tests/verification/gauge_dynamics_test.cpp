// gauge_dynamics_test.cpp — the deflection gauge as an instrument (GaugeInstrument in the
// crossing recorder) against its transfer function and an independent integration.
//
// The gauge reading y of the girder deflection w obeys (bridge_spec.hpp, GaugeInstrumentSpec)
//     τ v̇ + v = G w,   ÿ + 2ζω ẏ + ω² y = ω² v        (either stage optional)
// The recorder advances it exactly for a deflection linear between recorded rows. Checks:
//   - a step: 1 − e^{−t/τ} (first order) and the underdamped second-order step response;
//   - a sine in steady state: amplitude G/√(1+(ωτ)²), phase −atan(ωτ); |H(iΩ)| and arg H of
//     the second-order stage;
//   - lag and second-order stage in series on an irregularly sampled multi-sine, against a
//     fine RK4 integration of the 3-state ODE with the same linear-between-rows input;
//   - real crossings (Newmark and CVODE): the reading column against the same RK4 applied
//     offline to the deflection column, the first reading 0, and every other column unchanged.
// The synthetic deflections are fed through CrossingRecorder::Record directly: a one-element
// girder with the gauge at mid-span and a one-tyre "vehicle"; w is a multiple of the gauge's
// own shape-function row, so the gauge sees exactly the deflection asked for.
// The closed forms are written out here (a step response and |H| are one line each).
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/bridge/fe_girder.hpp"
#include "vbi/core/units.hpp"
#include "vbi/coupling/crossing.hpp"
#include "vbi/integrate/cvode_crossing.hpp"
#include "vbi/integrate/newmark_crossing.hpp"
#include "vbi/vehicle/vehicle_model.hpp"
#include "verification/support/crossing_setup.hpp"

namespace vbi {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kL = 10.0;  // span of the test girder [m]

// The step is a ramp over kRampWidth [s] (the recorder's input is linear between rows): its
// response differs from the ideal step's by at most G·(ramp width)·max|ẏ_step| ≤ G·ε/τ
// (first order) or G·ε·ω (second order: max|ẏ| of the unit step response is < ω).
constexpr double kRampWidth = 1e-9;
// The exact discretisation is exact up to round-off in the 5×5 matrix exponential and the
// accumulation over thousands of rows: relative 1e-12 per row, 1e-9 after 10⁴ rows.
constexpr double kRoundOff = 1e-9;

BridgeSpec TinySpan() {
  BridgeSpec s;
  s.name = "tiny";
  s.spans = {{kL, 1e9, 1000.0, 2}};
  s.damping_ratio = 0.02;
  return s;
}

VehicleModel OneTyre(double mass = 2000.0) {
  RigidBody b;
  b.name = "mass";
  b.mass = mass;
  b.dofs = {BodyDof::kBounce};
  Tyre t;
  t.name = "1";
  t.path = "right";
  t.point = {0, 0.0, 0.0};
  t.stiffness = 1e6;
  t.damping = 2e3;
  return VehicleModel("one tyre", {b}, {}, {t});
}

GaugeInstrumentSpec Lag(double gain, double tau) {
  GaugeInstrumentSpec s;
  s.gain = gain;
  s.time_constant = tau;
  return s;
}
GaugeInstrumentSpec SecondOrder(double gain, double fn, double zeta, double tau = 0.0) {
  GaugeInstrumentSpec s;
  s.gain = gain;
  s.time_constant = tau;
  s.natural_frequency = fn;
  s.damping_ratio = zeta;
  return s;
}

// H(iΩ) of the instrument: G / (1 + iΩτ) × ω² / (ω² − Ω² + 2iζωΩ).
std::complex<double> H(const GaugeInstrumentSpec& s, double Omega) {
  using C = std::complex<double>;
  C h = s.gain / C(1.0, Omega * s.time_constant);
  if (s.has_second_order()) {
    const double om = 2 * kPi * s.natural_frequency;
    h *= om * om / C(om * om - Omega * Omega, 2 * s.damping_ratio * om * Omega);
  }
  return h;
}

// Feeds a deflection history through a recorder (times t, deflections w [in]) with one gauge
// carrying `spec`; returns the recorded history.
struct Synthetic {
  FeGirder girder{TinySpan()};
  VehicleModel vehicle = OneTyre();
  test::FlatRoad road;
  Crossing c;
  Eigen::VectorXd shape;  // w = a · shape gives the gauge a deflection a·|N|² ...
  double shape_defl = 0;  // ... = a · shape_defl [m]

  explicit Synthetic(const std::optional<GaugeInstrumentSpec>& spec) {
    c = test::BaseCrossing(vehicle, girder, road, 10.0, 0.0, 1.0);
    c.gauge_names = {"G"};
    c.gauge_stations = {kL / 2};
    c.gauge_instruments = {spec};
    ShapeRow row;
    girder.Shape(kL / 2, 0.0, row);
    shape = Eigen::VectorXd::Zero(girder.ndof());
    for (int k = 0; k < row.size(); ++k) shape(row.idx(k)) += row.N(k);
    for (int k = 0; k < row.size(); ++k) shape_defl += row.N(k) * shape(row.idx(k));
  }
  TimeHistory Run(const std::vector<double>& t, const std::function<double(double)>& w_in) {
    CrossingRecorder rec(c);
    const Eigen::VectorXd P = Eigen::VectorXd::Zero(1), u = Eigen::VectorXd::Zero(vehicle.ndof());
    for (double ti : t) rec.Record(ti, P, u, shape * (w_in(ti) * unit::kInch / shape_defl));
    TimeHistory h = rec.Take();
    // The test's signals are in inches: its deflection and reading channels too.
    for (int r = 0; r < h.nrows(); ++r)
      for (int k = 0; k < h.ncols(); ++k)
        if (h.channels[static_cast<std::size_t>(k)].quantity == OutQty::kDisplacement) h.at(r, k) /= unit::kInch;
    return h;
  }
};

std::vector<double> Uniform(double h, int n, double first = 0.0) {
  std::vector<double> t;
  if (first > 0) t.push_back(0.0);
  for (int k = 0; k < n; ++k) t.push_back(first + k * h);
  return t;
}

// Steady-state amplitude and phase of column `col` against sin(Ω t) over whole periods from
// row `from` (rows uniform, an integer number of rows per period): discrete orthogonality.
std::pair<double, double> Fundamental(const TimeHistory& h, int col, int from, double Omega) {
  double a = 0, b = 0;
  const int n = h.nrows() - from;
  for (int r = from; r < h.nrows(); ++r) {
    const double t = h.at(r, 0), y = h.at(r, col);
    a += y * std::sin(Omega * t);
    b += y * std::cos(Omega * t);
  }
  a *= 2.0 / n;
  b *= 2.0 / n;
  return {std::hypot(a, b), std::atan2(b, a)};
}

// Independent reference: classical RK4 on z = [v, y, ẏ] (unused stages carried along but
// ignored), `sub` substeps per interval, the input linear between the given samples.
std::vector<double> Rk4Reading(const GaugeInstrumentSpec& s, const std::vector<double>& t,
                               const std::vector<double>& w, int sub) {
  const double G = s.gain, tau = s.time_constant;
  const double om = 2 * kPi * s.natural_frequency, ze = s.damping_ratio;
  auto f = [&](double u, const std::array<double, 3>& z) {
    const double v = s.has_lag() ? z[0] : G * u;
    return std::array<double, 3>{s.has_lag() ? (G * u - z[0]) / tau : 0.0, z[2],
                                 om * om * (v - z[1]) - 2 * ze * om * z[2]};
  };
  std::array<double, 3> z{G * w[0], G * w[0], 0.0};
  auto out = [&] { return s.has_second_order() ? z[1] : (s.has_lag() ? z[0] : G * w.back()); };
  std::vector<double> y{out()};
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double h = (t[k] - t[k - 1]) / sub;
    auto u = [&](double tt) { return w[k - 1] + (w[k] - w[k - 1]) * (tt - t[k - 1]) / (t[k] - t[k - 1]); };
    for (int j = 0; j < sub; ++j) {
      const double t0 = t[k - 1] + j * h;
      auto add = [](std::array<double, 3> a, const std::array<double, 3>& b, double c) {
        for (int i = 0; i < 3; ++i) a[i] += c * b[i];
        return a;
      };
      const auto k1 = f(u(t0), z);
      const auto k2 = f(u(t0 + h / 2), add(z, k1, h / 2));
      const auto k3 = f(u(t0 + h / 2), add(z, k2, h / 2));
      const auto k4 = f(u(t0 + h), add(z, k3, h));
      for (int i = 0; i < 3; ++i) z[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    y.push_back(out());
  }
  return y;
}

TEST(gauge_dynamics, IdealGaugesAddNoColumnAndInstrumentsComeLast) {
  Synthetic ideal(std::nullopt);
  ideal.c.gauge_instruments.clear();
  const TimeHistory a = ideal.Run({0.0, 1e-3}, [](double t) { return t; });
  EXPECT_EQ(a.Find("G_reading"), -1);
  EXPECT_EQ(CrossingRecorder(ideal.c).layout().gauge_reading, std::vector<int>{-1});

  Synthetic with(Lag(0.97, 5e-3));
  const TimeHistory b = with.Run({0.0, 1e-3}, [](double t) { return t; });
  ASSERT_EQ(b.ncols(), a.ncols() + 1);
  for (int k = 0; k < a.ncols(); ++k) EXPECT_EQ(a.channels[k], b.channels[k]);
  EXPECT_EQ(b.channels.back(), (Channel{"G_reading", OutQty::kDisplacement}));
  EXPECT_EQ(CrossingRecorder(with.c).layout().gauge_reading, std::vector<int>{a.ncols()});
  EXPECT_EQ(CrossingRecorder(with.c).layout().gauge_deflection, CrossingRecorder(ideal.c).layout().gauge_deflection);
}

TEST(gauge_dynamics, StartsAtRestAtTheStaticReading) {
  // A constant deflection from t = 0: the reading stays G·w exactly (the filter's steady state).
  for (const auto& s : {Lag(0.97, 5e-3), SecondOrder(0.9, 40, 0.6), SecondOrder(1.1, 40, 0.1, 2e-3)}) {
    Synthetic syn(s);
    const TimeHistory h = syn.Run(Uniform(1e-3, 200), [](double) { return 0.25; });
    const int yc = h.Find("G_reading");
    for (int r = 0; r < h.nrows(); ++r) EXPECT_NEAR(h.at(r, yc), s.gain * 0.25, 1e-14);
  }
}

TEST(gauge_dynamics, FirstOrderStep) {
  const double G = 0.97, tau = 5e-3;
  Synthetic syn(Lag(G, tau));
  // w = 0 at t = 0, 1 in from t = ε on: rows at 0, ε, ε + k·0.1 ms.
  const TimeHistory h = syn.Run(Uniform(1e-4, 1000, kRampWidth),
                                [](double t) { return t > 0 ? 1.0 : 0.0; });
  const int yc = h.Find("G_reading");
  EXPECT_EQ(h.at(0, yc), 0.0);
  double err = 0;
  for (int r = 1; r < h.nrows(); ++r) {
    const double t = h.at(r, 0) - kRampWidth;
    err = std::max(err, std::abs(h.at(r, yc) - G * (1 - std::exp(-t / tau))));
  }
  std::printf("first-order step: max |y - G(1 - e^-t/tau)| = %.3g in (bound %.3g)\n", err,
              G * kRampWidth / tau + kRoundOff);
  EXPECT_LT(err, G * kRampWidth / tau + kRoundOff);
}

TEST(gauge_dynamics, SecondOrderStepUnderdamped) {
  for (double zeta : {0.2, 0.6}) {
    const double G = 0.95, fn = 40, om = 2 * kPi * fn, wd = om * std::sqrt(1 - zeta * zeta);
    Synthetic syn(SecondOrder(G, fn, zeta));
    const TimeHistory h = syn.Run(Uniform(1e-4, 2000, kRampWidth),
                                  [](double t) { return t > 0 ? 1.0 : 0.0; });
    const int yc = h.Find("G_reading");
    double err = 0, peak = 0;
    for (int r = 1; r < h.nrows(); ++r) {
      const double t = h.at(r, 0) - kRampWidth;
      const double ref = G * (1 - std::exp(-zeta * om * t) *
                                      (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
      err = std::max(err, std::abs(h.at(r, yc) - ref));
      peak = std::max(peak, h.at(r, yc));
    }
    const double tol = G * om * kRampWidth + kRoundOff;
    std::printf("second-order step, zeta %.1f: max error %.3g in (bound %.3g); overshoot %.4f "
                "(closed form %.4f)\n", zeta, err, tol, peak / G - 1,
                std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta)));
    EXPECT_LT(err, tol);
  }
}

// Sine responses: rows every h = 0.1 ms, an integer number per period; the transient has
// decayed (e^{-30} or less) before the analysis window. The only error of the recorded
// reading is the linear interpolation of the input between rows: its fundamental is the
// sine's times sinc²(Ωh/2) ≈ 1 − (Ωh)²/12, with no phase shift (the hold is symmetric); the
// images near the sampling frequency alias onto Ω at < 1e-7 of the amplitude.
void CheckSine(const GaugeInstrumentSpec& s, double f, double settle) {
  const double h = 1e-4, Omega = 2 * kPi * f;
  const int per_period = static_cast<int>(std::lround(1 / (f * h)));
  ASSERT_NEAR(per_period * f * h, 1.0, 1e-12);
  const int from = static_cast<int>(std::ceil(settle / h / per_period)) * per_period;
  Synthetic syn(s);
  const TimeHistory hist =
      syn.Run(Uniform(h, from + 10 * per_period), [&](double t) { return std::sin(Omega * t); });
  const auto [amp, phase] = Fundamental(hist, hist.Find("G_reading"), from, Omega);
  const std::complex<double> Hw = H(s, Omega);
  const double x = Omega * h / 2, hold = std::pow(std::sin(x) / x, 2);  // the hold's factor
  const double amp_err = std::abs(amp / std::abs(Hw) - 1);
  const double held_err = std::abs(amp / (std::abs(Hw) * hold) - 1);
  const double phase_err = std::abs(phase - std::arg(Hw));
  std::printf("sine %.0f Hz (G %.2f, tau %.3g s, fn %.0f Hz, zeta %.2f): |H| %.6f, measured %.6f "
              "(rel. error %.2e; %.1e after the hold's sinc^2 %.7f); phase %.6f rad, error %.1e rad\n",
              f, s.gain, s.time_constant, s.natural_frequency, s.damping_ratio, std::abs(Hw), amp,
              amp_err, held_err, hold, std::arg(Hw), phase_err);
  // Tolerances: against |H| the hold's attenuation (Ωh)²/12 × 1.01; against |H|·sinc² only
  // the aliased images and round-off, 1e-7; phase 1e-6 rad (the hold adds none).
  EXPECT_LT(amp_err, 1.01 * (1 - hold));
  EXPECT_LT(held_err, 1e-7);
  EXPECT_LT(phase_err, 1e-6);
}

TEST(gauge_dynamics, FirstOrderSine) {
  CheckSine(Lag(0.97, 5e-3), 20.0, 30 * 5e-3);   // ωτ = 0.63
  CheckSine(Lag(1.0, 20e-3), 10.0, 30 * 20e-3);  // ωτ = 1.26
}

TEST(gauge_dynamics, SecondOrderSine) {
  CheckSine(SecondOrder(0.97, 40, 0.6), 20.0, 30 / (0.6 * 2 * kPi * 40));
  CheckSine(SecondOrder(1.0, 40, 0.1), 40.0, 30 / (0.1 * 2 * kPi * 40));  // at resonance: 1/(2ζ)
  CheckSine(SecondOrder(1.0, 40, 0.6, 4e-3), 25.0, 0.2);  // lag in series
}

TEST(gauge_dynamics, LagInSeriesAgainstRk4OnIrregularRows) {
  // Rows at irregular intervals (as CVODE's or a thinned Newmark output might be): 0.05 to
  // 0.5 ms; the input a sum of sines and a ramp. RK4 with 200 substeps per interval on the
  // same linear-between-rows input: its error ~ (ω δ)⁴ with δ ≤ 2.5 µs, ω ≤ 2π·60/s: < 1e-12.
  const GaugeInstrumentSpec s = SecondOrder(0.97, 40, 0.3, 3e-3);
  std::vector<double> t{0.0};
  for (int k = 1; k < 1500; ++k) t.push_back(t.back() + 5e-5 + 4.5e-4 * (0.5 + 0.5 * std::sin(0.7 * k)));
  auto w = [](double tt) {
    return 0.1 * std::sin(2 * kPi * 9.5 * tt) + 0.02 * std::sin(2 * kPi * 57 * tt + 1) + 0.3 * tt;
  };
  Synthetic syn(s);
  const TimeHistory h = syn.Run(t, w);
  std::vector<double> wv;
  for (double tt : t) wv.push_back(w(tt));
  const std::vector<double> ref = Rk4Reading(s, t, wv, 200);
  const int yc = h.Find("G_reading");
  double err = 0, peak = 0;
  for (int r = 0; r < h.nrows(); ++r) {
    err = std::max(err, std::abs(h.at(r, yc) - ref[static_cast<std::size_t>(r)]));
    peak = std::max(peak, std::abs(ref[static_cast<std::size_t>(r)]));
  }
  std::printf("lag + second order vs RK4 on %d irregular rows: max error %.3g of peak %.3g in\n",
              h.nrows(), err, peak);
  EXPECT_LT(err, 1e-10 * peak);  // round-off over 1500 rows (see kRoundOff) and RK4's 1e-12
}

// A real crossing: the reading column is the recorder's filter of the deflection column.
void CheckRun(bool cvode) {
  FeGirder girder(TinySpan());
  const VehicleModel veh = OneTyre(20000.0);
  const test::FlatRoad road;
  const double V = 20.0;
  Crossing c = test::BaseCrossing(veh, girder, road, V, 2.0, (kL + 4.0) / V);
  c.gauge_names = {"q", "mid"};
  c.gauge_stations = {kL / 4, kL / 2};
  const GaugeInstrumentSpec s = SecondOrder(0.97, 30, 0.5, 2e-3);
  Crossing ideal = c;
  c.gauge_instruments = {std::nullopt, s};
  TimeHistory h, h0;
  if (cvode) {
    CvodeCrossingOptions o;
    o.output_dt = 2.5e-4;
    h = RunCvode(c, o);
    h0 = RunCvode(ideal, o);
  } else {
    NewmarkOptions o;
    o.dt = 2.5e-4;
    h = RunNewmark(c, o);
    h0 = RunNewmark(ideal, o);
  }
  ASSERT_EQ(h.ncols(), h0.ncols() + 1);
  ASSERT_EQ(h.nrows(), h0.nrows());
  EXPECT_EQ(h.Find("q_reading"), -1);
  const int yc = h.Find("mid_reading"), wc = h.Find("mid_defl");
  ASSERT_EQ(yc, h.ncols() - 1);
  // Every other column bit for bit (the instrument only observes).
  for (int r = 0; r < h.nrows(); ++r)
    for (int k = 0; k < h0.ncols(); ++k) ASSERT_EQ(h.at(r, k), h0.at(r, k)) << h.channels[k].stem;
  std::vector<double> t, w;
  for (int r = 0; r < h.nrows(); ++r) {
    t.push_back(h.at(r, 0));
    w.push_back(h.at(r, wc));
  }
  EXPECT_EQ(h.at(0, yc), 0.0);  // static equilibrium: G·w(0) = 0 (the truck is off the deck)
  const std::vector<double> ref = Rk4Reading(s, t, w, 50);
  double err = 0, peak = 0, lagged = 0;
  for (int r = 0; r < h.nrows(); ++r) {
    const double y = h.at(r, yc), yr = ref[static_cast<std::size_t>(r)];
    err = std::max(err, std::abs(y - yr));
    peak = std::max(peak, std::abs(w[static_cast<std::size_t>(r)]));
    lagged = std::max(lagged, std::abs(y - s.gain * w[static_cast<std::size_t>(r)]));
  }
  std::printf("%s crossing: reading vs offline RK4 max error %.3g m; peak deflection %.4g m; "
              "max |reading - G w| %.3g m\n", cvode ? "CVODE" : "Newmark", err, peak, lagged);
  // CSV-free in-memory values: only round-off and RK4 (δ = 5 µs, ω ≤ 2π·30/s: ~1e-12 relative).
  EXPECT_LT(err, 1e-9 * peak);
  EXPECT_GT(lagged, 1e-3 * peak);  // the instrument does change the reading
}

TEST(gauge_dynamics, NewmarkCrossingReadingIsTheFilteredDeflection) { CheckRun(false); }
TEST(gauge_dynamics, CvodeCrossingReadingIsTheFilteredDeflection) { CheckRun(true); }

}  // namespace
}  // namespace vbi
