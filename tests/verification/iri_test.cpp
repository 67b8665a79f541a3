// iri_test.cpp — the ASTM E1926 IRI against closed forms of the golden car.
//
// Closed form for a sine profile y(x) = a sin(2π x/λ) driven at V (steady state):
//   with ω = 2πV/λ, the suspension stroke z_s − z_u = H(ω) y, where from the two equations
//   (iri.hpp)  (−ω² + iωc + k2) z_s = (iωc + k2) z_u
//              (−μω² + iωc + k2 + k1) z_u − (iωc + k2) z_s = k1 y
//   so  G = (iωc + k2)/(−ω² + iωc + k2),  z_u = k1 y / (−μω² + iωc + k2 + k1 − (iωc + k2) G),
//       H = (G − 1) z_u / y.
//   The stroke rate ż_s − ż_u = iω H a e^{iωt}; the mean of |A sin| over a period is (2/π)A, so
//       IRI = mean|ż_s − ż_u| / V = (2/π) ω |H| a / V = 4 a |H(ω)| / λ      [m/m].
//   The standard's 250 mm moving average multiplies a sine by sinc(B/λ) = sin(πB/λ)/(πB/λ),
//   and its slope input, held over each interval dx, by sinc(dx/λ) (a moving average over dx):
//       IRI = 4 a |H(ω)| sinc(B/λ) sinc(dx/λ) / λ,  ×1000 for m/km.
// Gaussian profile with PSD Gd(n): the stroke-rate-per-speed is Gaussian with variance
//   σ² = ∫ |H|² sinc²(B n) sinc²(dx n) (2πn)² Gd(n) dn, and E|X| = σ √(2/π) (Rice).
#include "vbi/road/iri.hpp"

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/core/error.hpp"
#include "vbi/road/iso8608.hpp"
#include "vbi/road/profile_spec.hpp"

