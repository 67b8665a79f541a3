// influence_lines_test.cpp — the girder's influence lines (bridge/influence_lines.hpp) against
// closed forms: every ordinate of moment, shear and reaction against the three-moment
// (Clapeyron) solution of the continuous beam, deflections at the nodes against its elastic
// line, and the reaction lines against Müller-Breslau's principle (the line of a support's
// reaction is the deflected shape of the beam without that support, under a force there,
// scaled to 1 at the support) — an independent construction of the same line.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/bridge/fe_girder.hpp"
#include "vbi/bridge/influence_lines.hpp"
#include "verification/benchmarks/three_moment.hpp"

namespace vbi {
namespace {

namespace bm = benchmarks;

// The issue-18 engineer's bridge: 25 + 32 + 25 m, a stiffer middle span, 8/10/8 elements.
BridgeSpec GirderOf(const std::vector<std::pair<double, double>>& spans, int elements_per_10m) {
  BridgeSpec b;
  b.name = "test";
  b.damping_ratio = 0.02;
  for (const auto& [L, EI] : spans) {
    SpanSpec s;
    s.length = L;
    s.EI = EI;
    s.mass_per_length = 2500;
    s.elements = std::max(2, static_cast<int>(std::lround(L / 10.0 * elements_per_10m)));
    b.spans.push_back(s);
  }
  return b;
}

std::vector<bm::StaticSpan> Spans(const BridgeSpec& b) {
  std::vector<bm::StaticSpan> s;
  for (const SpanSpec& sp : b.spans) s.push_back({sp.length, sp.EI});
  return s;
}

// Largest differences of one bridge's lines from the closed forms, relative to the largest
// ordinate of each kind.
struct Worst {
  double moment = 0, shear = 0, reaction = 0, deflection = 0;
};

Worst CompareWithThreeMoment(const BridgeSpec& b) {
  const FeGirder fe(b);
  std::vector<ResponseSection> secs = ResponseSectionsOf(b);
  // Sections inside elements too (not at nodes): moment and shear are exact there as well.
  const double L = fe.length();
  for (int k = 1; k < 9; ++k) secs.push_back({"q" + std::to_string(k), L * (k + 0.37) / 9.4});
  const GirderResponses rec(fe, secs);
  const InfluenceLines il = ComputeInfluenceLines(rec, InfluenceStations(fe, 4));
  const auto spans = Spans(b);
  const std::vector<double>& nodes = fe.node_stations();
  auto at_node = [&](double x) {
    for (double n : nodes)
      if (std::abs(n - x) < 1e-9 * L) return true;
    return false;
  };
  Worst w;
  double mmax = 0, dmax = 0;
  for (std::size_t k = 0; k < il.stations.size(); ++k) {
    const double xP = il.stations[k];
    const GirderResponseValues& v = il.values[k];
    for (std::size_t i = 0; i < secs.size(); ++i) {
      const double x = secs[i].station;
      const double m = bm::ContinuousBeamMoment(spans, 1.0, xP, x);
      mmax = std::max(mmax, std::abs(m));
      w.moment = std::max(w.moment, std::abs(v.moment[i] - m));
      if (at_node(x) && at_node(xP)) {
        const double d = bm::ContinuousBeamDeflection(spans, 1.0, xP, x);
        dmax = std::max(dmax, std::abs(d));
        w.deflection = std::max(w.deflection, std::abs(v.deflection[i] - d));
      }
      if (std::abs(x - xP) < 1e-9 * L) continue;  // the shear jumps under the load
      const double eps = 1e-7 * L;  // beside the section: V is constant there (no load between)
      if (std::isfinite(v.shear_right[i]) && x + eps < L)
        w.shear = std::max(w.shear, std::abs(v.shear_right[i] - bm::ContinuousBeamShear(spans, 1.0, xP, x + eps)));
      if (std::isfinite(v.shear_left[i]) && x - eps > 0)
        w.shear = std::max(w.shear, std::abs(v.shear_left[i] - bm::ContinuousBeamShear(spans, 1.0, xP, x - eps)));
    }
    const auto R = bm::ContinuousBeamReactions(spans, 1.0, xP);
    for (std::size_t s = 0; s < R.size(); ++s) w.reaction = std::max(w.reaction, std::abs(v.reaction[s] - R[s]));
  }
  w.moment /= mmax;  // shear and reaction ordinates are of order 1 already
  w.deflection /= dmax;
  return w;
}

// Round-off of the sparse K⁻¹ (measured 1e-13 to 1e-11): 1e-9 of the largest ordinate.
constexpr double kRoundOff = 1e-9;

TEST(InfluenceLines, EqualThreeMomentOnAThreeSpanGirderWithAStifferMiddleSpan) {
  const Worst w = CompareWithThreeMoment(GirderOf({{25, 8e9}, {32, 1.4e10}, {25, 8e9}}, 4));
  EXPECT_LT(w.moment, kRoundOff);
  EXPECT_LT(w.shear, 1e-6);  // eps = 1e-7 L: the closed form's V beside the section
  EXPECT_LT(w.reaction, kRoundOff);
  EXPECT_LT(w.deflection, kRoundOff);
}

TEST(InfluenceLines, EqualThreeMomentOnTheShippedBridges) {
  for (const char* f : {VBI_SOURCE_DIR "/bridges/two_span_30m.toml", VBI_SOURCE_DIR "/bridges/brushy_creek.toml"}) {
    const Worst w = CompareWithThreeMoment(LoadBridgeFile(f));
    EXPECT_LT(w.moment, kRoundOff) << f;
    EXPECT_LT(w.shear, 1e-6) << f;
    EXPECT_LT(w.reaction, kRoundOff) << f;
    EXPECT_LT(w.deflection, kRoundOff) << f;
  }
}

// Two equal spans: the closed form by hand, M_B = −P a (L² − a²)/(4 L²) for a force in span 1
// (Clapeyron with M_A = M_C = 0), so the pier moment's line is largest in magnitude at
// a = L/√3, −L/(6√3) = −0.0962 L.
TEST(InfluenceLines, PierMomentOfTwoEqualSpansByHand) {
  const double L = 30;
  const BridgeSpec b = GirderOf({{L, 1.26e10}, {L, 1.26e10}}, 6);
  const FeGirder fe(b);
  const GirderResponses rec(fe, ResponseSectionsOf(b));
  const InfluenceLines il = ComputeInfluenceLines(rec, InfluenceStations(fe, 8));
  std::size_t pier = 0;
  while (rec.sections()[pier].name != "P1") ++pier;
  double worst = 0, least = 0;
  for (std::size_t k = 0; k < il.stations.size(); ++k) {
    const double a = il.stations[k];
    const double mb = a <= L ? -a * (L * L - a * a) / (4 * L * L) : -(2 * L - a) * (L * L - (2 * L - a) * (2 * L - a)) / (4 * L * L);
    worst = std::max(worst, std::abs(il.values[k].moment[pier] - mb));
    least = std::min(least, il.values[k].moment[pier]);
  }
  EXPECT_LT(worst, kRoundOff * L);
  // The stations are every 30/48 m; the extreme at a = 17.32 m lies between two of them.
  EXPECT_NEAR(least, -L / (6 * std::sqrt(3.0)), 2e-4 * L);
}

// Müller-Breslau: the reaction line of support k is the deflected shape of the beam without
// that support under a force at it, divided by the deflection there (uniform EI, so the two
// spans beside the support merge into one span of the released beam).
TEST(InfluenceLines, ReactionLinesAreMullerBreslauShapes) {
  const double EI = 3e9;
  const BridgeSpec b = GirderOf({{20, EI}, {20, EI}, {20, EI}}, 5);
  const FeGirder fe(b);
  const GirderResponses rec(fe, ResponseSectionsOf(b));
  const InfluenceLines il = ComputeInfluenceLines(rec, InfluenceStations(fe, 3));
  // Support P1 (index 1, station 20 m) released: spans 40 + 20.
  const std::vector<bm::StaticSpan> released = {{40, EI}, {20, EI}};
  const double d11 = bm::ContinuousBeamDeflection(released, 1.0, 20.0, 20.0);
  double worst = 0;
  for (std::size_t k = 0; k < il.stations.size(); ++k) {
    const double shape = bm::ContinuousBeamDeflection(released, 1.0, 20.0, il.stations[k]) / d11;
    worst = std::max(worst, std::abs(il.values[k].reaction[1] - shape));
  }
  EXPECT_LT(worst, kRoundOff);
  // The end support A1 released: a 60 m overhang from P1 is not a beam on pinned supports;
  // instead check A1's line is 1 at A1, 0 at every other support (the principle's boundary values).
  EXPECT_NEAR(il.values.front().reaction[0], 1.0, kRoundOff);
  for (std::size_t k = 0; k < il.stations.size(); ++k)
    for (double s : {20.0, 40.0, 60.0})
      if (std::abs(il.stations[k] - s) < 1e-9) EXPECT_NEAR(il.values[k].reaction[0], 0.0, kRoundOff);
}

TEST(InfluenceLines, StationsAreEveryNodeAndPointsBetween) {
  const BridgeSpec b = GirderOf({{10, 1e9}, {20, 1e9}}, 2);  // 2 + 4 elements
  const FeGirder fe(b);
  const std::vector<double> s = InfluenceStations(fe, 4);
  ASSERT_EQ(s.size(), 6u * 4 + 1);
  EXPECT_DOUBLE_EQ(s.front(), 0.0);
  EXPECT_DOUBLE_EQ(s[1], 1.25);
  EXPECT_DOUBLE_EQ(s.back(), 30.0);
  for (std::size_t k = 1; k < s.size(); ++k) EXPECT_GT(s[k], s[k - 1]);
}

}  // namespace
}  // namespace vbi
