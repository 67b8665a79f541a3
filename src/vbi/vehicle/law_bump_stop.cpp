// law_bump_stop.cpp — bump stops of a suspension link, as one piecewise-linear law: a one-sided
// spring F = k_b·(e − c_r) beyond the rebound clearance c_r, F = k_b·(e + c_j) beyond the
// jounce clearance c_j, 0 between (clearances are free travel from the static ride height).
// Newmark: an active set (free, rebound stop, jounce stop); CVODE: the force as a function.
// Keys: [axle.bump_stop] jounce_clearance, rebound_clearance, stiffness.
#include <cmath>

#include "vbi/core/config.hpp"
#include "vbi/core/units.hpp"
#include "vbi/vehicle/link_law.hpp"
#include "vbi/vehicle/link_law_types.hpp"

namespace vbi {
namespace {

class BumpStop final : public LinkLaw {
 public:
  BumpStop(double cj, double cr, double kb) : cj_(cj), cr_(cr), kb_(kb) {}
  std::string_view name() const override { return "bump stop"; }
  std::string_view channel() const override { return "bumpstop"; }
  bool has_state() const override { return false; }

  // Which stop touches at extension e: +1 rebound, −1 jounce, 0 free.
  int Side(double e) const { return e > cr_ ? 1 : e < -cj_ ? -1 : 0; }
  double Force(double e, int side) const {
    return side > 0 ? kb_ * (e - cr_) : side < 0 ? kb_ * (e + cj_) : 0.0;
  }

  LawStepRow StepRow(const LawMemory& m, double) const override {
    if (m.mode == 0) return {LawStepRow::Type::kFixed, 0.0};
    const double clear = m.mode > 0 ? -cr_ : cj_;
    return {LawStepRow::Type::kLinear, kb_ * clear, kb_};  // F = k_b (e ∓ clearance)
  }
  bool UpdateStep(LawMemory& m, double, double e, double, double&) const override {
    const int side = Side(e);
    const bool changed = side != m.mode;
    m.mode = side;
    m.state = m.mode;
    return changed;
  }
  double OdeForce(double e, double, const double*, double*, double, double* state) const override {
    const int side = Side(e);
    *state = side;
    return Force(e, side);
  }

 private:
  double cj_, cr_, kb_;
};

std::shared_ptr<const LinkLaw> Read(const ConfigTable& t) {
  const double cj = t.Quantity("jounce_clearance", dim::kLength, Check::kNonNegative);
  const double cr = t.Quantity("rebound_clearance", dim::kLength, Check::kNonNegative);
  const double kb = t.Quantity("stiffness", dim::kStiffness, Check::kPositive);
  if (!(std::isfinite(cj) && std::isfinite(cr) && std::isfinite(kb) && kb > 0)) return nullptr;
  return MakeBumpStop(cj, cr, kb);
}

constexpr KeyDoc kKeys[] = {
    {"jounce_clearance", "length", "required", "free travel in compression from static"},
    {"rebound_clearance", "length", "required", "free travel in extension from static"},
    {"stiffness", "stiffness (force/length)", "required", "stop stiffness beyond the clearance"},
};
}  // namespace

std::shared_ptr<const LinkLaw> MakeBumpStop(double jounce_clearance, double rebound_clearance,
                                            double stiffness) {
  return std::make_shared<BumpStop>(jounce_clearance, rebound_clearance, stiffness);
}

const LinkLawType kBumpStopLawType{"bump_stop", "bump stops on the axle–frame displacement", "", "",
                                   kKeys, Read};

}  // namespace vbi
