// vehicle_file.cpp — TOML → VehicleSpec (vehicle_spec.hpp) → VehicleModel.
#include "vbi/vehicle/vehicle_file.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "vbi/core/error.hpp"
#include "vbi/core/estimates.hpp"
#include "vbi/core/names.hpp"
#include "vbi/vehicle/vehicle_spec.hpp"

namespace vbi {
namespace {

constexpr double g = unit::kGravity;
const char* kDampingExpected =
    "expected a ratio of critical (\"5 %\") or a coefficient (\"10 lbf*s/in\")";

DampingValue ReadDamping(const ConfigTable& t, std::string_view key) {
  DampingValue d{true, 0.0};
  if (!t.Has(key)) {
    t.Error(key, std::string("missing; ") + kDampingExpected);
    return d;
  }
  std::string text = t.String(key);
  try {
    vbi::Quantity q = ParseQuantity(text);
    if (q.dim == dim::kNone) {
      d = {true, q.si};
      if (!(q.si >= 0 && q.si < 1)) t.Error(key, "a damping ratio must be in [0 %, 100 %)");
    } else if (q.dim == dim::kDamping) {
      d = {false, q.si};
      if (!(q.si >= 0)) t.Error(key, "a damping coefficient must be >= 0");
    } else {
      t.Error(key, kDampingExpected);
    }
  } catch (const std::invalid_argument& e) {
    t.Error(key, std::string(e.what()) + "; " + kDampingExpected);
  }
  return d;
}

// The nonlinear elements of a corner, each an optional sub-table:
//   [axle.friction], [axle.bump_stop]  the link laws (vehicle/link_law.hpp: each law reads its
//                         own table: law_coulomb.cpp, law_leaf.cpp, law_bump_stop.cpp)
//   [axle.nonuniformity]  amplitude, rolling_radius, phase (right wheels), phase_left
// A value that cannot be used leaves the element off; its error is recorded.
void ReadLinkLaws(const ConfigTable& t, CornerSpec& c) {
  c.laws = ReadCornerLaws(t);
  if (auto n = t.OptionalTable("nonuniformity")) {
    const double A = n->Quantity("amplitude", dim::kForce, Check::kNonNegative);
    const double R = n->Quantity("rolling_radius", dim::kLength, Check::kPositive);
    const double ph = n->QuantityOr("phase", dim::kNone, 0.0);
    const double phl = n->QuantityOr("phase_left", dim::kNone, ph);
    if (std::isfinite(A) && std::isfinite(R) && R > 0 && std::isfinite(ph) && std::isfinite(phl)) {
      c.nonuniformity = {A, R, ph};
      c.nonuniformity_phase_left = phl;
    }
  }
}

CornerSpec ReadCorner(const ConfigTable& t) {
  CornerSpec c;
  c.suspension_stiffness = t.Quantity("suspension_stiffness", dim::kStiffness, Check::kPositive);
  c.suspension_damping = ReadDamping(t, "suspension_damping");
  c.tyre_stiffness = t.Quantity("tyre_stiffness", dim::kStiffness, Check::kPositive);
  c.tyre_damping = ReadDamping(t, "tyre_damping");
  c.tyres_per_side = static_cast<int>(t.IntegerOr("tyres_per_side", 1));
  if (c.tyres_per_side < 1 || c.tyres_per_side > 4) t.Error("tyres_per_side", "must be 1 (single) to 4");
  ReadLinkLaws(t, c);
  return c;
}

bool Finite(std::initializer_list<double> v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// Static wheel loads of one axle: static_load (split evenly) or static_load_right/_left.
// Returns false (and records the error) when unusable.
bool ReadStaticLoads(const ConfigTable& t, double& right, double& left) {
  const bool total = t.Has("static_load");
  const bool sides = t.Has("static_load_right") || t.Has("static_load_left");
  if (total && sides) {
    t.Error("static_load", "give static_load or static_load_right/static_load_left, not both");
    return false;
  }
  if (sides) {
    right = t.Quantity("static_load_right", dim::kForce, Check::kPositive);
    left = t.Quantity("static_load_left", dim::kForce, Check::kPositive);
  } else {
    const double w = t.Quantity("static_load", dim::kForce, Check::kPositive);
    right = left = w / 2;
  }
  return Finite({right, left});
}

}  // namespace

VehicleModel ReadVehicle(const ConfigTable& root) {
  if (root.IntegerOr("schema", 1) != 1) root.Error("schema", "only schema = 1 is known");
  std::string kind = root.String("kind");
  if (!kind.empty() && kind != "vehicle") root.Error("kind", "must be \"vehicle\"");
  VehicleSpec spec;
  spec.name = root.String("name");
  spec.description = root.StringOr("description", "");
  spec.vehicle_class = root.StringOr("class", "");
  ReadEstimates(root);  // [[estimate]]: checked here, listed by the report
  bool ok = true;  // false once a value is unusable for building (its error is recorded)

  // Bodies.
  std::set<std::string> body_names;
  std::vector<ConfigTable> body_tables = root.Tables("body");
  if (body_tables.empty()) {
    root.Error("body", "a vehicle needs at least one [[body]]");
    ok = false;
  }
  for (const auto& bt : body_tables) {
    BodySpec b;
    b.name = bt.String("name");
    if (bt.Has("name")) CheckName(bt, "name", b.name);
    if (!body_names.insert(b.name).second) bt.Error("name", "duplicate body name");
    for (const std::string& d : bt.StringArray("dofs")) {
      if (d == "bounce") b.dofs.push_back(BodyDof::kBounce);
      else if (d == "roll") b.dofs.push_back(BodyDof::kRoll);
      else if (d == "pitch") b.dofs.push_back(BodyDof::kPitch);
      else bt.Error("dofs", fmt::format("unknown dof \"{}\": use bounce, roll, pitch", d));
    }
    if (b.dofs.empty() || b.dofs.front() != BodyDof::kBounce) {
      bt.Error("dofs", "must start with \"bounce\" (e.g. [\"bounce\", \"roll\", \"pitch\"])");
      ok = false;
    }
    auto has = [&](BodyDof d) { return std::find(b.dofs.begin(), b.dofs.end(), d) != b.dofs.end(); };
    b.roll_radius_of_gyration = bt.QuantityOr("roll_radius_of_gyration", dim::kLength, NAN, Check::kPositive);
    b.pitch_radius_of_gyration = bt.QuantityOr("pitch_radius_of_gyration", dim::kLength, NAN, Check::kPositive);
    if (has(BodyDof::kRoll) && std::isnan(b.roll_radius_of_gyration)) {
      bt.Error("roll_radius_of_gyration", "missing; needed for the roll dof (a length, e.g. \"2 ft\")");
      ok = false;
    }
    if (has(BodyDof::kPitch) && std::isnan(b.pitch_radius_of_gyration)) {
      bt.Error("pitch_radius_of_gyration", "missing; needed for the pitch dof (a length, e.g. \"4 ft\")");
      ok = false;
    }
    if (!has(BodyDof::kRoll)) b.roll_radius_of_gyration = 0;
    if (!has(BodyDof::kPitch)) b.pitch_radius_of_gyration = 0;
    spec.bodies.push_back(b);
  }
  auto check_body = [&](const ConfigTable& t, const std::string& name, const char* key) {
    if (!body_names.count(name)) {
      t.Error(key, "names no [[body]] of this file");
      ok = false;
    }
  };

  // Single axles.
  for (const auto& at : root.Tables("axle")) {
    AxleSpec a;
    a.name = at.String("name");
    if (at.Has("name")) CheckName(at, "name", a.name);
    a.body = at.String("body");
    check_body(at, a.body, "body");
    a.position = at.Quantity("position", dim::kLength);
    a.track = at.Quantity("track", dim::kLength, Check::kPositive);
    const bool loads_ok = ReadStaticLoads(at, a.static_right, a.static_left);
    a.unsprung_mass = at.Quantity("unsprung_mass", dim::kMass, Check::kPositive);
    const std::string roll = at.Choice("roll", {"independent", "solid"}, std::string("independent"));
    a.solid = roll == "solid";
    a.axle_roll_radius_of_gyration =
        at.QuantityOr("axle_roll_radius_of_gyration", dim::kLength, 0.0, Check::kPositive);
    if (!a.solid && at.Has("axle_roll_radius_of_gyration"))
      at.Error("axle_roll_radius_of_gyration", "only for roll = \"solid\"");
    a.corner = ReadCorner(at);
    if (!loads_ok || !Finite({a.position, a.track, a.unsprung_mass, a.corner.suspension_stiffness,
                              a.corner.tyre_stiffness}) ||
        a.corner.tyres_per_side < 1 || a.corner.tyres_per_side > 4) {
      ok = false;
    } else if (std::min(a.static_right, a.static_left) / g <= a.unsprung_mass / 2) {
      at.Error("unsprung_mass", "must be less than the axle's static load / g");
      ok = false;
    }
    spec.axles.push_back(a);
  }

  // Tandem axle groups (walking beams).
  for (const auto& tt : root.Tables("tandem")) {
    TandemSpec t;
    t.name = tt.String("name");
    if (tt.Has("name")) CheckName(tt, "name", t.name);
    t.body = tt.String("body");
    check_body(tt, t.body, "body");
    std::vector<std::string> names = tt.StringArray("axles");
    std::vector<double> pos = tt.QuantityArray("positions", dim::kLength);
    t.track = tt.Quantity("track", dim::kLength, Check::kPositive);
    std::vector<double> total = tt.QuantityArray("static_loads", dim::kForce, Check::kPositive);
    std::vector<double> right = tt.QuantityArray("static_loads_right", dim::kForce, Check::kPositive);
    std::vector<double> left = tt.QuantityArray("static_loads_left", dim::kForce, Check::kPositive);
    std::vector<double> mu = tt.QuantityArray("unsprung_masses", dim::kMass, Check::kPositive);
    t.member_mass = tt.Quantity("member_mass", dim::kMass, Check::kNonNegative);
    t.corner = ReadCorner(tt);
    bool tok = true;
    auto need2 = [&](const auto& v, const char* key) {
      if (v.size() != 2) {
        tt.Error(key, "must list the two axles of the tandem");
        tok = false;
      }
    };
    need2(names, "axles");
    need2(pos, "positions");
    need2(mu, "unsprung_masses");
    if (!total.empty() && (!right.empty() || !left.empty())) {
      tt.Error("static_loads", "give static_loads or static_loads_right/static_loads_left, not both");
      tok = false;
    } else if (!total.empty()) {
      need2(total, "static_loads");
      if (tok) right = left = {total[0] / 2, total[1] / 2};
    } else {
      need2(right, "static_loads_right");
      need2(left, "static_loads_left");
    }
    if (tok) {
      for (int k = 0; k < 2; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        t.axle_names[ku] = names[ku];
        t.positions[ku] = pos[ku];
        t.static_right[ku] = right[ku];
        t.static_left[ku] = left[ku];
        t.unsprung_masses[ku] = mu[ku];
      }
      if (!Finite({pos[0], pos[1], right[0], right[1], left[0], left[1], mu[0], mu[1], t.track,
                   t.member_mass, t.corner.suspension_stiffness, t.corner.tyre_stiffness}))
        tok = false;
      else if (!(pos[1] > pos[0])) {
        tt.Error("positions", "the second axle must be behind the first");
        tok = false;
      }
    }
    ok = ok && tok;
    spec.tandems.push_back(t);
  }
  if (spec.axles.empty() && spec.tandems.empty()) {
    root.Error("axle", "a vehicle needs at least one [[axle]] or [[tandem]]");
    ok = false;
  }

  // Hitches (fifth wheels).
  for (const auto& ht : root.Tables("hitch")) {
    HitchSpec h;
    h.name = ht.String("name");
    if (ht.Has("name")) CheckName(ht, "name", h.name);
    h.front_body = ht.String("front_body");
    h.rear_body = ht.String("rear_body");
    check_body(ht, h.front_body, "front_body");
    check_body(ht, h.rear_body, "rear_body");
    h.position = ht.Quantity("position", dim::kLength);
    h.stiffness = ht.Quantity("stiffness", dim::kStiffness, Check::kPositive);
    h.damping = ht.QuantityOr("damping", dim::kDamping, 0.0, Check::kNonNegative);
    h.static_load = ht.Quantity("static_load", dim::kForce, Check::kPositive);
    if (!Finite({h.position, h.stiffness, h.damping, h.static_load})) ok = false;
    spec.hitches.push_back(h);
  }

  if (!ok) return VehicleModel(spec.name, {}, {}, {});  // errors recorded; Finish() throws
  VehicleModel v = BuildVehicle(spec);
  v.set_vehicle_class(spec.vehicle_class);
  return v;
}

VehicleModel LoadVehicleFile(const std::filesystem::path& path) {
  ConfigDocument doc = ConfigDocument::Load(path);
  std::optional<VehicleModel> v;
  try {
    v.emplace(ReadVehicle(doc.Root()));
  } catch (const InputError& e) {
    doc.Finish();  // file errors first, they are the likely cause
    throw InputError(fmt::format("{}: {}", path.string(), e.what()));
  }
  doc.Finish();
  return std::move(*v);
}

}  // namespace vbi
