#include "vbi/core/overlay_keys.hpp"

namespace vbi {
namespace {
constexpr KeyDoc kOverlay[] = {
    {"schema", "integer", "1", "file format version; only 1"},
    {"kind", "string", "required", "`\"overlay\"`"},
    {"description", "string", "\"\"", "free text"},
    {"experiment", "file", "—", "the experiment this overlay changes (`vbi run OVERLAY.toml`)"},
    {"unset", "table", "—", "keys removed before the values are set (if present)"},
    {"unset.*", "boolean", "—", "`\"<target>.<key path>\" = true` removes that key or table (e.g. a leaf friction's `rate_length` when the law becomes Coulomb); an array element cannot be removed"},
    {"set", "table", "— (one of set/unset)", "the changes"},
    {"set.*", "any", "—", "`\"<target>.<key path>\" = value`, targets `experiment.`, `bridge.`, `vehicle.` or `vehicle:<file stem>.`; the value as in the file (`docs/architecture.md`, Overlays)"},
};
}  // namespace

std::vector<KeyTable> OverlayKeyTables() {
  return {{"overlay", "Overlay files (kind = \"overlay\")",
           "Changes to a model applied in memory (`--overlay FILE`, `--set KEY=VALUE`, `--unset KEY`); every "
           "value is checked as if written in the file it targets.",
           kOverlay}};
}

}  // namespace vbi
