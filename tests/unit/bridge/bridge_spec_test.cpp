// bridge_spec_test.cpp — reading bridge files: values and units, defaults, and error texts
// that name file, line, key, value and rule.
#include "vbi/bridge/bridge_spec.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/bridge/girder_responses.hpp"
#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/units.hpp"

namespace vbi {
namespace {

// Unit conversions are exact products of defined factors: only round-off differs.
constexpr double kRoundOff = 1e-12;

const char* kFull = R"(schema = 1
kind = "bridge"
name = "test girder"
form = "modal"
modes = 6
girder_load_fraction = "60 %"
[damping]
kind = "rayleigh"
ratio = "2 %"
frequencies = ["10 Hz", "40 Hz"]
[[span]]
length = "50 ft"
EI = "1.1e7 kip*in^2"
mass_per_length = "1500 kg/m"
elements = 10
[[span]]
length = "20 m"
EI = "3e9 N*m^2"
mass_per_length = "100 lbm/ft"
elements = 4
[[gauge]]
name = "G1"
station = "12.5 ft"
)";

// Parses, reads and finishes; returns the error text ("" if none).
std::string ErrorOf(const std::string& text) {
  try {
    ParseBridge(text, "test.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A minimal bridge file whose first (only) span has the lines `span_lines` (from line 7).
std::string WithSpan(const std::string& span_lines) {
  return std::string("schema = 1\nkind = \"bridge\"\nname = \"b\"\n[damping]\nratio = \"2 %\"\n"
                     "[[span]]\n") + span_lines;
}

TEST(bridge_spec, ReadsEveryKeyWithUnits) {
  const BridgeSpec b = ParseBridge(kFull, "test.toml");
  EXPECT_EQ(b.name, "test girder");
  EXPECT_EQ(b.form, "modal");
  EXPECT_EQ(b.n_modes, 6);
  EXPECT_EQ(b.cutoff_hz, 0.0);
  EXPECT_NEAR(b.girder_load_fraction, 0.6, kRoundOff);
  EXPECT_EQ(b.damping_kind, "rayleigh");
  EXPECT_NEAR(b.damping_ratio, 0.02, kRoundOff);
  EXPECT_NEAR(b.rayleigh_freqs_hz[0], 10.0, kRoundOff);
  EXPECT_NEAR(b.rayleigh_freqs_hz[1], 40.0, kRoundOff);
  ASSERT_EQ(b.spans.size(), 2u);
  EXPECT_NEAR(b.spans[0].length, 50 * unit::kFoot, kRoundOff);
  const double kip_in2 = 1e3 * unit::kPoundForce * unit::kInch * unit::kInch;
  EXPECT_NEAR(b.spans[0].EI / (1.1e7 * kip_in2), 1.0, kRoundOff);
  EXPECT_NEAR(b.spans[0].mass_per_length, 1500.0, kRoundOff);
  EXPECT_EQ(b.spans[0].elements, 10);
  EXPECT_NEAR(b.spans[1].mass_per_length / (100 * 0.45359237 / unit::kFoot), 1.0, kRoundOff);
  EXPECT_EQ(b.total_elements(), 14);
  EXPECT_NEAR(b.length(), 50 * unit::kFoot + 20.0, kRoundOff);
  ASSERT_EQ(b.gauges.size(), 1u);
  EXPECT_EQ(b.gauges[0].name, "G1");
  EXPECT_NEAR(b.gauges[0].station, 12.5 * unit::kFoot, kRoundOff);
  EXPECT_FALSE(b.gauges[0].instrument);  // no [gauge.instrument]: an ideal gauge
  const auto xs = b.support_stations();
  ASSERT_EQ(xs.size(), 3u);
  EXPECT_NEAR(xs[1], 50 * unit::kFoot, kRoundOff);
}

TEST(bridge_spec, DefaultsAndCutoff) {
  const BridgeSpec b = ParseBridge(WithSpan("length = \"20 m\"\nEI = \"3e9 N*m^2\"\n"
                                            "mass_per_length = \"1500 kg/m\"\nelements = 10\n") +
                                       "", "d.toml");
  EXPECT_EQ(b.form, "fe");
  EXPECT_EQ(b.damping_kind, "rayleigh");
  EXPECT_EQ(b.rayleigh_freqs_hz[0], 0.0);  // "not given": f1 and f3 of the model
  EXPECT_EQ(b.n_modes, 10);
  EXPECT_EQ(b.girder_load_fraction, 1.0);
  EXPECT_TRUE(b.gauges.empty());

  const BridgeSpec c = ParseBridge(
      "schema = 1\nkind = \"bridge\"\nname = \"c\"\ncutoff = \"60 Hz\"\n[damping]\nkind = "
      "\"modal\"\nratio = \"1.5 %\"\n[[span]]\nlength = \"20 m\"\nEI = \"3e9 N*m^2\"\n"
      "mass_per_length = \"1500 kg/m\"\nelements = 10\n",
      "c.toml");
  EXPECT_NEAR(c.cutoff_hz, 60.0, kRoundOff);
  EXPECT_EQ(c.damping_kind, "modal");
  EXPECT_NEAR(c.damping_ratio, 0.015, kRoundOff);
}

TEST(bridge_spec, UnknownKeyNamesLineAndKey) {
  const std::string e = ErrorOf(WithSpan("length = \"20 m\"\nEI = \"3e9 N*m^2\"\n"
                                         "mass_per_length = \"1500 kg/m\"\nelements = 10\n"
                                         "colour = \"red\"\n"));
  EXPECT_NE(e.find("test.toml:11: span[0].colour: unknown key"), std::string::npos) << e;
}

TEST(bridge_spec, MissingUnitNamesLineKeyValue) {
  const std::string e = ErrorOf(WithSpan("length = \"20\"\nEI = \"3e9 N*m^2\"\n"
                                         "mass_per_length = \"1500 kg/m\"\nelements = 10\n"));
  EXPECT_NE(e.find("test.toml:7: span[0].length = \"20\": a number needs a unit"),
            std::string::npos) << e;
  EXPECT_NE(e.find("a length, e.g. \"50 ft\""), std::string::npos) << e;
}

TEST(bridge_spec, WrongDimensionNamesExpected) {
  const std::string e = ErrorOf(WithSpan("length = \"20 m\"\nEI = \"3e9 N*m\"\n"
                                         "mass_per_length = \"1500 kg/m\"\nelements = 10\n"));
  EXPECT_NE(e.find("test.toml:8: span[0].EI = \"3e9 N*m\": wrong dimension"), std::string::npos)
      << e;
  EXPECT_NE(e.find("bending stiffness EI"), std::string::npos) << e;
}

TEST(bridge_spec, NegativeEIIsAPhysicsError) {
  const std::string e = ErrorOf(WithSpan("length = \"20 m\"\nEI = \"-3e9 N*m^2\"\n"
                                         "mass_per_length = \"1500 kg/m\"\nelements = 10\n"));
  EXPECT_NE(e.find("test.toml:8: span[0].EI = \"-3e9 N*m^2\": must be > 0"), std::string::npos)
      << e;
}

TEST(bridge_spec, ReportsAllProblemsAtOnce) {
  const std::string e = ErrorOf(
      "schema = 1\nkind = \"bridge\"\nname = \"b\"\nmodes = 5\ncutoff = \"50 Hz\"\n"
      "girder_load_fraction = \"120 %\"\n"
      "[damping]\nkind = \"modal\"\nratio = \"100 %\"\nfrequencies = [\"1 Hz\", \"2 Hz\"]\n"
      "[[span]]\nlength = \"20 m\"\nEI = \"3e9 N*m^2\"\nmass_per_length = \"0 kg/m\"\n"
      "elements = 0\n"
      "[[gauge]]\nname = \"G1\"\nstation = \"25 m\"\n"
      "[[gauge]]\nname = \"G1\"\nstation = \"5 m\"\n");
  EXPECT_NE(e.find("test.toml:5: cutoff = \"50 Hz\": give either modes or cutoff"),
            std::string::npos) << e;
  EXPECT_NE(e.find("test.toml:6: girder_load_fraction = \"120 %\": must be <= 100 %"),
            std::string::npos) << e;
  EXPECT_NE(e.find("test.toml:9: damping.ratio = \"100 %\": must be < 100 %"), std::string::npos)
      << e;
  EXPECT_NE(e.find("test.toml:10: damping.frequencies"), std::string::npos) << e;
  EXPECT_NE(e.find("only for kind = \"rayleigh\""), std::string::npos) << e;
  EXPECT_NE(e.find("test.toml:14: span[0].mass_per_length = \"0 kg/m\": must be > 0"),
            std::string::npos) << e;
  EXPECT_NE(e.find("test.toml:15: span[0].elements = 0: must be from 1"), std::string::npos) << e;
  EXPECT_NE(e.find("test.toml:18: gauge[0].station = \"25 m\": must lie on the deck, 0 to 20 m"),
            std::string::npos) << e;
  EXPECT_NE(e.find("test.toml:20: gauge[1].name = \"G1\": another gauge has this name"),
            std::string::npos) << e;
}

TEST(bridge_spec, MissingSectionsAndKind) {
  const std::string e = ErrorOf("schema = 2\nkind = \"vehicle\"\nname = \"x\"\n");
  EXPECT_NE(e.find("test.toml:1: schema = 2: this version of vbi reads schema = 1"),
            std::string::npos) << e;
  EXPECT_NE(e.find("test.toml:2: kind = \"vehicle\": must be one of: bridge"), std::string::npos)
      << e;
  EXPECT_NE(e.find("damping: missing"), std::string::npos) << e;
  EXPECT_NE(e.find("span: missing; a bridge needs at least one [[span]]"), std::string::npos) << e;
}

TEST(bridge_spec, ReadBridgeTakesATableAndLeavesFinishToTheCaller) {
  ConfigDocument doc = ConfigDocument::Parse("extra = 1\n" + std::string(kFull), "t.toml");
  const BridgeSpec b = ReadBridge(doc.Root());
  EXPECT_EQ(b.spans.size(), 2u);
  try {
    doc.Finish();
    FAIL() << "unknown key not reported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.toml:1: extra: unknown key"), std::string::npos)
        << e.what();
  }
}

TEST(bridge_spec, LoadsTheShippedTestBridge) {
  const BridgeSpec b = LoadBridgeFile(VBI_SOURCE_DIR "/bridges/uniform_three_span.toml");
  ASSERT_EQ(b.spans.size(), 3u);
  for (const SpanSpec& s : b.spans) {
    EXPECT_EQ(s.length, 20.0);
    EXPECT_EQ(s.EI, 3e9);
    EXPECT_EQ(s.mass_per_length, 1500.0);
    EXPECT_EQ(s.elements, 10);
  }
  EXPECT_EQ(b.gauges.size(), 3u);
  EXPECT_THROW(LoadBridgeFile(VBI_SOURCE_DIR "/bridges/no_such_bridge.toml"), InputError);
}

TEST(bridge_spec, ValidateNamesTheFieldOfACodeBuiltSpec) {
  BridgeSpec b;
  b.name = "code";
  b.spans = {{20.0, -1.0, 1500.0, 10}};
  b.damping_ratio = 0.02;
  b.gauges = {{"G", 30.0}};
  try {
    ValidateBridge(b);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bridge \"code\": span[0].EI = -1 N*m^2: must be > 0"), std::string::npos) << m;
    EXPECT_NE(m.find("gauge[0].station = 30 m: must lie on the deck"), std::string::npos) << m;
  }
  b.spans[0].EI = 3e9;
  b.gauges[0].station = 20.0;
  EXPECT_NO_THROW(ValidateBridge(b));
}

