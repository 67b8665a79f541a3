// config.cpp — toml++ is used only here.
#include "vbi/core/config.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <limits>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "vbi/core/error.hpp"
#include "vbi/core/key_reference.hpp"

namespace vbi {
namespace detail {
/// Where a node set by an overlay comes from (every node of an entry's value, and every
/// table or array the entry created).
struct NodeOrigin {
  std::string origin;          // "--set", "overlay.toml:4"
  std::string target;          // "vehicle", "vehicle:class_V", "bridge", "experiment"
  std::filesystem::path base;  // folder for relative file paths; empty: the document's
  // For a table the entry appended to an array of tables: what that means, added to the
  // message about a key missing from it (a wrong index is the likely mistake).
  std::string appended;
};

struct ConfigContext {
  std::filesystem::path file;
  std::string kind;  // the root's `kind` value ("" when absent): for KeyAudit
  toml::table root;
  std::vector<std::pair<int, std::string>> errors;            // line, message
  std::map<const toml::table*, std::pair<std::string, std::set<std::string>>> used;  // path, keys
  std::map<const toml::node*, NodeOrigin> origins;            // nodes set by an overlay
  std::vector<FileReference> references;                      // files the readers resolved

  const NodeOrigin* OriginOf(const toml::node* n) const {
    auto it = origins.find(n);
    return it == origins.end() ? nullptr : &it->second;
  }
};
}  // namespace detail

namespace {
using detail::NodeOrigin;

int NodeLine(const toml::node* n) {
  return n ? static_cast<int>(n->source().begin.line) : 0;
}
std::string ValueToToml(const toml::node& n);
// A value as messages show it: strings in double quotes, arrays as toml++ prints them
// ([ 'a', 'b' ]), tables inline.
std::string Show(const toml::node* n) {
  if (n->is_table()) return ValueToToml(*n);
  std::ostringstream os;
  n->visit([&](auto&& v) {
    if constexpr (toml::is_string<decltype(v)>)
      os << '"' << v.get() << '"';
    else
      os << v;
  });
  return os.str();
}

// The message about a key whose node (or, for a missing key, whose table) an overlay set.
std::string OverlayMessage(const NodeOrigin& o, const std::string& key_path, const toml::node* n,
                           const std::string& rule, const std::filesystem::path& file) {
  return n ? fmt::format("{}{}.{} = {}: {} (applied to {})", OverlayLead(o.origin), o.target, key_path,
                         Show(n), rule, file.lexically_normal().string())
           : fmt::format("{}{}.{}: {} (applied to {})", OverlayLead(o.origin), o.target, key_path, rule,
                         file.lexically_normal().string());
}
}  // namespace

ConfigTable::ConfigTable(std::shared_ptr<detail::ConfigContext> ctx, const toml::table* t,
                         std::string path)
    : ctx_(std::move(ctx)), table_(t), path_(std::move(path)) {
  ctx_->used.try_emplace(table_, path_, std::set<std::string>{});
}

const std::filesystem::path& ConfigTable::file() const { return ctx_->file; }
int ConfigTable::line() const { return NodeLine(table_); }

bool ConfigTable::SetByProgram() const {
  const NodeOrigin* o = ctx_->OriginOf(table_);
  return o && o->base.empty();
}

std::string ConfigTable::Origin() const {
  if (const NodeOrigin* o = ctx_->OriginOf(table_)) return fmt::format("{}{}.{}", OverlayLead(o->origin), o->target, path_);
  return fmt::format("{}:{}: {}", ctx_->file.string(), line(), path_);
}

std::string ConfigTable::KeyPath(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const toml::node* ConfigTable::Get(std::string_view key) const {
  ctx_->used[table_].second.insert(std::string(key));
  return table_->get(key);
}

void ConfigTable::Audit(std::string_view key, std::string_view type) const {
  KeyAudit::Note(ctx_->kind, KeyPath(key), type);
}

bool ConfigTable::Has(std::string_view key) const { return table_->get(key) != nullptr; }

std::vector<std::string> ConfigTable::Keys() const {
  // In the order written (toml++ keeps a table's keys sorted by name).
  Audit("*", "any");
  std::vector<std::pair<std::pair<unsigned, unsigned>, std::string>> keys;
  for (const auto& [k, v] : *table_) {
    keys.push_back({{k.source().begin.line, k.source().begin.column}, std::string(k.str())});
    ctx_->used[table_].second.insert(keys.back().second);
  }
  std::stable_sort(keys.begin(), keys.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (auto& k : keys) out.push_back(std::move(k.second));
  return out;
}

int ConfigTable::LineOf(std::string_view key) const {
  for (const auto& [k, v] : *table_)
    if (k.str() == key) return k.source().begin.line ? static_cast<int>(k.source().begin.line)
                                                     : NodeLine(&v);
  return NodeLine(table_);
}

namespace {
// Replaces every floating-point value below `n` by a placeholder string, remembering its text.
void HideFloats(toml::node& n, std::vector<std::string>& texts) {
  auto hide = [&](toml::node& v) -> std::optional<std::string> {
    if (!v.is_floating_point()) return std::nullopt;
    // Shortest text that reads back to the same double (toml++ prints 17 digits: 0.14 →
    // 0.14000000000000001), with a point so that it stays a float.
    std::string text = fmt::format("{}", v.as_floating_point()->get());
    if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
    texts.push_back(text);
    return fmt::format("@@vbi-float-{}@@", texts.size() - 1);
  };
  if (toml::table* t = n.as_table()) {
    for (auto&& [k, v] : *t) {
      if (auto p = hide(v)) t->insert_or_assign(k, *p);
      else HideFloats(v, texts);
    }
  } else if (toml::array* a = n.as_array()) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (auto p = hide((*a)[i])) a->replace(a->cbegin() + static_cast<long>(i), *p);
      else HideFloats((*a)[i], texts);
    }
  }
}

// A table as TOML text (toml++'s writer; floats in their shortest exact form).
std::string Format(toml::table t, toml::format_flags flags) {
  std::vector<std::string> floats;
  HideFloats(t, floats);
  std::ostringstream os;
  os << toml::toml_formatter{t, flags};
  std::string text = os.str();
  for (std::size_t i = 0; i < floats.size(); ++i) {
    const std::string mark = fmt::format("\"@@vbi-float-{}@@\"", i);
    const std::size_t at = text.find(mark);
    VBI_CHECK(at != std::string::npos, "float placeholder lost");
    text.replace(at, mark.size(), floats[i]);
  }
  return text;
}

// One TOML value as TOML text (tables inline).
std::string ValueToToml(const toml::node& n) {
  toml::table holder;
  n.visit([&](const auto& concrete) { holder.insert_or_assign("v", concrete); });
  if (toml::table* t = holder.get("v")->as_table()) t->is_inline(true);
  std::string text = Format(std::move(holder), toml::toml_formatter::default_flags &
                                                   ~toml::format_flags::allow_literal_strings &
                                                   ~toml::format_flags::indentation);
  const std::size_t eq = text.find(" = ");
  text = eq == std::string::npos ? text : text.substr(eq + 3);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}
}  // namespace

std::string ConfigTable::TomlText(std::string_view key) const {
  const toml::node* n = Get(key);
  return n ? ValueToToml(*n) : std::string();
}

std::vector<std::string> ConfigTable::WrittenStrings(std::string_view key) const {
  std::vector<std::string> out;
  const toml::node* n = table_->get(key);
  if (n && n->is_string()) out.push_back(n->as_string()->get());
  if (n && n->is_array())
    for (const toml::node& e : *n->as_array())
      out.push_back(e.is_string() ? e.as_string()->get() : std::string());
  return out;
}

std::optional<std::string> ConfigTable::ValueAt(std::string_view key_path) const {
  std::vector<KeyStep> steps;
  try {
    steps = ParseKeyPath(key_path);
  } catch (const InputError&) {
    return std::nullopt;
  }
  const toml::node* n = table_;
  for (const KeyStep& s : steps) {
    n = n && n->is_table() ? n->as_table()->get(s.name) : nullptr;
    for (std::size_t idx : s.indices)
      n = n && n->is_array() && idx < n->as_array()->size() ? &(*n->as_array())[idx] : nullptr;
  }
  if (!n || steps.empty()) return std::nullopt;
  return ValueToToml(*n);
}

void ConfigTable::Error(std::string_view key, const std::string& rule) const {
  const toml::node* n = table_->get(key);
  if (const NodeOrigin* o = ctx_->OriginOf(n ? n : table_)) {
    const std::string full = !n && !o->appended.empty() ? rule + "; " + o->appended : rule;
    ctx_->errors.emplace_back(0, OverlayMessage(*o, KeyPath(key), n, full, ctx_->file));
    return;
  }
  int line = n ? NodeLine(n) : NodeLine(table_);
  std::string msg = n ? fmt::format("{}:{}: {} = {}: {}", ctx_->file.string(), line, KeyPath(key),
                                    Show(n), rule)
                      : fmt::format("{}:{}: {}: {}", ctx_->file.string(), line, KeyPath(key), rule);
  ctx_->errors.emplace_back(line, std::move(msg));
}

namespace {
// Reads one quantity node; records an error and returns NaN on failure.
double ReadQuantity(const ConfigTable& t, std::string_view key, const toml::node* n, const Dim& d,
                    Check check) {
  if (!n->is_string()) {
    t.Error(key, fmt::format("must be a string with a unit: {}", DescribeDim(d)));
    return NAN;
  }
  const std::string& text = n->as_string()->get();
  vbi::Quantity q;
  try {
    q = ParseQuantity(text);
  } catch (const std::invalid_argument& e) {
    t.Error(key, fmt::format("{}; expected {}", e.what(), DescribeDim(d)));
    return NAN;
  }
  if (!(q.dim == d)) {
    t.Error(key, fmt::format("wrong dimension ({}); expected {}", SiSymbol(q.dim), DescribeDim(d)));
    return NAN;
  }
  if (check == Check::kPositive && !(q.si > 0)) {
    t.Error(key, "must be > 0");
    return NAN;
  }
  if (check == Check::kNonNegative && !(q.si >= 0)) {
    t.Error(key, "must be >= 0");
    return NAN;
  }
  return q.si;
}
}  // namespace

double ConfigTable::Quantity(std::string_view key, const Dim& d, Check check) const {
  Audit(key, DimName(d));
  const toml::node* n = Get(key);
  if (!n) {
    Error(key, fmt::format("missing; expected {}", DescribeDim(d)));
    return NAN;
  }
  return ReadQuantity(*this, key, n, d, check);
}

std::optional<double> ConfigTable::OptionalQuantity(std::string_view key, const Dim& d,
                                                    Check check) const {
  Audit(key, DimName(d));
  const toml::node* n = Get(key);
  if (!n) return std::nullopt;
  return ReadQuantity(*this, key, n, d, check);
}

double ConfigTable::QuantityOr(std::string_view key, const Dim& d, double fallback,
                               Check check) const {
  return OptionalQuantity(key, d, check).value_or(fallback);
}

std::vector<double> ConfigTable::QuantityArray(std::string_view key, const Dim& d,
                                               Check check) const {
  Audit(key, "array of " + DimName(d));
  std::vector<double> out;
  const toml::node* n = Get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) {
    Error(key, fmt::format("must be an array of {}", DescribeDim(d)));
    return out;
  }
  for (const toml::node& e : *a) out.push_back(ReadQuantity(*this, key, &e, d, check));
  return out;
}

