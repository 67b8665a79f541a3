// link_law.cpp — the registry of link-law kinds and the reader of a corner's law tables
// (link_law.hpp).
#include "vbi/vehicle/link_law.hpp"

#include <algorithm>
#include <deque>
#include <string>

#include "vbi/core/config.hpp"
#include "vbi/vehicle/link_law_types.hpp"

namespace vbi {

const std::vector<LinkLawType>& LinkLawTypes() {
  // One line per law (friction before bump stops: the order of a link's laws).
  static const std::vector<LinkLawType> types = {kCoulombLawType, kLeafLawType, kBumpStopLawType};
  return types;
}

namespace {
// The corner tables the laws use, in registry order, each with its kinds.
std::vector<std::pair<std::string_view, std::vector<const LinkLawType*>>> LawTables() {
  std::vector<std::pair<std::string_view, std::vector<const LinkLawType*>>> out;
  for (const LinkLawType& t : LinkLawTypes()) {
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == t.table; });
    if (it == out.end()) {
      out.push_back({t.table, {}});
      it = out.end() - 1;
    }
    it->second.push_back(&t);
  }
  return out;
}

bool ReadsKey(const LinkLawType& t, std::string_view key) {
  return std::any_of(t.keys.begin(), t.keys.end(), [&](const KeyDoc& k) { return k.path == key; });
}
}  // namespace

std::vector<std::shared_ptr<const LinkLaw>> ReadCornerLaws(const ConfigTable& corner) {
  std::vector<std::shared_ptr<const LinkLaw>> laws;
  for (const auto& [name, types] : LawTables()) {
    const std::optional<ConfigTable> t = corner.OptionalTable(name);
    if (!t) continue;
    const LinkLawType* chosen = nullptr;
    if (types.size() == 1 && types.front()->kind.empty()) {
      chosen = types.front();
    } else {
      // A table of several laws: `kind` chooses one ("none" switches the table off; its values
      // are still checked, as the first kind reads them).
      std::vector<std::string> kinds;
      for (const LinkLawType* k : types) kinds.emplace_back(k->kind);
      kinds.emplace_back("none");
      const std::string kind = t->Choice("kind", kinds);
      for (const LinkLawType* k : types)
        if (k->kind == kind) chosen = k;
      const LinkLawType* reader = chosen ? chosen : types.front();
      // A key only another kind reads is an error naming that kind.
      for (const LinkLawType* other : types) {
        if (other == reader) continue;
        for (const KeyDoc& key : other->keys)
          if (!ReadsKey(*reader, key.path) && t->Has(key.path))
            t->Error(key.path, "only for kind = \"" + std::string(other->kind) + "\" (" + std::string(key.meaning) + ")");
      }
      if (!chosen) {
        reader->read(*t);  // kind = "none": checked, not used
        continue;
      }
    }
    if (std::shared_ptr<const LinkLaw> law = chosen->read(*t)) laws.push_back(std::move(law));
  }
  return laws;
}

std::vector<KeyDoc> CornerLawKeys(std::deque<std::string>& storage) {
  // KeyDoc holds views: the composed paths and texts live in `storage` (a deque: stable).
  std::vector<KeyDoc> out;
  const auto tables = LawTables();
  auto keep = [&](std::string s) -> std::string_view { return storage.emplace_back(std::move(s)); };
  for (const auto& [name, types] : tables) {
    out.push_back({name, "table", "—", types.front()->table_meaning});
    if (!(types.size() == 1 && types.front()->kind.empty())) {
      std::string choices;
      for (const LinkLawType* t : types) {
        choices += (choices.empty() ? "" : ", ") + std::string("`\"") + std::string(t->kind) + "\"`";
        if (!t->kind_meaning.empty()) choices += " " + std::string(t->kind_meaning);
      }
      out.push_back({keep(std::string(name) + ".kind"), "choice", "required", keep(choices + " or `\"none\"`")});
    }
    for (const LinkLawType* t : types)
      for (const KeyDoc& k : t->keys) {
        const std::string path = std::string(name) + "." + std::string(k.path);
        if (std::any_of(out.begin(), out.end(), [&](const KeyDoc& d) { return d.path == path; })) continue;
        out.push_back({keep(path), k.type, k.default_value, k.meaning});
      }
  }
  return out;
}

}  // namespace vbi
