// iso8608_test.cpp — the ISO 8608 generator: PSD of generated profiles against Gd(n),
// reproducibility from the seed, the coherence of two wheel paths against the isotropic model,
// and the coherence formula against a numerical integral of the isotropic 2-D spectrum.
//
// Periodogram of one period P = N dx of N samples: G_k = 2 |X_k|² dx / N at n_k = k/P, with
// X the DFT. For a track with deterministic amplitudes it equals Gd(n_k) exactly (every seed);
// the right track of "coherent" paths has |Z_R|² = A²(1 + 2ρ√(1−ρ²) cos(φ − ψ)), random with
// mean A²: its mean over S seeds and the M harmonics of a third-octave band scatters with a
// relative standard deviation ≤ √2·ρ√(1−ρ²)/√(S M) ≤ 0.71/√(S M); tolerance 4 of those.
#include "vbi/road/iso8608.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/compare/fft.hpp"

namespace vbi {
namespace {

constexpr double kPi = std::numbers::pi;
// Exact-by-construction comparisons: FFT rounding over 2^13 samples.
constexpr double kExact = 1e-9;

Iso8608Params Params(const std::string& paths, std::uint64_t seed) {
  Iso8608Params p;
  p.gd_n0 = 256e-6;  // class C
  p.spacing = 0.25 / 6;
  p.paths = paths;
  p.track = 1.8;
  p.seed = seed;
  return p;
}
constexpr std::size_t kN = 8192;  // 341 m period at 0.0417 m

std::vector<std::complex<double>> Dft(const std::vector<double>& z) { return ForwardFft(z); }

TEST(Iso8608, ClassTable) {
  const auto& c = IsoRoughnessClasses();
  const double means[8] = {16e-6, 64e-6, 256e-6, 1024e-6, 4096e-6, 16384e-6, 65536e-6, 262144e-6};
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(c[i].name, 'A' + i);
    EXPECT_DOUBLE_EQ(c[i].mean, means[i]);
    if (i > 0) EXPECT_DOUBLE_EQ(c[i].lower, c[i - 1].upper);
  }
  EXPECT_EQ(c[0].lower, 0.0);
  EXPECT_DOUBLE_EQ(c[0].upper, 32e-6);
  EXPECT_TRUE(std::isinf(c[7].upper));
  EXPECT_EQ(IsoClassOf(16e-6), "A");
  EXPECT_EQ(IsoClassOf(32e-6), "B");
  EXPECT_EQ(IsoClassOf(200e-6), "C");
  EXPECT_EQ(IsoClassOf(1e-3), "D");
  EXPECT_EQ(IsoClassOf(1.0), "H");
  EXPECT_EQ(IsoClassOf(0.0), "");
  EXPECT_DOUBLE_EQ(IsoPsd(64e-6, 2.0, 0.2), 16e-6);
}

// ISO 8608 Table 1 (w = 2), Gd(n0) at n0 = 0.1 cycles/m in 1e-6 m^3: A < 32, B 32–128, C 128–512,
// D 512–2048, E 2048–8192, F 8192–32768, G 32768–131072, H > 131072; each class spans a factor 4
// about its geometric mean (16, 64, ..., 262144).
TEST(Iso8608, ClassBoundariesAndTheLevelAtN0) {
  const double bounds[7] = {32e-6, 128e-6, 512e-6, 2048e-6, 8192e-6, 32768e-6, 131072e-6};
  const auto& c = IsoRoughnessClasses();
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(c[i].upper, bounds[i], 1e-18) << c[i].name;
    EXPECT_NEAR(c[i + 1].lower, bounds[i], 1e-18) << c[i + 1].name;
    EXPECT_NEAR(c[i + 1].mean, std::sqrt(bounds[i] * (4 * bounds[i])), 1e-15) << c[i + 1].name;
    // Just below a boundary is the class below, the boundary itself the class above.
    EXPECT_EQ(IsoClassOf(bounds[i] * (1 - 1e-9)), std::string(1, 'A' + i));
    EXPECT_EQ(IsoClassOf(bounds[i]), std::string(1, 'A' + i + 1));
  }
  // Gd(n) = Gd(n0) (n/n0)^-w with n0 = 0.1 cycles/m: the class level is the PSD at 0.1 cycles/m
  // whatever the waviness, and a decade above it is 100 times lower (w = 2).
  EXPECT_EQ(kIsoN0, 0.1);
  for (double w : {1.5, 2.0, 3.0}) EXPECT_DOUBLE_EQ(IsoPsd(256e-6, w, 0.1), 256e-6);
  EXPECT_DOUBLE_EQ(IsoPsd(256e-6, 2.0, 1.0), 256e-6 / 100);   // class C at 1 cycle/m: 2.56e-6 m^3
  EXPECT_DOUBLE_EQ(IsoPsd(16e-6, 2.0, 0.05), 16e-6 * 4);      // class A at 20 m wavelength
  // The class fit of exact power-law bands returns their level at n0 and w.
  PsdBands b;
  for (double n : {0.0125, 0.025, 0.05, 0.1, 0.2, 0.4, 0.8, 1.6}) {
    b.n.push_back(n);
    b.psd.push_back(1024e-6 * std::pow(n / 0.1, -2.0));
    b.count.push_back(1);
  }
  const IsoClassEstimate e = EstimateIsoClass(b);
  EXPECT_NEAR(e.gd_n0, 1024e-6, 1e-12 * 1024e-6);
  EXPECT_NEAR(e.waviness, 2.0, 1e-12);
  EXPECT_EQ(e.roughness_class, "D");
}

