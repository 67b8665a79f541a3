#include "vbi/bridge/bridge_keys.hpp"

namespace vbi {
namespace {
constexpr KeyDoc kBridge[] = {
    {"schema", "number", "1", "file format version; only 1"},
    {"kind", "choice", "required", "`\"bridge\"`"},
    {"name", "string", "file stem", "the bridge's name in outputs"},
    {"form", "choice", "`\"fe\"`", "`\"fe\"`: the full finite-element girder; `\"modal\"`: reduced to its lowest modes"},
    {"modes", "integer", "10", "modal form: number of lowest modes kept (the FE form: modes reported and checked against the time step)"},
    {"cutoff", "frequency", "—", "modal form: keep every mode below this frequency (instead of `modes`)"},
    {"girder_load_fraction", "dimensionless value", "100 %", "share of each wheel force carried by the modelled girder (lateral distribution)"},
    {"damping", "table", "required", "the girder's damping"},
    {"damping.kind", "choice", "`\"rayleigh\"`", "`\"rayleigh\"` (mass + stiffness proportional) or `\"modal\"` (one ratio for every mode)"},
    {"damping.ratio", "dimensionless value", "required", "damping ratio of critical, e.g. `\"2 %\"`"},
    {"damping.frequencies", "array of frequency", "f1 and f3", "rayleigh: the two frequencies at which the ratio holds; by default the first and the THIRD natural frequency (f1, f3: the ratio is below it between them, above it outside)"},
    {"span", "tables", "required", "spans in the direction of travel, from the first support; continuous over the inner supports"},
    {"span[].length", "length", "required", "span length, support to support"},
    {"span[].EI", "bending stiffness EI", "required", "bending stiffness of the girder (composite section)"},
    {"span[].mass_per_length", "mass per length", "required", "girder mass per length (deck share included)"},
    {"span[].elements", "integer", "required", "FE beam elements in the span (1 to the limit in the message)"},
    {"gauge", "tables", "—", "deflection gauges on the deck"},
    {"gauge[].name", "string", "required", "gauge name (columns `<name>_defl_<unit>`)"},
    {"gauge[].station", "length", "required", "**deck station**: from the deck start (first support), 0 to the deck length"},
    {"gauge[].instrument", "table", "—", "the gauge's instrument: a reading `<name>_reading_<unit>` beside the deflection"},
    {"gauge[].instrument.gain", "dimensionless value", "100 %", "static gain of the instrument"},
    {"gauge[].instrument.time_constant", "time", "0 s", "first-order lag τ (0: none)"},
    {"gauge[].instrument.natural_frequency", "frequency", "—", "second-order stage f_n (with `damping_ratio`)"},
    {"gauge[].instrument.damping_ratio", "dimensionless value", "—", "second-order stage ζ (with `natural_frequency`)"},
    {"sections", "table", "—", "which response sections are generated (besides the `[[section]]`s)"},
    {"sections.defaults", "bool", "true", "keep the default sections: every support and every midspan (`A1, M1, P1, …, A2`)"},
    {"sections.every", "length", "—", "also a section `S<k>` at every k × this from the deck start (none on a default's station)"},
    {"section", "tables", "—", "response sections: where moment, shear, deflection and acceleration are recorded, added to the defaults"},
    {"section[].name", "string", "required", "section name (unique among sections and gauges)"},
    {"section[].station", "length", "required", "**deck station** of the section (from the deck start)"},
    {"estimate", "tables", "—", "values of this file that are estimates (listed in the report, `docs/estimates.md`)"},
    {"estimate[].key", "string", "required", "key path of the estimated value in this file, e.g. `\"span[1].EI\"`"},
    {"estimate[].note", "string", "required", "what was estimated and from what"},
};
}  // namespace

std::vector<KeyTable> BridgeKeyTables() {
  return {{"bridge", "Bridge files (`bridges/*.toml`, kind = \"bridge\")",
           "A continuous girder over `[[span]]`s (Euler–Bernoulli FE, `docs/model.md`). "
           "Stations on the deck are from the deck start (first support).",
           kBridge}};
}

}  // namespace vbi