// A bridge with one gauge whose [gauge.instrument] table holds `lines` (from line 15).
std::string WithInstrument(const std::string& lines) {
  return WithSpan("length = \"20 m\"\nEI = \"3e9 N*m^2\"\nmass_per_length = \"1500 kg/m\"\n"
                  "elements = 10\n[[gauge]]\nname = \"G1\"\nstation = \"10 m\"\n"
                  "[gauge.instrument]\n") + lines;
}

TEST(bridge_spec, ReadsAGaugeInstrument) {
  const BridgeSpec b = ParseBridge(WithInstrument("gain = \"97 %\"\ntime_constant = \"5 ms\"\n"
                                                  "natural_frequency = \"40 Hz\"\n"
                                                  "damping_ratio = \"60 %\"\n"), "g.toml");
  ASSERT_EQ(b.gauges.size(), 1u);
  ASSERT_TRUE(b.gauges[0].instrument);
  const GaugeInstrumentSpec& s = *b.gauges[0].instrument;
  EXPECT_NEAR(s.gain, 0.97, kRoundOff);
  EXPECT_NEAR(s.time_constant, 5e-3, kRoundOff);
  EXPECT_NEAR(s.natural_frequency, 40.0, kRoundOff);
  EXPECT_NEAR(s.damping_ratio, 0.6, kRoundOff);
  EXPECT_TRUE(s.has_lag());
  EXPECT_TRUE(s.has_second_order());
  EXPECT_NO_THROW(ValidateBridge(b));

  // Defaults: gain 100 %, no lag, no second-order stage; a ratio as a number is "0.97 1".
  const BridgeSpec c = ParseBridge(WithInstrument("gain = \"0.97 1\"\n"), "g.toml");
  ASSERT_TRUE(c.gauges[0].instrument);
  EXPECT_NEAR(c.gauges[0].instrument->gain, 0.97, kRoundOff);
  EXPECT_FALSE(c.gauges[0].instrument->has_lag());
  EXPECT_FALSE(c.gauges[0].instrument->has_second_order());
  const BridgeSpec d = ParseBridge(WithInstrument("time_constant = \"0.2 s\"\n"), "g.toml");
  EXPECT_EQ(d.gauges[0].instrument->gain, 1.0);
  EXPECT_NEAR(d.gauges[0].instrument->time_constant, 0.2, kRoundOff);
}

