// overlay.cpp — overlay entries, key paths, overlay files. The entries are applied to a
// parsed document by ConfigDocument (config.cpp, the only user of toml++).
#include "vbi/core/overlay.hpp"

#include <cctype>
#include <fstream>

#include <fmt/format.h>

#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

bool IsBareKeyChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

// The problem with a key path ("" when fine); fills `steps`.
std::string KeyPathProblem(std::string_view text, std::vector<KeyStep>& steps) {
  steps.clear();
  if (text.empty()) return "no key path";
  std::size_t i = 0;
  for (;;) {
    KeyStep s;
    while (i < text.size() && IsBareKeyChar(text[i])) s.name += text[i++];
    if (s.name.empty())
      return i < text.size() ? fmt::format("'{}' at position {}: expected a key name (A-Z a-z 0-9 _ -)",
                                           text[i], i + 1)
                             : "ends without a key name";
    while (i < text.size() && text[i] == '[') {
      ++i;
      std::string digits;
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) digits += text[i++];
      if (digits.empty() || i >= text.size() || text[i] != ']')
        return fmt::format("{}[...]: an index is a 0-based integer in brackets, e.g. {}[0]", s.name,
                           s.name);
      ++i;
      if (digits.size() > 9) return fmt::format("{}[{}]: index too large", s.name, digits);
      s.indices.push_back(std::stoul(digits));
    }
    steps.push_back(std::move(s));
    if (i == text.size()) return {};
    if (text[i] != '.')
      return fmt::format("'{}' at position {}: expected '.' or '[' after {}", text[i], i + 1,
                         steps.back().name);
    ++i;
  }
}

std::string JoinKeyPath(const std::vector<KeyStep>& steps) {
  std::string out;
  for (const KeyStep& s : steps) {
    out += (out.empty() ? "" : ".") + s.name;
    for (std::size_t i : s.indices) out += fmt::format("[{}]", i);
  }
  return out;
}

// Splits "vehicle:class_V.axle[0].k" into target and normalized key; the problem or "".
std::string TargetKeyProblem(std::string_view full, std::string& target, std::string& key) {
  std::size_t dot;
  if (full.starts_with("vehicle:")) {
    dot = full.find('.', 8);
    if (dot == 8 || full.size() == 8)
      return "vehicle:<file stem> needs the stem of a vehicle file, e.g. vehicle:class_V.axle[0].tyre_stiffness";
  } else {
    dot = full.find('.');
  }
  target = std::string(full.substr(0, dot));
  if (target != "experiment" && target != "bridge" && target != "vehicle" &&
      !target.starts_with("vehicle:"))
    return fmt::format("target \"{}\": a key starts with experiment., bridge., vehicle. or "
                       "vehicle:<file stem>.",
                       target);
  if (dot == std::string_view::npos || dot + 1 == full.size())
    return fmt::format("needs a key after the target, e.g. {}.name", target);
  std::vector<KeyStep> steps;
  std::string problem = KeyPathProblem(full.substr(dot + 1), steps);
  if (!problem.empty()) return problem;
  key = JoinKeyPath(steps);
  return {};
}

}  // namespace

std::vector<KeyStep> ParseKeyPath(std::string_view text, std::string_view origin) {
  std::vector<KeyStep> steps;
  const std::string problem = KeyPathProblem(text, steps);
  if (!problem.empty())
    throw InputError(origin.empty() ? fmt::format("key {}: {}", text, problem)
                                    : fmt::format("{}: key {}: {}", origin, text, problem));
  return steps;
}

std::string OverlayLead(std::string_view origin) {
  return origin.starts_with("--") || origin.empty() ? std::string(origin) + " " : std::string(origin) + ": ";
}

namespace {
// "unset " before a removal's key, unless the origin says it already ("--unset").
std::string UnsetWord(std::string_view origin) { return origin == "--unset" ? "" : "unset "; }
}  // namespace

std::string OverlayEntry::Describe() const {
  if (unset) return OverlayLead(origin) + UnsetWord(origin) + FullKey();
  return fmt::format("{}{} = {}", OverlayLead(origin), FullKey(), TomlValueText(value));
}

namespace {
// An entry for `full_key` (its target and key split off); throws InputError naming `origin`.
OverlayEntry NewEntry(std::string_view full_key, std::string origin, bool unset) {
  OverlayEntry e;
  const std::string problem = TargetKeyProblem(full_key, e.target, e.key);
  if (!problem.empty())
    throw InputError(fmt::format("{}{}{}: {}", OverlayLead(origin), unset ? UnsetWord(origin) : "", full_key, problem));
  e.origin = std::move(origin);
  e.unset = unset;
  return e;
}

void Place(std::vector<OverlayEntry>& entries, OverlayEntry e) {
  for (OverlayEntry& o : entries)
    if (o.target == e.target && o.key == e.key) {
      o = std::move(e);
      return;
    }
  entries.push_back(std::move(e));
}
}  // namespace

ModelOverlay& ModelOverlay::Unset(std::string_view full_key, std::string origin) {
  Place(entries_, NewEntry(full_key, std::move(origin), true));
  return *this;
}

ModelOverlay& ModelOverlay::Set(std::string_view full_key, std::string value, std::string origin,
                                std::filesystem::path base) {
  OverlayEntry e = NewEntry(full_key, std::move(origin), false);
  e.value = std::move(value);
  e.base = std::move(base);
  Place(entries_, std::move(e));
  return *this;
}

