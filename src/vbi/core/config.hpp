// config.hpp — reading TOML data files into plain values, with units and with errors that
// name file, line, key path, value and the rule. Every key a reader does not ask for is an
// "unknown key" error; all problems of a file are reported at once (ConfigDocument::Finish).
// An overlay (overlay.hpp) is applied to the parsed document before it is read; errors about
// a value an overlay set name the entry's origin ("--set ...", "overlay.toml:4: ...").
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "vbi/core/overlay.hpp"
#include "vbi/core/units.hpp"

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace vbi {

/// Physical checks applied to a quantity when it is read.
enum class Check { kNone, kPositive, kNonNegative };

namespace detail {
struct ConfigContext;
}

/// A view of one TOML table of a file, with the key path from the root ("axle[1]").
class ConfigTable {
 public:
  /// Required quantity, in SI. `dim` is the expected dimension.
  double Quantity(std::string_view key, const Dim& dim, Check check = Check::kNone) const;
  /// Quantity or `fallback_si` when the key is absent.
  double QuantityOr(std::string_view key, const Dim& dim, double fallback_si,
                    Check check = Check::kNone) const;
  std::optional<double> OptionalQuantity(std::string_view key, const Dim& dim,
                                         Check check = Check::kNone) const;
  /// Array of quantities (["1 ft", "2 ft"]); empty when absent.
  std::vector<double> QuantityArray(std::string_view key, const Dim& dim,
                                    Check check = Check::kNone) const;

  std::string String(std::string_view key) const;
  std::string StringOr(std::string_view key, std::string fallback) const;
  /// String that must be one of `allowed`.
  std::string Choice(std::string_view key, const std::vector<std::string>& allowed,
                     std::optional<std::string> fallback = std::nullopt) const;
  std::vector<std::string> StringArray(std::string_view key) const;
  /// Array of file paths, each resolved and checked as Path(); empty when absent.
  std::vector<std::filesystem::path> PathArray(std::string_view key) const;
  long long Integer(std::string_view key) const;
  long long IntegerOr(std::string_view key, long long fallback) const;
  bool BoolOr(std::string_view key, bool fallback) const;
  /// A plain number without unit (only for genuinely unitless counts/flags like "schema").
  double NumberOr(std::string_view key, double fallback) const;

  ConfigTable Table(std::string_view key) const;
  std::optional<ConfigTable> OptionalTable(std::string_view key) const;
  /// [[key]] array of tables; empty when absent.
  std::vector<ConfigTable> Tables(std::string_view key) const;

  bool Has(std::string_view key) const;
  /// Every key of this table, in order (each counts as read: no "unknown key" for them).
  std::vector<std::string> Keys() const;
  /// The value of `key` written as TOML ("\"300 lbf\"", "3", "[\"a\", \"b\"]"); "" when absent.
  std::string TomlText(std::string_view key) const;
  /// The strings written at `key` (one string, or each element of an array; "" for an element
  /// that is not a string) without reading them: e.g. a quantity as typed ("60 km/h").
  std::vector<std::string> WrittenStrings(std::string_view key) const;
  /// The value at a key path below this table ("span[1].EI") as TOML text, without reading it
  /// (no key counts as read); nullopt when there is none.
  std::optional<std::string> ValueAt(std::string_view key_path) const;
  /// Line of `key` in the file (of the table when absent).
  int LineOf(std::string_view key) const;
  /// Records an error about `key` of this table (line of the key, or of the table).
  void Error(std::string_view key, const std::string& rule) const;
  /// Path of a file named by `key`, resolved relative to this file's folder; must exist.
  std::filesystem::path Path(std::string_view key) const;

  const std::string& key_path() const { return path_; }
  const std::filesystem::path& file() const;
  int line() const;
  /// Where this table comes from, for messages: "experiments/x.toml:42: profile[1].feature[0]",
  /// or for a table an overlay created "<origin>: experiment.profile[1].feature[3]".
  std::string Origin() const;
  /// True if a program's overlay entry (one without a base folder, e.g. a diagnosis candidate)
  /// created this table — not the user's file, `--set` or an overlay file.
  bool SetByProgram() const;

 private:
  friend class ConfigDocument;
  ConfigTable(std::shared_ptr<detail::ConfigContext> ctx, const toml::table* t, std::string path);
  const toml::node* Get(std::string_view key) const;
  std::string Where(std::string_view key) const;
  std::string KeyPath(std::string_view key) const;
  // Tells a KeyAudit (key_reference.hpp), if one is alive, that `key` was asked for as `type`.
  void Audit(std::string_view key, std::string_view type) const;

  std::shared_ptr<detail::ConfigContext> ctx_;
  const toml::table* table_;
  std::string path_;
};

/// A file named by a document (read with ConfigTable::Path / PathArray).
struct FileReference {
  std::string key_path;          ///< "profile[1].feature[0].file", "sweep[0].vehicles[1]"
  std::filesystem::path file;    ///< as resolved by the reader
};

/// One parsed TOML file. Use Root(), read everything, then Finish() to throw all errors.
class ConfigDocument {
 public:
  /// Parses the file and applies `overlay` (entries for this file, in order); throws
  /// InputError for a missing file, a TOML syntax error, or entries that cannot be applied
  /// (an index beyond an array's end, indexing a non-array, descending into a non-table),
  /// every such entry named by its origin.
  static ConfigDocument Load(const std::filesystem::path& path,
                             const std::vector<OverlayEntry>& overlay = {});
  /// Parses TOML text (for tests); `name` is used in messages and to resolve relative paths.
  static ConfigDocument Parse(std::string_view text, const std::filesystem::path& name,
                              const std::vector<OverlayEntry>& overlay = {});

  ConfigTable Root() const;
  /// Throws InputError listing every recorded error and every unknown key, if any.
  void Finish() const;
  const std::filesystem::path& path() const;
  /// Every file the readers resolved in this document, in the order read (one per key path).
  std::vector<FileReference> file_references() const;
  /// Every string value of the document (overlay applied), tables and arrays included.
  std::vector<std::string> StringValues() const;
  /// The document (overlay applied) as TOML text, with the string at each key path of
  /// `replace` (e.g. a file reference) replaced by the given string. Comments are not kept.
  std::string ToToml(const std::map<std::string, std::string>& replace = {}) const;

 private:
  std::shared_ptr<detail::ConfigContext> ctx_;
};

/// A value text as TOML: itself when it parses as one TOML value (`3`, `true`, `"x"`,
/// `["a", "b"]`), otherwise the TOML string holding it (`300 lbf` → `"300 lbf"`).
std::string TomlValueText(std::string_view text);
/// A TOML basic string holding `s` (quotes and escapes): keys and values of written files.
std::string TomlQuote(std::string_view s);

}  // namespace vbi