TEST(bridge_spec, BadGaugeInstrumentValuesNameFileLineAndKey) {
  struct Case {
    std::string lines, message;
  };
  const std::vector<Case> cases = {
      {"time_constant = \"-5 ms\"\n",
       "g.toml:15: gauge[0].instrument.time_constant = \"-5 ms\": must be >= 0"},
      {"time_constant = \"5 m\"\n",
       "g.toml:15: gauge[0].instrument.time_constant = \"5 m\": wrong dimension"},
      {"gain = \"0 %\"\n", "g.toml:15: gauge[0].instrument.gain = \"0 %\": must be > 0"},
      {"gain = \"-97 %\"\n", "g.toml:15: gauge[0].instrument.gain = \"-97 %\": must be > 0"},
      {"natural_frequency = \"0 Hz\"\ndamping_ratio = \"60 %\"\n",
       "g.toml:15: gauge[0].instrument.natural_frequency = \"0 Hz\": must be > 0"},
      {"natural_frequency = \"-40 Hz\"\ndamping_ratio = \"60 %\"\n",
       "g.toml:15: gauge[0].instrument.natural_frequency = \"-40 Hz\": must be > 0"},
      {"natural_frequency = \"40 Hz\"\ndamping_ratio = \"-10 %\"\n",
       "g.toml:16: gauge[0].instrument.damping_ratio = \"-10 %\": must be >= 0"},
      {"gain = \"0.97\"\n",  // as every ratio in the project: "97 %" or "0.97 1"
       "g.toml:15: gauge[0].instrument.gain = \"0.97\": a number needs a unit"},
      {"time_constant = 5\n",
       "g.toml:15: gauge[0].instrument.time_constant = 5: must be a string with a unit"},
      {"natural_frequency = \"40 Hz\"\n",
       "g.toml:15: gauge[0].instrument.natural_frequency = \"40 Hz\": a second-order stage needs "
       "damping_ratio too"},
      {"damping_ratio = \"60 %\"\n",
       "g.toml:15: gauge[0].instrument.damping_ratio = \"60 %\": only with natural_frequency"},
      {"gain = \"97 %\"\ntime_constnat = \"5 ms\"\n",
       "g.toml:16: gauge[0].instrument.time_constnat: unknown key"},
  };
  for (const Case& c : cases) {
    std::string e;
    try {
      ParseBridge(WithInstrument(c.lines), "g.toml");
    } catch (const InputError& x) {
      e = x.what();
    }
    EXPECT_NE(e.find(c.message), std::string::npos) << "file:\n" << c.lines << "error:\n" << e;
  }
}