ModelOverlay& ModelOverlay::Merge(const ModelOverlay& other) {
  for (const OverlayEntry& e : other.entries_) Place(entries_, e);
  if (experiment_.empty()) experiment_ = other.experiment_;
  if (description_.empty()) description_ = other.description_;
  return *this;
}

std::vector<OverlayEntry> ModelOverlay::EntriesFor(std::string_view kind,
                                                   std::string_view file_stem) const {
  std::vector<OverlayEntry> out;
  const std::string one = "vehicle:" + std::string(file_stem);
  for (const bool removals : {true, false})
    for (const OverlayEntry& e : entries_)
      if (e.unset == removals && (e.target == kind || (kind == "vehicle" && e.target == one))) out.push_back(e);
  return out;
}

void SetFromCommandLine(ModelOverlay& overlay, std::string_view assignment) {
  auto trim = [](std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
  };
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos)
    throw InputError(fmt::format("--set {}: expected KEY=VALUE, e.g. --set \"bridge.damping.ratio=3 %\"",
                                 assignment));
  overlay.Set(trim(assignment.substr(0, eq)), std::string(trim(assignment.substr(eq + 1))), "--set",
              ".");
}

ModelOverlay ReadOverlayFile(const std::filesystem::path& file) {
  ConfigDocument doc = ConfigDocument::Load(file);
  ConfigTable root = doc.Root();
  ModelOverlay o;
  if (root.IntegerOr("schema", 1) != 1) root.Error("schema", "only schema = 1 is known");
  if (root.String("kind") != "overlay") root.Error("kind", "must be \"overlay\"");
  o.set_description(root.StringOr("description", ""));
  if (root.Has("experiment")) o.set_experiment(root.Path("experiment"));
  const std::filesystem::path base = file.parent_path().empty() ? "." : file.parent_path();
  auto unset = root.OptionalTable("unset");
  if (unset) {
    for (const std::string& key : unset->Keys()) {
      std::string target, path;
      const std::string problem = TargetKeyProblem(key, target, path);
      if (!problem.empty()) {
        unset->Error(key, problem);
        continue;
      }
      if (unset->TomlText(key) != "true") {
        unset->Error(key, "expected true (\"key.path\" = true removes the key)");
        continue;
      }
      o.Unset(key, fmt::format("{}:{}", file.string(), unset->LineOf(key)));
    }
  }
  if (auto set = root.OptionalTable("set")) {
    for (const std::string& key : set->Keys()) {
      std::string target, path;
      const std::string problem = TargetKeyProblem(key, target, path);
      if (!problem.empty()) {
        const bool dotted = set->TomlText(key).starts_with("{") && key.find('.') == std::string::npos;
        set->Error(key, dotted ? problem + "; a key path is quoted: \"vehicle.axle[0].tyre_stiffness\" = ..."
                               : problem);
        continue;
      }
      o.Set(key, set->TomlText(key), fmt::format("{}:{}", file.string(), set->LineOf(key)), base);
    }
  } else if (!unset) {
    root.Error("set", "missing; expected a [set] table of \"key.path\" = value entries");
  }
  doc.Finish();
  return o;
}

std::string OverlayFileText(const ModelOverlay& overlay, const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  std::string text =
      "# Overlay written by vbi: changes applied to the model in memory; the model files are not\n"
      "# rewritten. Run with  vbi run <this file>  or  vbi run EXPERIMENT.toml --overlay <this file>.\n"
      "schema = 1\nkind = \"overlay\"\n";
  if (!overlay.description().empty()) text += "description = " + TomlQuote(overlay.description()) + "\n";
  if (!overlay.experiment().empty()) {
    const fs::path exp = fs::absolute(overlay.experiment()).lexically_normal();
    const fs::path dir = fs::absolute(folder.empty() ? fs::path(".") : folder).lexically_normal();
    fs::path rel = exp.lexically_relative(dir);
    if (rel.empty()) rel = overlay.experiment();
    text += "experiment = " + TomlQuote(rel.generic_string()) + "\n";
  }
  // The origin as a comment, without a folder (no absolute paths in written files).
  auto origin = [](const OverlayEntry& e) {
    return e.origin.empty() ? std::string()
                            : "  # " + (e.origin.starts_with("--") ? e.origin : fs::path(e.origin).filename().string());
  };
  bool removals = false;
  for (const OverlayEntry& e : overlay.entries()) removals = removals || e.unset;
  if (removals) {
    text += "\n[unset]                 # removed before the values below are set\n";
    for (const OverlayEntry& e : overlay.entries())
      if (e.unset) text += TomlQuote(e.FullKey()) + " = true" + origin(e) + "\n";
  }
  text += "\n[set]\n";
  for (const OverlayEntry& e : overlay.entries())
    if (!e.unset) text += TomlQuote(e.FullKey()) + " = " + TomlValueText(e.value) + origin(e) + "\n";
  return text;
}

void WriteOverlayFile(const ModelOverlay& overlay, const std::filesystem::path& file) {
  std::ofstream os(file);
  if (!os) throw InputError(fmt::format("{}: cannot write", file.string()));
  os << OverlayFileText(overlay, file.parent_path());
  if (!os) throw InputError(fmt::format("{}: cannot write", file.string()));
}

}  // namespace vbi