namespace vbi {
namespace {

constexpr double kPi = std::numbers::pi;

// |H(ω)| of the golden car: suspension stroke per profile elevation (closed form above).
double StrokeGain(double omega, const GoldenCar& g = {}) {
  using C = std::complex<double>;
  const C i(0.0, 1.0);
  const C G = (i * omega * g.c + g.k2) / (-omega * omega + i * omega * g.c + g.k2);
  const C zu = g.k1 / (-g.mu * omega * omega + i * omega * g.c + g.k2 + g.k1 - (i * omega * g.c + g.k2) * G);
  return std::abs((G - 1.0) * zu);
}

double Sinc(double x) { return x == 0.0 ? 1.0 : std::sin(kPi * x) / (kPi * x); }

// IRI [m/km] of the closed form for a sine of amplitude a, wavelength λ, sampled at dx.
double SineIri(double a, double lambda, double dx) {
  const GoldenCar g;
  const double omega = 2.0 * kPi * g.speed / lambda;
  const double base = std::max(1.0, std::round(kIriBaseLength / dx)) * dx;
  return 1000.0 * 4.0 * a * StrokeGain(omega) * std::abs(Sinc(base / lambda) * Sinc(dx / lambda)) / lambda;
}

std::vector<double> SineProfile(double a, double lambda, double dx, double length) {
  std::vector<double> z(static_cast<std::size_t>(std::round(length / dx)) + 1);
  for (std::size_t j = 0; j < z.size(); ++j) z[j] = a * std::sin(2.0 * kPi * j * dx / lambda);
  return z;
}

// The standard averages |Z1 − Z3| at the N = λ/dx samples of each period, not over the
// continuous period: the mean of |sin| over N equally spaced points (N even) is
// (2/N) cos θ / sin(π/N) with |θ| <= π/N depending on the phase, i.e. (2/π) times a factor in
// [(π/N)/tan(π/N), (π/N)/sin(π/N)] (N = 20: -0.82 % .. +0.41 %).
::testing::AssertionResult WithinSampling(double ratio, double lambda, double dx) {
  // The run starts from the standard's 11-m-slope initialisation, not the steady state; the
  // transient (body mode, decay length ~7 m at 80 km/h) weighs < 0.3 % of a 4000 m profile.
  constexpr double kTransientTol = 0.003;
  const double x = std::numbers::pi * dx / lambda;
  const double lo = x / std::tan(x) - kTransientTol, hi = x / std::sin(x) + kTransientTol;
  if (ratio >= lo && ratio <= hi) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "IRI / closed form = " << ratio << " not in [" << lo
                                       << ", " << hi << "] (lambda " << lambda << " m, dx " << dx << " m)";
}

// The sine's IRI against the closed form, for wavelengths across the gain curve.
TEST(Iri, SineProfileMatchesTheClosedForm) {
  const double a = 0.005, dx = 0.025;
  for (double lambda : {0.5, 1.0, 2.5, 5.0, 10.0, 15.0, 30.0, 60.0}) {
    const double length = std::ceil(4000.0 / lambda) * lambda;  // whole periods
    const double iri = InternationalRoughnessIndex(SineProfile(a, lambda, dx, length), dx);
    const double expected = SineIri(a, lambda, dx);
    EXPECT_TRUE(WithinSampling(iri / expected, lambda, dx)) << "IRI " << iri << " m/km, closed form "
                                                            << expected;
  }
}

// A measured-profile file, through its reader: a sine of 0.2 in amplitude and 10 ft wavelength
// written as station_ft,elevation_in every 0.25 ft (0.0762 m: the base is k = 3 samples,
// 0.2286 m). Read back in SI, its IRI is the closed form's for a = 5.08 mm, λ = 3.048 m.
TEST(Iri, MeasuredProfileFileMatchesTheClosedForm) {
  const auto dir = std::filesystem::temp_directory_path() / "vbi_iri_measured_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "sine_profile.csv";
  {
    std::ofstream os(file);
    os.precision(12);
    os << "# a 0.2-in, 10-ft sine (test data written by iri_test.cpp)\nstation_ft,elevation_in\n";
    const int n = 4 * 13124;  // 4000 m at 0.25 ft, cut below to whole periods: 1312 of 10 ft
    for (int j = 0; j <= n - n % 40; ++j) os << 0.25 * j << "," << 0.2 * std::sin(2 * kPi * j / 40.0) << "\n";
  }
  const ProfileSamples p = ReadProfileCsv(file);
  std::filesystem::remove_all(dir);
  ASSERT_GT(p.s.size(), 50000u);
  const double dx = p.s[1] - p.s[0];
  EXPECT_NEAR(dx, 0.25 * 0.3048, 1e-12);
  const double iri = InternationalRoughnessIndex(p.z, dx);
  const double a = 0.2 * 0.0254, lambda = 10 * 0.3048;
  EXPECT_TRUE(WithinSampling(iri / SineIri(a, lambda, dx), lambda, dx))
      << "IRI " << iri << " m/km, closed form " << SineIri(a, lambda, dx);
}

// Sampling: the 0.25 m base at dx = 0.05, 0.125 and 0.25 m (k = 5, 2, 1) also follows it.
TEST(Iri, OtherSampleIntervals) {
  for (double dx : {0.05, 0.125, 0.25}) {
    const double lambda = 2.5, a = 0.003;
    const double iri = InternationalRoughnessIndex(SineProfile(a, lambda, dx, 4000.0), dx);
    EXPECT_TRUE(WithinSampling(iri / SineIri(a, lambda, dx), lambda, dx));
  }
}

// The slope gain |H| (IRI per slope amplitude ×π/2, without the smoothing) peaks at the wheel
// hop (~2.3-2.4 m) and the body bounce (~15 m) wavelengths (Sayers 1995, Fig. 2).
TEST(Iri, GainCurvePeaksNearTheWheelHopAndBodyWavelengths) {
  const GoldenCar g;
  std::vector<double> lambda, gain;
  for (double l = 0.5; l < 100.0; l *= 1.002) {
    lambda.push_back(l);
    gain.push_back(StrokeGain(2.0 * kPi * g.speed / l));
  }
  std::vector<double> peaks;
  for (std::size_t i = 1; i + 1 < gain.size(); ++i)
    if (gain[i] > gain[i - 1] && gain[i] > gain[i + 1]) peaks.push_back(lambda[i]);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0], 2.4, 0.25);   // wheel hop ~ 9.5 Hz at 22.2 m/s
  EXPECT_NEAR(peaks[1], 15.4, 1.6);   // body ~ 1.4 Hz
  // The simulated IRI of sines of equal slope amplitude shows the same two peaks.
  const double dx = 0.05;
  auto iri_of = [&](double l) {
    const double a = 0.002 * l / (2 * kPi);  // slope amplitude 2 m/km
    return InternationalRoughnessIndex(SineProfile(a, l, dx, std::ceil(1500.0 / l) * l), dx);
  };
  EXPECT_GT(iri_of(2.4), iri_of(1.2));
  EXPECT_GT(iri_of(2.4), iri_of(5.0));
  EXPECT_GT(iri_of(15.0), iri_of(7.0));
  EXPECT_GT(iri_of(15.0), iri_of(40.0));
}

