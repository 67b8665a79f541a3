// alignment_test.cpp — offset from position and by cross-correlation, resampling onto another
// rate, dropped samples, and the residual metrics of known signals.
#include "vbi/compare/alignment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "compare_test_signals.hpp"
#include "vbi/compare/metrics.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

using test::Signal;

const std::vector<std::string> kIds = {"G1", "W1R", "S1R"};
const std::vector<ChannelKind> kKinds = {ChannelKind::kGauge, ChannelKind::kTyreForce,
                                         ChannelKind::kLink};
const std::vector<Signal> kSignals = {[](double t) { return test::Deflection(t); }, test::TyreForce,
                                      test::Suspension};

constexpr double kSimDt = 1e-3;         // simulation output step [s]
constexpr double kMeasDt = 1.0 / 600;   // measured sample interval [s]: another rate
constexpr double kOffset = -99.6783;    // measured clock starts at 100 s
// Offset fit on 3 % noise (of each channel's RMS, static load included): the noise limit
// σ_n / (√N RMS(ṡ)) of this 3.5 s record is ~0.3 ms per channel, ~0.17 ms for the three; the
// fit must be within 3 such σ: 0.5 ms, 0.3 of the measured sample interval (sub-sample).
constexpr double kOffsetTol = 0.3 * kMeasDt;
// Noise-free: the only errors are the linear interpolation and the golden-section tolerance.
constexpr double kOffsetTolExact = 0.01 * kMeasDt;
// Linear resampling of the 1 ms simulation: the interpolation error h² max|y''| / 8 of the
// 11.3 Hz wheel hop is 1e-3 of its amplitude; NRMSE of noise-free aligned data below 1e-3.
constexpr double kResampleNrmse = 1e-3;

SimulatedSeries Sim() { return test::MakeSimulation(kIds, kKinds, kSignals, 4.0, kSimDt); }

TEST(Alignment, CrossCorrelationRecoversOffsetToSubSample) {
  const MeasuredData m =
      test::MakeMeasurement(kIds, kKinds, kSignals, 100.0, 103.5, kMeasDt, kOffset, 0.03, 7);
  const AlignedSignals a = Align(m, Sim());
  EXPECT_EQ(a.alignment.source, OffsetSource::kCrossCorrelation);
  EXPECT_NEAR(a.alignment.offset, kOffset, kOffsetTol);
  EXPECT_GT(a.alignment.correlation, 0.9);
  EXPECT_NE(a.alignment.Describe().find("cross-correlation"), std::string::npos);
}

TEST(Alignment, CrossCorrelationExactWithoutNoise) {
  const MeasuredData m =
      test::MakeMeasurement(kIds, kKinds, kSignals, 100.0, 103.5, kMeasDt, kOffset, 0.0);
  EXPECT_NEAR(FitTimeOffset(m, Sim()), kOffset, kOffsetTolExact);
}

// A measured clock in Unix-epoch seconds (issue 16: the golden-section search never ended once
// the offset's rounding step exceeded its 1e-4 h tolerance), and far larger clocks: the search is
// bounded and the offset found to what the clock's resolution allows.
TEST(Alignment, EpochAndHugeClocksEndAndFindTheOffset) {
  for (const double clock : {1734857000.0, 1e10, 1e12}) {
    const MeasuredData m = test::MakeMeasurement(kIds, kKinds, kSignals, clock + 100.0, clock + 103.5,
                                                 kMeasDt, kOffset - clock, 0.0);
    const double resolution = clock * 2.3e-16;  // spacing of doubles near the clock
    const double tol = kOffsetTolExact + 4 * resolution;
    EXPECT_NEAR(FitTimeOffset(m, Sim()) - (kOffset - clock), 0.0, tol) << "clock " << clock;
    const AlignedSignals al = Align(m, Sim());
    EXPECT_GT(al.alignment.kept, 1000) << "clock " << clock;
  }
}

TEST(Alignment, CrossCorrelationOnAShortMeasurementInsideTheSimulation) {
  // Gauge only, measured over 1.5 s of the 4 s simulation, 2 % noise.
  const MeasuredData m = test::MakeMeasurement({"G1"}, {ChannelKind::kGauge}, {kSignals[0]}, 5.0,
                                               6.5, 1.0 / 400, -4.2, 0.02, 3);
  double corr = 0;
  const double tau = FitTimeOffset(m, Sim(), 0.5, &corr);
  EXPECT_NEAR(tau, -4.2, 0.3 / 400);  // as kOffsetTol: 0.3 of the sample interval
  EXPECT_GT(corr, 0.95);
}