std::string ConfigTable::String(std::string_view key) const {
  Audit(key, "string");
  const toml::node* n = Get(key);
  if (!n || !n->is_string()) {
    Error(key, n ? "must be a string" : "missing; expected a string");
    return {};
  }
  return n->as_string()->get();
}

std::string ConfigTable::StringOr(std::string_view key, std::string fallback) const {
  Audit(key, "string");
  return Has(key) ? String(key) : (Get(key), fallback);
}

std::string ConfigTable::Choice(std::string_view key, const std::vector<std::string>& allowed,
                                std::optional<std::string> fallback) const {
  Audit(key, "choice");
  if (!Has(key) && fallback) {
    Get(key);
    return *fallback;
  }
  std::string v = String(key);
  for (const auto& a : allowed)
    if (a == v) return v;
  if (Has(key) && table_->get(key)->is_string())
    Error(key, fmt::format("must be one of: {}", fmt::join(allowed, ", ")));
  return allowed.empty() ? std::string() : allowed.front();
}

std::vector<std::string> ConfigTable::StringArray(std::string_view key) const {
  Audit(key, "array of strings");
  std::vector<std::string> out;
  const toml::node* n = Get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) {
    Error(key, "must be an array of strings");
    return out;
  }
  for (const toml::node& e : *a) {
    if (!e.is_string())
      Error(key, "every element must be a string");
    else
      out.push_back(e.as_string()->get());
  }
  return out;
}

