// measured_data.cpp — the measured-data CSV reader (format in measured_data.hpp).
#include "vbi/compare/measured_data.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "vbi/core/csv_table.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

constexpr std::string_view kTimeForms = "t (seconds), t_s, t_ms or t[ms]";

// SI value of one `unit`, which must have dimension `want`; on failure returns NaN and sets
// `problem`.
double UnitFactor(std::string_view unit, const Dim& want, std::string_view what,
                  std::string& problem) {
  Quantity q;
  try {
    q = ParseQuantity("1 " + std::string(unit));
  } catch (const std::invalid_argument& e) {
    problem = fmt::format("unknown unit \"{}\": {}", unit, e.what());
    return NAN;
  }
  if (!(q.dim == want)) {
    problem = fmt::format("unit \"{}\" is {}, but {} needs {}", unit, DescribeDim(q.dim), what,
                          DescribeDim(want));
    return NAN;
  }
  return q.si;
}

// Time column: "t", "time", "t_<unit>", "time_<unit>", "t[<unit>]", "time[<unit>]".
bool IsTimeName(std::string_view h) {
  for (std::string_view base : {"t", "time"}) {
    if (h == base) return true;
    if (h.size() > base.size() && h.starts_with(base) &&
        (h[base.size()] == '_' || h[base.size()] == '['))
      return true;
  }
  return false;
}

double TimeFactor(std::string_view h, std::string& problem) {
  const std::size_t b = h.find('[');
  std::string_view unit;
  if (b != std::string_view::npos) {
    if (h.back() != ']') {
      problem = fmt::format("unclosed '[' in the time column; expected {}", kTimeForms);
      return NAN;
    }
    unit = h.substr(b + 1, h.size() - b - 2);
  } else if (const std::size_t u = h.find('_'); u != std::string_view::npos) {
    unit = h.substr(u + 1);
  } else {
    return 1.0;
  }
  return UnitFactor(unit, dim::kTime, "the time", problem);
}

// Recorder columns of model-internal quantities that `vbi run` writes beside the channels
// (link-law forces and states, wheel non-uniformity forces): skipped, so that a run's CSV
// is valid measured input.
constexpr std::string_view kInternalWords[] = {"friction", "slip", "bumpstop", "nonuniformity"};

bool IsInternalColumn(std::string_view h, const ModelChannels& m) {
  for (const ChannelDef& d : m.all()) {
    if (d.kind != ChannelKind::kTyreForce && d.kind != ChannelKind::kLink) continue;
    if (!h.starts_with(d.id) || h.size() <= d.id.size() || h[d.id.size()] != '_') continue;
    const std::string_view rest = h.substr(d.id.size() + 1);
    for (std::string_view w : kInternalWords)
      if (rest == w || (rest.starts_with(w) && rest.size() > w.size() && rest[w.size()] == '_'))
        return true;
  }
  return false;
}

// Girder-response columns of `vbi run` (observe/responses.hpp: <gauge or section>_moment_<u>,
// _shear_<u>, _shear_left_<u>, _shear_right_<u>, _accel_<u>, _reaction_<u>, and <section>_defl_<u>
// at the bridge's own sections, which always come with their _moment_ column): recorded
// beside the channels, not channels; skipped, so that a run's CSV (US or SI units) is valid
// measured input. `header` is the whole header (for the _defl_ rule).
constexpr std::string_view kResponseWords[] = {"moment", "shear", "shear_left", "shear_right",
                                               "accel", "reaction"};

bool IsResponseColumn(std::string_view h, const std::vector<std::string>& header, const ModelChannels& m) {
  for (std::string_view w : kResponseWords) {
    std::string mid(1, '_');
    mid.append(w).push_back('_');
    if (const std::size_t p = h.rfind(mid); p != std::string_view::npos && p > 0 &&
                                            h.find('_', p + mid.size()) == std::string_view::npos) {
      // the unit after the word is the last part (m_s2: the acceleration's two parts)
      return true;
    }
    if (w == "accel" && h.ends_with("_accel_m_s2")) return true;
  }
  if (const std::size_t p = h.find("_defl_"); p != std::string_view::npos && p > 0) {
    const std::string_view id = h.substr(0, p);
    if (m.Find(id)) return false;
    for (const std::string& o : header)
      if (o.starts_with(id) && std::string_view(o).substr(id.size()).starts_with("_moment_")) return true;
  }
  return false;
}

