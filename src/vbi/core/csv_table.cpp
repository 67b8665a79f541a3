// csv_table.cpp — generic CSV reading with located problems (see csv_table.hpp).
#include "vbi/core/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {

std::string_view Trim(std::string_view v) {
  const std::string_view ws = " \t\r";
  const std::size_t b = v.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  const std::size_t e = v.find_last_not_of(ws);
  return v.substr(b, e - b + 1);
}

}  // namespace

std::string CutForMessage(std::string_view text, std::size_t max) {
  if (text.size() <= max) return std::string(text);
  const std::size_t head = max * 2 / 3, tail = max - head;
  return fmt::format("{}... [{} characters cut] ...{}", text.substr(0, head), text.size() - head - tail,
                     text.substr(text.size() - tail));
}

void CsvProblems::Add(int line, const std::string& what, int column, std::string_view column_name) {
  ++count_;
  if (msgs_.size() >= max_listed_) return;
  std::string where = fmt::format("{}:{}:", file_, line);
  if (column > 0) {
    where += fmt::format(" column {}", column);
    if (!column_name.empty()) where += fmt::format(" \"{}\"", CutForMessage(column_name, 80));
    where += ":";
  }
  // The rule is at the end of `what`: a huge field in it is cut, the rule kept.
  msgs_.push_back(where + " " + CutForMessage(what, 400));
}

void CsvProblems::AddFile(const std::string& what) {
  ++count_;
  if (msgs_.size() < max_listed_) msgs_.push_back(fmt::format("{}: {}", file_, what));
}

void CsvProblems::ThrowIfAny() const {
  if (count_ == 0) return;
  std::string text = fmt::format("{}", fmt::join(msgs_, "\n"));
  if (count_ > msgs_.size())
    text += fmt::format("\n{}: ... and {} more problems", file_, count_ - msgs_.size());
  throw InputError(text);
}

int CsvTable::Column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

int NumericCsv::Column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

bool SplitCsvLine(std::string_view line, std::vector<std::string>& out) {
  out.clear();
  std::string f;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        f += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        f += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back(Trim(f));
      f.clear();
    } else {
      f += c;
    }
  }
  out.emplace_back(Trim(f));
  return !quoted;
}

CsvTable ParseCsvTable(std::string_view text, const std::string& name, CsvProblems& problems) {
  CsvTable t;
  t.file = name;
  bool have_header = false;
  std::vector<std::string> fields;
  // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first column's name.
  std::size_t pos = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  for (int line = 1; pos <= text.size(); ++line) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    const std::string_view raw = Trim(text.substr(pos, eol - pos));
    pos = eol + 1;
    if (raw.empty()) continue;
    if (raw.front() == '#') {
      if (!have_header) t.metadata.emplace_back(Trim(raw.substr(1)));
      continue;
    }
    if (!SplitCsvLine(raw, fields)) {
      problems.Add(line, "unterminated quoted field (a quote opened in this line is not closed)");
      continue;
    }
    if (!have_header) {
      have_header = true;
      t.header = fields;
      t.header_line = line;
      std::set<std::string> seen;
      for (std::size_t c = 0; c < fields.size(); ++c) {
        if (fields[c].empty())
          problems.Add(line, "empty column name; every column needs a name", int(c) + 1);
        else if (!seen.insert(fields[c]).second)
          problems.Add(line, "repeated column name; every column must be named once", int(c) + 1,
                       fields[c]);
      }
      continue;
    }
    if (fields.size() != t.header.size()) {
      problems.Add(line, fmt::format("{} field{}, but the header (line {}) has {} columns (a comma "
                                     "too many or too few, or a missing value)",
                                     fields.size(), fields.size() == 1 ? "" : "s", t.header_line,
                                     t.header.size()));
      continue;
    }
    t.rows.push_back({line, fields});
  }
  if (!have_header) problems.AddFile("no header row; expected a line of column names");
  return t;
}

std::string ReadTextFile(const std::filesystem::path& path, std::string_view what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the {}", path.string(), what));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CsvTable ReadCsvTable(const std::filesystem::path& path) {
  const std::string text = ReadTextFile(path, "CSV file");
  CsvProblems problems(path.string());
  CsvTable t = ParseCsvTable(text, path.string(), problems);
  problems.ThrowIfAny();
  return t;
}

std::string ParseCsvNumber(std::string_view field, double& value) {
  if (field.empty()) return "is empty; expected a number (missing value)";
  std::string_view digits = field.front() == '+' ? field.substr(1) : field;
  auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc() && ptr == digits.data() + digits.size() && !std::isfinite(value))
    return "is not finite; expected a finite number";
  if (ec != std::errc() || ptr != digits.data() + digits.size())
    return "is not a number; expected a number such as 12, -0.75 or 1.5e-2";
  return {};
}

NumericCsv ParseNumericCsv(std::string_view text, const std::string& name, CsvProblems& problems) {
  CsvTable t = ParseCsvTable(text, name, problems);
  NumericCsv n;
  n.file = t.file;
  n.metadata = std::move(t.metadata);
  n.header = std::move(t.header);
  n.header_line = t.header_line;
  std::vector<double> row(n.header.size());
  for (const CsvTable::Row& r : t.rows) {
    bool ok = true;
    for (std::size_t c = 0; c < r.fields.size(); ++c) {
      const std::string bad = ParseCsvNumber(r.fields[c], row[c]);
      if (!bad.empty()) {
        problems.Add(r.line, fmt::format("\"{}\" {}", r.fields[c], bad), int(c) + 1, n.header[c]);
        ok = false;
      }
    }
    if (!ok) continue;
    n.lines.push_back(r.line);
    n.data.insert(n.data.end(), row.begin(), row.end());
  }
  return n;
}

NumericCsv ReadNumericCsv(const std::filesystem::path& path) {
  const std::string text = ReadTextFile(path, "CSV file");
  CsvProblems problems(path.string());
  NumericCsv n = ParseNumericCsv(text, path.string(), problems);
  problems.ThrowIfAny();
  return n;
}

}  // namespace vbi