long long ConfigTable::Integer(std::string_view key) const {
  Audit(key, "integer");
  const toml::node* n = Get(key);
  if (!n || !n->is_integer()) {
    Error(key, n ? "must be an integer" : "missing; expected an integer");
    return 0;
  }
  // Every integer of a data file is a count or an index held in an int: one that does not
  // fit is an error, not a value wrapped modulo 2^32 (modes = 4294967306 would be 10).
  const long long v = n->as_integer()->get();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    Error(key, fmt::format("too large: must be from {} to {}", std::numeric_limits<int>::min(),
                           std::numeric_limits<int>::max()));
    return 0;
  }
  return v;
}

long long ConfigTable::IntegerOr(std::string_view key, long long fallback) const {
  Audit(key, "integer");
  return Has(key) ? Integer(key) : (Get(key), fallback);
}

bool ConfigTable::BoolOr(std::string_view key, bool fallback) const {
  Audit(key, "bool");
  const toml::node* n = Get(key);
  if (!n) return fallback;
  if (!n->is_boolean()) {
    Error(key, "must be true or false");
    return fallback;
  }
  return n->as_boolean()->get();
}

double ConfigTable::NumberOr(std::string_view key, double fallback) const {
  Audit(key, "number");
  const toml::node* n = Get(key);
  if (!n) return fallback;
  if (n->is_integer()) return static_cast<double>(n->as_integer()->get());
  if (n->is_floating_point() && std::isfinite(n->as_floating_point()->get()))
    return n->as_floating_point()->get();
  Error(key, "must be a finite number");
  return fallback;
}

