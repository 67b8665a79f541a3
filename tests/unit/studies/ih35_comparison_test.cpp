// ih35_comparison_test.cpp — the IH-35 comparison (report 108-1F ch. 7, Tables 10/11) on the
// real measurements of experiments/data/i35: cell counts, a bracketing prediction set, ranges
// shifted by known amounts, hand-computed cells, reader errors and the written files.
#include "vbi/studies/ih35/ih35_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(VBI_SOURCE_DIR) / "experiments" / "data" / "i35";
// Percentages are ratios of small counts: exact up to rounding of one division.
constexpr double kPctTol = 1e-9;

// The measured cells alone (no predictions).
std::vector<Ih35Cell> MeasuredCells() { return CompareIh35({}, kData).cells; }

WheelLoadPrediction Predict(const Ih35Cell& c, double lo, double hi) {
  WheelLoadPrediction w;
  w.vehicle_class = c.vehicle_class;
  w.roughness = c.roughness;
  w.speed_mph = c.speed_mph;
  w.axle = c.axle;
  w.side = "L";
  w.scale = c.scale;
  w.min_lbf = lo;
  w.max_lbf = hi;
  w.mean_lbf = 0.5 * (lo + hi);
  w.static_lbf = c.observed_static_lbf;
  return w;
}

const Ih35TableRow& Row(const std::vector<Ih35TableRow>& rows, const std::string& cls, int speed) {
  for (const Ih35TableRow& r : rows)
    if (r.vehicle_class == cls && r.speed_mph == speed) return r;
  throw std::runtime_error("no row " + cls + " " + std::to_string(speed));
}

const Ih35Cell& Cell(const std::vector<Ih35Cell>& cells, int rough, int speed, int axle,
                     const std::string& scale) {
  for (const Ih35Cell& c : cells)
    if (c.roughness == rough && c.speed_mph == speed && c.axle == axle && c.scale == scale)
      return c;
  throw std::runtime_error("no cell");
}

void ExpectPct(const Ih35TableRow& r, const std::array<double, kIh35Bins>& want) {
  for (int b = 0; b < kIh35Bins; ++b)
    EXPECT_NEAR(r.pct[b], want[b], kPctTol)
        << r.vehicle_class << " " << r.speed_mph << " mph, class " << kIh35BinLabels[b];
}

// (d) 12 runs × 17 axles × 6 left scales = 1224 cells; 408 per speed (the OCR's "418" is a
// misprint or misread: 4 roughnesses × 17 × 6 = 408); 576 tandem cells (Table 11 footnote).
TEST(observe_Ih35Comparison, CellCountsMatchChapter7) {
  const Ih35Comparison c = CompareIh35({}, kData);
  EXPECT_EQ(c.cells.size(), 1224u);
  std::map<int, int> per_speed;
  std::map<std::pair<std::string, int>, int> per_class_speed;
  int tandem = 0;
  for (const Ih35Cell& x : c.cells) {
    ++per_speed[x.speed_mph];
    ++per_class_speed[{x.vehicle_class, x.speed_mph}];
    tandem += x.tandem;
  }
  EXPECT_EQ(per_speed, (std::map<int, int>{{10, 408}, {30, 408}, {60, 408}}));
  const std::map<std::string, int> axles{{"I", 2}, {"II", 3}, {"III", 3}, {"IV", 4}, {"V", 5}};
  for (const auto& [cls, n] : axles)
    for (int s : {10, 30, 60}) EXPECT_EQ((per_class_speed[{cls, s}]), 4 * 6 * n) << cls << s;
  EXPECT_EQ(tandem, 576);
  EXPECT_EQ(c.tandem_axles, (std::vector<int>{7, 8, 11, 12, 14, 15, 16, 17}));
  // Eight left-path samples are illegible in C.1–C.36 (README); e.g. C.35 axle 16 at 1L.
  EXPECT_EQ(c.n_missing_samples, 8);
  const Ih35Cell& m = Cell(c.cells, 4, 30, 16, "1L");
  EXPECT_EQ(m.samples_lbf, (std::vector<double>{9300, 10500}));
  EXPECT_EQ(m.replicates, (std::vector<int>{1, 2}));
  // The static loads of Table 13, ×100 lb.
  EXPECT_EQ(Cell(c.cells, 1, 10, 2, "1L").observed_static_lbf, 7100);
  EXPECT_EQ(Cell(c.cells, 4, 10, 2, "1L").observed_static_lbf, 7100);  // blank in C.31
  // Nothing predicted: no cell counted.
  EXPECT_EQ(c.n_predicted_cells, 0);
  EXPECT_EQ(Row(c.table10, "I-V", 10).n, 0);
  EXPECT_TRUE(std::isnan(Row(c.table10, "I-V", 10).pct[0]));
  // The report's values are read: the goal 92 / 82 / 53 %.
  std::map<int, double> goal;
  for (const Ih35ReportRow& r : c.report_table10)
    if (r.vehicle_class == "I-V") goal[r.speed_mph] = r.pct_within_10;
  EXPECT_EQ(goal, (std::map<int, double>{{0, 75}, {10, 92}, {30, 82}, {60, 53}}));
  EXPECT_EQ(c.report_table11.size(), 13u);
}