TEST(Iri, FlatAndConstantSlopeGiveZero) {
  const double dx = 0.05;
  std::vector<double> flat(4001, 0.12), slope(4001);
  for (std::size_t j = 0; j < slope.size(); ++j) slope[j] = 0.03 * j * dx - 1.0;  // 3 % grade
  EXPECT_EQ(InternationalRoughnessIndex(flat, dx), 0.0);
  EXPECT_LT(InternationalRoughnessIndex(slope, dx), 1e-9);  // rounding only (2e-12 seen)
}

TEST(Iri, UnitsAndRefusals) {
  EXPECT_NEAR(kInPerMiPerMPerKm, 63.36, 1e-9);
  EXPECT_THROW(InternationalRoughnessIndex(std::vector<double>(100, 0.0), 0.05), InputError);  // 5 m
  EXPECT_THROW(InternationalRoughnessIndex(std::vector<double>(100, 0.0), 0.5), InputError);
  try {
    InternationalRoughnessIndex(std::vector<double>(100, 0.0), 0.05);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("11 m"), std::string::npos) << e.what();
  }
}

// A generated ISO 8608 road: the mean IRI over seeds equals √(2/π)·σ from the spectral
// integral (Rice), within kRandomTol. Tolerance: the IRI of one 2-km profile scatters by
// about 4 % (the stroke rate's correlation length ~10 m: ~200 independent samples of |X|,
// CV of |X| 0.76, /√200 ≈ 5 %); the mean of 8 seeds by ~2 %: 3 sigma ≈ 6 %.
TEST(Iri, RandomProfileMatchesTheSpectralIntegral) {
  constexpr double kRandomTol = 0.06;
  Iso8608Params p;
  p.gd_n0 = 64e-6;  // class B
  p.spacing = 0.25 / 6;
  p.paths = "identical";
  const std::size_t n = Iso8608PeriodSamples(2000.0, p.spacing);
  double mean = 0.0;
  const int seeds = 8;
  for (int s = 0; s < seeds; ++s) {
    p.seed = static_cast<std::uint64_t>(s + 1);
    mean += InternationalRoughnessIndex(GenerateIso8608(p, n).left, p.spacing) / seeds;
  }
  // σ² over the generated band, on a fine grid (trapezoid in log n).
  const GoldenCar g;
  const double base = 6 * p.spacing;
  double var = 0.0;
  const int m = 20000;
  for (int i = 0; i <= m; ++i) {
    const double nn = p.n_min * std::pow(p.n_max / p.n_min, static_cast<double>(i) / m);
    const double w = (i == 0 || i == m ? 0.5 : 1.0) * std::log(p.n_max / p.n_min) / m * nn;
    const double h = StrokeGain(2 * kPi * g.speed * nn) * Sinc(base * nn) * Sinc(p.spacing * nn);
    var += w * h * h * std::pow(2 * kPi * nn, 2) * IsoPsd(p.gd_n0, 2.0, nn);
  }
  const double expected = 1000.0 * std::sqrt(var) * std::sqrt(2.0 / kPi);
  EXPECT_NEAR(mean / expected, 1.0, kRandomTol) << "mean IRI " << mean << " m/km, expected " << expected;
}

}  // namespace
}  // namespace vbi