ConfigTable ConfigTable::Table(std::string_view key) const {
  if (auto t = OptionalTable(key)) return *t;
  Error(key, "missing; expected a table");
  static const toml::table empty;
  return ConfigTable(ctx_, &empty, KeyPath(key));
}

std::optional<ConfigTable> ConfigTable::OptionalTable(std::string_view key) const {
  Audit(key, "table");
  const toml::node* n = Get(key);
  if (!n) return std::nullopt;
  if (!n->is_table()) {
    Error(key, "must be a table");
    return std::nullopt;
  }
  return ConfigTable(ctx_, n->as_table(), KeyPath(key));
}

std::vector<ConfigTable> ConfigTable::Tables(std::string_view key) const {
  Audit(key, "tables");
  std::vector<ConfigTable> out;
  const toml::node* n = Get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) {
    Error(key, fmt::format("must be an array of tables ([[{}]])", key));
    return out;
  }
  for (std::size_t i = 0; i < a->size(); ++i)
    out.push_back(ConfigTable(ctx_, (*a)[i].as_table(), fmt::format("{}[{}]", KeyPath(key), i)));
  return out;
}

namespace {
// A file path written in `n`: relative to the overlay's base when an overlay set it, else to
// the document's folder.
std::filesystem::path Resolve(const detail::ConfigContext& ctx, const toml::node* n,
                              const std::string& text) {
  std::filesystem::path p(text);
  if (!p.is_relative()) return p;
  const NodeOrigin* o = ctx.OriginOf(n);
  return (o && !o->base.empty() ? o->base : ctx.file.parent_path()) / p;
}
void Record(detail::ConfigContext& ctx, std::string key_path, const std::filesystem::path& p) {
  for (auto& r : ctx.references)
    if (r.key_path == key_path) {
      r.file = p;
      return;
    }
  ctx.references.push_back({std::move(key_path), p});
}
}  // namespace

