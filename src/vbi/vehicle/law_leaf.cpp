// law_leaf.cpp — leaf-spring interleaf friction after Fancher, Ervin, MacAdam & Winkler (1980,
// UMTRI "Measurement and representation of the mechanical properties of truck leaf springs",
// SAE 800905): the spring force follows an upper envelope while the deflection grows and a
// lower one while it shrinks, approached EXPONENTIALLY in deflection after each reversal,
//     F = F_env + (F_rev − F_env)·exp(−|δ − δ_rev| / β).
// Here the envelopes are parallel to the linear spring k_s (its mean), ±F_c about it, so the
// hysteretic part h = F − k_s·e obeys, for motion in direction s,
//     h(e) = s·F_c + (h₀ − s·F_c)·exp(−|e − e₀| / β),   dh/de = (F_c − s·h)/β,
// exact from any point (h₀, e₀) of a monotone branch (the exponential forgets where the branch
// began). β → 0 is Coulomb friction; F_c → 0 is the linear spring. Newmark: Newton on the exact
// branch from the previous step's (h, e); CVODE: h is a state with ḣ = (F_c ė − h|ė|)/β.
// Keys: [axle.friction] kind = "leaf", force (F_c), rate_length (β).
#include <cmath>

#include "vbi/core/config.hpp"
#include "vbi/core/units.hpp"
#include "vbi/vehicle/link_law.hpp"
#include "vbi/vehicle/link_law_types.hpp"

namespace vbi {

double law::LeafForce(double Fc, double beta, double h0, double e0, double e, double s_hint,
                      double* slope) {
  const double de = e - e0;
  const double s = de > 0 ? 1.0 : de < 0 ? -1.0 : (s_hint >= 0 ? 1.0 : -1.0);
  const double x = std::exp(-std::abs(de) / beta);
  const double h = s * Fc + (h0 - s * Fc) * x;
  if (slope) *slope = (Fc - s * h0) / beta * x;
  return h;
}

double law::LeafRate(double Fc, double beta, double h, double edot) {
  return (Fc * edot - h * std::abs(edot)) / beta;
}

namespace {
// The leaf force is on its branch within 1e-7 of F_c (Newton converges quadratically: the
// second solve of a step is typically there, the 1e-7 F_c left is < 1e-4 lbf).
constexpr double kLeafRelTol = 1e-7;

class LeafFriction final : public LinkLaw {
 public:
  LeafFriction(double Fc, double beta) : Fc_(Fc), beta_(beta) {}
  std::string_view name() const override { return "leaf"; }
  std::string_view channel() const override { return "friction"; }
  bool has_state() const override { return true; }  // ±1 branch direction

  LawStepRow StepRow(const LawMemory& m, double estar) const override {
    double g1 = 0;
    const double g0 = law::LeafForce(Fc_, beta_, m.h_prev, m.e_prev, estar, m.dir, &g1);
    return {LawStepRow::Type::kLinear, g0 - g1 * estar, g1};  // F = g(e*) + g'(e*)(e − e*)
  }
  bool UpdateStep(LawMemory& m, double F, double e, double, double& estar) const override {
    const double de = e - m.e_prev;
    if (de != 0) m.dir = de > 0 ? 1.0 : -1.0;
    const double g = law::LeafForce(Fc_, beta_, m.h_prev, m.e_prev, e, m.dir);
    estar = e;
    m.state = m.dir;
    return std::abs(g - F) > kLeafRelTol * Fc_;
  }
  int ode_states() const override { return 1; }
  double OdeForce(double, double edot, const double* x, double* xdot, double, double* state) const override {
    *state = edot >= 0 ? 1.0 : -1.0;
    if (xdot) xdot[0] = law::LeafRate(Fc_, beta_, x[0], edot);
    return x[0];
  }

 private:
  double Fc_, beta_;
};

std::shared_ptr<const LinkLaw> Read(const ConfigTable& t) {
  const double F = t.Quantity("force", dim::kForce, Check::kNonNegative);
  const double beta = t.Quantity("rate_length", dim::kLength, Check::kPositive);
  if (!(std::isfinite(F) && std::isfinite(beta) && F > 0)) return nullptr;
  return MakeLeafFriction(F, beta);
}

constexpr KeyDoc kKeys[] = {
    {"force", "force", "required", "friction force level per side"},
    {"rate_length", "length", "required for leaf", "leaf: Fancher's exponential approach length β"},
};
}  // namespace

std::shared_ptr<const LinkLaw> MakeLeafFriction(double envelope_half_gap, double rate_length) {
  return std::make_shared<LeafFriction>(envelope_half_gap, rate_length);
}

const LinkLawType kLeafLawType{"friction", "suspension friction (`docs/effects.md`)", "leaf",
                               "(Fancher's hysteresis)", kKeys, Read};

}  // namespace vbi