// (a) A range from the lowest to the highest replicate brackets every observation: all in "0",
// whichever reading.
TEST(observe_Ih35Comparison, BracketingRangesAreAllInside) {
  std::vector<WheelLoadPrediction> p;
  for (const Ih35Cell& c : MeasuredCells()) {
    const auto [lo, hi] = std::minmax_element(c.samples_lbf.begin(), c.samples_lbf.end());
    p.push_back(Predict(c, *lo, *hi));
  }
  for (auto obs : {Ih35Observation::kClosestReplicate, Ih35Observation::kReplicateMean})
    for (auto base : {Ih35DifferenceBase::kRangeEnd, Ih35DifferenceBase::kStatic}) {
      const Ih35Comparison c = CompareIh35(p, kData, {obs, base});
      EXPECT_EQ(c.n_predicted_cells, 1224);
      for (const auto* t : {&c.table10, &c.table11})
        for (const Ih35TableRow& r : *t) {
          EXPECT_GT(r.n, 0);
          ExpectPct(r, {100, 0, 0, 0, 0, 0});
        }
      EXPECT_EQ(Row(c.table10, "I-V", 0).n, 1224);
      EXPECT_EQ(Row(c.table11, "III-V", 0).n, 576);
      for (const Ih35Reading& r : c.readings) EXPECT_NEAR(r.pct_within_10_all, 100, kPctTol);
    }
}

// (b) Degenerate ranges placed d % of static above the highest or below the lowest replicate:
// the closest replicate is d % of static away (exact for every cell, also where all three
// replicates read 0, the wheel off the ground at R-2/R-3 60 mph; a range below 0 lbf is
// allowed for this purpose).
TEST(observe_Ih35Comparison, ShiftedRangesFallInTheExpectedClasses) {
  // axle -> signed d [%] (+ above, − below; 0 = bracketing range).
  const std::map<int, double> d{{1, 3},   {2, -3},  {3, -12}, {4, 12},  {5, -12}, {6, 8},
                                {7, 0},   {8, 0},   {9, -30}, {10, 30}, {11, 18}, {12, -18},
                                {13, -3}, {14, 30}, {15, -30}, {16, 30}, {17, 30}};
  std::vector<WheelLoadPrediction> p;
  for (const Ih35Cell& c : MeasuredCells()) {
    const auto [lo, hi] = std::minmax_element(c.samples_lbf.begin(), c.samples_lbf.end());
    const double shift = d.at(c.axle) / 100.0 * c.observed_static_lbf;
    if (shift > 0) p.push_back(Predict(c, *hi + shift, *hi + shift));
    else if (shift < 0) p.push_back(Predict(c, *lo + shift, *lo + shift));
    else p.push_back(Predict(c, *lo, *hi));
  }
  const Ih35Comparison c =
      CompareIh35(p, kData, {Ih35Observation::kClosestReplicate, Ih35DifferenceBase::kStatic});
  for (const Ih35Cell& x : c.cells)
    ASSERT_NEAR(x.difference_pct, std::abs(d.at(x.axle)), 1e-9) << "axle " << x.axle;
  for (int s : {10, 30, 60, 0}) {
    ExpectPct(Row(c.table10, "I", s), {0, 100, 0, 0, 0, 0});
    ExpectPct(Row(c.table10, "II", s), {0, 0, 0, 100, 0, 0});
    ExpectPct(Row(c.table10, "III", s), {200.0 / 3, 0, 100.0 / 3, 0, 0, 0});
    ExpectPct(Row(c.table10, "IV", s), {0, 0, 0, 0, 50, 50});
    ExpectPct(Row(c.table10, "V", s), {0, 20, 0, 0, 0, 80});
    // Per speed 24 cells per axle; all classes: axles 7-8 | 1,2,13 | 6 | 3-5 | 11-12 | rest.
    ExpectPct(Row(c.table10, "I-V", s),
              {200.0 / 17, 300.0 / 17, 100.0 / 17, 300.0 / 17, 200.0 / 17, 600.0 / 17});
    ExpectPct(Row(c.table11, "III", s), {100, 0, 0, 0, 0, 0});
    ExpectPct(Row(c.table11, "IV", s), {0, 0, 0, 0, 100, 0});
    ExpectPct(Row(c.table11, "V", s), {0, 0, 0, 0, 0, 100});
    ExpectPct(Row(c.table11, "III-V", s), {25, 0, 0, 0, 25, 50});
  }
  EXPECT_NEAR(Row(c.table10, "I-V", 10).pct_within_10(), 600.0 / 17, kPctTol);
}