TEST(bridge_spec, ValidateChecksACodeBuiltInstrument) {
  BridgeSpec b;
  b.name = "code";
  b.spans = {{20.0, 3e9, 1500.0, 10}};
  b.damping_ratio = 0.02;
  GaugeInstrumentSpec s;
  s.gain = 0.97;
  s.time_constant = -1e-3;
  s.natural_frequency = 40;
  s.damping_ratio = -0.5;
  b.gauges = {{"G", 10.0, s}};
  try {
    ValidateBridge(b);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bridge \"code\": gauge[0].instrument.time_constant = -0.001 s: must be >= 0"),
              std::string::npos) << m;
    EXPECT_NE(m.find("gauge[0].instrument.damping_ratio = -0.5: must be >= 0"), std::string::npos)
        << m;
  }
  b.gauges[0].instrument->time_constant = 1e-3;
  b.gauges[0].instrument->damping_ratio = 0.5;
  EXPECT_NO_THROW(ValidateBridge(b));
}

// ------------------------------------------------------------------ response sections (issue 18)

std::vector<std::string> SectionNames(const std::string& text) {
  std::vector<std::string> out;
  for (const ResponseSection& s : ResponseSectionsOf(ParseBridge(text, "test.toml"))) out.push_back(s.name);
  return out;
}
const std::string kTwoSpans = std::string("schema = 1\nkind = \"bridge\"\n[damping]\nratio = \"2 %\"\n") +
                              "[[span]]\nlength = \"30 m\"\nEI = \"1e10 N*m^2\"\nmass_per_length = \"2500 kg/m\"\n"
                              "elements = 6\n[[span]]\nlength = \"30 m\"\nEI = \"1e10 N*m^2\"\n"
                              "mass_per_length = \"2500 kg/m\"\nelements = 6\n";

