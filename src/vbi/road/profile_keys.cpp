#include "vbi/road/profile_keys.hpp"

namespace vbi {
namespace {
constexpr KeyDoc kProfile[] = {
    {"profile", "tables", "required", "named road profiles; a run names one"},
    {"profile[].name", "string", "required", "profile name (letters, digits, `_ - . +`; part of run names)"},
    {"profile[].description", "string", "\"\"", "free text"},
    {"profile[].feature", "tables", "— (smooth)", "features added to a smooth road; none: a smooth profile"},
    {"profile[].feature[].kind", "string", "required", "`board`, `step`, `half_sine`, `full_sine`, `ramp`, `measured` (a CSV file) or `iso8608` (random road)"},
    {"profile[].feature[].path", "string", "required (iso8608: `\"both\"`)", "wheel path: `\"left\"`, `\"right\"` or `\"both\"`"},
    {"profile[].feature[].position", "length", "required (iso8608: 0)", "**route station** of the feature's start (from the route start, where the first axle starts; the deck starts at `approach_length`)"},
    {"profile[].feature[].height", "length", "required", "board/step/sine/ramp: height (+ up)"},
    {"profile[].feature[].length", "length", "required", "board/sine/ramp: length along the road; iso8608: length of the generated road"},
    {"profile[].feature[].file", "file", "required", "measured: a measured-profile CSV (below), relative to the experiment file"},
    {"profile[].feature[].offset", "length", "0", "measured: route station of the file's station 0"},
    {"profile[].feature[].scale", "dimensionless value", "1", "measured: the file's elevations times this factor (e.g. a roughness amplitude fitted by a diagnosis), >= 0"},
    {"profile[].feature[].class", "string", "— (or `gd_n0`)", "iso8608: roughness class `\"A\"`..`\"H\"` (its geometric mean Gd(n0))"},
    {"profile[].feature[].gd_n0", "displacement PSD Gd(n) (length^3)", "— (or `class`)", "iso8608: Gd at n0 = 0.1 cycles/m"},
    {"profile[].feature[].waviness", "number", "2", "iso8608: waviness w, Gd(n) = Gd(n0)(n/n0)^-w, in (0, 6]"},
    {"profile[].feature[].seed", "integer", "required", "iso8608: random seed >= 0 (the same seed gives the same road)"},
    {"profile[].feature[].paths", "string", "required", "iso8608: the two tracks `\"identical\"`, `\"independent\"` or `\"coherent\"` (isotropic coherence)"},
    {"profile[].feature[].track", "length", "required for coherent", "iso8608 coherent: distance between the wheel paths"},
    {"profile[].feature[].n_min", "spatial frequency", "0.011 cycles/m", "iso8608: lowest harmonic"},
    {"profile[].feature[].n_max", "spatial frequency", "2.83 cycles/m", "iso8608: highest harmonic"},
    {"profile[].feature[].spacing", "length", "from n_max", "iso8608: sample spacing, <= 1/(4 n_max)"},
};
}  // namespace

std::vector<KeyTable> ProfileKeyTables() {
  return {{"experiment", "Profiles and their features (`[[profile]]` of an experiment)",
           "A profile is a smooth road plus its features, on both wheel paths unless a feature "
           "says otherwise; features add. Positions are **route stations** (from the route "
           "start). `docs/profiles.md` explains ISO 8608 roads and `vbi profile`.",
           kProfile}};
}

}  // namespace vbi