TEST(Iso8608, EveryRealisationHasThePsdAtItsHarmonics) {
  for (const std::string paths : {"identical", "independent"}) {
    const Iso8608Tracks t = GenerateIso8608(Params(paths, 3), kN);
    const double P = kN * t.dx;
    EXPECT_NEAR(t.dn, 1.0 / P, 1e-15);
    for (const auto* z : {&t.left, &t.right}) {
      const auto X = Dft(*z);
      double worst = 0.0;
      for (std::size_t k = 1; k < kN / 2; ++k) {
        const double n = k / P, g = 2.0 * std::norm(X[k]) * t.dx / kN;
        const bool in_band = n >= 0.011 - 1e-12 && n <= 2.83 + 1e-12;
        const double expected = in_band ? IsoPsd(256e-6, 2.0, n) : 0.0;
        worst = std::max(worst, std::abs(g - expected) / IsoPsd(256e-6, 2.0, n));
      }
      EXPECT_LT(worst, kExact) << paths;
    }
  }
}

TEST(Iso8608, VarianceIsTheSumOfTheHarmonicsPowers) {
  const Iso8608Tracks t = GenerateIso8608(Params("independent", 11), kN);
  double var = 0.0, mean = 0.0, expected = 0.0;
  for (double z : t.left) mean += z / kN;
  for (double z : t.left) var += (z - mean) * (z - mean) / kN;
  for (std::size_t k = 1; k < kN / 2; ++k) {
    const double n = k * t.dn;
    if (n >= 0.011 && n <= 2.83) expected += IsoPsd(256e-6, 2.0, n) * t.dn;  // A²/2 = Gd Δn
  }
  EXPECT_NEAR(mean, 0.0, 1e-15);
  EXPECT_NEAR(var / expected, 1.0, kExact);
  // The harmonic sum is the midpoint rule of ∫ Gd dn over [n_first − Δn/2, n_last + Δn/2]
  // (w = 2: Gd(n0) n0² (1/lo − 1/hi)), within 1 % (the midpoint error of the steep n^-2 in the
  // first cells). Against ISO's nominal band [0.011, 2.83] it is 6.6 % higher here: the band's
  // lowest harmonic, 0.0117 cycles/m, stands for [0.0103, 0.0132] (docs/profiles.md).
  double lo = 1e9, hi = 0;
  for (std::size_t k = 1; k < kN / 2; ++k) {
    const double n = k * t.dn;
    if (n >= 0.011 && n <= 2.83) lo = std::min(lo, n - t.dn / 2), hi = std::max(hi, n + t.dn / 2);
  }
  EXPECT_NEAR(expected / (256e-6 * 0.01 * (1 / lo - 1 / hi)), 1.0, 0.01);
}

TEST(Iso8608, SameSeedSameBitsOtherSeedOtherRoad) {
  for (const std::string paths : {"identical", "independent", "coherent"}) {
    const Iso8608Tracks a = GenerateIso8608(Params(paths, 42), kN);
    const Iso8608Tracks b = GenerateIso8608(Params(paths, 42), kN);
    const Iso8608Tracks c = GenerateIso8608(Params(paths, 43), kN);
    EXPECT_EQ(a.left, b.left) << paths;  // bit for bit
    EXPECT_EQ(a.right, b.right) << paths;
    double diff = 0.0;
    for (std::size_t j = 0; j < kN; ++j) diff = std::max(diff, std::abs(a.left[j] - c.left[j]));
    EXPECT_GT(diff, 1e-3) << paths;
  }
  // The left track does not depend on how the right one is made.
  EXPECT_EQ(GenerateIso8608(Params("identical", 5), kN).left,
            GenerateIso8608(Params("coherent", 5), kN).left);
  EXPECT_EQ(GenerateIso8608(Params("identical", 5), kN).right,
            GenerateIso8608(Params("identical", 5), kN).left);
}

