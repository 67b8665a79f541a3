// impact_test.cpp — the impact Monte Carlo: identical results for a seed whatever the number
// of threads, a different seed gives different roads, the quantile used for p95, and every code
// value beside the statistics against a hand calculation (docs/bridge_impact.md, the table of
// code values): AASHTO Standard 3.8.2.1 I = 50/(L + 125) <= 0.30 with L [ft] per 3.8.2.2, AASHTO
// LRFD Table 3.6.2.1-1, CSA S6-14 3.8.4.5.3 and EN 1991-2 4.6.1(6).
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/core/units.hpp"
#include "vbi/studies/impact/impact.hpp"

namespace vbi {
namespace {

ImpactOptions Small(int threads, unsigned long long seed) {
  ImpactOptions o;
  o.bridge = VBI_SOURCE_DIR "/bridges/brushy_creek.toml";
  o.vehicle = VBI_SOURCE_DIR "/vehicles/brushy_creek_truck.toml";
  o.classes = {"B", "C"};
  o.speeds = {50 * unit::kMph};
  o.speed_texts = {"50 mph"};
  o.samples = 4;
  o.seed = seed;
  o.threads = threads;
  o.approach = 30.0;
  return o;
}

std::vector<double> Values(const ImpactResult& r) {
  std::vector<double> v;
  for (const auto& s : r.samples) v.push_back(s.value);
  for (const auto& x : r.rows) {
    v.push_back(x.mean);
    v.push_back(x.p95);
  }
  return v;
}

TEST(Impact, SameSeedSameResultWhateverTheThreads) {
  const auto dir = std::filesystem::temp_directory_path() / "vbi_impact_test";
  const ImpactResult one = RunImpact(Small(1, 7), dir / "a/impact_experiment.toml");
  const ImpactResult three = RunImpact(Small(3, 7), dir / "b/impact_experiment.toml");
  ASSERT_FALSE(one.samples.empty());
  const auto a = Values(one), b = Values(three);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)  // bit for bit (NaN where a static peak is 0)
    EXPECT_TRUE(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))) << i << ": " << a[i] << " vs " << b[i];
  ASSERT_EQ(one.rows.size(), three.rows.size());
  for (std::size_t i = 0; i < one.rows.size(); ++i) {
    EXPECT_EQ(one.rows[i].location, three.rows[i].location);
    EXPECT_EQ(one.rows[i].code, three.rows[i].code);
  }
  const ImpactResult other = RunImpact(Small(2, 8), dir / "c/impact_experiment.toml");
  EXPECT_NE(Values(one), Values(other));
  // Samples differ from each other (different roads and vehicles per sample).
  EXPECT_NE(one.samples[0].value, one.samples[1].value);
  std::filesystem::remove_all(dir);
}

TEST(Impact, QuantileType7) {
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4, 5}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(Quantile({5, 1, 4, 2, 3}, 0.95), 4.8);
  EXPECT_DOUBLE_EQ(Quantile({2}, 0.95), 2.0);
}

// The p95's distribution-free interval, ranks by hand from Binomial(n, 0.95) (a 2.5 % tail each
// side): n = 20: l = 17, no upper rank (0.95^20 = 0.36 > 0.025: "p95" is about the largest);
// n = 100: l = 90 (P(B <= 89) = 0.0115, P(B <= 90) = 0.0282), u = 100 (P(B >= 99) = 0.037,
// P(B = 100) = 0.0059).
TEST(Impact, QuantileConfidenceFromOrderStatistics) {
  std::vector<double> v20, v100;
  for (int k = 1; k <= 20; ++k) v20.push_back(k);
  for (int k = 100; k >= 1; --k) v100.push_back(k);  // (unsorted: the function sorts)
  const auto [l20, u20] = QuantileConfidence(v20, 0.95, 0.95);
  EXPECT_DOUBLE_EQ(l20, 17.0);
  EXPECT_TRUE(std::isnan(u20));
  const auto [l100, u100] = QuantileConfidence(v100, 0.95, 0.95);
  EXPECT_DOUBLE_EQ(l100, 90.0);
  EXPECT_DOUBLE_EQ(u100, 100.0);
  // The median of 9: ranks 2 and 8 (P(B <= 1) = 0.0195, P(B <= 2) = 0.0898).
  const auto [lm, um] = QuantileConfidence({1, 2, 3, 4, 5, 6, 7, 8, 9}, 0.5, 0.95);
  EXPECT_DOUBLE_EQ(lm, 2.0);
  EXPECT_DOUBLE_EQ(um, 8.0);
  // The default sample count bounds the interval (issue 18: 20 did not).
  EXPECT_GE(ImpactOptions{}.samples, 72);
}

