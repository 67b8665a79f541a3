// csv_table.hpp — the generic part of reading a CSV data file: `#` metadata lines before the
// header, one header row, records with their source line numbers, and problems located by
// file, line and column, reported together.
//
// Grammar: RFC-4180 fields (a quoted field may hold commas and doubled quotes), LF or CRLF,
// one record per line. Blank lines are skipped. Lines starting with `#` before the header are
// kept as metadata (text after the `#`, trimmed); `#` lines after the header are comments and
// are skipped. Every field is trimmed of spaces and tabs.
//
// Two levels: ReadCsvTable keeps the fields as text (some observation files mix numbers
// and class names); ReadNumericCsv also parses every field as a finite number (time
// histories, measured profiles).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vbi {

/// Problems of one file, collected and thrown together as one InputError.
/// Each message reads `file:line: column k "name": what is wrong; what is expected`.
class CsvProblems {
 public:
  explicit CsvProblems(std::string file, std::size_t max_listed = 20)
      : file_(std::move(file)), max_listed_(max_listed) {}
  /// A problem of a whole line (`column` = 0) or of one field (`column` 1-based, with the
  /// header name when known).
  void Add(int line, const std::string& what, int column = 0, std::string_view column_name = {});
  /// A problem of the whole file (no line).
  void AddFile(const std::string& what);
  bool empty() const { return count_ == 0; }
  std::size_t count() const { return count_; }
  /// Throws InputError listing the first `max_listed` problems and counting the rest.
  void ThrowIfAny() const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::size_t max_listed_;
  std::size_t count_ = 0;
  std::vector<std::string> msgs_;
};

/// A CSV file read as text fields.
struct CsvTable {
  std::string file;                   ///< as given (for messages)
  std::vector<std::string> metadata;  ///< `#` lines before the header, without the `#`
  std::vector<std::string> header;    ///< column names, trimmed
  int header_line = 0;                ///< 1-based source line of the header
  struct Row {
    int line = 0;                     ///< 1-based source line
    std::vector<std::string> fields;  ///< as many as the header (ragged rows are problems)
  };
  std::vector<Row> rows;
  int Column(std::string_view name) const;  ///< 0-based index, -1 if absent
};

/// Splits one CSV line into trimmed fields; returns false if a quoted field is not closed.
bool SplitCsvLine(std::string_view line, std::vector<std::string>& out);

/// Parses CSV text (`name` is used in messages). Ragged rows, unclosed quotes, repeated or
/// empty header names and a missing header are recorded in `problems` (not thrown), so a
/// caller can add its own and throw once.
CsvTable ParseCsvTable(std::string_view text, const std::string& name, CsvProblems& problems);

/// Reads a CSV file; throws InputError if it cannot be opened or has problems.
CsvTable ReadCsvTable(const std::filesystem::path& path);

/// A CSV file whose every field is a finite number.
struct NumericCsv {
  std::string file;
  std::vector<std::string> metadata;
  std::vector<std::string> header;
  int header_line = 0;
  std::vector<int> lines;    ///< source line of each row
  std::vector<double> data;  ///< row-major, header.size() values per row
  int ncols() const { return static_cast<int>(header.size()); }
  int nrows() const { return static_cast<int>(lines.size()); }
  double at(int row, int col) const {
    return data[static_cast<std::size_t>(row) * header.size() + static_cast<std::size_t>(col)];
  }
  int Column(std::string_view name) const;  ///< 0-based index, -1 if absent
};

/// Parses a whole field as a finite number (a leading '+' allowed); returns what is wrong
/// ("is empty; expected a number", ...) or "" on success.
std::string ParseCsvNumber(std::string_view field, double& value);

/// `text` as an error message shows it: whole up to `max` characters, else its start and end
/// with the count of characters cut between ("... [104857600 characters cut] ..."), so a huge
/// field never fills a message. Every CsvProblems message passes through it.
std::string CutForMessage(std::string_view text, std::size_t max = 240);

/// CSV text → numbers; every non-numeric, empty, NaN or infinite field is a located problem
/// (recorded in `problems`, not thrown). Rows with a problem are left out of `data`.
NumericCsv ParseNumericCsv(std::string_view text, const std::string& name, CsvProblems& problems);

/// Reads a numeric CSV file; throws InputError listing every problem.
NumericCsv ReadNumericCsv(const std::filesystem::path& path);

/// Reads a whole file as text; throws InputError naming `what` if it cannot be opened.
std::string ReadTextFile(const std::filesystem::path& path, std::string_view what);

}  // namespace vbi