// (b) The same in % of the range end: a range at hi / (1 − d) is d of its end above the
// highest replicate — except where every replicate is 0 (wheel off the ground), which is
// 100 % below any positive range.
TEST(observe_Ih35Comparison, ShiftedRangesRelativeToTheRangeEnd) {
  const std::map<std::string, double> d{{"I", 3}, {"II", 8}, {"III", 12}, {"IV", 18}, {"V", 30}};
  std::vector<WheelLoadPrediction> p;
  for (const Ih35Cell& c : MeasuredCells()) {
    const double hi = *std::max_element(c.samples_lbf.begin(), c.samples_lbf.end());
    const double top = hi > 0 ? hi / (1 - d.at(c.vehicle_class) / 100) : 1000.0;
    p.push_back(Predict(c, top, top));
  }
  const Ih35Comparison c = CompareIh35(p, kData);
  int zero_cells = 0;
  for (const Ih35Cell& x : c.cells) {
    const bool zero = std::all_of(x.samples_lbf.begin(), x.samples_lbf.end(),
                                  [](double v) { return v == 0; });
    zero_cells += zero;
    ASSERT_NEAR(x.difference_pct, zero ? 100.0 : d.at(x.vehicle_class), 1e-9)
        << x.roughness << " " << x.speed_mph << " " << x.axle << " " << x.scale;
  }
  EXPECT_GT(zero_cells, 0);
  for (int s : {10, 30}) {  // no all-zero cell below 60 mph
    ExpectPct(Row(c.table10, "I", s), {0, 100, 0, 0, 0, 0});
    ExpectPct(Row(c.table10, "II", s), {0, 0, 100, 0, 0, 0});
    ExpectPct(Row(c.table10, "III", s), {0, 0, 0, 100, 0, 0});
    ExpectPct(Row(c.table10, "IV", s), {0, 0, 0, 0, 100, 0});
    ExpectPct(Row(c.table10, "V", s), {0, 0, 0, 0, 0, 100});
  }
}