std::filesystem::path ConfigTable::Path(std::string_view key) const {
  Audit(key, "file");
  std::string s = String(key);
  if (s.empty()) return {};
  std::filesystem::path p = Resolve(*ctx_, table_->get(key), s);
  if (!std::filesystem::exists(p)) Error(key, fmt::format("file not found: {}", p.string()));
  Record(*ctx_, KeyPath(key), p);
  return p;
}

std::vector<std::filesystem::path> ConfigTable::PathArray(std::string_view key) const {
  Audit(key, "array of files");
  std::vector<std::filesystem::path> out;
  const toml::node* n = Get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) {
    Error(key, "must be an array of file names");
    return out;
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = (*a)[i];
    if (!e.is_string()) {
      Error(key, "every element must be a string (a file name)");
      continue;
    }
    std::filesystem::path p = Resolve(*ctx_, ctx_->OriginOf(&e) ? &e : n, e.as_string()->get());
    if (!std::filesystem::exists(p)) Error(key, fmt::format("file not found: {}", p.string()));
    Record(*ctx_, fmt::format("{}[{}]", KeyPath(key), i), p);
    out.push_back(p);
  }
  return out;
}

namespace {
// The TOML value a value text stands for: itself when it parses as one TOML value, else the
// string holding it. Returned inside a one-key table {v = value}.
toml::table ParseValueText(std::string_view text) {
  std::string trimmed(text);
  while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.back()))) trimmed.pop_back();
  std::size_t first = 0;
  while (first < trimmed.size() && std::isspace(static_cast<unsigned char>(trimmed[first]))) ++first;
  trimmed.erase(0, first);
  if (!trimmed.empty() && trimmed.find('\n') == std::string::npos) {
    try {
      toml::table t = toml::parse("v = " + trimmed + "\n");
      if (t.size() == 1 && t.get("v")) return t;
    } catch (const toml::parse_error&) {
    }
  }
  toml::table t;
  t.insert("v", std::string(text));
  return t;
}

const char* TypeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}

void Register(detail::ConfigContext& ctx, const toml::node& n, const NodeOrigin& o) {
  ctx.origins[&n] = o;
  if (const toml::table* t = n.as_table())
    for (const auto& [k, v] : *t) Register(ctx, v, o);
  else if (const toml::array* a = n.as_array())
    for (const auto& v : *a) Register(ctx, v, o);
}
void Unregister(detail::ConfigContext& ctx, const toml::node& n) {
  ctx.origins.erase(&n);
  if (const toml::table* t = n.as_table())
    for (const auto& [k, v] : *t) Unregister(ctx, v);
  else if (const toml::array* a = n.as_array())
    for (const auto& v : *a) Unregister(ctx, v);
}