TEST(Alignment, ResamplesOntoTheMeasuredRate) {
  const MeasuredData m =
      test::MakeMeasurement(kIds, kKinds, kSignals, 100.0, 103.5, kMeasDt, kOffset, 0.0);
  AlignOptions o;
  o.offset = kOffset;
  const AlignedSignals a = Align(m, Sim(), o);
  const ComparisonMetrics cm = Compare(a);
  for (const ChannelMetrics& c : cm.channels) EXPECT_LT(c.nrmse_dynamic, kResampleNrmse) << c.id;
  EXPECT_EQ(a.samples(), static_cast<int>(m.t.size()));
}

TEST(Alignment, DropsAndCountsSamplesOutsideTheSimulation) {
  // Measured 99.5 … 104.7 s → simulated −0.18 … 5.02 s; the simulation spans 0 … 4 s.
  const MeasuredData m =
      test::MakeMeasurement(kIds, kKinds, kSignals, 99.5, 104.7, kMeasDt, kOffset, 0.0);
  AlignOptions o;
  o.offset = kOffset;
  const AlignedSignals a = Align(m, Sim(), o);
  int before = 0, after = 0;
  for (double t : m.t) {
    if (t + kOffset < 0) ++before;
    if (t + kOffset > 4.0) ++after;
  }
  EXPECT_GT(before, 0);
  EXPECT_GT(after, 0);
  EXPECT_EQ(a.alignment.dropped_before, before);
  EXPECT_EQ(a.alignment.dropped_after, after);
  EXPECT_EQ(a.alignment.kept + before + after, static_cast<int>(m.t.size()));
  EXPECT_GE(a.t_sim.front(), 0.0);
  EXPECT_LE(a.t_sim.back(), 4.0);
}

TEST(Alignment, ByPositionWhenTheFileHasOne) {
  const MeasuredData m = test::MakeMeasurement(kIds, kKinds, kSignals, 100.0, 103.5, kMeasDt,
                                               kOffset, 0.03, 5, /*with_station=*/true);
  const AlignedSignals a = Align(m, Sim());
  EXPECT_EQ(a.alignment.source, OffsetSource::kPosition);
  EXPECT_NEAR(a.alignment.offset, kOffset, 1e-9);  // exact stations: exact offset
  EXPECT_LT(a.alignment.position_spread, 1e-9);
  AlignOptions no_pos;
  no_pos.use_position = false;
  EXPECT_EQ(Align(m, Sim(), no_pos).alignment.source, OffsetSource::kCrossCorrelation);
}

TEST(Alignment, NoOverlapIsAnInputError) {
  const MeasuredData m =
      test::MakeMeasurement(kIds, kKinds, kSignals, 0.0, 1.0, kMeasDt, 0.0, 0.0);
  AlignOptions o;
  o.offset = 10.0;
  EXPECT_THROW(Align(m, Sim(), o), InputError);
}

TEST(Interpolation, LinearAndOutside) {
  const std::vector<double> x = {0, 1, 3}, y = {0, 2, 6};
  EXPECT_DOUBLE_EQ(InterpolateLinear(x, y, 2.0), 4.0);
  EXPECT_DOUBLE_EQ(InterpolateLinear(x, y, 3.0), 6.0);
  EXPECT_TRUE(std::isnan(InterpolateLinear(x, y, 3.1)));
  EXPECT_TRUE(std::isnan(InterpolateLinear(x, y, -0.1)));
}

// ResampleLinear walks increasing queries once instead of searching each: its values must be
// InterpolateLinear's bit for bit, for increasing, repeated, decreasing, outside and NaN queries.
TEST(Interpolation, ResampleEqualsPointwiseBitForBit) {
  std::vector<double> x, y;
  for (int i = 0; i < 200; ++i) {
    x.push_back(0.013 * i + 1e-4 * std::sin(3.0 * i));
    y.push_back(std::cos(0.7 * i) + 0.01 * i);
  }
  std::vector<double> q = {-0.5, x.front(), x.back(), x.back() + 1e-9, NAN, x[7], x[7]};
  for (int i = 0; i < 500; ++i) q.push_back(-0.1 + 0.0061 * i);  // increasing, past both ends
  for (int i = 0; i < 50; ++i) q.push_back(2.5 - 0.047 * i);     // decreasing
  const std::vector<double> r = ResampleLinear(x, y, q);
  ASSERT_EQ(r.size(), q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double p = InterpolateLinear(x, y, q[i]);
    if (std::isnan(p)) {
      EXPECT_TRUE(std::isnan(r[i])) << "query " << i;
    } else {
      EXPECT_EQ(r[i], p) << "query " << i << " at " << q[i];
    }
  }
}