struct Meaning {
  bool skip = false;
  const ChannelDef* def = nullptr;
  double factor = NAN;
  std::string problem;
};

std::string Forms(const ModelChannels& m) {
  return fmt::format("this model's channels are: {} (written as <id>_<quantity>_<unit> like "
                     "G1_defl_in, as <id>[<unit>] like G1[mm], or as a bare id in SI)",
                     m.ListIds());
}

Meaning Interpret(std::string_view h, const ModelChannels& m) {
  Meaning r;
  if (IsInternalColumn(h, m)) {
    r.skip = true;
    return r;
  }
  // <id>[<unit>]
  if (const std::size_t b = h.find('['); b != std::string_view::npos) {
    if (h.back() != ']') {
      r.problem = "unclosed '['; expected <id>[<unit>], e.g. G1[mm]";
      return r;
    }
    const std::string_view id = h.substr(0, b), unit = h.substr(b + 1, h.size() - b - 2);
    r.def = m.Find(id);
    if (!r.def) {
      r.problem = fmt::format("unknown channel \"{}\"; {}", id, Forms(m));
      return r;
    }
    r.factor = UnitFactor(unit, r.def->dim, fmt::format("channel {}", r.def->id), r.problem);
    return r;
  }
  // bare id in SI
  if ((r.def = m.Find(h))) {
    r.factor = 1.0;
    return r;
  }
  // <id>_<quantity>_<unit> (front_station_<unit> has no quantity word)
  if (const std::size_t u = h.rfind('_'); u != std::string_view::npos && u + 1 < h.size()) {
    const std::string_view rest = h.substr(0, u), unit = h.substr(u + 1);
    for (const ChannelDef& d : m.all()) {
      const std::string expect = d.quantity.empty() ? d.id : d.id + "_" + d.quantity;
      if (rest != expect) continue;
      r.def = &d;
      r.factor = UnitFactor(unit, d.dim, fmt::format("channel {}", d.id), r.problem);
      return r;
    }
  }
  r.problem = fmt::format("unknown channel \"{}\"; {}", h, Forms(m));
  return r;
}

}  // namespace

std::vector<std::string> MeasuredData::ids() const {
  std::vector<std::string> out;
  for (const MeasuredChannel& c : channels) out.push_back(c.id);
  return out;
}

const MeasuredChannel* MeasuredData::Find(std::string_view id) const {
  for (const MeasuredChannel& c : channels)
    if (c.id == id) return &c;
  return nullptr;
}

