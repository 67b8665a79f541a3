// study_plots_test.cpp — decimated plot data keeps every column's extremes; [report] keys and
// [[estimate]] entries are read and checked where they are read.
#include "vbi/core/units.hpp"
#include "vbi/report/study_plots.hpp"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/estimates.hpp"
#include "vbi/study/experiment.hpp"

namespace vbi {
namespace {

TimeHistory Sine(int rows) {
  TimeHistory h;
  h.channels = {{"t", OutQty::kTime}, {"front_station", OutQty::kStation},
                {"G1_defl", OutQty::kDisplacement}, {"W1R_force", OutQty::kForce}};
  for (int r = 0; r < rows; ++r) {
    const double t = r * 1e-3;
    h.data.insert(h.data.end(), {t, 10 * t, std::sin(97 * t) + (r == 7777 ? 5.0 : 0.0),
                                 std::cos(31 * t) - (r == 123 ? 3.0 : 0.0)});
  }
  return h;
}

std::vector<std::vector<double>> Rows(const std::string& csv) {
  std::stringstream ss(csv);
  std::string line;
  std::getline(ss, line);  // header
  std::vector<std::vector<double>> out;
  while (std::getline(ss, line)) {
    std::stringstream ls(line);
    std::string cell;
    out.emplace_back();
    while (std::getline(ls, cell, ',')) out.back().push_back(std::stod(cell));
  }
  return out;
}

TEST(StudyPlots, DecimationKeepsEveryColumnsExtremesAndAboutThePoints) {
  const TimeHistory h = Sine(14000);
  const TimeHistory d = DecimateHistory(h, kPlotPoints);
  EXPECT_EQ(d.channels, h.channels);
  EXPECT_LE(d.nrows(), kPlotPoints);
  EXPECT_GE(d.nrows(), kPlotPoints - 2);
  for (int c = 2; c < 4; ++c) {
    double hmin = 1e300, hmax = -1e300, dmin = 1e300, dmax = -1e300;
    for (int r = 0; r < h.nrows(); ++r) hmin = std::min(hmin, h.at(r, c)), hmax = std::max(hmax, h.at(r, c));
    for (int r = 0; r < d.nrows(); ++r) dmin = std::min(dmin, d.at(r, c)), dmax = std::max(dmax, d.at(r, c));
    EXPECT_EQ(dmin, hmin) << h.channels[c].stem;  // exactly: decimation keeps values
    EXPECT_EQ(dmax, hmax) << h.channels[c].stem;
  }
  for (int r = 1; r < d.nrows(); ++r) EXPECT_GE(d.at(r, 0), d.at(r - 1, 0));  // time in order
  // Written in the output units: the header names them, the values are converted.
  std::ostringstream os;
  WriteDecimatedHistory(h, kPlotPoints, OutputUnits(UnitSystem::kUS), os);
  EXPECT_EQ(os.str().substr(0, os.str().find('\n')), "t_s,front_station_ft,G1_defl_in,W1R_force_lbf");
  const auto rows = Rows(os.str());
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(d.nrows()));
  EXPECT_NEAR(rows[5][1], d.at(5, 1) / unit::kFoot, 1e-6 * std::abs(rows[5][1]) + 1e-9);
}

TEST(StudyPlots, ShortHistoriesAreWrittenWhole) {
  const TimeHistory h = Sine(500);
  EXPECT_EQ(DecimateHistory(h, kPlotPoints).data, h.data);
  std::ostringstream os;
  WriteDecimatedHistory(h, kPlotPoints, OutputUnits(UnitSystem::kSI), os);
  EXPECT_EQ(Rows(os.str()).size(), 500u);
}

// A minimal experiment (the shipped truck, no bridge), with extra text.
std::string Experiment(const std::string& extra) {
  return R"(schema = 1
kind = "experiment"
name = "t"
vehicle = "../vehicles/brushy_creek_truck.toml"
[route]
length = "200 ft"
[[profile]]
name = "smooth"
[[run]]
profile = "smooth"
speed = "30 mph"
)" + extra;
}

TEST(ReportKeys, RunsPlotsAndPngAreRead) {
  const ExperimentSpec e = ParseExperiment(
      Experiment("[report]\nruns = [\"smooth_*\"]\nplots = \"all\"\npng = true\n"), "experiments/t.toml");
  ASSERT_EQ(e.report.runs.size(), 1u);
  EXPECT_EQ(e.report.plots, "all");
  EXPECT_TRUE(e.report.png);
  EXPECT_EQ(ParseExperiment(Experiment(""), "experiments/t.toml").report.plots, "report");
}

TEST(ReportKeys, APatternNamingNoRunIsALocatedError) {
  try {
    ParseExperiment(Experiment("[report]\nruns = [\"K_*\"]\n"), "experiments/t.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("experiments/t.toml:13: report.runs"), std::string::npos) << m;
    EXPECT_NE(m.find("\"K_*\" names no run"), std::string::npos) << m;
    EXPECT_NE(m.find("smooth_30mph_coupled"), std::string::npos) << m;
  }
  try {
    ParseExperiment(Experiment("[report]\nplots = \"some\"\n"), "experiments/t.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must be one of: report, all, none"), std::string::npos) << e.what();
  }
}

TEST(Estimates, EntriesNameValuesOfTheFile) {
  const ConfigDocument doc = ConfigDocument::Parse(
      "kind = \"bridge\"\n[[span]]\nEI = \"1 N*m^2\"\n[[estimate]]\nkey = \"span[0].EI\"\n"
      "note = \"guessed\"\n",
      "b.toml");
  const auto est = ReadEstimates(doc.Root());
  ASSERT_EQ(est.size(), 1u);
  EXPECT_EQ(est[0].key, "span[0].EI");
  EXPECT_EQ(est[0].value, "\"1 N*m^2\"");
  EXPECT_EQ(est[0].note, "guessed");
}

TEST(Estimates, AKeyNamingNoValueIsALocatedError) {
  const ConfigDocument doc = ConfigDocument::Parse(
      "kind = \"bridge\"\n[[span]]\nEI = \"1 N*m^2\"\n[[estimate]]\nkey = \"span[1].EI\"\n"
      "note = \"guessed\"\n[[estimate]]\nkey = \"span[0].EI\"\n",
      "b.toml");
  ConfigTable root = doc.Root();
  ReadEstimates(root);
  root.Tables("span")[0].Quantity("EI", dim::kFlexuralRigidity);
  root.String("kind");
  try {
    doc.Finish();
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("b.toml:5: estimate[0].key = \"span[1].EI\": names no value"), std::string::npos) << m;
    EXPECT_NE(m.find("estimate[1].note: missing"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace vbi