// (b) Hand-computed cells of R-1, 10 mph, scale 1L (C.1, C.4, C.7):
//   axle 1 (Class I):  samples 30, 30, 30 (100 lb), static 30; range [3320, 3500] lbf
//   axle 2 (Class I):  samples 72, 65, 70, static 71;           range [5000, 5500] lbf
//   axle 16 (Class V): samples 57, 59, 59, static 57;           range [6000, 6100] lbf
TEST(observe_Ih35Comparison, HandComputedCells) {
  const std::vector<Ih35Cell> cells = MeasuredCells();
  const Ih35Cell& a1 = Cell(cells, 1, 10, 1, "1L");
  const Ih35Cell& a2 = Cell(cells, 1, 10, 2, "1L");
  const Ih35Cell& a16 = Cell(cells, 1, 10, 16, "1L");
  ASSERT_EQ(a1.samples_lbf, (std::vector<double>{3000, 3000, 3000}));
  ASSERT_EQ(a2.samples_lbf, (std::vector<double>{7200, 6500, 7000}));
  ASSERT_EQ(a16.samples_lbf, (std::vector<double>{5700, 5900, 5900}));
  const std::vector<WheelLoadPrediction> p{Predict(a1, 3320, 3500), Predict(a2, 5000, 5500),
                                           Predict(a16, 6000, 6100)};
  struct Want {
    Ih35Options o;
    double d1, d2, d16;
    int b1, b2, b16;
    double obs2;
  };
  const std::vector<Want> wants{
      // closest replicate, % of range end: 320/3320, (6500−5500)/5500, (6000−5900)/6000
      {{Ih35Observation::kClosestReplicate, Ih35DifferenceBase::kRangeEnd},
       100 * 320.0 / 3320, 100 * 1000.0 / 5500, 100 * 100.0 / 6000, 2, 4, 1, 6500},
      // closest replicate, % of static: 320/3000, 1000/7100, 100/5700
      {{Ih35Observation::kClosestReplicate, Ih35DifferenceBase::kStatic},
       100 * 320.0 / 3000, 100 * 1000.0 / 7100, 100 * 100.0 / 5700, 3, 3, 1, 6500},
      // replicate mean (6900, 5833.3), % of range end: 1400/5500, 166.7/6000
      {{Ih35Observation::kReplicateMean, Ih35DifferenceBase::kRangeEnd},
       100 * 320.0 / 3320, 100 * 1400.0 / 5500, 100 * (6000 - 17500.0 / 3) / 6000, 2, 5, 1, 6900},
      // replicate mean, % of static: 1400/7100
      {{Ih35Observation::kReplicateMean, Ih35DifferenceBase::kStatic},
       100 * 320.0 / 3000, 100 * 1400.0 / 7100, 100 * (6000 - 17500.0 / 3) / 5700, 3, 4, 1, 6900},
  };
  for (const Want& w : wants) {
    const Ih35Comparison c = CompareIh35(p, kData, w.o);
    const std::string what = ToString(w.o.observation) + ", " + ToString(w.o.base);
    EXPECT_EQ(c.n_predicted_cells, 3);
    const Ih35Cell& c1 = Cell(c.cells, 1, 10, 1, "1L");
    const Ih35Cell& c2 = Cell(c.cells, 1, 10, 2, "1L");
    const Ih35Cell& c16 = Cell(c.cells, 1, 10, 16, "1L");
    EXPECT_NEAR(c1.difference_pct, w.d1, 1e-9) << what;
    EXPECT_NEAR(c2.difference_pct, w.d2, 1e-9) << what;
    EXPECT_NEAR(c16.difference_pct, w.d16, 1e-9) << what;
    EXPECT_EQ(c1.bin, w.b1) << what;
    EXPECT_EQ(c2.bin, w.b2) << what;
    EXPECT_EQ(c16.bin, w.b16) << what;
    EXPECT_NEAR(c2.observed_lbf, w.obs2, 1e-9) << what;
    EXPECT_EQ(Row(c.table10, "I", 10).n, 2);
    EXPECT_EQ(Row(c.table10, "V", 10).n, 1);
    EXPECT_EQ(Row(c.table10, "I-V", 30).n, 0);
    EXPECT_FALSE(c.cells[100].predicted);
  }
}

TEST(observe_Ih35Comparison, BinEdges) {
  EXPECT_EQ(Ih35Bin(0.0), 0);
  EXPECT_EQ(Ih35Bin(1e-6), 1);
  EXPECT_EQ(Ih35Bin(5.0), 1);
  EXPECT_EQ(Ih35Bin(5.0001), 2);
  EXPECT_EQ(Ih35Bin(100 * 300.0 / 3000), 2);  // 10.000000000000002 in binary: on the edge
  EXPECT_EQ(Ih35Bin(15.0), 3);
  EXPECT_EQ(Ih35Bin(20.0), 4);
  EXPECT_EQ(Ih35Bin(20.01), 5);
  EXPECT_EQ(Ih35Bin(std::numeric_limits<double>::infinity()), 5);
}

// Copies the data folder so a test can damage one file.
fs::path CopyData(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(kData))
    if (e.path().extension() == ".csv") fs::copy_file(e.path(), dir / e.path().filename());
  return dir;
}

// Replaces line `n` (1-based) of a file.
void ReplaceLine(const fs::path& file, int n, const std::function<void(std::string&)>& edit) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  in.close();
  edit(lines.at(n - 1));
  std::ofstream out(file);
  for (const std::string& l : lines) out << l << '\n';
}

