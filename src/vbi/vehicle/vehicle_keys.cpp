#include "vbi/vehicle/vehicle_keys.hpp"

#include "vbi/vehicle/link_law.hpp"

#include <deque>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vbi {
namespace {
// The keys of a suspension corner, relative to its table: one table, listed under both
// [[axle]] and [[tandem]] (VehicleKeys).
constexpr KeyDoc kCorner[] = {
    {"suspension_stiffness", "stiffness (force/length)", "required", "suspension spring rate per side (all leaves of the side)"},
    {"suspension_damping", "string", "required", "per side: a ratio of critical (`\"5 %\"`) or a coefficient (`\"10 lbf*s/in\"`)"},
    {"tyre_stiffness", "stiffness (force/length)", "required", "radial stiffness of ONE tyre; the side's spring K_t (report 108-1F's Kt) is tyre_stiffness × tyres_per_side"},
    {"tyre_damping", "string", "required", "per side: a ratio of the side's critical damping (on K_t = tyre_stiffness × tyres_per_side) or the side's coefficient"},
    {"tyres_per_side", "integer", "1", "tyres at the wheel position: 1 (single) to 4 (duals: 2); multiplies tyre_stiffness (the report's files: 1, the stiffness given per wheel position)"},
};
// (then the link laws' tables and keys, from the laws themselves: vehicle/link_law.hpp)
constexpr KeyDoc kCornerAfterLaws[] = {
    {"nonuniformity", "table", "—", "once-per-revolution radial force of the wheels"},
    {"nonuniformity.amplitude", "force", "required", "force amplitude per wheel"},
    {"nonuniformity.rolling_radius", "length", "required", "rolling radius (the revolution's length 2πR)"},
    {"nonuniformity.phase", "dimensionless value", "0", "phase of the right wheels (an angle: `\"90 deg\"`)"},
    {"nonuniformity.phase_left", "dimensionless value", "`phase`", "phase of the left wheels"},
};

// The file's own keys, in reference order, in three parts: the corner keys go between them.
constexpr KeyDoc kBeforeAxleCorner[] = {
    {"schema", "integer", "1", "file format version; only 1"},
    {"kind", "string", "required", "`\"vehicle\"`"},
    {"name", "string", "required", "the vehicle's name in outputs"},
    {"description", "string", "\"\"", "free text"},
    {"class", "string", "\"\"", "a class label (report 108-1F: `\"I\"`..`\"V\"`), for the studies that group vehicles by class"},
    {"body", "tables", "required", "rigid sprung bodies (tractor, trailer)"},
    {"body[].name", "string", "required", "body name (axles and hitches name it)"},
    {"body[].dofs", "array of strings", "required", "degrees of freedom, starting with `\"bounce\"`: `[\"bounce\", \"roll\", \"pitch\"]`"},
    {"body[].roll_radius_of_gyration", "length", "required with roll", "roll radius of gyration of the sprung mass"},
    {"body[].pitch_radius_of_gyration", "length", "required with pitch", "pitch radius of gyration of the sprung mass"},
    {"axle", "tables", "—", "single axles; the body's mass follows from the static loads"},
    {"axle[].name", "string", "required", "axle name; tyres are `<name>R`/`<name>L` (e.g. `1R`)"},
    {"axle[].body", "string", "required", "the body the axle carries"},
    {"axle[].position", "length", "required", "**vehicle station**: distance behind the first axle (0 for the front axle)"},
    {"axle[].track", "length", "required", "distance between the left and right wheel paths"},
    {"axle[].unsprung_mass", "mass", "required", "unsprung mass of the axle (both sides)"},
    {"axle[].roll", "choice", "`\"independent\"`", "`\"independent\"` wheels or a `\"solid\"` axle (bounce + roll)"},
    {"axle[].axle_roll_radius_of_gyration", "length", "track/2", "solid axle: roll radius of gyration"},
    {"axle[].static_load", "force", "required (or the sides)", "static axle load, split evenly between the sides"},
    {"axle[].static_load_right", "force", "—", "static load of the right side (with `static_load_left`, instead of `static_load`)"},
    {"axle[].static_load_left", "force", "—", "static load of the left side"},
};
constexpr KeyDoc kBeforeTandemCorner[] = {
    {"tandem", "tables", "—", "tandem (walking-beam) axle groups: a member with bounce and pitch carrying two axles"},
    {"tandem[].name", "string", "required", "group name"},
    {"tandem[].body", "string", "required", "the body the group carries"},
    {"tandem[].axles", "array of strings", "required", "the two axle names"},
    {"tandem[].positions", "array of length", "required", "vehicle stations of the two axles (behind the first axle)"},
    {"tandem[].track", "length", "required", "distance between the wheel paths"},
    {"tandem[].static_loads", "array of force", "required (or the sides)", "static axle loads, split evenly"},
    {"tandem[].static_loads_right", "array of force", "—", "static loads of the right side"},
    {"tandem[].static_loads_left", "array of force", "—", "static loads of the left side"},
    {"tandem[].unsprung_masses", "array of mass", "required", "unsprung mass of each axle"},
    {"tandem[].member_mass", "mass", "required", "mass of the walking-beam member"},
};
constexpr KeyDoc kAfterCorners[] = {
    {"hitch", "tables", "—", "a fifth wheel: a spring (and damper) between two bodies"},
    {"hitch[].name", "string", "required", "hitch name"},
    {"hitch[].front_body", "string", "required", "the leading body (tractor)"},
    {"hitch[].rear_body", "string", "required", "the trailing body (trailer)"},
    {"hitch[].position", "length", "required", "vehicle station of the hitch (behind the first axle)"},
    {"hitch[].stiffness", "stiffness (force/length)", "required", "vertical stiffness"},
    {"hitch[].damping", "damping coefficient (force/velocity)", "0", "vertical damping coefficient"},
    {"hitch[].static_load", "force", "required", "static load carried by the hitch"},
    {"estimate", "tables", "—", "values of this file that are estimates (listed in the report)"},
    {"estimate[].key", "string", "required", "key path of the estimated value, e.g. `\"axle[1].tyre_stiffness\"`"},
    {"estimate[].note", "string", "required", "what was estimated and from what"},
};
// The whole table: the corner keys listed once under `axle[].` and once under `tandem[].`.
// Built once; KeyDoc holds views, so the prefixed paths live here as long as the program.
std::span<const KeyDoc> VehicleKeys() {
  struct Table {
    std::deque<std::string> paths;  // stable addresses for the views
    std::vector<KeyDoc> keys;
    void Add(std::span<const KeyDoc> docs) { keys.insert(keys.end(), docs.begin(), docs.end()); }
    void AddCorner(std::string_view prefix) {
      std::vector<KeyDoc> corner(std::begin(kCorner), std::end(kCorner));
      for (const KeyDoc& k : CornerLawKeys(paths)) corner.push_back(k);
      corner.insert(corner.end(), std::begin(kCornerAfterLaws), std::end(kCornerAfterLaws));
      for (const KeyDoc& k : corner) {
        paths.push_back(std::string(prefix) + std::string(k.path));
        keys.push_back({paths.back(), k.type, k.default_value, k.meaning});
      }
    }
  };
  static const Table table = [] {
    Table t;
    t.Add(kBeforeAxleCorner);
    t.AddCorner("axle[].");
    t.Add(kBeforeTandemCorner);
    t.AddCorner("tandem[].");
    t.Add(kAfterCorners);
    return t;
  }();
  return table.keys;
}

}  // namespace

std::vector<KeyTable> VehicleKeyTables() {
  return {{"vehicle", "Vehicle files (`vehicles/*.toml`, kind = \"vehicle\")",
           "Bodies, axles, tandems and hitches (`docs/model.md`). Vehicle stations are measured "
           "backwards from the first axle; the first axle starts at route station 0. Per side: "
           "the right and left wheel paths each get one spring, damper and tyre.",
           VehicleKeys()}};
}

}  // namespace vbi
