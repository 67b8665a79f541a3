// overlay.hpp — changes to a model made by a program or on the command line, without
// rewriting the user's files. A model file is the user's document (its comments carry the
// source of every value); an overlay is an ordered list of entries applied to the parsed
// document in memory before the normal readers read it, so that a value set by an overlay
// gets exactly the validation of a value in the file, and its errors name the entry's origin
// ("--set", "overlay.toml:4") instead of a file line.
//
// An entry's key is written as the error messages print key paths, after a target:
//   experiment.run[0].speed                  the experiment file
//   bridge.damping.ratio                     the bridge file
//   vehicle.axle[1].suspension_stiffness     every vehicle file the experiment loads
//   vehicle:class_V.axle[0].tyre_stiffness   the vehicle file with stem "class_V"
// Names are TOML bare keys (A-Z a-z 0-9 _ -), indices are 0-based. Setting an existing key
// replaces it; a missing key or table is created; an index equal to an array's size appends
// (a new table to an array of tables: `experiment.profile[5].name` adds a [[profile]]).
//
// A value is TOML text when it parses as one TOML value (`3`, `true`, `"x"`, `["a", "b"]`,
// `2.5`), otherwise a string (`300 lbf`, `3 %`, `coulomb`).
//
// Overlay files (`kind = "overlay"`):
//   schema = 1
//   kind = "overlay"
//   description = "why"
//   experiment = "../experiments/brushy_creek.toml"    # optional; relative to this file
//   [unset]                                             # optional: keys removed
//   "vehicle.axle[1].friction.rate_length" = true
//   [set]
//   "vehicle.axle[1].friction.force" = "300 lbf"
// An unset entry removes a key (or a whole table) of a document if it is there — nothing if it
// is not — so that a program can change a value's form (leaf friction to Coulomb drops the
// leaf's rate length) without rewriting the file. Removals are applied before the values are
// set (an overlay file cannot interleave two tables); an element of an array cannot be removed.
// File paths set by an overlay file resolve from the overlay file's folder; paths set with
// `--set` from the current folder; paths set by a program (no base) from the folder of the
// model file they are applied to, like a value written in that file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vbi {

/// One step of a key path: a name and the indices that follow it ("feature[2]" → feature, {2}).
struct KeyStep {
  std::string name;
  std::vector<std::size_t> indices;
};

/// Parses "profile[0].feature[2].height"; throws InputError("<origin> <text>: ...") when the
/// syntax is wrong.
std::vector<KeyStep> ParseKeyPath(std::string_view text, std::string_view origin = {});

/// One change to a model document.
struct OverlayEntry {
  std::string target;      ///< "experiment", "bridge", "vehicle" or "vehicle:<file stem>"
  std::string key;         ///< key path inside the document, "axle[1].suspension_stiffness"
  std::string value;       ///< value text (TOML value or plain string, see above)
  std::string origin;      ///< where the entry comes from: "--set", "overlay.toml:4", a program
  std::filesystem::path base;  ///< folder for relative file paths in the value; empty: the document's
  bool unset = false;      ///< remove the key instead of setting it (value unused)

  /// "vehicle.axle[1].suspension_stiffness" (target and key).
  std::string FullKey() const { return target + "." + key; }
  /// How messages introduce the entry: "--set vehicle.axle[1].k = \"-5 lbf/in\"" or
  /// "overlay.toml:4: vehicle.axle[1].k = \"-5 lbf/in\"" (the value as TOML); an unset entry
  /// "overlay.toml:3: unset vehicle.axle[1].friction.rate_length".
  std::string Describe() const;
};

/// An ordered list of entries; a plain value type, cheap to copy. Later entries win.
class ModelOverlay {
 public:
  /// Adds an entry; `full_key` starts with its target ("bridge.damping.ratio"). Setting a key
  /// that is already in the overlay replaces that entry's value and origin in place (so the
  /// list has one entry per key and an overlay file can hold it). Throws InputError naming
  /// `origin` when the target or the key path is malformed.
  ModelOverlay& Set(std::string_view full_key, std::string value, std::string origin,
                    std::filesystem::path base = {});
  /// Adds an entry removing `full_key` (replacing an entry of the same key, like Set).
  ModelOverlay& Unset(std::string_view full_key, std::string origin);
  /// Adds every entry of `other` after this overlay's (so `other` wins).
  ModelOverlay& Merge(const ModelOverlay& other);

  /// The entries for one document: target "experiment" / "bridge", or for a vehicle file both
  /// "vehicle" and "vehicle:<stem>": the removals first, then the values, each in overlay order.
  std::vector<OverlayEntry> EntriesFor(std::string_view kind, std::string_view file_stem = {}) const;

  const std::vector<OverlayEntry>& entries() const { return entries_; }
  bool empty() const { return entries_.empty(); }

  /// The experiment an overlay file names (resolved from its folder); empty if none.
  const std::filesystem::path& experiment() const { return experiment_; }
  void set_experiment(std::filesystem::path p) { experiment_ = std::move(p); }
  const std::string& description() const { return description_; }
  void set_description(std::string d) { description_ = std::move(d); }

 private:
  std::vector<OverlayEntry> entries_;
  std::filesystem::path experiment_;
  std::string description_;
};

/// How a message introduces something an overlay entry of `origin` did: "--set " for a
/// command-line origin (or none), "overlay.toml:4: " otherwise.
std::string OverlayLead(std::string_view origin);

/// Parses "KEY=VALUE" of `--set` (spaces around both trimmed) into `overlay`, origin "--set",
/// relative file paths from the current folder. Throws InputError without "=".
void SetFromCommandLine(ModelOverlay& overlay, std::string_view assignment);

/// Reads an overlay file; errors name the file and line. Its entries' origins are
/// "<file>:<line>"; `experiment` and file paths in values resolve from its folder.
ModelOverlay ReadOverlayFile(const std::filesystem::path& file);
/// The text of an overlay file holding `overlay` (experiment written relative to `folder`,
/// the folder the file will be in). Values are written as given.
std::string OverlayFileText(const ModelOverlay& overlay, const std::filesystem::path& folder);
/// Writes OverlayFileText to `file` (its experiment relative to the file's folder).
void WriteOverlayFile(const ModelOverlay& overlay, const std::filesystem::path& file);

}  // namespace vbi