MeasuredData ParseMeasuredData(std::string_view text, const std::string& name,
                               const ModelChannels& model) {
  CsvProblems problems(name);
  NumericCsv csv = ParseNumericCsv(text, name, problems);
  MeasuredData out;
  out.file = name;
  out.metadata = csv.metadata;
  if (csv.header.empty()) {
    problems.ThrowIfAny();
    throw InputError(fmt::format("{}: no header row", name));
  }
  const int hl = csv.header_line;

  // Header: time first, then channels.
  double t_factor = NAN;
  if (!IsTimeName(csv.header[0])) {
    problems.Add(hl, fmt::format("the first column must be the time: {}", kTimeForms), 1,
                 csv.header[0]);
  } else {
    std::string p;
    t_factor = TimeFactor(csv.header[0], p);
    if (!p.empty()) problems.Add(hl, p, 1, csv.header[0]);
  }
  std::vector<Meaning> meanings(csv.header.size());
  std::map<std::string, int> seen;  // channel id → column (1-based)
  int position_col = -1;
  for (int c = 1; c < csv.ncols(); ++c) {
    const std::string& h = csv.header[static_cast<std::size_t>(c)];
    Meaning mn = Interpret(h, model);
    if (!mn.skip && !mn.problem.empty() && IsResponseColumn(h, csv.header, model)) {
      mn.skip = true;
      mn.problem.clear();
    }
    if (mn.skip) {
      out.skipped.push_back(h);
    } else if (!mn.problem.empty()) {
      problems.Add(hl, mn.problem, c + 1, h);
    } else if (auto [it, fresh] = seen.emplace(mn.def->id, c + 1); !fresh) {
      problems.Add(hl, fmt::format("channel {} is already given by column {}; give each channel once",
                                   mn.def->id, it->second), c + 1, h);
      mn.def = nullptr;
    } else if (mn.def->kind == ChannelKind::kPosition) {
      position_col = c;
    }
    meanings[static_cast<std::size_t>(c)] = std::move(mn);
  }
  if (csv.ncols() >= 1 && seen.size() - (position_col >= 0 ? 1 : 0) == 0 && problems.empty())
    problems.Add(hl, fmt::format("no measured channel after the time column; {}", Forms(model)));

  // Rows: strictly increasing time (rows with bad fields were already left out and reported).
  int prev_row = -1;
  for (int r = 0; r < csv.nrows(); ++r) {
    if (prev_row >= 0) {
      const double t0 = csv.at(prev_row, 0), t1 = csv.at(r, 0);
      if (!(t1 > t0)) {
        problems.Add(csv.lines[static_cast<std::size_t>(r)],
                     t1 == t0 ? fmt::format("time {} repeats the time of line {}; times must "
                                            "strictly increase", t1, csv.lines[static_cast<std::size_t>(prev_row)])
                              : fmt::format("time {} is before the time {} of line {}; times must "
                                            "strictly increase (rows sorted by time)",
                                            t1, t0, csv.lines[static_cast<std::size_t>(prev_row)]),
                     1, csv.header[0]);
        continue;
      }
    }
    prev_row = r;
  }
  if (problems.empty() && csv.nrows() < 2)
    problems.Add(hl, fmt::format("{} data row(s) after the header; expected at least 2", csv.nrows()));
  problems.ThrowIfAny();

  // Convert.
  const int n = csv.nrows();
  out.lines = csv.lines;
  out.t.resize(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) out.t[static_cast<std::size_t>(r)] = csv.at(r, 0) * t_factor;
  for (int c = 1; c < csv.ncols(); ++c) {
    const Meaning& mn = meanings[static_cast<std::size_t>(c)];
    if (mn.skip) continue;
    std::vector<double> v(static_cast<std::size_t>(n));
    for (int r = 0; r < n; ++r) v[static_cast<std::size_t>(r)] = csv.at(r, c) * mn.factor;
    if (c == position_col) {
      out.front_station = std::move(v);
      continue;
    }
    out.channels.push_back({mn.def->id, csv.header[static_cast<std::size_t>(c)], mn.def->kind,
                            mn.factor, std::move(v)});
  }
  return out;
}

void CheckComparable(const MeasuredData& d) {
  std::vector<std::string> problems;
  const int n = static_cast<int>(d.t.size());
  if (n < kMinComparedSamples)
    problems.push_back(fmt::format("{}: {} data row(s); a comparison needs at least {}", d.file, n,
                                   kMinComparedSamples));
  for (const MeasuredChannel& c : d.channels) {
    if (c.values.empty()) continue;
    const bool force = c.kind == ChannelKind::kTyreForce || c.kind == ChannelKind::kAxleForce;
    const double bound = force ? 1e7 : 10.0;  // [N], [m]
    for (std::size_t r = 0; r < c.values.size(); ++r)
      if (!(std::abs(c.values[r]) <= bound)) {
        problems.push_back(fmt::format("{}:{}: {} = {:.6g}: beyond {} — not a {} a record can hold",
                                       d.file, r < d.lines.size() ? d.lines[r] : 0, c.header,
                                       c.values[r] / c.unit_to_si, force ? "1e7 N" : "10 m",
                                       force ? "wheel or axle force" : "deflection or axle–frame displacement"));
        break;  // the first such row of the column
      }
    const auto [lo, hi] = std::minmax_element(c.values.begin(), c.values.end());
    if (*lo == *hi)
      problems.push_back(fmt::format("{}: column {} is constant (every value {:.6g}): nothing to compare; "
                                     "leave a stuck or empty channel out", d.file, c.header,
                                     *lo / c.unit_to_si));
  }
  if (problems.empty()) return;
  std::string m;
  for (const auto& p : problems) m += (m.empty() ? "" : "\n") + p;
  throw InputError(m);
}

MeasuredData ReadMeasuredData(const std::filesystem::path& path, const ModelChannels& model) {
  return ParseMeasuredData(ReadTextFile(path, "measured data file"), path.string(), model);
}

}  // namespace vbi
