#include "vbi/vehicle/vehicle_spec.hpp"

#include <cmath>
#include <map>

#include <fmt/format.h>

#include "vbi/core/error.hpp"
#include "vbi/core/units.hpp"

namespace vbi {

double DampingValue::Coefficient(double k, double m) const {
  return is_ratio ? value * 2.0 * std::sqrt(k * m) : value;
}

namespace {

constexpr double g = unit::kGravity;

// An upward force on a sprung body from one of its supports (static).
struct Support {
  double force, x, y;
};

// Per-side walking beam of a tandem: mass, c.g., pitch inertia and pivot.
struct Beam {
  double mass, x_cg, pitch_inertia, pivot;
};

Beam TandemBeam(const TandemSpec& t, int side) {
  const auto& W = side == 0 ? t.static_right : t.static_left;
  const double m2 = t.unsprung_masses[0] / 2, m3 = t.unsprung_masses[1] / 2, mm = t.member_mass;
  const double x2 = t.positions[0], x3 = t.positions[1], xm = 0.5 * (x2 + x3);
  Beam b;
  b.mass = m2 + m3 + mm;
  b.x_cg = (m2 * x2 + m3 * x3 + mm * xm) / b.mass;
  const double len = x3 - x2;
  b.pitch_inertia = m2 * std::pow(x2 - b.x_cg, 2) + m3 * std::pow(x3 - b.x_cg, 2) +
                    mm * (len * len / 12.0 + std::pow(xm - b.x_cg, 2));
  // Pivot where the tyre loads W2, W3 balance the beam: moments about the origin.
  b.pivot = (W[0] * x2 + W[1] * x3 - b.mass * g * b.x_cg) / (W[0] + W[1] - b.mass * g);
  return b;
}

}  // namespace

VehicleModel BuildVehicle(const VehicleSpec& spec) {
  const std::string& vn = spec.name;
  std::map<std::string, int> body_index;
  for (std::size_t i = 0; i < spec.bodies.size(); ++i) body_index[spec.bodies[i].name] = static_cast<int>(i);
  auto body_of = [&](const std::string& name, const std::string& what) {
    auto it = body_index.find(name);
    if (it == body_index.end())
      throw InputError(fmt::format("vehicle {}: {} names no body \"{}\"", vn, what, name));
    return it->second;
  };

  // Supports of every sprung body.
  std::vector<std::vector<Support>> supports(spec.bodies.size());
  for (const auto& a : spec.axles) {
    const int b = body_of(a.body, "axle " + a.name);
    supports[static_cast<std::size_t>(b)].push_back({a.static_right - a.unsprung_mass / 2 * g, a.position, -a.track / 2});
    supports[static_cast<std::size_t>(b)].push_back({a.static_left - a.unsprung_mass / 2 * g, a.position, a.track / 2});
  }
  for (const auto& t : spec.tandems) {
    const int b = body_of(t.body, "tandem " + t.name);
    for (int side = 0; side < 2; ++side) {
      const Beam beam = TandemBeam(t, side);
      const auto& W = side == 0 ? t.static_right : t.static_left;
      if (!(beam.pivot > t.positions[0] && beam.pivot < t.positions[1]))
        throw InputError(fmt::format("vehicle {}: tandem {}: its static loads put the beam pivot at "
                                     "{:.2f} ft, outside its axles", vn, t.name, beam.pivot / unit::kFoot));
      supports[static_cast<std::size_t>(b)].push_back(
          {W[0] + W[1] - beam.mass * g, beam.pivot, side == 0 ? -t.track / 2 : t.track / 2});
    }
  }
  for (const auto& h : spec.hitches) {
    const int f = body_of(h.front_body, "hitch " + h.name), r = body_of(h.rear_body, "hitch " + h.name);
    if (f == r) throw InputError(fmt::format("vehicle {}: hitch {} joins a body to itself", vn, h.name));
    supports[static_cast<std::size_t>(f)].push_back({-h.static_load, h.position, 0.0});
    supports[static_cast<std::size_t>(r)].push_back({h.static_load, h.position, 0.0});
  }

  // Sprung bodies: weight = Σ support forces, c.g. = their centroid.
  std::vector<RigidBody> bodies;
  for (std::size_t i = 0; i < spec.bodies.size(); ++i) {
    const BodySpec& bs = spec.bodies[i];
    double F = 0, Fx = 0, Fy = 0;
    for (const auto& s : supports[i]) {
      F += s.force;
      Fx += s.force * s.x;
      Fy += s.force * s.y;
    }
    if (!(F > 0))
      throw InputError(fmt::format("vehicle {}: body {} carries no weight ({:.0f} lbf): check its "
                                   "axles' static and unsprung loads and its hitch loads", vn, bs.name,
                                   F / unit::kPoundForce));
    RigidBody b;
    b.name = bs.name;
    b.dofs = bs.dofs;
    b.mass = F / g;
    b.x_cg = Fx / F;
    b.y_cg = Fy / F;
    b.roll_inertia = b.mass * bs.roll_radius_of_gyration * bs.roll_radius_of_gyration;
    b.pitch_inertia = b.mass * bs.pitch_radius_of_gyration * bs.pitch_radius_of_gyration;
    bodies.push_back(b);
  }

  std::vector<Link> links;
  std::vector<Tyre> tyres;
  auto add_body = [&](RigidBody b) {
    bodies.push_back(std::move(b));
    return static_cast<int>(bodies.size()) - 1;
  };
  auto add_corner = [&](const std::string& name, int frame, double x, double y, int lower,
                        double lower_x, double lower_y, const CornerSpec& c, double m_corner) {
    Link l;
    l.name = name;
    l.kind = "suspension";
    l.a = {frame, x, y};
    l.b = {lower, lower_x, lower_y};
    l.stiffness = c.suspension_stiffness;
    l.damping = c.suspension_damping.Coefficient(c.suspension_stiffness, m_corner);
    l.laws = c.laws;
    links.push_back(l);
  };
  auto add_tyre = [&](const std::string& name, int body, double x, double y, const CornerSpec& c,
                      double m_wheel, double static_load) {
    Tyre t;
    t.static_load = static_load;  // the file's wheel load
    t.name = name;
    t.path = y < 0 ? "right" : "left";
    t.point = {body, x, y};
    t.stiffness = c.tyre_stiffness * c.tyres_per_side;
    t.damping = c.tyre_damping.Coefficient(t.stiffness, m_wheel);
    t.nonuniformity = c.nonuniformity;
    if (t.path == "left") t.nonuniformity.phase = c.nonuniformity_phase_left;
    tyres.push_back(t);
  };

  for (const auto& a : spec.axles) {
    const int frame = body_index[a.body];
    if (!a.solid) {
      for (int side = 0; side < 2; ++side) {  // 0 right, 1 left
        const std::string s = side == 0 ? "R" : "L";
        const double y = side == 0 ? -a.track / 2 : a.track / 2;
        const double W = side == 0 ? a.static_right : a.static_left;
        RigidBody w;
        w.name = a.name + s;
        w.mass = a.unsprung_mass / 2;
        w.x_cg = a.position;
        w.y_cg = y;
        w.dofs = {BodyDof::kBounce};
        const int wi = add_body(w);
        add_corner(a.name + s, frame, a.position, y, wi, a.position, y, a.corner, W / g - w.mass);
        add_tyre(a.name + s, wi, a.position, y, a.corner, w.mass, W);
      }
    } else {
      RigidBody ax;
      ax.name = a.name;
      ax.mass = a.unsprung_mass;
      ax.x_cg = a.position;
      const double r = a.axle_roll_radius_of_gyration > 0 ? a.axle_roll_radius_of_gyration : a.track / 2;
      ax.roll_inertia = ax.mass * r * r;
      ax.dofs = {BodyDof::kBounce, BodyDof::kRoll};
      const int ai = add_body(ax);
      for (int side = 0; side < 2; ++side) {
        const std::string s = side == 0 ? "R" : "L";
        const double y = side == 0 ? -a.track / 2 : a.track / 2;
        const double W = side == 0 ? a.static_right : a.static_left;
        add_corner(a.name + s, frame, a.position, y, ai, a.position, y, a.corner, W / g - ax.mass / 2);
        add_tyre(a.name + s, ai, a.position, y, a.corner, ax.mass / 2, W);
      }
    }
  }
  for (const auto& t : spec.tandems) {
    const int frame = body_index[t.body];
    for (int side = 0; side < 2; ++side) {
      const std::string s = side == 0 ? "R" : "L";
      const double y = side == 0 ? -t.track / 2 : t.track / 2;
      const auto& W = side == 0 ? t.static_right : t.static_left;
      const Beam beam = TandemBeam(t, side);
      RigidBody b;
      b.name = t.name + s;
      b.mass = beam.mass;
      b.x_cg = beam.x_cg;
      b.y_cg = y;
      b.pitch_inertia = beam.pitch_inertia;
      b.dofs = {BodyDof::kBounce, BodyDof::kPitch};
      const int bi = add_body(b);
      add_corner(t.name + s, frame, beam.pivot, y, bi, beam.pivot, y, t.corner,
                 (W[0] + W[1]) / g - beam.mass);
      for (int k = 0; k < 2; ++k)
        add_tyre(t.axle_names[static_cast<std::size_t>(k)] + s, bi, t.positions[static_cast<std::size_t>(k)], y,
                 t.corner, t.unsprung_masses[static_cast<std::size_t>(k)] / 2, W[static_cast<std::size_t>(k)]);
    }
  }
  for (const auto& h : spec.hitches) {
    Link l;
    l.name = h.name;
    l.kind = "hitch";
    l.a = {body_index[h.front_body], h.position, 0.0};
    l.b = {body_index[h.rear_body], h.position, 0.0};
    l.stiffness = h.stiffness;
    l.damping = h.damping;
    links.push_back(l);
  }
  return VehicleModel(vn, std::move(bodies), std::move(links), std::move(tyres));
}

}  // namespace vbi
