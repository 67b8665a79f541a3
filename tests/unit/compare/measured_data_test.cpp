// measured_data_test.cpp — the measured-data reader: every header form, units to SI, axle-level
// channels, a `vbi run` file as input, and every error with its file, line and column.
#include "vbi/compare/measured_data.hpp"

#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {

constexpr double kLbf = unit::kPoundForce, kIn = unit::kInch, kFt = unit::kFoot;
constexpr double kTight = 1e-12;  // exact unit conversions: relative rounding only

// A two-axle truck with a hitch and a tandem (names as vehicle_spec.cpp makes them).
ModelChannels Model() {
  return ModelChannels({"1R", "1L", "2R", "2L", "3R", "4R", "3L", "4L"},
                       {{"1R", "suspension"}, {"1L", "suspension"}, {"2R", "suspension"},
                        {"2L", "suspension"}, {"34R", "suspension"}, {"34L", "suspension"},
                        {"fifth_wheel", "hitch"}},
                       {"G1", "G2"});
}

std::string ErrorOf(std::string_view text) {
  try {
    ParseMeasuredData(text, "m.csv", Model());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

// What a diagnosis refuses (issue 16): too few rows, a constant channel, a value beyond what
// the channel can be (each located); a usable record passes.
TEST(MeasuredData, ComparableRecordsOnly) {
  auto record = [](int rows, const std::string& g2, int huge_row) {
    std::string t = "t_s,G1[mm],G2[mm],W1R[kN]\n";
    for (int r = 0; r < rows; ++r)
      t += fmt::format("{},{},{},{}\n", 0.01 * r, r == huge_row ? "1e308" : fmt::format("{}", std::sin(r)),
                       g2.empty() ? fmt::format("{}", std::cos(r)) : g2, 30 + r % 3);
    return ParseMeasuredData(t, "m.csv", Model());
  };
  EXPECT_NO_THROW(CheckComparable(record(20, "", -1)));
  auto error = [](const MeasuredData& d) {
    try {
      CheckComparable(d);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_HAS(error(record(2, "", -1)), "m.csv: 2 data row(s); a comparison needs at least 16");
  EXPECT_HAS(error(record(20, "0", -1)), "m.csv: column G2[mm] is constant (every value 0)");
  EXPECT_HAS(error(record(20, "", 5)), "m.csv:7: G1[mm] = 1e+308: beyond 10 m");
}

TEST(MeasuredData, RunFormWithMetadata) {
  const MeasuredData d = ParseMeasuredData(
      "# synthetic record\n# gauges: LVDT\n"
      "t_s,front_station_ft,W1R_force_lbf,G1_defl_in,S1R_suspension_in,Sfifth_wheel_hitch_in,"
      "S34L_suspension_in,W2_force_lbf\n"
      "0,10,3000,0,0.1,0,0.2,6000\n0.001,10.05,3100,-0.01,0.12,0.01,0.3,6100\n",
      "m.csv", Model());
  ASSERT_EQ(d.metadata.size(), 2u);
  EXPECT_EQ(d.metadata[1], "gauges: LVDT");
  ASSERT_EQ(d.t.size(), 2u);
  EXPECT_DOUBLE_EQ(d.t[1], 0.001);
  ASSERT_TRUE(d.front_station);
  EXPECT_NEAR((*d.front_station)[1], 10.05 * kFt, kTight);
  ASSERT_EQ(d.channels.size(), 6u);
  EXPECT_EQ(d.ids(), (std::vector<std::string>{"W1R", "G1", "S1R", "Sfifth_wheel", "S34L", "W2"}));
  EXPECT_NEAR(d.Find("W1R")->values[1], 3100 * kLbf, 3100 * kLbf * kTight);
  EXPECT_NEAR(d.Find("G1")->values[1], -0.01 * kIn, kTight);
  EXPECT_EQ(d.Find("W2")->kind, ChannelKind::kAxleForce);
  EXPECT_EQ(d.Find("Sfifth_wheel")->kind, ChannelKind::kLink);
  EXPECT_EQ(d.lines, (std::vector<int>{4, 5}));
}

TEST(MeasuredData, BracketForm) {
  const MeasuredData d = ParseMeasuredData(
      "t[ms],G1[mm],W1R[kN],S1[cm],front_station[m],W1[lbf],S34[in]\n"
      "0,1,20,0.5,3,1000,1\n20,2,21,0.6,4,1100,2\n",
      "m.csv", Model());
  EXPECT_NEAR(d.t[1], 0.020, kTight);
  EXPECT_NEAR(d.Find("G1")->values[1], 2e-3, kTight);
  EXPECT_NEAR(d.Find("W1R")->values[0], 20e3, 20e3 * kTight);
  EXPECT_NEAR(d.Find("S1")->values[1], 0.006, kTight);
  EXPECT_EQ(d.Find("S1")->kind, ChannelKind::kAxleLink);
  EXPECT_EQ(d.Find("S34")->kind, ChannelKind::kAxleLink);
  EXPECT_NEAR((*d.front_station)[1], 4.0, kTight);
  EXPECT_NEAR(d.Find("W1")->values[1], 1100 * kLbf, 1100 * kLbf * kTight);
}

TEST(MeasuredData, BareIdsAreSi) {
  const MeasuredData d =
      ParseMeasuredData("t,G1,W1R,W1,S2\n0,0.001,5000,10000,0.01\n0.5,0.002,5100,10100,0.02\n",
                        "m.csv", Model());
  EXPECT_DOUBLE_EQ(d.t[1], 0.5);
  EXPECT_DOUBLE_EQ(d.Find("G1")->values[1], 0.002);
  EXPECT_DOUBLE_EQ(d.Find("W1R")->values[1], 5100);
  EXPECT_DOUBLE_EQ(d.Find("W1")->values[0], 10000);
  EXPECT_DOUBLE_EQ(d.Find("S2")->values[1], 0.02);
  EXPECT_FALSE(d.front_station);
}

TEST(MeasuredData, OtherUnitSuffixesAndTimeNames) {
  const MeasuredData d =
      ParseMeasuredData("time_ms,G1_defl_mm,W1R_force_kN\n0,1,2\n5,2,3\n", "m.csv", Model());
  EXPECT_NEAR(d.t[1], 0.005, kTight);
  EXPECT_NEAR(d.Find("G1")->values[1], 2e-3, kTight);
  EXPECT_NEAR(d.Find("W1R")->values[1], 3e3, 3e3 * kTight);
}

// runs/<run>.csv as `vbi run` writes it (report/study_output.cpp: columns joined by ',',
// values as {:.7g}), with the link-law and non-uniformity columns of the effect library.
TEST(MeasuredData, RunFileIsValidInput) {
  const std::vector<std::string> cols = {
      "t_s", "front_station_ft", "W1R_force_lbf", "W1L_force_lbf", "G1_defl_in", "G2_defl_in",
      "S1R_suspension_in", "S1L_suspension_in", "S1R_friction_lbf", "S1R_slip",
      "S2R_bumpstop_lbf", "W1R_nonuniformity_lbf"};
  std::string text = fmt::format("{}\n", fmt::join(cols, ","));
  for (int r = 0; r < 5; ++r) {
    std::vector<std::string> v;
    for (std::size_t c = 0; c < cols.size(); ++c) v.push_back(fmt::format("{:.7g}", r * 1e-3 + c * 0.1234567));
    text += fmt::format("{}\n", fmt::join(v, ","));
  }
  const auto path = std::filesystem::temp_directory_path() / "vbi_measured_run.csv";
  std::ofstream(path) << text;
  const MeasuredData d = ReadMeasuredData(path, Model());
  EXPECT_EQ(d.ids(), (std::vector<std::string>{"W1R", "W1L", "G1", "G2", "S1R", "S1L"}));
  EXPECT_EQ(d.skipped, (std::vector<std::string>{"S1R_friction_lbf", "S1R_slip", "S2R_bumpstop_lbf",
                                                 "W1R_nonuniformity_lbf"}));
  EXPECT_EQ(d.file, path.string());
  std::filesystem::remove(path);
}

TEST(MeasuredData, MissingValueNamesLineAndColumn) {
  EXPECT_HAS(ErrorOf("t,G1\n0,1\n0.1,\n"), "m.csv:3: column 2 \"G1\": \"\" is empty");
}

TEST(MeasuredData, NanAndInfNameLineAndColumn) {
  const std::string e = ErrorOf("t_s,G1_defl_in,G2_defl_in\n0,1,2\n0.1,nan,2\n0.2,3,inf\n");
  EXPECT_HAS(e, "m.csv:3: column 2 \"G1_defl_in\": \"nan\" is not finite");
  EXPECT_HAS(e, "m.csv:4: column 3 \"G2_defl_in\": \"inf\" is not finite");
}

TEST(MeasuredData, UnsortedAndRepeatedTimes) {
  const std::string e = ErrorOf("t,G1\n0,1\n0.2,1\n0.1,1\n0.3,1\n0.3,1\n");
  EXPECT_HAS(e, "m.csv:4: column 1 \"t\": time 0.1 is before the time 0.2 of line 3");
  EXPECT_HAS(e, "m.csv:6: column 1 \"t\": time 0.3 repeats the time of line 5");
}

TEST(MeasuredData, UnknownChannelListsTheModels) {
  const std::string e = ErrorOf("# meta\nt,G9[mm]\n0,1\n1,2\n");
  EXPECT_HAS(e, "m.csv:2: column 2 \"G9[mm]\": unknown channel \"G9\"");
  EXPECT_HAS(e, "W1R W1L W2R W2L W3R W4R W3L W4L W1 W2 W3 W4 G1 G2 S1R S1L S2R S2L S34R S34L "
                "Sfifth_wheel S1 S2 S34 front_station");
  EXPECT_HAS(ErrorOf("t,G1_strain_in\n0,1\n1,2\n"), "column 2 \"G1_strain_in\": unknown channel");
  // A tandem has no per-axle suspension link: S3 is not a channel.
  EXPECT_HAS(ErrorOf("t,S3[mm]\n0,1\n1,2\n"), "column 2 \"S3[mm]\": unknown channel \"S3\"");
}

TEST(MeasuredData, WrongDimensionAndUnknownUnit) {
  EXPECT_HAS(ErrorOf("t,G1[lbf]\n0,1\n1,2\n"),
             "m.csv:1: column 2 \"G1[lbf]\": unit \"lbf\" is a force, e.g. \"6360 lbf\", but channel "
             "G1 needs a length");
  EXPECT_HAS(ErrorOf("t,W1R_force_in\n0,1\n1,2\n"), "column 2 \"W1R_force_in\": unit \"in\" is a length");
  EXPECT_HAS(ErrorOf("t,G1[furlong]\n0,1\n1,2\n"), "column 2 \"G1[furlong]\": unknown unit \"furlong\"");
  EXPECT_HAS(ErrorOf("t[kg],G1\n0,1\n1,2\n"), "column 1 \"t[kg]\": unit \"kg\" is a mass");
}

TEST(MeasuredData, HeaderWithoutTimeColumn) {
  EXPECT_HAS(ErrorOf("G1,G2\n0,1\n1,2\n"),
             "m.csv:1: column 1 \"G1\": the first column must be the time: t (seconds), t_s");
}

TEST(MeasuredData, RaggedRowsAndRepeatedChannels) {
  EXPECT_HAS(ErrorOf("t,G1\n0,1\n1,2,3\n"), "m.csv:3: 3 fields, but the header (line 1) has 2 columns");
  EXPECT_HAS(ErrorOf("t,G1,G1[mm]\n0,1,2\n1,2,3\n"),
             "m.csv:1: column 3 \"G1[mm]\": channel G1 is already given by column 2");
}

TEST(MeasuredData, TooFewRowsOrNoChannel) {
  EXPECT_HAS(ErrorOf("t,G1\n0,1\n"), "m.csv:1: 1 data row(s) after the header; expected at least 2");
  EXPECT_HAS(ErrorOf("t,front_station_ft\n0,1\n1,2\n"), "m.csv:1: no measured channel");
}

TEST(MeasuredData, AllProblemsAtOnce) {
  const std::string e = ErrorOf("t,G1,X[mm]\n0,1,1\n0.1,,1\n");
  EXPECT_HAS(e, "column 3 \"X[mm]\": unknown channel");
  EXPECT_HAS(e, "m.csv:3: column 2 \"G1\"");
}

TEST(MeasuredData, MissingFile) {
  try {
    ReadMeasuredData("/nonexistent/m.csv", Model());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_HAS(std::string(e.what()), "/nonexistent/m.csv: cannot open the measured data file");
  }
}

TEST(Channels, AxleOfTyresAndLinks) {
  EXPECT_EQ(AxleOf("1R"), "1");
  EXPECT_EQ(AxleOf("34L"), "34");
  EXPECT_EQ(AxleOf("fifth_wheel"), "");
  EXPECT_EQ(AxleOf("R"), "");
}

TEST(Channels, SimulatedSignalsInSiWithAxleSumsAndMeans) {
  TimeHistory h;
  // (a hand-made SI history: the values below are the US numbers times their unit)
  for (const char* c : {"t", "front_station", "W1R_force", "W1L_force", "G1_defl", "S1R_suspension",
                        "S1L_suspension", "S34R_suspension", "S34L_suspension"})
    h.Add(c, OutQty::kNone);
  h.layout.time = 0;
  h.layout.front_station = 1;
  const double f = kLbf, d = kIn;
  h.data = {0, 0, 1000 * f, 2000 * f, -0.1 * d, 0.5 * d, 1.5 * d, 1 * d, 3 * d,
            1, 10 * kFt, 1100 * f, 2100 * f, -0.2 * d, 0.6 * d, 1.6 * d, 2 * d, 4 * d};
  const SimulatedSeries s = SimulatedChannels(h, Model(), {"W1", "W1L", "G1", "S1", "S34", "S1R"});
  EXPECT_DOUBLE_EQ(s.front_station[1], 10 * kFt);
  EXPECT_NEAR(s.values[0][1], 3200 * kLbf, 1e-9);
  EXPECT_NEAR(s.values[1][0], 2000 * kLbf, 1e-9);
  EXPECT_NEAR(s.values[2][1], -0.2 * kIn, 1e-15);
  EXPECT_NEAR(s.values[3][0], 1.0 * kIn, 1e-15);
  EXPECT_NEAR(s.values[4][1], 3.0 * kIn, 1e-15);
  EXPECT_NEAR(s.values[5][1], 0.6 * kIn, 1e-15);
  EXPECT_EQ(s.kinds[3], ChannelKind::kAxleLink);
  try {
    SimulatedChannels(h, Model(), {"W2R"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_HAS(std::string(e.what()), "no channel \"W2R_force\"");
  }
}

}  // namespace
}  // namespace vbi
