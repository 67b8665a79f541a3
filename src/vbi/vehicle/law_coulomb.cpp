// law_coulomb.cpp — dry (Coulomb) friction of a suspension link: F ∈ F_c·Sgn(ė), any |F| ≤ F_c
// while the link sticks (ė = 0), F = F_c·sign(ė) while it slips. Set-valued: Newmark solves
// stick/slip exactly with the tyre contact (velocity-level stick, Moreau); CVODE, which needs
// a function, uses F_c·tanh(ė/v_ε) (its error against the exact law is measured in
// tests/verification/friction_test). Keys: [axle.friction] kind = "coulomb", force.
#include <cmath>

#include "vbi/core/config.hpp"
#include "vbi/core/units.hpp"
#include "vbi/vehicle/link_law.hpp"
#include "vbi/vehicle/link_law_types.hpp"

namespace vbi {
namespace {
// A sticking link may carry F_c within a relative 1e-9 (round-off of the solve), a slipping
// one may reverse by 1e-9 m/s before it sticks.
constexpr double kForceRelTol = 1e-9;
constexpr double kVelocityTol = 1e-9;  // [m/s]

class CoulombFriction final : public LinkLaw {
 public:
  explicit CoulombFriction(double Fc) : Fc_(Fc) {}
  std::string_view name() const override { return "coulomb"; }
  std::string_view channel() const override { return "friction"; }
  bool has_state() const override { return true; }  // 0 stick, ±1 slip direction

  LawStepRow StepRow(const LawMemory& m, double) const override {
    if (m.mode == 0) return {LawStepRow::Type::kStick};
    return {LawStepRow::Type::kFixed, m.mode * Fc_};
  }
  bool UpdateStep(LawMemory& m, double F, double, double edot, double&) const override {
    bool changed = false;
    if (m.mode == 0 && std::abs(F) > Fc_ * (1 + kForceRelTol)) {
      m.mode = F > 0 ? 1 : -1;
      changed = true;
    } else if (m.mode != 0 && m.mode * edot < -kVelocityTol) {
      m.mode = 0;
      changed = true;
    }
    m.state = m.mode;
    return changed;
  }
  double OdeForce(double, double edot, const double*, double*, double v_eps, double* state) const override {
    *state = std::abs(edot) < v_eps ? 0.0 : (edot > 0 ? 1.0 : -1.0);
    return Fc_ * std::tanh(edot / v_eps);
  }

 private:
  double Fc_;
};

std::shared_ptr<const LinkLaw> Read(const ConfigTable& t) {
  const double F = t.Quantity("force", dim::kForce, Check::kNonNegative);
  if (!(std::isfinite(F) && F > 0)) return nullptr;  // an error recorded, or no friction
  return MakeCoulombFriction(F);
}

constexpr KeyDoc kKeys[] = {
    {"force", "force", "required", "friction force level per side"},
};
}  // namespace

std::shared_ptr<const LinkLaw> MakeCoulombFriction(double slip_force) {
  return std::make_shared<CoulombFriction>(slip_force);
}

const LinkLawType kCoulombLawType{"friction", "suspension friction (`docs/effects.md`)", "coulomb", "",
                                  kKeys, Read};

}  // namespace vbi