TEST(bridge_spec, OneSectionKeepsTheDefaultSections) {
  using V = std::vector<std::string>;
  EXPECT_EQ(SectionNames(kTwoSpans), (V{"A1", "M1", "P1", "M2", "A2"}));
  // Before issue 18 one [[section]] dropped every default (supports and midspans).
  EXPECT_EQ(SectionNames(kTwoSpans + "[[section]]\nname = \"Q\"\nstation = \"20 m\"\n"),
            (V{"A1", "M1", "Q", "P1", "M2", "A2"}));
  EXPECT_EQ(SectionNames(kTwoSpans + "[sections]\ndefaults = false\n[[section]]\nname = \"Q\"\nstation = \"20 m\"\n"),
            (V{"Q"}));
}

TEST(bridge_spec, ASectionEveryNMetres) {
  using V = std::vector<std::string>;
  // Every 10 m on 30 + 30 m: S1 S2 at 10, 20; 30 m is P1 (no S3); S4 S5 at 40, 50.
  const auto secs = ResponseSectionsOf(ParseBridge(kTwoSpans + "[sections]\nevery = \"10 m\"\n", "t.toml"));
  std::vector<std::string> names;
  for (const auto& s : secs) names.push_back(s.name);
  EXPECT_EQ(names, (V{"A1", "S1", "M1", "S2", "P1", "S4", "M2", "S5", "A2"}));
  EXPECT_DOUBLE_EQ(secs[7].station, 50.0);
  // Without the defaults the stations of every k·N inside the deck.
  EXPECT_EQ(SectionNames(kTwoSpans + "[sections]\ndefaults = false\nevery = \"20 m\"\n"), (V{"S1", "S2"}));
}

TEST(bridge_spec, ASectionNamedAsADefaultIsALocatedError) {
  const std::string text = kTwoSpans + "[[section]]\nname = \"M1\"\nstation = \"20 m\"\n";
  const std::string e = ErrorOf(text);
  EXPECT_NE(e.find("test.toml:16: section[0].name = \"M1\": a default section has this name"), std::string::npos) << e;
  EXPECT_EQ(ErrorOf(kTwoSpans + "[sections]\ndefaults = false\n[[section]]\nname = \"M1\"\nstation = \"20 m\"\n"), "");
  EXPECT_NE(ErrorOf(kTwoSpans + "[sections]\nevery = \"1 mm\"\n").find("sections.every = \"1 mm\": gives more than 1000"),
            std::string::npos);
}

}  // namespace
}  // namespace vbi
