// ih35_comparison.cpp — reading the IH-35 measurements (Appendix C of report 108-1F), the
// Table 10/11 statistic, the dynamic-component means and distributions, and their output.
#include "vbi/studies/ih35/ih35_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include "vbi/core/csv_table.hpp"
#include "vbi/core/error.hpp"
#include "vbi/observe/gnuplot.hpp"

namespace vbi {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The C tables print loads in hundreds of pounds ("All Weights in 100 Pounds").
constexpr double kLbfPerTableUnit = 100.0;
// A predicted speed matches a test speed within this (a simulated 30 mph, converted to m/s
// and back, is 29.999999…).
constexpr double kSpeedMatchTolerance_mph = 0.01;
// A difference within this of a class edge counts as on the edge: quotients of 100-lb values
// such as 300/3000 are not exact in binary (10.000000000000002 would otherwise be class "15").
constexpr double kBinEdgeTolerance_pct = 1e-9;
// Two consecutive axles closer than this form a tandem. The tandems of the five test vehicles
// are 48–51 in apart (vehicles.csv); the shortest other spacing is 128 in (Class II).
constexpr double kTandemMaxSpacing_in = 72.0;
// Share of the CDF samples inside the plotted x range (see WriteCdf).
constexpr double kCdfPlottedShare = 0.98;
// At most this many problems are listed in one InputError (the count of the rest follows).
constexpr std::size_t kMaxListedProblems = 25;

// The vehicle classes, speeds, roughnesses and scales of the field study (the layout of the
// data set, as in its README; the vehicles themselves are data).
const std::array<std::string, 5> kClasses{"I", "II", "III", "IV", "V"};
const std::array<int, 3> kSpeeds{10, 30, 60};
constexpr int kRoughnesses = 4;
constexpr int kReplicates = 3;
const std::array<std::string, 6> kLeftScales{"1L", "2L", "4L", "5L", "6L", "7L"};
const std::array<std::string, 3> kRightScales{"1R", "3R", "4R"};

int ClassIndex(const std::string& c) {
  for (std::size_t i = 0; i < kClasses.size(); ++i)
    if (kClasses[i] == c) return static_cast<int>(i);
  return -1;
}
int LeftScaleIndex(const std::string& s) {
  for (std::size_t i = 0; i < kLeftScales.size(); ++i)
    if (kLeftScales[i] == s) return static_cast<int>(i);
  return -1;
}
int SpeedIndex(int mph) {
  for (std::size_t i = 0; i < kSpeeds.size(); ++i)
    if (kSpeeds[i] == mph) return static_cast<int>(i);
  return -1;
}

// ---------------------------------------------------------------------------------------------
// CSV: read by the generic reader (core/csv_table.hpp: RFC-4180 fields, CRLF or LF, blank
// lines skipped, the first line the header); here: the columns each file must have.

using Problems = CsvProblems;
using CsvRow = CsvTable::Row;

struct Csv {
  std::string file;
  std::vector<std::string> header;
  std::map<std::string, int> column;
  std::vector<CsvRow> rows;

