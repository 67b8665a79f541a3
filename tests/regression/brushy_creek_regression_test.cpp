// brushy_creek_regression_test.cpp — the shipped Brushy Creek experiment (experiments/
// brushy_creek.toml, 35 crossings) run in-process and compared, run by run and column by
// column, with the committed answer file tests/regression/answers/brushy_creek_summary.csv
// (SUNDIALS' .out files); and the acceptance bands of the seed findings (report 108-1F,
// ch. 10) on the runs they name.
//
// The answer file is the summary.csv that `vbi run experiments/brushy_creek.toml` writes.
// To regenerate it after a change that is MEANT to move the numbers:
//     tests/regression/update_answers.sh [build-dir]
// then review `git diff tests/regression/answers` and say in the commit why they moved.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "vbi/report/study_output.hpp"
#include "vbi/study/study.hpp"

namespace vbi {
namespace {

namespace fs = std::filesystem;

const fs::path kExperiment = fs::path(VBI_SOURCE_DIR) / "experiments/brushy_creek.toml";
const fs::path kAnswers = fs::path(VBI_SOURCE_DIR) / "tests/regression/answers/brushy_creek_summary.csv";

// Same arithmetic as the run that wrote the answers; allow for another compiler, libm or
// Eigen version reordering floating-point sums: 1e-6 relative. The file carries 6
// significant digits ({:.6g}), so two values within 1e-6 may still print one unit apart in
// the 6th digit: that unit is allowed too (it is 1e-6 to 1e-5 of the value).
constexpr double kRelTol = 1e-6;
constexpr int kPrintedDigits = 6;
// Round-off-level values (the axle–frame motion of a one-way crossing of the smooth road is
// ~2e-16 in) carry no information: anything below 1e-9 (in, ft, lbf, ratios) counts as equal.
constexpr double kAbsFloor = 1e-9;

// Columns that are names, not numbers.
const std::set<std::string> kTextColumns = {"run",        "profile",   "coupling",
                                            "integrator", "peak_wheel", "peak_gauge",
                                            // governing sections of the girder responses
                                            "deflection_location", "moment_location",
                                            "shear_location", "reaction_location",
                                            "acceleration_location"};

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

Csv ReadCsv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  if (!std::getline(in, line)) return c;
  c.header = SplitCsv(line);
  while (std::getline(in, line))
    if (!line.empty()) c.rows.push_back(SplitCsv(line));
  return c;
}

bool ParseNumber(const std::string& s, double& v) {
  if (s == "nan") {
    v = NAN;
    return true;
  }
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}

// One unit in the last printed digit of `v`.
double LastDigit(double v) {
  if (v == 0) return 0;
  return std::pow(10.0, std::floor(std::log10(std::abs(v))) - (kPrintedDigits - 1));
}

TEST(BrushyCreekRegression, EveryRunAndColumnMatchesTheAnswerFile) {
  const Csv answers = ReadCsv(kAnswers);
  ASSERT_FALSE(answers.header.empty()) << "cannot read " << kAnswers;

  const StudyModel m = LoadStudy(kExperiment);
  const std::vector<RunOutcome> runs = RunStudy(m, /*threads=*/0);

  // Same columns (a new or renamed column means: regenerate the answers) and same runs.
  const std::vector<std::string> header = SummaryHeader(m);
  ASSERT_EQ(header, answers.header) << "summary columns changed: run tests/regression/update_answers.sh";
  ASSERT_EQ(runs.size(), answers.rows.size());

  int compared = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::vector<std::string> got = SummaryRow(m, runs[r]);
    const std::vector<std::string>& want = answers.rows[r];
    ASSERT_EQ(got.size(), header.size());
    ASSERT_EQ(want.size(), header.size()) << "answer row " << r + 1;
    SCOPED_TRACE(want[0]);
    ASSERT_EQ(got[0], want[0]) << "run order changed";
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (kTextColumns.count(header[c])) {
        EXPECT_EQ(got[c], want[c]) << header[c];
        continue;
      }
      double a = 0, b = 0;
      ASSERT_TRUE(ParseNumber(want[c], b)) << header[c] << " = \"" << want[c] << "\" in the answers";
      ASSERT_TRUE(ParseNumber(got[c], a)) << header[c] << " = \"" << got[c] << "\"";
      if (std::isnan(b)) {
        EXPECT_TRUE(std::isnan(a)) << header[c] << ": " << got[c] << ", answer nan";
        continue;
      }
      const double tol = std::max({kRelTol * std::abs(b), LastDigit(b), kAbsFloor});
      EXPECT_NEAR(a, b, tol) << header[c];
      ++compared;
    }
  }
  EXPECT_GT(compared, 35 * 30);  // every numeric column of every run was compared
}

// The seed findings' acceptance bands (the bands on the report's statements, ch. 10).
TEST(BrushyCreekRegression, SeedFindingsInsideTheirAcceptanceBands) {
  StudyOverrides o;
  o.only_runs = {"N_30mph_coupled", "N_30mph_one-way", "K_60mph_coupled", "L_30mph_coupled"};
  const StudyModel m = LoadStudy(kExperiment, o);
  const std::vector<RunOutcome> runs = RunStudy(m, /*threads=*/0);
  std::map<std::string, const RunMetrics*> by_name;
  for (const auto& r : runs) by_name[r.spec.name] = &r.metrics;
  ASSERT_EQ(by_name.size(), 4u);

  // "The bridge oscillated at about 10 Hz".
  ASSERT_FALSE(m.bridge_frequencies_hz.empty());
  const double f1 = m.bridge_frequencies_hz.front();
  EXPECT_GE(f1, 8.0);
  EXPECT_LE(f1, 12.0);

  // Peak girder deflection "on the order of 0.1 in" (N, 30 mph).
  const RunMetrics& n30 = *by_name.at("N_30mph_coupled");
  EXPECT_GE(n30.peak_deflection, 0.07 * unit::kInch);
  EXPECT_LE(n30.peak_deflection, 0.14 * unit::kInch);

  // Peak tyre force / static: K 60 mph "in excess of 170 %", L 30 mph "more than 180 %",
  // N 30 mph "more than 2.5 x".
  const double k60 = by_name.at("K_60mph_coupled")->peak_wheel_force_ratio;
  const double l30 = by_name.at("L_30mph_coupled")->peak_wheel_force_ratio;
  EXPECT_GE(k60, 1.7);
  EXPECT_LE(k60, 2.2);
  EXPECT_GE(l30, 1.8);
  EXPECT_LE(l30, 2.4);
  EXPECT_GE(n30.peak_wheel_force_ratio, 2.5);
  EXPECT_LE(n30.peak_wheel_force_ratio, 3.2);

  // "Girder deflection changes the tyre forces only slightly": coupled vs one-way within 5 %.
  const double one_way = by_name.at("N_30mph_one-way")->peak_wheel_force_ratio;
  EXPECT_LE(std::abs(n30.peak_wheel_force_ratio - one_way), 0.05 * one_way)
      << fmt::format("coupled {:.4f}, one-way {:.4f}", n30.peak_wheel_force_ratio, one_way);
}

}  // namespace
}  // namespace vbi