// NRMSE of known signals: s = (1 + ε) m gives NRMSE ε exactly, peak error ε, correlation 1.
TEST(Metrics, KnownSignals) {
  std::vector<double> m, s1, s2, big_m, big_s;
  for (int i = 0; i < 1000; ++i) {
    const double v = std::sin(2 * test::kPi * i / 100.0);
    m.push_back(v);
    s1.push_back(1.1 * v);
    s2.push_back(v + 0.3 * std::cos(2 * test::kPi * i / 50.0));
  }
  const ChannelMetrics a = CompareChannel("a", m, s1);
  EXPECT_NEAR(a.nrmse, 0.1, 1e-12);
  EXPECT_NEAR(a.peak_error, 0.1, 1e-12);
  EXPECT_NEAR(a.correlation, 1.0, 1e-12);
  const ChannelMetrics b = CompareChannel("b", m, s2);
  EXPECT_NEAR(b.nrmse, 0.3, 1e-12);
  EXPECT_NEAR(b.correlation, 1 / std::sqrt(1 + 0.09), 1e-9);

  // Overall: channels equally weighted, whatever their unit: sqrt((0.1² + 0.3²)/2).
  AlignedSignals al;
  al.ids = {"G1", "W1R"};
  al.kinds = {ChannelKind::kGauge, ChannelKind::kTyreForce};
  for (double& v : s2) v *= 1e4;
  std::vector<double> m4 = m;
  for (double& v : m4) v *= 1e4;
  al.measured = {m, m4};
  al.simulated = {s1, s2};
  al.t.resize(m.size());
  const ComparisonMetrics cm = Compare(al);
  EXPECT_NEAR(cm.nrmse, std::sqrt((0.01 + 0.09) / 2), 1e-12);
  EXPECT_NE(cm.Table().find("| overall | 0.224"), std::string::npos) << cm.Table();
}

// The normalisation, by hand: m = 3 + sin (whole periods: mean 3, mean square 9 + 1/2), s = m +
// 0.3: RMS(e) = 0.3, NRMSE = 0.3/√9.5 = 0.0973 (over the RMS, static part included), dynamic
// NRMSE = 0.3/√0.5 = 0.424 (over the standard deviation); overall with a second channel of
// NRMSE 0.2 = √((0.3²/9.5 + 0.2²)/2): each channel by its own RMS, equally weighted.
TEST(Metrics, NormalisationByHand) {
  std::vector<double> m, s, m2, s2;
  for (int i = 0; i < 1000; ++i) {
    const double v = std::sin(2 * test::kPi * i / 100.0);
    m.push_back(3 + v);
    s.push_back(3 + v + 0.3);
    m2.push_back(50 * v);
    s2.push_back(50 * 1.2 * v);
  }
  const ChannelMetrics c = CompareChannel("G1", m, s);
  EXPECT_NEAR(c.rms_measured, std::sqrt(9.5), 1e-12);
  EXPECT_NEAR(c.rms_residual, 0.3, 1e-12);
  EXPECT_NEAR(c.nrmse, 0.3 / std::sqrt(9.5), 1e-12);
  EXPECT_NEAR(c.nrmse_dynamic, 0.3 / std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(c.peak_error, 0.3 / 4.0, 1e-12);  // max|s| = 4.3 against max|m| = 4
  EXPECT_NEAR(c.max_abs_residual, 0.3, 1e-12);
  AlignedSignals al;
  al.ids = {"G1", "S1"};
  al.kinds = {ChannelKind::kGauge, ChannelKind::kGauge};
  al.measured = {m, m2};
  al.simulated = {s, s2};
  al.t.resize(m.size());
  const ComparisonMetrics cm = Compare(al);
  EXPECT_NEAR(cm.channels[1].nrmse, 0.2, 1e-12);
  EXPECT_NEAR(cm.nrmse, std::sqrt((0.09 / 9.5 + 0.04) / 2), 1e-12);
  EXPECT_NEAR(cm.nrmse_dynamic, std::sqrt((0.09 / 0.5 + 0.04) / 2), 1e-9);
}

TEST(Metrics, DynamicNrmseIgnoresTheStaticPart) {
  std::vector<double> m, s;
  for (int i = 0; i < 1000; ++i) {
    const double v = std::sin(2 * test::kPi * i / 100.0);
    m.push_back(100 + v);
    s.push_back(100 + 1.1 * v);
  }
  const ChannelMetrics c = CompareChannel("W1R", m, s);
  EXPECT_NEAR(c.nrmse_dynamic, 0.1, 1e-9);
  EXPECT_LT(c.nrmse, 0.001);
}

}  // namespace
}  // namespace vbi