  const std::string& Get(const CsvRow& r, const std::string& name) const {
    return r.fields[column.at(name)];
  }
};

Csv ReadCsv(const fs::path& path, const std::vector<std::string>& required) {
  Csv csv;
  csv.file = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(fmt::format("{}: cannot open (the IH-35 data folder must hold it; see "
                                 "experiments/data/i35/README.md)", csv.file));
  Problems problems(csv.file, kMaxListedProblems);
  CsvTable t = ParseCsvTable(ReadTextFile(path, "IH-35 data file"), csv.file, problems);
  csv.header = std::move(t.header);
  for (std::size_t i = 0; i < csv.header.size(); ++i) csv.column[csv.header[i]] = int(i);
  if (t.header_line > 0)
    for (const std::string& r : required)
      if (!csv.column.count(r)) problems.Add(t.header_line, fmt::format("missing column '{}'", r));
  csv.rows = std::move(t.rows);
  problems.ThrowIfAny();
  return csv;
}

// A whole number in [lo, hi]; records a problem and returns nullopt otherwise.
std::optional<int> GetInt(const Csv& csv, const CsvRow& r, const std::string& col, int lo,
                          int hi, Problems& p) {
  const std::string v = csv.Get(r, col);
  int x = 0;
  std::size_t used = 0;
  try {
    x = std::stoi(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (v.empty() || used != v.size()) {
    p.Add(r.line, fmt::format("{} = \"{}\": must be a whole number in {}..{}", col, v, lo, hi));
    return std::nullopt;
  }
  if (x < lo || x > hi) {
    p.Add(r.line, fmt::format("{} = {}: must be in {}..{}", col, x, lo, hi));
    return std::nullopt;
  }
  return x;
}

// A finite number, or NaN for an empty field when `allow_empty`; records a problem otherwise.
std::optional<double> GetNumber(const Csv& csv, const CsvRow& r, const std::string& col,
                                bool allow_empty, const std::string& what, Problems& p) {
  const std::string v = csv.Get(r, col);
  if (v.empty()) {
    if (allow_empty) return kNaN;
    p.Add(r.line, fmt::format("{} is empty: must be a number ({})", col, what));
    return std::nullopt;
  }
  double x = 0;  // decimal only: std::stod took "0x26" as 38
  if (!ParseCsvNumber(v, x).empty()) {
    p.Add(r.line, fmt::format("{} = \"{}\": must be a number ({}){}", col, v, what,
                              allow_empty ? " or empty" : ""));
    return std::nullopt;
  }
  return x;
}

std::optional<int> GetSpeed(const Csv& csv, const CsvRow& r, Problems& p) {
  const auto s = GetInt(csv, r, "speed_mph", 1, 1000, p);
  if (!s) return std::nullopt;
  if (SpeedIndex(*s) < 0) {
    p.Add(r.line, fmt::format("speed_mph = {}: must be 10, 30 or 60", *s));
    return std::nullopt;
  }
  return s;
}

std::optional<std::string> GetClass(const Csv& csv, const CsvRow& r, Problems& p) {
  const std::string c = csv.Get(r, "vehicle_class");
  if (ClassIndex(c) < 0) {
    p.Add(r.line, fmt::format("vehicle_class = \"{}\": must be I, II, III, IV or V", c));
    return std::nullopt;
  }
  return c;
}

// ---------------------------------------------------------------------------------------------
// The measured data.

using CellKey = std::tuple<int, int, int, int>;  // roughness, speed, axle, left-scale index

struct MeasuredData {
  std::map<CellKey, Ih35Cell> cells;            // ordered by roughness, speed, axle, scale
  std::map<int, std::string> axle_class;        // axle -> class
  std::map<int, double> static_lbf;             // axle -> left static wheel load
  std::set<int> tandem;
  std::map<CellKey, std::pair<double, std::string>> printed;  // C.37–C.48: value, status
  std::vector<Ih35ReportRow> report10, report11;
  int missing_samples = 0;
};

void ReadObservations(const fs::path& file, MeasuredData& d,
                      std::map<std::pair<std::string, int>, int>& vehicle_axle) {
  std::vector<std::string> cols{"roughness", "replicate", "speed_mph", "vehicle_class", "axle",
                                "vehicle_axle", "L_static"};
  for (const auto& s : kLeftScales) cols.push_back("L_" + s);
  const Csv csv = ReadCsv(file, cols);
  Problems p(csv.file, kMaxListedProblems);
  std::set<std::tuple<int, int, int, int>> seen;
  std::map<int, std::map<double, int>> static_votes;
  std::map<int, int> class_line;
  for (const CsvRow& r : csv.rows) {
    const auto rough = GetInt(csv, r, "roughness", 1, kRoughnesses, p);
    const auto rep = GetInt(csv, r, "replicate", 1, kReplicates, p);
    const auto speed = GetSpeed(csv, r, p);
    const auto cls = GetClass(csv, r, p);
    const auto axle = GetInt(csv, r, "axle", 1, 1000, p);
    const auto vaxle = GetInt(csv, r, "vehicle_axle", 1, 100, p);
    const auto stat = GetNumber(csv, r, "L_static", true, "static load, 100 lb", p);
    std::array<std::optional<double>, 6> s;
    for (std::size_t k = 0; k < kLeftScales.size(); ++k)
      s[k] = GetNumber(csv, r, "L_" + kLeftScales[k], true, "wheel load, 100 lb", p);
    if (!rough || !rep || !speed || !cls || !axle || !vaxle || !stat) continue;
    if (!seen.insert({*rough, *rep, *speed, *axle}).second) {
      p.Add(r.line, fmt::format("second row for roughness {}, replicate {}, {} mph, axle {}",
                                *rough, *rep, *speed, *axle));
      continue;
    }
    auto [it, fresh] = d.axle_class.emplace(*axle, *cls);
    if (!fresh && it->second != *cls) {
      p.Add(r.line, fmt::format("axle {} is Class {} here but Class {} on line {}", *axle, *cls,
                                it->second, class_line[*axle]));
      continue;
    }
    if (fresh) class_line[*axle] = r.line;
    vehicle_axle[{*cls, *vaxle}] = *axle;
    if (std::isfinite(*stat)) {
      if (*stat <= 0) p.Add(r.line, fmt::format("L_static = {}: must be > 0", *stat));
      else ++static_votes[*axle][*stat * kLbfPerTableUnit];
    }
    for (std::size_t k = 0; k < kLeftScales.size(); ++k) {
      if (!s[k]) continue;
      Ih35Cell& c = d.cells[{*rough, *speed, *axle, int(k)}];
      c.roughness = *rough;
      c.speed_mph = *speed;
      c.axle = *axle;
      c.vehicle_class = *cls;
      c.scale = kLeftScales[k];
      if (std::isnan(*s[k])) {
        ++d.missing_samples;
        continue;
      }
      if (*s[k] < 0) {
        p.Add(r.line, fmt::format("L_{} = {}: a wheel load must be >= 0", kLeftScales[k], *s[k]));
        continue;
      }
      c.samples_lbf.push_back(*s[k] * kLbfPerTableUnit);
      c.replicates.push_back(*rep);
    }
  }
  // The static load of an axle is printed in every table; the most frequent value is taken
  // (one cell, C.31 axle 2, is blank in the OCR).
  for (const auto& [axle, cls] : d.axle_class) {
    const auto v = static_votes.find(axle);
    if (v == static_votes.end()) {
      p.Add(class_line[axle], fmt::format("axle {}: no row gives L_static", axle));
      continue;
    }
    const auto best = std::max_element(v->second.begin(), v->second.end(),
                                       [](auto& a, auto& b) { return a.second < b.second; });
    d.static_lbf[axle] = best->first;
  }
  p.ThrowIfAny();
  // Drop cells whose every sample is missing (none in the shipped data).
  for (auto it = d.cells.begin(); it != d.cells.end();) {
    if (it->second.samples_lbf.empty()) {
      it = d.cells.erase(it);
      continue;
    }
    Ih35Cell& c = it->second;
    c.observed_static_lbf = d.static_lbf.at(c.axle);
    double sum = 0;
    for (double x : c.samples_lbf) sum += x;
    c.observed_mean_lbf = sum / double(c.samples_lbf.size());
    ++it;
  }
}

void ReadDynamicMeans(const fs::path& file, MeasuredData& d) {
  const Csv csv = ReadCsv(file, {"roughness", "speed_mph", "axle", "vehicle_class", "scale",
                                 "dynamic_component_pct", "status"});
  Problems p(csv.file, kMaxListedProblems);
  for (const CsvRow& r : csv.rows) {
    const auto rough = GetInt(csv, r, "roughness", 1, kRoughnesses, p);
    const auto speed = GetSpeed(csv, r, p);
    const auto axle = GetInt(csv, r, "axle", 1, 1000, p);
    const auto cls = GetClass(csv, r, p);
    const std::string scale = csv.Get(r, "scale");
    const auto value = GetNumber(csv, r, "dynamic_component_pct", true, "percent", p);
    const int k = LeftScaleIndex(scale);
    if (k < 0) p.Add(r.line, fmt::format("scale = \"{}\": must be a left-path scale "
                                         "(1L, 2L, 4L, 5L, 6L, 7L)", scale));
    if (!rough || !speed || !axle || !cls || !value || k < 0) continue;
    const auto owner = d.axle_class.find(*axle);
    if (owner == d.axle_class.end() || owner->second != *cls) {
      p.Add(r.line, fmt::format("axle {} Class {}: observations.csv has {}", *axle, *cls,
                                owner == d.axle_class.end() ? "no such axle"
                                                            : "Class " + owner->second));
      continue;
    }
    if (!d.printed.emplace(CellKey{*rough, *speed, *axle, k},
                           std::pair{*value, csv.Get(r, "status")}).second)
      p.Add(r.line, fmt::format("second row for roughness {}, {} mph, axle {}, scale {}", *rough,
                                *speed, *axle, scale));
  }
  p.ThrowIfAny();
}

void ReadReportTables(const fs::path& file, MeasuredData& d) {
  const Csv csv = ReadCsv(file, {"table", "vehicle_class", "speed_mph", "pct_0", "pct_5",
                                 "pct_10", "pct_15", "pct_20", "pct_ge25", "pct_ge25_implied",
                                 "pct_within_10"});
  Problems p(csv.file, kMaxListedProblems);
  const std::array<std::string, kIh35Bins> cols{"pct_0",  "pct_5",  "pct_10",
                                                "pct_15", "pct_20", "pct_ge25"};
  for (const CsvRow& r : csv.rows) {
    const auto table = GetInt(csv, r, "table", 10, 11, p);
    Ih35ReportRow row;
    row.vehicle_class = csv.Get(r, "vehicle_class");
    const std::string sp = csv.Get(r, "speed_mph");
    if (sp == "10,30,60") row.speed_mph = 0;
    else if (sp == "10" || sp == "30" || sp == "60") row.speed_mph = std::stoi(sp);
    else p.Add(r.line, fmt::format("speed_mph = \"{}\": must be 10, 30, 60 or \"10,30,60\"", sp));
    bool ok = table.has_value();
    for (int b = 0; b < kIh35Bins; ++b) {
      const auto v = GetNumber(csv, r, cols[b], b == kIh35Bins - 1, "percent", p);
      if (!v) ok = false;
      else row.pct[b] = *v;
    }
    if (ok && std::isnan(row.pct[kIh35Bins - 1])) {
      const auto v = GetNumber(csv, r, "pct_ge25_implied", false, "percent", p);
      if (!v) ok = false;
      else {
        row.pct[kIh35Bins - 1] = *v;
        row.ge25_implied = true;
      }
    }
    const auto w = GetNumber(csv, r, "pct_within_10", true, "percent", p);
    if (!w) ok = false;
    if (!ok) continue;
    row.pct_within_10 = std::isnan(*w) ? row.pct[0] + row.pct[1] + row.pct[2] : *w;
    (*table == 10 ? d.report10 : d.report11).push_back(row);
  }
  p.ThrowIfAny();
}

// Tandem axles: in the vehicle of each class that ran the major experiment, consecutive axles
// closer than kTandemMaxSpacing_in (X1k_in = distance from axle 1 to axle k).
void ReadTandems(const fs::path& file, const std::map<std::pair<std::string, int>, int>& vaxle,
                 MeasuredData& d) {
  const Csv csv = ReadCsv(file, {"vehicle_id", "vehicle_class", "ran_major_experiment",
                                 "X12_in", "X13_in", "X14_in", "X15_in"});
  Problems p(csv.file, kMaxListedProblems);
  std::map<std::string, int> axles_of;  // class -> number of axles in observations.csv
  for (const auto& [key, axle] : vaxle)
    axles_of[key.first] = std::max(axles_of[key.first], key.second);
  std::map<std::string, int> major_line;
  for (const CsvRow& r : csv.rows) {
    if (csv.Get(r, "ran_major_experiment") != "yes") continue;
    const auto cls = GetClass(csv, r, p);
    if (!cls) continue;
    if (major_line.count(*cls)) {
      p.Add(r.line, fmt::format("a second Class {} vehicle ran the major experiment (line {})",
                                *cls, major_line[*cls]));
      continue;
    }
    major_line[*cls] = r.line;
    const int n = axles_of.count(*cls) ? axles_of[*cls] : 0;
    std::vector<double> x{0.0};
    for (int k = 2; k <= n; ++k) {
      const std::string col = fmt::format("X1{}_in", k);
      if (!csv.column.count(col)) {
        p.Add(r.line, fmt::format("no column {} for the {}-axle Class {} vehicle", col, n, *cls));
        break;
      }
      const auto v = GetNumber(csv, r, col, false, "axle 1 to axle k, in", p);
      if (!v) break;
      x.push_back(*v);
    }
    if (int(x.size()) != n) continue;
    for (int k = 1; k < n; ++k) {
      if (x[k] - x[k - 1] > kTandemMaxSpacing_in) continue;
      for (int a : {k, k + 1}) {
        const auto it = vaxle.find({*cls, a});
        if (it == vaxle.end())
          p.Add(r.line, fmt::format("Class {} axle {} (vehicle_axle) has no row in "
                                    "observations.csv", *cls, a));
        else
          d.tandem.insert(it->second);
      }
    }
  }
  for (const auto& [cls, n] : axles_of)
    if (!major_line.count(cls))
      p.Add(1, fmt::format("no Class {} vehicle has ran_major_experiment = yes", cls));
  p.ThrowIfAny();
}

// ---------------------------------------------------------------------------------------------
// The statistic.

double Difference(double obs, double lo, double hi, double static_lbf, Ih35DifferenceBase b) {
  if (obs >= lo && obs <= hi) return 0.0;
  const bool below = obs < lo;
  const double gap = below ? lo - obs : obs - hi;
  const double ref = b == Ih35DifferenceBase::kStatic ? static_lbf : (below ? lo : hi);
  return ref > 0 ? 100.0 * gap / ref : kInf;
}

void Evaluate(Ih35Cell& c, const Ih35Options& o) {
  if (!c.predicted) {
    c.bin = -1;
    return;
  }
  if (o.observation == Ih35Observation::kReplicateMean) {
    c.observed_lbf = c.observed_mean_lbf;
    c.difference_pct =
        Difference(c.observed_lbf, c.min_lbf, c.max_lbf, c.observed_static_lbf, o.base);
  } else {
    // The replicate with the smallest difference; the first of equals.
    for (std::size_t i = 0; i < c.samples_lbf.size(); ++i) {
      const double s = c.samples_lbf[i];
      const double d = Difference(s, c.min_lbf, c.max_lbf, c.observed_static_lbf, o.base);
      if (i == 0 || d < c.difference_pct) {
        c.difference_pct = d;
        c.observed_lbf = s;
      }
    }
  }
  c.bin = Ih35Bin(c.difference_pct);
}

std::string CombinedLabel(const std::vector<std::string>& classes) {
  if (classes.empty()) return "";
  return classes.size() == 1 ? classes.front() : classes.front() + "-" + classes.back();
}

// Rows per class (in kClasses order), then the combined classes; per speed, then all speeds.
std::vector<Ih35TableRow> Tabulate(const std::vector<Ih35Cell>& cells, bool tandem_only) {
  std::vector<std::string> classes;
  for (const std::string& k : kClasses)
    if (std::any_of(cells.begin(), cells.end(), [&](const Ih35Cell& c) {
          return c.vehicle_class == k && (!tandem_only || c.tandem);
        }))
      classes.push_back(k);
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  for (const std::string& k : classes) groups.push_back({k, {k}});
  groups.push_back({CombinedLabel(classes), classes});
  std::vector<Ih35TableRow> rows;
  for (const auto& [label, members] : groups)
    for (int speed : {10, 30, 60, 0}) {
      Ih35TableRow row;
      row.vehicle_class = label;
      row.speed_mph = speed;
      std::array<int, kIh35Bins> count{};
      for (const Ih35Cell& c : cells) {
        if (!c.predicted || (tandem_only && !c.tandem)) continue;
        if (speed != 0 && c.speed_mph != speed) continue;
        if (std::find(members.begin(), members.end(), c.vehicle_class) == members.end()) continue;
        ++count[c.bin];
        ++row.n;
      }
      for (int b = 0; b < kIh35Bins; ++b)
        row.pct[b] = row.n > 0 ? 100.0 * count[b] / row.n : kNaN;
      rows.push_back(row);
    }
  return rows;
}

const Ih35TableRow* FindRow(const std::vector<Ih35TableRow>& rows, const std::string& cls,
                            int speed) {
  for (const Ih35TableRow& r : rows)
    if (r.vehicle_class == cls && r.speed_mph == speed) return &r;
  return nullptr;
}

std::string PredictionLabel(std::size_t i, const WheelLoadPrediction& w) {
  return fmt::format("prediction[{}] (Class {}, R-{}, {:g} mph, axle {}, scale {})", i,
                     w.vehicle_class, w.roughness, w.speed_mph, w.axle, w.scale);
}

}  // namespace

std::string ToString(Ih35Observation o) {
  return o == Ih35Observation::kClosestReplicate ? "closest replicate" : "replicate mean";
}
std::string ToString(Ih35DifferenceBase b) {
  return b == Ih35DifferenceBase::kRangeEnd ? "% of nearest range end" : "% of static";
}

int Ih35Bin(double d) {
  if (d <= 0.0) return 0;
  for (std::size_t k = 0; k < kIh35BinEdgesPct.size(); ++k)
    if (d <= kIh35BinEdgesPct[k] + kBinEdgeTolerance_pct) return int(k) + 1;
  return kIh35Bins - 1;
}

double Ih35ScaleMean::observed_pct() const {
  return std::isnan(printed_pct) ? recomputed_pct : printed_pct;
}

namespace {
// The four files of the data folder, each checked whole (all its problems at once).
MeasuredData ReadMeasuredData(const fs::path& data_dir) {
  MeasuredData d;
  std::map<std::pair<std::string, int>, int> vehicle_axle;
  ReadObservations(data_dir / "observations.csv", d, vehicle_axle);
  ReadDynamicMeans(data_dir / "dynamic_component_means.csv", d);
  ReadReportTables(data_dir / "summary_table10_11_model_vs_observed.csv", d);
  ReadTandems(data_dir / "vehicles.csv", vehicle_axle, d);
  return d;
}
}  // namespace

void CheckIh35Data(const fs::path& data_dir) { ReadMeasuredData(data_dir); }

Ih35Comparison CompareIh35(const std::vector<WheelLoadPrediction>& predictions,
                           const fs::path& data_dir, const Ih35Options& options) {
  MeasuredData d = ReadMeasuredData(data_dir);

  Ih35Comparison out;
  out.options = options;
  out.n_predictions = int(predictions.size());
  out.n_missing_samples = d.missing_samples;
  out.tandem_axles.assign(d.tandem.begin(), d.tandem.end());
  out.report_table10 = d.report10;
  out.report_table11 = d.report11;
  for (auto& [key, c] : d.cells) c.tandem = d.tandem.count(c.axle) > 0;

  // Attach the predictions; every inconsistency is reported together.
  std::vector<std::string> problems;
  std::set<std::tuple<int, int, int, std::string>> seen;
  for (std::size_t i = 0; i < predictions.size(); ++i) {
    const WheelLoadPrediction& w = predictions[i];
    const std::string who = PredictionLabel(i, w);
    std::vector<std::string> bad;
    const auto owner = d.axle_class.find(w.axle);
    if (ClassIndex(w.vehicle_class) < 0) bad.push_back("vehicle_class must be I, II, III, IV or V");
    if (w.roughness < 1 || w.roughness > kRoughnesses) bad.push_back("roughness must be 1..4");
    int speed = 0;
    for (int s : kSpeeds)
      if (std::abs(w.speed_mph - s) <= kSpeedMatchTolerance_mph) speed = s;
    if (speed == 0) bad.push_back("speed_mph must be 10, 30 or 60");
    if (owner == d.axle_class.end())
      bad.push_back(fmt::format("axle must be one of the {} axles of observations.csv",
                                d.axle_class.size()));
    else if (owner->second != w.vehicle_class)
      bad.push_back(fmt::format("axle {} belongs to Class {}", w.axle, owner->second));
    const bool left = w.side == "L", right = w.side == "R";
    if (!left && !right) bad.push_back("side must be \"L\" or \"R\"");
    const int k = LeftScaleIndex(w.scale);
    const bool right_scale =
        std::find(kRightScales.begin(), kRightScales.end(), w.scale) != kRightScales.end();
    if ((left && k < 0) || (right && !right_scale))
      bad.push_back(fmt::format("scale must be one of the {} path's scales ({})",
                                left ? "left" : "right",
                                left ? "1L 2L 4L 5L 6L 7L" : "1R 3R 4R"));
    if (!std::isfinite(w.min_lbf) || !std::isfinite(w.max_lbf) || !std::isfinite(w.mean_lbf) ||
        !std::isfinite(w.static_lbf))
      bad.push_back("min_lbf, max_lbf, mean_lbf and static_lbf must be finite");
    else if (w.min_lbf > w.max_lbf)
      bad.push_back(fmt::format("min_lbf = {:g} > max_lbf = {:g}", w.min_lbf, w.max_lbf));
    if (!(w.static_lbf > 0)) bad.push_back(fmt::format("static_lbf = {:g}: must be > 0", w.static_lbf));
    if (bad.empty() && !seen.insert({w.roughness, speed, w.axle, w.scale}).second)
      bad.push_back("a second prediction for this cell");
    for (const std::string& b : bad) problems.push_back(who + ": " + b);
    if (!bad.empty()) continue;
    if (right) {
      ++out.n_right_path;
      continue;
    }
    const auto cell = d.cells.find({w.roughness, speed, w.axle, k});
    if (cell == d.cells.end()) {
      problems.push_back(who + ": no measured sample for this cell in observations.csv");
      continue;
    }
    Ih35Cell& c = cell->second;
    c.predicted = true;
    c.min_lbf = w.min_lbf;
    c.max_lbf = w.max_lbf;
    c.predicted_mean_lbf = w.mean_lbf;
    c.predicted_static_lbf = w.static_lbf;
    ++out.n_predicted_cells;
  }
  if (!problems.empty()) {
    std::string text = fmt::format("{} of the {} wheel-load predictions are inconsistent with "
                                   "the IH-35 data in {}:", problems.size(), predictions.size(),
                                   data_dir.string());
    for (std::size_t i = 0; i < problems.size() && i < kMaxListedProblems; ++i)
      text += "\n  " + problems[i];
    if (problems.size() > kMaxListedProblems)
      text += fmt::format("\n  … and {} more", problems.size() - kMaxListedProblems);
    throw InputError(text);
  }

  for (auto& [key, c] : d.cells) out.cells.push_back(c);

  // The four readings of ch. 7; the chosen one is kept in the cells and tables.
  std::vector<Ih35Options> readings{options};
  for (auto obs : {Ih35Observation::kClosestReplicate, Ih35Observation::kReplicateMean})
    for (auto base : {Ih35DifferenceBase::kRangeEnd, Ih35DifferenceBase::kStatic})
      if (obs != options.observation || base != options.base) readings.push_back({obs, base});
  for (std::size_t i = readings.size(); i-- > 0;) {
    for (Ih35Cell& c : out.cells) Evaluate(c, readings[i]);
    const std::vector<Ih35TableRow> t = Tabulate(out.cells, false);
    Ih35Reading r;
    r.options = readings[i];
    const std::string all = t.back().vehicle_class;
    for (std::size_t s = 0; s < kSpeeds.size(); ++s)
      r.pct_within_10[s] = FindRow(t, all, kSpeeds[s])->pct_within_10();
    r.pct_within_10_all = FindRow(t, all, 0)->pct_within_10();
    out.readings.insert(out.readings.begin(), r);
  }
  // out.cells now hold readings[0] = options.
  out.table10 = Tabulate(out.cells, false);
  out.table11 = Tabulate(out.cells, true);

  // Mean dynamic components (C.37–C.48) and the distributions of Figs 59–64.
  for (const Ih35Cell& c : out.cells) {
    Ih35ScaleMean m;
    m.roughness = c.roughness;
    m.speed_mph = c.speed_mph;
    m.axle = c.axle;
    m.vehicle_class = c.vehicle_class;
    m.scale = c.scale;
    const auto pr = d.printed.find({c.roughness, c.speed_mph, c.axle, LeftScaleIndex(c.scale)});
    m.printed_pct = pr == d.printed.end() ? kNaN : pr->second.first;
    m.printed_status = pr == d.printed.end() ? "absent" : pr->second.second;
    m.recomputed_pct = 100.0 * (c.observed_mean_lbf - c.observed_static_lbf) / c.observed_static_lbf;
    m.predicted = c.predicted;
    if (c.predicted) {
      m.predicted_pct =
          100.0 * (c.predicted_mean_lbf - c.predicted_static_lbf) / c.predicted_static_lbf;
      out.cdf.push_back({c.vehicle_class, c.roughness, c.speed_mph, c.axle, c.scale,
                         std::abs(m.predicted_pct), std::abs(m.observed_pct())});
    }
    out.scale_means.push_back(m);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Output.
namespace {

std::string Num(double v, int decimals = 1) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.{}f}", v, decimals);
}
std::string Int(double v) { return std::isfinite(v) ? fmt::format("{:.0f}", v) : "—"; }
std::string SpeedText(int s) { return s == 0 ? "all" : std::to_string(s); }

void WriteTable(const std::vector<Ih35TableRow>& rows, std::ostream& os) {
  os << "vehicle_class,speed_mph,pct_0,pct_5,pct_10,pct_15,pct_20,pct_ge25\n";
  for (const Ih35TableRow& r : rows) {
    if (r.speed_mph == 0) continue;
    os << r.vehicle_class << ',' << r.speed_mph;
    for (double p : r.pct) os << ',' << Num(p);
    os << '\n';
  }
}

void WriteTableReport(const std::vector<Ih35TableRow>& ours,
                      const std::vector<Ih35ReportRow>& report, std::ostream& os) {
  os << "vehicle_class,speed_mph,n,pct_0,pct_5,pct_10,pct_15,pct_20,pct_ge25,pct_within_10,"
        "report_pct_0,report_pct_5,report_pct_10,report_pct_15,report_pct_20,report_pct_ge25,"
        "report_ge25_implied,report_pct_within_10,within_10_minus_report\n";
  for (const Ih35ReportRow& rr : report) {
    const Ih35TableRow* r = FindRow(ours, rr.vehicle_class, rr.speed_mph);
    os << rr.vehicle_class << ',' << SpeedText(rr.speed_mph) << ',' << (r ? r->n : 0);
    for (int b = 0; b < kIh35Bins; ++b) os << ',' << (r ? Num(r->pct[b]) : "");
    os << ',' << (r ? Num(r->pct_within_10()) : "");
    for (double p : rr.pct) os << ',' << Num(p, 0);
    os << ',' << (rr.ge25_implied ? "yes" : "no") << ',' << Num(rr.pct_within_10, 0) << ','
       << (r ? Num(r->pct_within_10() - rr.pct_within_10) : "") << '\n';
  }
}

// Markdown: our row beside the report's, "ours (DYMOL)" in each class.
void MarkdownTable(const std::vector<Ih35TableRow>& ours, const std::vector<Ih35ReportRow>& report,
                   std::ostream& md) {
  md << "| class | mph | n |";
  for (const char* l : kIh35BinLabels) md << ' ' << l << " |";
  md << " within 10 |\n|---|---|---:|";
  for (int b = 0; b <= kIh35Bins; ++b) md << "---:|";
  md << '\n';
  for (const Ih35ReportRow& rr : report) {
    const Ih35TableRow* r = FindRow(ours, rr.vehicle_class, rr.speed_mph);
    md << "| " << rr.vehicle_class << " | " << (rr.speed_mph ? std::to_string(rr.speed_mph)
                                                               : std::string("10, 30, 60"))
       << " | " << (r ? r->n : 0) << " |";
    for (int b = 0; b < kIh35Bins; ++b)
      md << ' ' << (r ? Int(r->pct[b]) : "—") << " (" << Int(rr.pct[b])
         << (b == kIh35Bins - 1 && rr.ge25_implied ? "*" : "") << ") |";
    md << " **" << (r ? Int(r->pct_within_10()) : "—") << "** (" << Int(rr.pct_within_10)
       << ") |\n";
  }
}

struct CdfGroup {
  std::string label, column;  // "I-V" / "all"
  std::vector<double> pred, obs;
};

// Writes cdf_<tag>.csv (+ .gp, .svg); returns a line for the report.
std::string WriteCdf(const Ih35Comparison& c, int speed, OutputDir& out, const std::string& dir) {
  const std::string tag = speed == 0 ? "all" : fmt::format("{}mph", speed);
  std::vector<CdfGroup> groups{{"I-V", "all", {}, {}}};
  for (const std::string& k : kClasses) groups.push_back({k, k, {}, {}});
  double xmax = 0;
  for (const Ih35CdfSample& s : c.cdf) {
    if (speed != 0 && s.speed_mph != speed) continue;
    for (CdfGroup& g : groups)
      if (g.column == "all" || g.column == s.vehicle_class) {
        g.pred.push_back(s.predicted_abs_pct);
        g.obs.push_back(s.observed_abs_pct);
      }
    xmax = std::max({xmax, s.predicted_abs_pct, s.observed_abs_pct});
  }
  for (CdfGroup& g : groups) {
    std::sort(g.pred.begin(), g.pred.end());
    std::sort(g.obs.begin(), g.obs.end());
  }
  // Cumulative % of samples <= x on a 1 % grid up to the largest sample (at least 100 %).
  const int top = std::max(100, int(std::ceil(xmax / 10.0)) * 10);
  const std::string csv_name = "cdf_" + tag + ".csv";
  {
    std::ofstream os = out.Open(dir + csv_name);
    os << "abs_dynamic_component_pct";
    for (const CdfGroup& g : groups) os << ",pred_" << g.column << ",obs_" << g.column;
    os << '\n';
    auto share = [](const std::vector<double>& v, double x) {
      if (v.empty()) return kNaN;
      return 100.0 * double(std::upper_bound(v.begin(), v.end(), x) - v.begin()) / v.size();
    };
    for (int x = 0; x <= top; ++x) {
      os << x;
      for (const CdfGroup& g : groups) os << ',' << Num(share(g.pred, x), 2) << ',' << Num(share(g.obs, x), 2);
      os << '\n';
    }
  }
  // The figure shows up to the 98th percentile (at least 50 %): a few wheel-hop cells reach
  // 200 % and would squeeze the part that matters; the CSV goes to the largest sample.
  std::vector<double> all = groups[0].pred;
  all.insert(all.end(), groups[0].obs.begin(), groups[0].obs.end());
  std::sort(all.begin(), all.end());
  const double p98 = all.empty() ? 0.0 : all[std::size_t(kCdfPlottedShare * (all.size() - 1))];
  const int shown = std::min(top, std::max(50, int(std::ceil(p98 / 10.0)) * 10));
  std::vector<int> drawn;
  for (std::size_t i = 0; i < groups.size(); ++i)
    if (!groups[i].pred.empty()) drawn.push_back(int(i));
  if (drawn.empty()) return fmt::format("{}: no predicted cells, no figure", csv_name);

  const std::string gp_name = "cdf_" + tag + ".gp", svg = "cdf_" + tag + ".svg";
  const int ncols = std::min<int>(3, drawn.size());
  const int nrows = (int(drawn.size()) + ncols - 1) / ncols;
  {
    std::ofstream gp = out.Open(dir + gp_name);
    fmt::print(gp, "# {} — written by vbi (IH-35 comparison); run: gnuplot {}\n", gp_name, gp_name);
    fmt::print(gp, "set terminal svg size {},{} dynamic enhanced font 'Helvetica,10' "
                   "background rgb 'white'\n", 380 * ncols, 60 + 300 * nrows);
    fmt::print(gp, "set output '{}'\nset datafile separator ','\n", svg);
    fmt::print(gp, "set grid lc rgb '#dddddd'\nset key bottom right opaque\n");
    fmt::print(gp, "set xrange [0:{}]\nset yrange [0:100]\n", shown);
    fmt::print(gp, "set xlabel '|dynamic - static| / static [%]'\n");
    fmt::print(gp, "set ylabel 'cumulative frequency [%]'\n");
    fmt::print(gp, "set multiplot layout {},{} title \"{}\"\n", nrows, ncols,
               GnuplotText(fmt::format("IH-35: absolute dynamic load component, predicted vs "
                                       "observed ({}; cf. report 108-1F Figs 59-64)",
                                       speed == 0 ? "10, 30, 60 mph" : tag)));
    for (int i : drawn) {
      const CdfGroup& g = groups[i];
      fmt::print(gp, "set title \"{}\"\n",
                 GnuplotText(fmt::format("Class{} {} (n = {})", g.label == "I-V" ? "es" : "",
                                         g.label, g.pred.size())));
      fmt::print(gp, "plot '{}' skip 1 using 1:{} with lines lw 2 lc rgb '#1f5fa8' title "
                     "'predicted', '' skip 1 using 1:{} with lines lw 2 dt 2 lc rgb '#b03a2e' "
                     "title 'observed'\n", csv_name, 2 + 2 * i, 3 + 2 * i);
    }
    fmt::print(gp, "unset multiplot\n");
  }
  const std::string failure = RunGnuplot(out.staging() / dir, gp_name);
  return failure.empty() ? fmt::format("![{}]({})", svg, svg)
                         : fmt::format("{} skipped: {} ({} is written)", svg, failure, gp_name);
}

}  // namespace

void WriteIh35Comparison(const Ih35Comparison& c, OutputDir& out, std::ostream& md, const std::string& folder) {
  const std::string dir = folder.empty() ? "" : folder + "/";  // (file names below are in it)
  {
    std::ofstream os = out.Open(dir + "table10.csv");
    WriteTable(c.table10, os);
  }
  {
    std::ofstream os = out.Open(dir + "table11.csv");
    WriteTable(c.table11, os);
  }
  {
    std::ofstream os = out.Open(dir + "table10_report.csv");
    WriteTableReport(c.table10, c.report_table10, os);
  }
  {
    std::ofstream os = out.Open(dir + "table11_report.csv");
    WriteTableReport(c.table11, c.report_table11, os);
  }
  {
    std::ofstream os = out.Open(dir + "readings.csv");
    os << "observation,base,within_10_10mph,within_10_30mph,within_10_60mph,within_10_all\n";
    for (const Ih35Reading& r : c.readings)
      os << ToString(r.options.observation) << ',' << ToString(r.options.base) << ','
         << Num(r.pct_within_10[0]) << ',' << Num(r.pct_within_10[1]) << ','
         << Num(r.pct_within_10[2]) << ',' << Num(r.pct_within_10_all) << '\n';
  }
  {
    std::ofstream os = out.Open(dir + "cells.csv");
    os << "roughness,speed_mph,vehicle_class,axle,tandem,scale,obs_rep1_lbf,obs_rep2_lbf,"
          "obs_rep3_lbf,observed_static_lbf,observed_lbf,predicted_min_lbf,predicted_max_lbf,"
          "predicted_static_lbf,difference_pct,class\n";
    for (const Ih35Cell& x : c.cells) {
      std::array<double, 3> rep{kNaN, kNaN, kNaN};
      for (std::size_t i = 0; i < x.samples_lbf.size(); ++i)
        if (x.replicates[i] >= 1 && x.replicates[i] <= 3) rep[x.replicates[i] - 1] = x.samples_lbf[i];
      os << x.roughness << ',' << x.speed_mph << ',' << x.vehicle_class << ',' << x.axle << ','
         << (x.tandem ? "yes" : "no") << ',' << x.scale << ',' << Num(rep[0], 0) << ','
         << Num(rep[1], 0) << ',' << Num(rep[2], 0) << ',' << Num(x.observed_static_lbf, 0);
      if (x.predicted)
        os << ',' << Num(x.observed_lbf, 1) << ',' << Num(x.min_lbf, 1) << ','
           << Num(x.max_lbf, 1) << ',' << Num(x.predicted_static_lbf, 1) << ','
           << Num(x.difference_pct, 3) << ',' << kIh35BinLabels[x.bin] << '\n';
      else
        os << ",,,,,,\n";
    }
  }
  {
    std::ofstream os = out.Open(dir + "scale_means.csv");
    os << "roughness,speed_mph,vehicle_class,axle,scale,predicted_mean_lbf,predicted_static_lbf,"
          "predicted_dynamic_pct,observed_dynamic_pct,observed_status,observed_recomputed_pct,"
          "difference_pct\n";
    for (std::size_t i = 0; i < c.scale_means.size(); ++i) {
      const Ih35ScaleMean& m = c.scale_means[i];
      const Ih35Cell& x = c.cells[i];
      os << m.roughness << ',' << m.speed_mph << ',' << m.vehicle_class << ',' << m.axle << ','
         << m.scale << ',' << (m.predicted ? Num(x.predicted_mean_lbf) : "") << ','
         << (m.predicted ? Num(x.predicted_static_lbf) : "") << ','
         << (m.predicted ? Num(m.predicted_pct, 2) : "") << ',' << Num(m.printed_pct, 0) << ','
         << m.printed_status << ',' << Num(m.recomputed_pct, 2) << ','
         << (m.predicted ? Num(m.predicted_pct - m.observed_pct(), 2) : "") << '\n';
    }
  }
  std::vector<std::string> figures;
  for (int s : {10, 30, 60, 0}) figures.push_back(WriteCdf(c, s, out, dir));

  // ---- The report section.
  auto report_within = [&](int speed) {
    for (const Ih35ReportRow& r : c.report_table10)
      if (r.speed_mph == speed && r.vehicle_class == (c.table10.empty() ? "I-V"
                                                          : c.table10.back().vehicle_class))
        return Int(r.pct_within_10);
    return std::string("n/a");
  };
  auto ours_within = [&](int speed) {
    const Ih35TableRow* r =
        c.table10.empty() ? nullptr : FindRow(c.table10, c.table10.back().vehicle_class, speed);
    return r && r->n > 0 ? Int(r->pct_within_10()) : std::string("—");
  };
  const int cells_total = int(c.cells.size());
  fmt::print(md, "## IH-35 wheel loads: predicted vs measured (report 108-1F, ch. 7)\n\n");
  fmt::print(md, "DYMOL: {} / {} / {} % of observations within 10 % of the predicted range at "
                 "10 / 30 / 60 mph\n\n",
             report_within(10), report_within(30), report_within(60));
  fmt::print(md, "vbi: **{} / {} / {} %** of observations within 10 % of the predicted range at "
                 "10 / 30 / 60 mph ({} % over all speeds; DYMOL {} %).\n\n",
             ours_within(10), ours_within(30), ours_within(60), ours_within(0), report_within(0));
  // Range widths: the statistic rewards a wide range, so a score is read with its width.
  std::array<double, 4> width{};
  std::array<int, 4> width_n{};
  for (const Ih35Cell& x : c.cells) {
    const int k = SpeedIndex(x.speed_mph);
    if (!x.predicted || k < 0) continue;
    const double w = 100.0 * (x.max_lbf - x.min_lbf) / x.observed_static_lbf;
    width[k] += w;
    ++width_n[k];
    width[3] += w;
    ++width_n[3];
  }
  auto mean_width = [&](int i) {
    return width_n[i] > 0 ? fmt::format("{:.1f}", width[i] / width_n[i]) : std::string("—");
  };
  fmt::print(md, "Predicted ranges: mean width (max − min) / static = {} / {} / {} % at 10 / 30 / "
                 "60 mph ({} % overall). The statistic rewards a wide range; read a score with "
                 "its width.\n\n",
             mean_width(0), mean_width(1), mean_width(2), mean_width(3));
  fmt::print(md, "Cells: {} of {} left-path cells (roughness × speed × axle × scale; "
                 "{} per speed) predicted; {} right-path predictions (not used); {} illegible "
                 "replicate samples of C.1–C.36 skipped.\n\n",
             c.n_predicted_cells, cells_total, cells_total / 3, c.n_right_path,
             c.n_missing_samples);
  fmt::print(md, "Reading of ch. 7 used: each cell's predicted range [min, max] over the "
                 "platform against the **{}**; difference 0 inside the range, else the distance "
                 "to the nearest end in **{}**; classes 0 = inside, 5 = (0, 5], 10 = (5, 10], "
                 "15 = (10, 15], 20 = (15, 20], ≥25 = above 20 %. See docs/ih35.md.\n\n",
             ToString(c.options.observation), ToString(c.options.base));

  fmt::print(md, "### Table 10 — all axles, left-path scales: % of cells per class, vbi (DYMOL)\n\n");
  MarkdownTable(c.table10, c.report_table10, md);
  fmt::print(md, "\n(*) the report's ≥25 cell is illegible in the OCR: 100 − the other five.\n\n");
  fmt::print(md, "### Table 11 — tandem axles (axles {}): vbi (DYMOL)\n\n",
             fmt::join(c.tandem_axles, ", "));
  MarkdownTable(c.table11, c.report_table11, md);

  fmt::print(md, "\n### Sensitivity to the reading of ch. 7 (% within 10, all classes)\n\n");
  fmt::print(md, "| observation | difference in | 10 mph | 30 mph | 60 mph | all |\n"
                 "|---|---|---:|---:|---:|---:|\n");
  for (const Ih35Reading& r : c.readings)
    fmt::print(md, "| {} | {} | {} | {} | {} | {} |\n", ToString(r.options.observation),
               ToString(r.options.base), Int(r.pct_within_10[0]), Int(r.pct_within_10[1]),
               Int(r.pct_within_10[2]), Int(r.pct_within_10_all));
  fmt::print(md, "| DYMOL (report) | | {} | {} | {} | {} |\n\n", report_within(10),
             report_within(30), report_within(60), report_within(0));

  // Mean dynamic components per speed (C.37–C.48).
  fmt::print(md, "### Mean dynamic components (C.37–C.48), predicted − observed\n\n");
  fmt::print(md, "| mph | cells | mean predicted [%] | mean observed [%] | mean difference [%] "
                 "| mean abs. difference [%] |\n|---:|---:|---:|---:|---:|---:|\n");
  for (int s : {10, 30, 60, 0}) {
    int n = 0;
    double p = 0, o = 0, a = 0;
    for (const Ih35ScaleMean& m : c.scale_means) {
      if (!m.predicted || (s != 0 && m.speed_mph != s)) continue;
      ++n;
      p += m.predicted_pct;
      o += m.observed_pct();
      a += std::abs(m.predicted_pct - m.observed_pct());
    }
    if (n == 0) {
      fmt::print(md, "| {} | 0 | — | — | — | — |\n", SpeedText(s));
      continue;
    }
    fmt::print(md, "| {} | {} | {:.1f} | {:.1f} | {:+.1f} | {:.1f} |\n", SpeedText(s), n, p / n,
               o / n, (p - o) / n, a / n);
  }
  // The model's static loads against the measured ones (a wrong vehicle file shows here first).
  double worst = 0;
  const Ih35Cell* worst_cell = nullptr;
  for (const Ih35Cell& x : c.cells) {
    if (!x.predicted) continue;
    const double e = std::abs(x.predicted_static_lbf / x.observed_static_lbf - 1.0);
    if (e > worst || !worst_cell) worst = e, worst_cell = &x;
  }
  if (worst_cell)
    fmt::print(md, "\nStatic wheel loads: the model's differ from the measured by at most "
                   "{:.1f} % (axle {}: {:.0f} vs {:.0f} lbf).\n",
               100 * worst, worst_cell->axle, worst_cell->predicted_static_lbf,
               worst_cell->observed_static_lbf);

  fmt::print(md, "\n### Cumulative distributions of |dynamic − static| / static (Figs 59–64)\n\n");
  fmt::print(md, "Predicted: the platform-average force; observed: the mean of the three "
                 "replicates (C.37–C.48, recomputed from C.1–C.36 where the OCR lost the "
                 "printed value). Files cdf_*.csv; cdf_all is the report's form.\n\n");
  for (const std::string& f : figures) fmt::print(md, "{}\n\n", f);
}

}  // namespace vbi