// Applies one entry to the document; returns the problem ("" when applied).
std::string ApplyEntry(detail::ConfigContext& ctx, const OverlayEntry& e) {
  std::vector<KeyStep> steps;
  try {
    steps = ParseKeyPath(e.key);
  } catch (const InputError& err) {
    return err.what();
  }
  if (steps.empty()) return "no key path";
  if (e.unset) {  // remove the key if it is there; a missing key or table is nothing to remove
    toml::table* t = &ctx.root;
    for (std::size_t si = 0; si < steps.size(); ++si) {
      const KeyStep& s = steps[si];
      toml::node* n = t->get(s.name);
      if (!n) return {};
      if (si + 1 == steps.size() && s.indices.empty()) {
        Unregister(ctx, *n);
        t->erase(s.name);
        return {};
      }
      for (std::size_t ii = 0; ii < s.indices.size(); ++ii) {
        toml::array* a = n->as_array();
        if (!a || s.indices[ii] >= a->size()) return {};
        if (si + 1 == steps.size() && ii + 1 == s.indices.size())
          return fmt::format("an element of the array {} cannot be removed (only a key of a table)", s.name);
        n = &(*a)[s.indices[ii]];
      }
      if (!n->is_table()) return {};
      t = n->as_table();
    }
    return {};
  }
  const NodeOrigin o{e.origin, e.target, e.base, {}};
  const toml::table holder = ParseValueText(e.value);
  const toml::node& value = *holder.get("v");

  toml::table* t = &ctx.root;
  std::string at;  // key path walked so far, for messages
  for (std::size_t si = 0; si < steps.size(); ++si) {
    const KeyStep& s = steps[si];
    const bool last_step = si + 1 == steps.size();
    at += (at.empty() ? "" : ".") + s.name;
    toml::node* n = t->get(s.name);
    if (s.indices.empty() && last_step) {  // set or replace the value
      if (n) Unregister(ctx, *n);
      value.visit([&](const auto& concrete) { t->insert_or_assign(s.name, concrete); });
      Register(ctx, *t->get(s.name), o);
      return {};
    }
    if (!n) {  // a missing table (or array) is created
      if (s.indices.empty())
        t->insert(s.name, toml::table{});
      else
        t->insert(s.name, toml::array{});
      n = t->get(s.name);
      Register(ctx, *n, o);
    }
    for (std::size_t ii = 0; ii < s.indices.size(); ++ii) {
      const std::size_t idx = s.indices[ii];
      const bool last = last_step && ii + 1 == s.indices.size();
      toml::array* a = n->as_array();
      if (!a) return fmt::format("{} is {}, not an array", at, TypeName(*n));
      if (idx > a->size())
        return fmt::format("index {} is beyond the end of {} ({} entr{}; {}[{}] appends one)", idx,
                           at, a->size(), a->size() == 1 ? "y" : "ies", at, a->size());
      const std::string here = fmt::format("{}[{}]", at, idx);
      if (last) {
        if (idx == a->size()) {
          value.visit([&](const auto& concrete) { a->push_back(concrete); });
        } else {
          Unregister(ctx, (*a)[idx]);
          value.visit([&](const auto& concrete) { a->replace(a->cbegin() + static_cast<long>(idx), concrete); });
        }
        Register(ctx, (*a)[idx], o);
        return {};
      }
      if (idx == a->size()) {  // append a new table (or array, for a[i][j])
        if (ii + 1 < s.indices.size()) {
          a->push_back(toml::array{});
        } else {
          if (!a->empty() && !a->is_array_of_tables())
            return fmt::format("{} is an array of values; a table cannot be appended to it", at);
          a->push_back(toml::table{});
        }
        NodeOrigin appended = o;
        if (a->back().is_table())
          appended.appended =
              idx == 0 ? fmt::format("{} had no entries: {} is a new one (indices are 0-based)", at, here)
                       : fmt::format("index {} is out of range ({}: 0..{}, indices are 0-based): {} "
                                     "appends a new entry, which needs every required key",
                                     idx, at, idx - 1, here);
        Register(ctx, a->back(), appended);
      }
      n = &(*a)[idx];
      at = here;
    }
    if (!n->is_table()) return fmt::format("{} is {}, not a table", at, TypeName(*n));
    t = n->as_table();
  }
  return {};
}
}  // namespace

