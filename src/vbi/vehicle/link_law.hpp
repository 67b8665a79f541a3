// link_law.hpp — a nonlinear force law of a suspension link, in parallel with the link's
// linear spring and dashpot (which stay in the vehicle's K and C, so that Newmark's step stays
// exact), as ONE object per law: its keys and reader, its force, its linearisation and state
// update inside Newmark's direct step solve (integrate/link_law_step.cpp), its CVODE
// right-hand side and states (integrate/cvode_crossing.cpp), and its output channels. The
// integrators know only this interface.
//
// Sign convention (as Link): e = D(a) − D(b) is the link's extension from STATIC equilibrium
// (a the frame point, b the axle point; + = rebound, − = jounce); a law force F > 0 pulls the
// two points together (resists extension), entering the vehicle as −Lᵀ F.
//
// The laws (one file each; docs/effects.md):
//   coulomb    (law_coulomb.cpp)    dry friction F ∈ F_c·Sgn(ė)
//   leaf       (law_leaf.cpp)       Fancher's leaf-spring hysteresis
//   bump stop  (law_bump_stop.cpp)  one-sided springs beyond the jounce/rebound clearances
// Adding a law: one law_<name>.cpp defining its class and a LinkLawType, and one line in
// LinkLawTypes() (link_law.cpp). docs/architecture.md, "Adding a force law".
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <span>
#include <string_view>
#include <vector>

#include "vbi/core/key_reference.hpp"

namespace vbi {

class ConfigTable;

/// What a law remembers between the iterations and steps of Newmark's solve.
struct LawMemory {
  int mode = 0;        ///< the law's active-set state (coulomb 0 stick / ±1 slip; stop 0 / ±1)
  double dir = 1;      ///< direction of the current monotone branch (leaf)
  double h_prev = 0;   ///< law force at the end of the previous step [N]
  double e_prev = 0;   ///< extension at the end of the previous step [m]
  double state = 0;    ///< the recorded state (S<link>_slip)
};

/// The law's equation for one step, linear once its mode is chosen.
struct LawStepRow {
  enum class Type {
    kFixed,   ///< F = value (a slipping friction link, a free stop)
    kLinear,  ///< F = slope·e + value (a touching stop, the leaf's Newton linearisation)
    kStick,   ///< ė = 0: the link does not move during the step (F is what that takes)
  };
  Type type = Type::kFixed;
  double value = 0, slope = 0;
};

class LinkLaw {
 public:
  virtual ~LinkLaw() = default;
  /// Name in messages and the vehicle description ("coulomb", "leaf", "bump stop").
  virtual std::string_view name() const = 0;
  /// Output channels: force `S<link>_<channel()>` [N]; a state `S<link>_slip` if has_state().
  virtual std::string_view channel() const = 0;
  virtual bool has_state() const = 0;
  /// True for a friction law (its force is plotted with the spring's in the suspension loops).
  bool friction() const { return channel() == "friction"; }

  // --- Newmark's exact step (integrate/link_law_step.cpp) -------------------------------
  /// The equation of the step for the memory `m`, linearised (where the law is smooth) at
  /// the extension `estar`.
  virtual LawStepRow StepRow(const LawMemory& m, double estar) const = 0;
  /// After a solve with law force F, extension e and rate ė: checks the mode against the
  /// result and updates it, the linearisation point `estar` and m.state. Returns true when
  /// the step must be solved again.
  virtual bool UpdateStep(LawMemory& m, double F, double e, double edot, double& estar) const = 0;

  // --- CVODE (integrate/cvode_crossing.cpp) ---------------------------------------------
  /// Internal ODE states of the law (the leaf's hysteretic force).
  virtual int ode_states() const { return 0; }
  /// Force at extension e and rate ė with the law's states `x` (ode_states() of them); their
  /// rates into `xdot` when non-null; the recorded state into *state. A set-valued law is
  /// regularised over the velocity `v_eps` [m/s].
  virtual double OdeForce(double e, double edot, const double* x, double* xdot, double v_eps,
                          double* state) const = 0;
};

/// One kind of law a suspension corner can have: where its keys are and how to read it.
struct LinkLawType {
  std::string_view table;          ///< the corner's sub-table ("friction", "bump_stop")
  std::string_view table_meaning;  ///< that table's line in docs/reference.md
  std::string_view kind;           ///< the table's `kind` value that selects it; "" = the table is the law
  std::string_view kind_meaning;   ///< after the kind in the `kind` key's line ("" for none)
  std::span<const KeyDoc> keys;    ///< the keys of the table it reads (paths relative to it)
  /// Reads the law from its table; null when a value could not be used (the table recorded
  /// the error).
  std::shared_ptr<const LinkLaw> (*read)(const ConfigTable& table);
};

/// Every law kind, in the order a corner's laws are read (friction before bump stops).
const std::vector<LinkLawType>& LinkLawTypes();

/// Reads the laws of a suspension corner table ([[axle]] or [[tandem]]) from its law tables.
std::vector<std::shared_ptr<const LinkLaw>> ReadCornerLaws(const ConfigTable& corner);

/// The law tables' keys for the key reference, relative to the corner ("friction.kind", ...).
std::vector<KeyDoc> CornerLawKeys(std::deque<std::string>& storage);

// Constructors for programs and tests (the readers use them too).
std::shared_ptr<const LinkLaw> MakeCoulombFriction(double slip_force);
std::shared_ptr<const LinkLaw> MakeLeafFriction(double envelope_half_gap, double rate_length);
std::shared_ptr<const LinkLaw> MakeBumpStop(double jounce_clearance, double rebound_clearance,
                                            double stiffness);

namespace law {
/// Leaf hysteresis force from (h0 at e0) to e along one monotone branch; dh/de in *slope.
/// The branch direction is that of e − e0 (s_hint when e == e0) (law_leaf.cpp).
double LeafForce(double Fc, double beta, double h0, double e0, double e, double s_hint,
                 double* slope = nullptr);
/// Rate of the leaf hysteresis force [N/s] for extension rate edot (the same law in time).
double LeafRate(double Fc, double beta, double h, double edot);
}  // namespace law

}  // namespace vbi