// Statistical test over 20 seeds: the coherent right track's mean periodogram in third-octave
// bands within 4 standard deviations of Gd (bound above), and the left-right coherence
// Re Σ Z_L Z_R* / √(Σ|Z_L|² Σ|Z_R|²) within 4 standard deviations of ρ(n) = x K1(x).
TEST(Iso8608, CoherentPathsPsdAndCoherenceOverSeeds) {
  constexpr int kSeeds = 20;
  const double P = kN * (0.25 / 6);
  std::vector<double> gl(kN / 2, 0.0), gr(kN / 2, 0.0), cross(kN / 2, 0.0);
  for (int s = 0; s < kSeeds; ++s) {
    const Iso8608Tracks t = GenerateIso8608(Params("coherent", 100 + s), kN);
    const auto L = Dft(t.left), R = Dft(t.right);
    for (std::size_t k = 1; k < kN / 2; ++k) {
      gl[k] += 2.0 * std::norm(L[k]) * t.dx / kN / kSeeds;
      gr[k] += 2.0 * std::norm(R[k]) * t.dx / kN / kSeeds;
      cross[k] += 2.0 * std::real(L[k] * std::conj(R[k])) * t.dx / kN / kSeeds;
    }
  }
  int checked = 0;
  for (double c = 0.02; c < 2.5; c *= std::pow(2.0, 1.0 / 3.0)) {
    const double lo = c / std::pow(2.0, 1.0 / 6.0), hi = c * std::pow(2.0, 1.0 / 6.0);
    double sl = 0, sr = 0, sx = 0, sg = 0, rho = 0;
    int m = 0;
    for (std::size_t k = 1; k < kN / 2; ++k) {
      const double n = k / P;
      if (n < lo || n >= hi) continue;
      sl += gl[k];
      sr += gr[k];
      sx += cross[k];
      sg += IsoPsd(256e-6, 2.0, n);
      rho += IsotropicCoherence(n, 1.8, 2.0);
      ++m;
    }
    if (m < 4) continue;
    rho /= m;
    const double sigma = 0.71 / std::sqrt(static_cast<double>(kSeeds * m));
    EXPECT_NEAR(sl / sg, 1.0, kExact) << "band " << c;
    EXPECT_NEAR(sr / sg, 1.0, 4 * sigma) << "band " << c << " cycles/m, " << m << " harmonics";
    EXPECT_NEAR(sx / std::sqrt(sl * sr), rho, 4 * sigma) << "band " << c << " cycles/m";
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

// ρ(n) = x K1(x) (w = 2) and the general-w formula against the definition: the cross-spectrum
// of two lines of an isotropic surface with 2-D spectrum ∝ |κ|^-(w+1), integrated numerically,
// ∫ (n² + m²)^(-(w+1)/2) cos(2π m b) dm / ∫ (n² + m²)^(-(w+1)/2) dm.
TEST(Iso8608, IsotropicCoherenceIsTheIntegralOfThe2dSpectrum) {
  constexpr double kQuad = 1e-6;  // trapezoid in m = n sinh(u), 40000 points over |u| <= 12
  for (double w : {1.5, 2.0, 3.0})
    for (double n : {0.01, 0.05, 0.2, 0.5}) {
      const double b = 1.8;
      double num = 0, den = 0;
      const double du = 24.0 / 40000;
      for (int i = -20000; i <= 20000; ++i) {
        const double u = i * du, m = n * std::sinh(u), dm = n * std::cosh(u) * du;
        const double s = std::pow(n * n + m * m, -(w + 1) / 2);
        num += s * std::cos(2 * kPi * m * b) * dm;
        den += s * dm;
      }
      EXPECT_NEAR(IsotropicCoherence(n, b, w), num / den, kQuad) << "w " << w << " n " << n;
    }
  const double x = 2 * kPi * 0.1 * 1.8;
  EXPECT_NEAR(IsotropicCoherence(0.1, 1.8, 2.0), x * std::cyl_bessel_k(1.0, x), 1e-14);
  EXPECT_EQ(IsotropicCoherence(0.0, 1.8, 2.0), 1.0);
  EXPECT_EQ(IsotropicCoherence(1e4, 1.8, 2.0), 0.0);
}

TEST(Iso8608, ClassOfGeneratedProfilesFromTheirBands) {
  for (const auto& cls : IsoRoughnessClasses()) {
    Iso8608Params p = Params("identical", 9);
    p.gd_n0 = cls.mean;
    const Iso8608Tracks t = GenerateIso8608(p, kN);
    const auto X = Dft(t.left);
    std::vector<double> n, g;
    for (std::size_t k = 1; k < kN / 2; ++k) {
      n.push_back(k * t.dn);
      g.push_back(2.0 * std::norm(X[k]) * t.dx / kN);
    }
    const IsoClassEstimate e = EstimateIsoClass(OctaveBands(n, g, 0.011, 2.83));
    EXPECT_EQ(e.roughness_class, std::string(1, cls.name));
    EXPECT_NEAR(e.gd_n0 / cls.mean, 1.0, 0.05);  // band means of n^-2 vs the centre value
    EXPECT_NEAR(e.waviness, 2.0, 0.05);
  }
}

}  // namespace
}  // namespace vbi