ConfigDocument ConfigDocument::Parse(std::string_view text, const std::filesystem::path& name,
                                     const std::vector<OverlayEntry>& overlay) {
  ConfigDocument doc;
  doc.ctx_ = std::make_shared<detail::ConfigContext>();
  doc.ctx_->file = name;
  try {
    doc.ctx_->root = toml::parse(text, name.string());
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}: TOML syntax error: {}", name.string(),
                                 e.source().begin.line, e.description()));
  }
  std::string problems;
  for (const OverlayEntry& e : overlay) {
    const std::string problem = ApplyEntry(*doc.ctx_, e);
    if (!problem.empty())
      problems += fmt::format("{}{}: {} (applied to {})", problems.empty() ? "" : "\n",
                              e.Describe(), problem, name.lexically_normal().string());
  }
  if (!problems.empty()) throw InputError(problems);
  if (const toml::node* k = doc.ctx_->root.get("kind"); k && k->is_string())
    doc.ctx_->kind = k->as_string()->get();
  if (doc.ctx_->root.empty())
    throw InputError(fmt::format("{}: the file is empty (no keys); a data file starts with "
                                 "kind = \"...\" and schema = 1 (see the shipped files)",
                                 name.string()));
  return doc;
}

ConfigDocument ConfigDocument::Load(const std::filesystem::path& path,
                                    const std::vector<OverlayEntry>& overlay) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(fmt::format("{}: file not found", path.string()));
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return Parse(ss.str(), path, overlay);
}

std::vector<FileReference> ConfigDocument::file_references() const { return ctx_->references; }

std::string ConfigDocument::ToToml(const std::map<std::string, std::string>& replace) const {
  toml::table copy = ctx_->root;
  for (const auto& [key_path, text] : replace) {
    const std::vector<KeyStep> steps = ParseKeyPath(key_path);
    toml::node* n = &copy;
    for (const KeyStep& s : steps) {
      n = n && n->is_table() ? n->as_table()->get(s.name) : nullptr;
      for (std::size_t idx : s.indices)
        n = n && n->is_array() && idx < n->as_array()->size() ? &(*n->as_array())[idx] : nullptr;
    }
    VBI_CHECK(n && n->is_string(), fmt::format("{}: no string at {}", ctx_->file.string(), key_path));
    *n->as_string() = text;
  }
  return Format(std::move(copy), toml::toml_formatter::default_flags &
                                    ~toml::format_flags::allow_literal_strings) + "\n";
}

std::string TomlValueText(std::string_view text) {
  return ValueToToml(*ParseValueText(text).get("v"));
}

std::string TomlQuote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
        else
          out += c;
    }
  }
  return out + "\"";
}

namespace {
void CollectStrings(const toml::node& n, std::vector<std::string>& out) {
  if (n.is_string()) out.push_back(n.as_string()->get());
  if (n.is_table())
    for (const auto& [k, v] : *n.as_table()) CollectStrings(v, out);
  if (n.is_array())
    for (const toml::node& e : *n.as_array()) CollectStrings(e, out);
}
}  // namespace

std::vector<std::string> ConfigDocument::StringValues() const {
  std::vector<std::string> out;
  CollectStrings(ctx_->root, out);
  return out;
}

ConfigTable ConfigDocument::Root() const { return ConfigTable(ctx_, &ctx_->root, ""); }
const std::filesystem::path& ConfigDocument::path() const { return ctx_->file; }

void ConfigDocument::Finish() const {
  auto errors = ctx_->errors;
  for (const auto& [table, entry] : ctx_->used) {
    const auto& [path, keys] = entry;
    for (const auto& [k, v] : *table) {
      if (keys.count(std::string(k.str()))) continue;
      std::string kp = path.empty() ? std::string(k.str()) : path + "." + std::string(k.str());
      if (const NodeOrigin* o = ctx_->OriginOf(&v)) {
        errors.emplace_back(0, OverlayMessage(*o, kp, &v, "unknown key", ctx_->file));
        continue;
      }
      int line = static_cast<int>(k.source().begin.line);
      if (line == 0) line = NodeLine(&v);
      errors.emplace_back(line, fmt::format("{}:{}: {}: unknown key", ctx_->file.string(), line, kp));
    }
  }
  if (errors.empty()) return;
  std::stable_sort(errors.begin(), errors.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  // One line per distinct problem (a sweep repeats its own for every run it expands to).
  errors.erase(std::unique(errors.begin(), errors.end()), errors.end());
  std::string msg;
  for (const auto& e : errors) msg += (msg.empty() ? "" : "\n") + e.second;
  throw InputError(msg);
}

}  // namespace vbi
