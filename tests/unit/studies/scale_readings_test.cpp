// scale_readings_test.cpp — what a wheel-load transducer reports (studies/ih35/scale_readings.hpp):
// the platform average of a rigid platform, and a dynamic platform (platform_frequency) against
// the closed form of an undamped second-order stage driven by a ramp (the tyre's contact rolling
// onto the platform) and then a constant force.
#include "vbi/studies/ih35/scale_readings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "vbi/core/units.hpp"

namespace vbi {
namespace {

constexpr double kF = 1000 * unit::kPoundForce;  // constant tyre force [N] (1000 lbf)
constexpr double kV = 26.8224;      // 60 mph [m/s]
constexpr double kA = 8 * 0.0254;   // contact length [m]
constexpr double kP = 10.0;         // platform leading edge [m]

// One tyre at the vehicle origin, a constant force, recorded every dt from 1 m before the platform.
struct OneTyre {
  VehicleModel v;
  TimeHistory h;
  Crossing c;
  explicit OneTyre(double dt)
      : v("one tyre", {[] { RigidBody b; b.name = "body"; b.mass = kF / 9.80665; b.dofs = {BodyDof::kBounce}; return b; }()},
          {}, {[] { Tyre t; t.name = "1L"; t.path = "left"; t.point = {0, 0, 0.5}; t.stiffness = 1e6;
                    t.static_load = kF; return t; }()}) {
    h.layout.time = h.Add("t", OutQty::kTime);
    h.layout.front_station = h.Add("front_station", OutQty::kStation);
    h.layout.tyre_force = {h.Add("W1L_force", OutQty::kForce)};
    for (double t = 0; t < 0.2; t += dt)
      h.data.insert(h.data.end(), {t, kP - 1 + kV * t, kF});
    c.vehicle = &v;
  }
};

TEST(ScaleReadings, RigidPlatformReadsTheTyreForce) {
  OneTyre o(1e-4);
  const auto r = ReadScales(o.c, o.h, {{"1L", "left", kP}}, kA);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].mean, kF, 1e-9);
  EXPECT_NEAR(r[0].min, kF, 1e-9);
  EXPECT_GT(r[0].samples, 50);  // 10 in at 60 mph = 9.5 ms
}

// y'' + ω² y = ω² F_on, F_on ramping from 0 to F over τ = a/V, then F: y = F [1 − (sin ωt −
// sin ω(t − τ))/(ωτ)] for t ≥ τ; its mean over the fully-on window [τ, τ + T], T = (L − a)/V:
// F [1 − (cos ωτ − cos ω(τ + T) − 1 + cos ωT)/(ω² τ T)].
TEST(ScaleReadings, DynamicPlatformMatchesTheClosedForm) {
  const double L = 18 * 0.0254, tau = kA / kV, T = (L - kA) / kV;
  for (double f : {50.0, 120.0, 400.0}) {
    OneTyre o(2e-6);  // the window's discrete mean within 1e-3 of the integral
    ScaleSpec s{"1L", "left", kP};
    s.platform_frequency = f;
    const auto r = ReadScales(o.c, o.h, {s}, kA);
    ASSERT_EQ(r.size(), 1u);
    const double w = 2 * std::numbers::pi * f;
    const double mean = kF * (1 - (std::cos(w * tau) - std::cos(w * (tau + T)) - 1 + std::cos(w * T)) /
                                      (w * w * tau * T));
    EXPECT_NEAR(r[0].mean, mean, 1e-3 * kF) << f << " Hz";
  }
  // A stiff, damped platform reads the tyre force.
  OneTyre o(1e-5);
  ScaleSpec s{"1L", "left", kP};
  s.platform_frequency = 5000;
  s.platform_damping = 0.7;
  EXPECT_NEAR(ReadScales(o.c, o.h, {s}, kA)[0].mean, kF, 0.01 * kF);
}

}  // namespace
}  // namespace vbi