std::string ErrorOf(const fs::path& dir, const std::vector<WheelLoadPrediction>& p = {}) {
  try {
    CompareIh35(p, dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// (c) Malformed lines: the message names file, line, column and value.
TEST(observe_Ih35Comparison, ReaderNamesFileAndLine) {
  {
    const fs::path dir = CopyData("vbi_ih35_bad_sample");
    // Line 10 is C.1 axle 9: its 2L sample (the 9th field) becomes "3x".
    ReplaceLine(dir / "observations.csv", 10, [](std::string& l) {
      std::size_t pos = 0;
      for (int i = 0; i < 8; ++i) pos = l.find(',', pos) + 1;
      l.replace(pos, l.find(',', pos) - pos, "3x");
    });
    const std::string e = ErrorOf(dir);
    EXPECT_NE(e.find("observations.csv:10: L_2L = \"3x\": must be a number"), std::string::npos)
        << e;
  }
  {
    const fs::path dir = CopyData("vbi_ih35_hex_sample");
    // Decimal only: std::stod took "0x26" as 38.
    ReplaceLine(dir / "observations.csv", 10, [](std::string& l) {
      std::size_t pos = 0;
      for (int i = 0; i < 8; ++i) pos = l.find(',', pos) + 1;
      l.replace(pos, l.find(',', pos) - pos, "0x26");
    });
    const std::string e = ErrorOf(dir);
    EXPECT_NE(e.find("observations.csv:10: L_2L = \"0x26\": must be a number"), std::string::npos) << e;
  }
  {
    const fs::path dir = CopyData("vbi_ih35_bad_fields");
    ReplaceLine(dir / "dynamic_component_means.csv", 5, [](std::string& l) {
      l += ",extra";
    });
    const std::string e = ErrorOf(dir);
    EXPECT_NE(e.find("dynamic_component_means.csv:5: 14 fields, but the header (line 1) has 13 columns"),
              std::string::npos) << e;
  }
  {
    const fs::path dir = CopyData("vbi_ih35_bad_speed");
    ReplaceLine(dir / "observations.csv", 3, [](std::string& l) {
      l.replace(l.find(",10,I,"), 6, ",20,I,");
    });
    const std::string e = ErrorOf(dir);
    EXPECT_NE(e.find("observations.csv:3: speed_mph = 20: must be 10, 30 or 60"),
              std::string::npos) << e;
  }
  {
    const fs::path dir = CopyData("vbi_ih35_no_file");
    fs::remove(dir / "vehicles.csv");
    const std::string e = ErrorOf(dir);
    EXPECT_NE(e.find("vehicles.csv: cannot open"), std::string::npos) << e;
  }
}

// CheckIh35Data reads the same files with the same checks, before any run (vbi check).
TEST(observe_Ih35Comparison, CheckReadsTheDataWithoutPredictions) {
  EXPECT_NO_THROW(CheckIh35Data(kData));
  const fs::path dir = CopyData("vbi_ih35_check_bad");
  ReplaceLine(dir / "observations.csv", 3, [](std::string& l) { l.replace(l.find(",10,I,"), 6, ",20,I,"); });
  std::string e;
  try {
    CheckIh35Data(dir);
  } catch (const InputError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("observations.csv:3: speed_mph = 20: must be 10, 30 or 60"), std::string::npos) << e;
  fs::remove_all(dir);
}

TEST(observe_Ih35Comparison, InconsistentPredictionsAreRejectedTogether) {
  const std::vector<Ih35Cell> cells = MeasuredCells();
  WheelLoadPrediction wrong_class = Predict(cells[0], 1000, 2000);
  wrong_class.vehicle_class = "III";
  WheelLoadPrediction reversed = Predict(cells[1], 2000, 1000);
  WheelLoadPrediction twice = Predict(cells[2], 1000, 2000);
  WheelLoadPrediction speed = Predict(cells[3], 1000, 2000);
  speed.speed_mph = 45;
  const std::string e = ErrorOf(kData, {wrong_class, reversed, twice, twice, speed});
  EXPECT_NE(e.find("4 of the 5 wheel-load predictions"), std::string::npos) << e;
  EXPECT_NE(e.find("prediction[0] (Class III, R-1, 10 mph, axle 1, scale 1L): axle 1 belongs "
                   "to Class I"), std::string::npos) << e;
  EXPECT_NE(e.find("prediction[1] (Class I, R-1, 10 mph, axle 1, scale 2L): min_lbf = 2000 > "
                   "max_lbf = 1000"), std::string::npos) << e;
  EXPECT_NE(e.find("prediction[3] (Class I, R-1, 10 mph, axle 1, scale 4L): a second "
                   "prediction for this cell"), std::string::npos) << e;
  EXPECT_NE(e.find("prediction[4] (Class I, R-1, 45 mph, axle 1, scale 5L): speed_mph must be "
                   "10, 30 or 60"), std::string::npos) << e;
  // Right-path predictions are accepted and not counted.
  WheelLoadPrediction right = Predict(cells[0], 1000, 2000);
  right.side = "R";
  right.scale = "3R";
  const Ih35Comparison c = CompareIh35({right}, kData);
  EXPECT_EQ(c.n_right_path, 1);
  EXPECT_EQ(c.n_predicted_cells, 0);
}

std::vector<std::string> Lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(observe_Ih35Comparison, WritesTablesDistributionsAndMarkdown) {
  // Ranges ±5 % about the replicate mean, the transducer reading the mean + 2 % of static.
  std::vector<WheelLoadPrediction> p;
  for (const Ih35Cell& c : MeasuredCells()) {
    WheelLoadPrediction w = Predict(c, 0.95 * c.observed_mean_lbf, 1.05 * c.observed_mean_lbf);
    w.mean_lbf = c.observed_mean_lbf + 0.02 * c.observed_static_lbf;
    p.push_back(w);
  }
  const Ih35Comparison c = CompareIh35(p, kData);
  const fs::path target = fs::temp_directory_path() / "vbi_ih35_comparison_test";
  fs::remove_all(target);
  std::ostringstream md;
  {
    OutputDir out(target, true);
    WriteIh35Comparison(c, out, md);
    out.Commit();
  }
  const auto t10 = Lines(target / "table10.csv");
  ASSERT_EQ(t10.size(), 19u);  // header + (5 classes + I-V) × 3 speeds
  EXPECT_EQ(t10[0], "vehicle_class,speed_mph,pct_0,pct_5,pct_10,pct_15,pct_20,pct_ge25");
  EXPECT_EQ(t10[1].rfind("I,10,", 0), 0u) << t10[1];
  EXPECT_EQ(t10[16].rfind("I-V,10,", 0), 0u) << t10[16];
  const auto t10r = Lines(target / "table10_report.csv");
  ASSERT_EQ(t10r.size(), 20u);  // + the all-speeds I-V row of the report
  EXPECT_EQ(t10r.back().rfind("I-V,all,1224,", 0), 0u) << t10r.back();
  EXPECT_EQ(Lines(target / "table11.csv").size(), 13u);  // III, IV, V, III-V × 3 speeds
  EXPECT_EQ(Lines(target / "scale_means.csv").size(), 1225u);
  EXPECT_EQ(Lines(target / "cells.csv").size(), 1225u);
  EXPECT_EQ(Lines(target / "readings.csv").size(), 5u);
  for (const char* s : {"10mph", "30mph", "60mph", "all"}) {
    const auto cdf = Lines(target / (std::string("cdf_") + s + ".csv"));
    ASSERT_GT(cdf.size(), 100u) << s;
    EXPECT_EQ(cdf[0].rfind("abs_dynamic_component_pct,pred_all,obs_all,pred_I,obs_I", 0), 0u);
    EXPECT_TRUE(fs::exists(target / (std::string("cdf_") + s + ".gp")));
    // The last grid point holds every sample.
    EXPECT_NE(cdf.back().find(",100.00,100.00"), std::string::npos) << cdf.back();
  }
  // Predicted components exceed observed by 2 % of static everywhere.
  for (const Ih35ScaleMean& m : c.scale_means)
    ASSERT_NEAR(m.predicted_pct - m.recomputed_pct, 2.0, 1e-9);
  const std::string text = md.str();
  EXPECT_NE(text.find("DYMOL: 92 / 82 / 53 % of observations within 10 % of the predicted range "
                      "at 10 / 30 / 60 mph"), std::string::npos) << text;
  EXPECT_NE(text.find("| I-V | 10 | 408 |"), std::string::npos) << text;
  EXPECT_NE(text.find("### Table 11"), std::string::npos);
}

}  // namespace
}  // namespace vbi