// impact.md's governing tables: the moment's sagging and hogging apart, each naming the
// location of its largest p95, with the code values as columns (issue 18: the one "governing"
// table showed the span's sagging moment, the larger pier hogging one was not in it).
TEST(Impact, GoverningTablesSplitSaggingAndHogging) {
  std::vector<ImpactRow> rows;
  auto add = [&](const char* resp, const char* loc, const char* sense, double p95) {
    for (const auto& [code, value] : {std::pair{"AASHTO LRFD Table 3.6.2.1-1 all other limit states", 0.33},
                                      std::pair{"CSA S6-14 3.8.4.5.3 (3 axles)", 0.25}}) {
      ImpactRow r;
      r.response = resp;
      r.location = loc;
      r.roughness = "B";
      r.speed_text = "100 km/h";
      r.mean = p95 / 2;
      r.p95 = p95;
      r.p95_low = p95 - 0.05;
      r.p95_high = NAN;
      r.sense = sense;
      r.code = code;
      r.code_value = value;
      r.exceeds = p95 > value;
      rows.push_back(r);
    }
  };
  add("moment", "M1", "sagging", 0.234);
  add("moment", "G1", "sagging", 0.200);
  add("moment", "P1", "hogging", 0.333);
  const std::string md = ImpactGoverningMarkdown(rows);
  EXPECT_NE(md.find("### moment, sagging\n"), std::string::npos) << md;
  EXPECT_NE(md.find("### moment, hogging\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| B | 100 km/h | M1 | 0.117 | 0.234 | [0.184, above the largest sample] | 0.330 | 0.250 |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| B | 100 km/h | P1 | 0.167 | 0.333 | [0.283, above the largest sample] | 0.330 **exceeded** | "
                    "0.250 **exceeded** |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| AASHTO LRFD Table 3.6.2.1-1 all other limit states | CSA S6-14 3.8.4.5.3 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("G1"), std::string::npos) << md;  // not the governing sagging location
}

// --- Code values, each against its hand calculation ---------------------------------------
// Code values are exact arithmetic on literals: compared to 1e-12.
constexpr double kCodeTol = 1e-12;

// Support stations [m] of a shipped bridge: 0 and the running sum of its spans.
std::vector<double> Supports(const char* bridge) {
  const BridgeSpec b = LoadBridgeFile(std::filesystem::path(VBI_SOURCE_DIR) / bridge);
  std::vector<double> x = {0.0};
  for (const auto& s : b.spans) x.push_back(x.back() + s.length);
  return x;
}

// The code of `name` among `codes` (fails the test when it is not there).
ImpactCode Named(const std::vector<ImpactCode>& codes, const std::string& name) {
  for (const auto& c : codes)
    if (c.name.find(name) != std::string::npos) return c;
  ADD_FAILURE() << "no code \"" << name << "\"";
  return {};
}

TEST(ImpactCodes, AashtoStandardOnBrushyCreek) {
  const std::vector<double> s = Supports("bridges/brushy_creek.toml");  // 3 x 50 ft
  ASSERT_EQ(s.size(), 4u);
  const double ft = unit::kFoot;
  // Inside span 1 (M1, 25 ft): L = the span = 50 ft.
  EXPECT_NEAR(AashtoLoadedLengthFt("M1", 25 * ft, s, "moment"), 50.0, 1e-9);
  auto std_code = [&](const std::string& resp, const std::string& loc, double x) {
    return Named(GirderImpactCodes(resp, loc, x, s, 2, UnitSystem::kUS), "AASHTO Standard");
  };
  const ImpactCode m1 = std_code("moment", "M1", 25 * ft);
  EXPECT_NEAR(m1.value, 50.0 / (50.0 + 125.0), kCodeTol);  // 0.2857: L = 50 ft, AASHTO Std 3.8.2.1
  EXPECT_NE(m1.name.find("L = 50 ft"), std::string::npos) << m1.name;
  EXPECT_NEAR(std_code("deflection", "G1", 12.5 * ft).value, 50.0 / (50.0 + 125.0), kCodeTol);
  // At the interior support P2 (50 ft): the mean of the adjacent spans, (50 + 50)/2 = 50 ft
  // (3.8.2.2(e), negative moment; the reaction likewise).
  EXPECT_NEAR(std_code("moment", "P2", 50 * ft).value, 50.0 / (50.0 + 125.0), kCodeTol);
  EXPECT_NEAR(std_code("reaction", "P2", 50 * ft).value, 50.0 / (50.0 + 125.0), kCodeTol);
  // The shear beside P2: the span on that side, 50 ft.
  EXPECT_NEAR(std_code("shear", "P2 right", 50 * ft).value, 50.0 / (50.0 + 125.0), kCodeTol);
  // The shear at midspan M2 (75 ft): the loaded length to the far reaction, 25 ft
  // (3.8.2.2(d)): 50/(25 + 125) = 0.333 > 0.30, so the cap.
  EXPECT_NEAR(AashtoLoadedLengthFt("M2", 75 * ft, s, "shear"), 25.0, 1e-9);
  EXPECT_NEAR(std_code("shear", "M2", 75 * ft).value, 0.30, kCodeTol);
  // The shear at G4 (66 ft 8 in, a third point of span 2): the far reaction is P3 at 100 ft,
  // L = 100 - 66.667 = 33.33 ft: capped 0.30.
  EXPECT_NEAR(AashtoLoadedLengthFt("G4", (66 + 8.0 / 12) * ft, s, "shear"), 100.0 - (66 + 8.0 / 12), 1e-9);
}

TEST(ImpactCodes, AashtoStandardOnTheTwoSpan30mBridgeInSi) {
  const std::vector<double> s = Supports("bridges/two_span_30m.toml");  // 2 x 30 m
  ASSERT_EQ(s.size(), 3u);
  const double L = 30.0 / 0.3048;  // 98.43 ft
  const std::vector<ImpactCode> g1 = GirderImpactCodes("moment", "G1", 15.0, s, 5, UnitSystem::kSI);
  const ImpactCode a = Named(g1, "AASHTO Standard");
  EXPECT_NEAR(a.value, 50.0 / (98.425196850393701 + 125.0), kCodeTol);  // 0.2238: L = 98.43 ft
  EXPECT_NEAR(a.value, 50.0 / (L + 125.0), kCodeTol);
  EXPECT_NE(a.name.find("L = 98.43 ft (30 m)"), std::string::npos) << a.name;
  // Interior support P1 (30 m): (30 + 30)/2 m = 98.43 ft; the shear beside it: one span.
  EXPECT_NEAR(Named(GirderImpactCodes("reaction", "P1", 30.0, s, 5, UnitSystem::kSI), "AASHTO Standard").value,
              50.0 / (L + 125.0), kCodeTol);
  EXPECT_NEAR(Named(GirderImpactCodes("shear", "P1 left", 30.0, s, 5, UnitSystem::kSI), "AASHTO Standard").value,
              50.0 / (L + 125.0), kCodeTol);
  // The shear at midspan G1: L = 15 m = 49.21 ft, 50/(49.21 + 125) = 0.2870.
  EXPECT_NEAR(Named(GirderImpactCodes("shear", "G1", 15.0, s, 5, UnitSystem::kSI), "AASHTO Standard").value,
              50.0 / (15.0 / 0.3048 + 125.0), kCodeTol);
  // US labels carry no metres.
  EXPECT_EQ(Named(GirderImpactCodes("moment", "G1", 15.0, s, 5, UnitSystem::kUS), "AASHTO Standard").name.find(" m)"),
            std::string::npos);
}

// Unequal spans tell the interior-support rule from "the span": 60 ft + 100 ft.
TEST(ImpactCodes, AashtoStandardInteriorSupportIsTheMeanOfTheAdjacentSpans) {
  const double ft = unit::kFoot;
  const std::vector<double> s = {0.0, 60 * ft, 160 * ft};
  auto I = [&](const std::string& resp, const std::string& loc, double x) {
    return Named(GirderImpactCodes(resp, loc, x, s, 3, UnitSystem::kUS), "AASHTO Standard").value;
  };
  EXPECT_NEAR(I("moment", "P1", 60 * ft), 50.0 / ((60.0 + 100.0) / 2 + 125.0), kCodeTol);    // L = 80 ft: 0.2439
  EXPECT_NEAR(I("reaction", "P1", 60 * ft), 50.0 / ((60.0 + 100.0) / 2 + 125.0), kCodeTol);
  EXPECT_NEAR(I("shear", "P1 left", 60 * ft), 50.0 / (60.0 + 125.0), kCodeTol);    // L = 60 ft: 0.2703
  EXPECT_NEAR(I("shear", "P1 right", 60 * ft), 50.0 / (100.0 + 125.0), kCodeTol);  // L = 100 ft: 0.2222
  EXPECT_NEAR(I("moment", "M2", 110 * ft), 50.0 / (100.0 + 125.0), kCodeTol);      // in span 2: its 100 ft
  EXPECT_NEAR(I("shear", "M2", 110 * ft), 50.0 / (50.0 + 125.0), kCodeTol);        // to the far reaction: 50 ft
  EXPECT_NEAR(I("shear", "Q", 85 * ft), 50.0 / (75.0 + 125.0), kCodeTol);          // 25 ft into span 2: 75 ft
  EXPECT_NEAR(I("moment", "A1", 0.0), 50.0 / (60.0 + 125.0), kCodeTol);            // end support: its span
  EXPECT_NEAR(I("reaction", "A2", 160 * ft), 50.0 / (100.0 + 125.0), kCodeTol);
}

// I = 50/(L + 125) reaches 0.30 at L = 50/0.30 − 125 = 41.67 ft: shorter spans get the cap.
TEST(ImpactCodes, AashtoStandardCapForSpansUnder41_67Ft) {
  EXPECT_NEAR(AashtoStandardImpact(50.0 / 0.30 - 125.0), 0.30, kCodeTol);
  EXPECT_NEAR(AashtoStandardImpact(30.0), 0.30, kCodeTol);   // 50/155 = 0.32 -> 0.30
  EXPECT_NEAR(AashtoStandardImpact(41.0), 0.30, kCodeTol);   // 50/166 = 0.301 -> 0.30
  EXPECT_NEAR(AashtoStandardImpact(42.0), 50.0 / (42.0 + 125.0), kCodeTol);  // 0.2994
  const double ft = unit::kFoot;
  const std::vector<double> s = {0.0, 40 * ft};
  const ImpactCode c = Named(GirderImpactCodes("moment", "M1", 20 * ft, s, 2, UnitSystem::kUS), "AASHTO Standard");
  EXPECT_NEAR(c.value, 0.30, kCodeTol);  // L = 40 ft
  EXPECT_NE(c.name.find("L = 40 ft"), std::string::npos) << c.name;
}

TEST(ImpactCodes, LrfdCsaAndEurocodeValues) {
  const std::vector<double> s = {0.0, 15.24};
  const std::vector<ImpactCode> g = GirderImpactCodes("moment", "M1", 7.62, s, 2, UnitSystem::kUS);
  EXPECT_NEAR(Named(g, "LRFD Table 3.6.2.1-1 all other limit states").value, 0.33, kCodeTol);  // 33 %
  EXPECT_NEAR(Named(g, "LRFD Table 3.6.2.1-1 fatigue and fracture").value, 0.15, kCodeTol);    // 15 %
  EXPECT_EQ(g.size(), 4u);
  // CSA S6-14 3.8.4.5.3: 0.40 one axle, 0.30 two, 0.25 three or more.
  EXPECT_NEAR(CsaS6Allowance(1), 0.40, kCodeTol);
  EXPECT_NEAR(CsaS6Allowance(2), 0.30, kCodeTol);
  EXPECT_NEAR(CsaS6Allowance(3), 0.25, kCodeTol);
  EXPECT_NEAR(CsaS6Allowance(5), 0.25, kCodeTol);
  EXPECT_NEAR(Named(g, "CSA S6-14 3.8.4.5.3 (2 axles)").value, 0.30, kCodeTol);
  EXPECT_NEAR(Named(GirderImpactCodes("moment", "M1", 7.62, s, 1, UnitSystem::kUS), "CSA S6-14 3.8.4.5.3 (1 axle)").value,
              0.40, kCodeTol);
  EXPECT_NEAR(Named(GirderImpactCodes("moment", "M1", 7.62, s, 5, UnitSystem::kUS), "CSA S6-14 3.8.4.5.3 (5 axles)").value,
              0.25, kCodeTol);
  // The deck: LRFD deck joints 75 %, all other limit states 33 %, EN 1991-2 4.6.1(6)
  // Δφ_fat = 1.30 at an expansion joint (impact 1.30 − 1 = 0.30), report 108-1F 150–200 %.
  const std::vector<ImpactCode> d = DeckImpactCodes();
  EXPECT_NEAR(Named(d, "LRFD Table 3.6.2.1-1 deck joints").value, 0.75, kCodeTol);
  EXPECT_NEAR(Named(d, "LRFD Table 3.6.2.1-1 all other limit states").value, 0.33, kCodeTol);
  EXPECT_NEAR(Named(d, "EN 1991-2 4.6.1(6)").value, 1.30 - 1.0, kCodeTol);
  EXPECT_NEAR(Named(d, "lower end (150 %)").value, 1.50, kCodeTol);
  EXPECT_NEAR(Named(d, "upper end (200 %)").value, 2.00, kCodeTol);
}

// The Monte Carlo's rows carry those values (one sample, one class, one speed): the AASHTO
// Standard value of every girder row on Brushy Creek with its loaded length, and the CSA value
// for the two-axle truck.
TEST(ImpactCodes, RowsOfARunCarryTheCodeValues) {
  ImpactOptions o = Small(1, 3);
  o.classes = {"A"};
  o.samples = 1;
  const auto dir = std::filesystem::temp_directory_path() / "vbi_impact_codes_test";
  const ImpactResult r = RunImpact(o, dir / "impact_experiment.toml");
  std::filesystem::remove_all(dir);
  int girder = 0, deck = 0;
  for (const auto& x : r.rows) {
    if (x.response == "deck_impact") {
      if (x.code.find("deck joints") != std::string::npos) EXPECT_NEAR(x.code_value, 0.75, kCodeTol);
      ++deck;
      continue;
    }
    if (x.code.find("AASHTO Standard") != std::string::npos) {
      // 50-ft spans: 0.2857 (L = 50 ft) except the shear inside a span (L < 50 ft: the cap).
      const bool shear_inside = x.response == "shear" && x.location.find(' ') == std::string::npos &&
                                x.location[0] != 'A' && x.location[0] != 'P';
      if (shear_inside) {
        EXPECT_NEAR(x.code_value, 0.30, kCodeTol) << x.location;
      } else {
        EXPECT_NEAR(x.code_value, 50.0 / (50.0 + 125.0), kCodeTol) << x.response << " at " << x.location;
        EXPECT_NE(x.code.find("L = 50 ft"), std::string::npos) << x.code;
      }
      ++girder;
    }
    if (x.code.find("CSA") != std::string::npos) {
      EXPECT_NEAR(x.code_value, 0.30, kCodeTol);
      EXPECT_NE(x.code.find("(2 axles)"), std::string::npos) << x.code;
    }
  }
  EXPECT_GT(girder, 10);
  EXPECT_EQ(deck, 5);
}

}  // namespace
}  // namespace vbi
