// candidates.hpp — the effects `vbi diagnose` tries, each an element of the effect library
// with few parameters and physical bounds, expressed as overlay entries (the model is never
// rewritten; core/overlay.hpp). Parameters and bounds (docs/diagnose.md, Candidates):
//
//   none                  no parameter: the model as it is.
//   suspension_friction   ratio μ ∈ [0, 0.15] [-]: Coulomb friction F_c = μ·F_s on every
//                         suspension spring, F_s its static load (k times its static
//                         compression). Coulomb, not leaf: one parameter that Newmark's direct
//                         solve treats exactly (stick/slip), and a leaf law with a fixed β is a
//                         Coulomb law smoothed over β; with β free the two parameters trade off
//                         in a single crossing. Leaf friction in data shows as a Coulomb ratio.
//                         Keys: [[axle]] k → axle[k].friction, [[tandem]] j → tandem[j].friction.
//   bridge_damping        ratio ζ ∈ [0.2 %, 10 %] of critical: bridge.damping.ratio.
//   speed_tyre_stiffness  factor f ∈ [0.7, 1.5] on every tyre stiffness of the diagnosed runs
//                         (the tyre stiffness at the run's speed, report ch. 9: 4000 lbf/in at
//                         ≤ 30 mph, 4500 at 60 mph): experiment.run[i].tyre_stiffness_factor.
//   bridge_interaction    no parameter: the runs switched from one-way (or forces-only) to
//                         coupled (experiment.run[i].coupling); tried only if some diagnosed run
//                         is not coupled and the experiment has a bridge.
//   gauge_compliance      gain G ∈ [80 %, 120 %] and first-order lag τ ∈ [0, 20 ms], one pair
//                         common to every gauge (the instrument chain: calibration and time
//                         response): bridge.gauge[g].instrument.gain / .time_constant. Tried
//                         only if some measured channel is a gauge; the measured gauge channel
//                         is then the instrument's reading (synthetic.hpp, UseGaugeReadings).
//   tyre_enveloping       envelope length ℓ ∈ [0, 16 in]: experiment.tyre_envelope (the profile
//                         averaged over the tyre contact length; the model's own value is one of
//                         the scan's starts).
//   tandem_member_mass    connecting-member (walking-beam) mass per side m ∈ [0, 500 kg], common to
//                         every tandem: vehicle:<stem>.tandem[i].member_mass. Only for vehicles
//                         with [[tandem]] tables.
//   wheel_nonuniformity   one per axle k: the radial force variation A cos(s/R + φ) of axle k's
//                         wheels, fitted as its in-phase and quadrature parts a = A cos φ,
//                         b = A sin φ ∈ [−1000, 1000] lbf (the response is linear in a, b; A and
//                         φ follow): vehicle:<stem>.axle[k].nonuniformity.amplitude / .phase,
//                         rolling radius R fixed: the vehicle file's, else 19.5 in (the loaded
//                         radius of a 22.5-in truck tyre). Signature: a tyre-force line at V/(2πR).
//   profile_feature       one per kind (half_sine: a bump; ramp: a settlement, height kept after
//                         it): leading-edge station x [route], height h ∈ [−3, 3] in, length
//                         L ∈ [0.3, 6 m] of one feature appended to every diagnosed run's profile
//                         (experiment.profile[p].feature[N], N = its feature count), path both.
//                         The position search starts where the baseline residual sets in
//                         (CandidateHints::onset_station): a scan of x ∈ onset + [−3, +0.5] m at
//                         h = ±0.5 in, L = 1 m, then the 3-parameter fit.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "vbi/core/overlay.hpp"
#include "vbi/study/study.hpp"

namespace vbi {

struct CandidateParameter {
  std::string name;      ///< "ratio", "factor"
  std::string unit;      ///< display unit: "%", "-"
  double display = 1;    ///< display value of 1 internal unit (100 for %)
  double lower = 0, upper = 1, start = 0;  ///< internal units
};

struct CandidateEffect {
  std::string name;         ///< "suspension_friction", ...
  std::string description;  ///< one line: what the parameters mean
  std::vector<CandidateParameter> parameters;
  /// The overlay entries of the effect at parameters x (internal units).
  std::function<ModelOverlay(const std::vector<double>&)> overlay;
  /// Extra start points (each one full parameter vector) the fit's start is chosen from, besides
  /// `start` and the 1-parameter scan.
  std::vector<std::vector<double>> scan = {};
  /// Why the candidate cannot apply to the data at hand (empty: it applies); it is then listed
  /// (a `--candidates` name stays valid) but not tried, e.g. gauge_compliance without a
  /// measured gauge channel.
  std::string not_applicable = {};
};

/// What the baseline residual says before the candidates are built.
struct CandidateHints {
  double onset_station = NAN;  ///< front-axle station where the baseline residual sets in [m]
  double route_begin = 0;      ///< first station of the route [m]
  double route_end = NAN;      ///< last station of interest (deck end, else route end) [m]
  bool gauge_measured = true;  ///< some measured channel is a gauge (gauge_compliance applies)
};

/// Rolling radius used by wheel_nonuniformity when the vehicle file gives none [m] (19.5 in).
inline constexpr double kDefaultRollingRadius = 19.5 * 0.0254;

/// Static load of each suspension spring of axle k (file order of the axles) [N]: the spring
/// stiffness times its static compression, mean over the axle's springs.
std::vector<double> StaticSpringLoads(const VehicleModel& v);
/// The same with each group's name: the axle of an [[axle]] ("1"), a tandem's name ("23").
std::vector<std::pair<std::string, double>> StaticSpringLoadsByAxle(const VehicleModel& v);

/// The parameters of the leaf form of suspension_friction — the ratio of the envelope to the
/// static load (0-15 %) and Fancher's rate length beta (0.01-1 in) — and its extra start points.
std::vector<CandidateParameter> LeafFrictionParameters();
std::vector<std::vector<double>> LeafFrictionStarts();

/// tyre_enveloping: the experiment's envelope length, 0-16 in, starting at the model's own
/// (experiment.tyre_envelope, set with `origin`).
CandidateEffect TyreEnvelopingCandidate(double own_envelope, const std::string& origin,
                                        std::string description);

/// The candidates for diagnosing runs `run_indices` (indices into m.experiment.runs, each from a
/// [[run]] table) of the loaded model, `none` first.
/// Throws InputError when a name asked for (`--candidates`) is none of `candidates`' (or
/// "none"): a misspelt name is an error listing the names, never a silently dropped candidate.
void CheckCandidateNames(const std::vector<std::string>& asked, const std::vector<CandidateEffect>& candidates);

std::vector<CandidateEffect> StandardCandidates(const StudyModel& m,
                                                const std::vector<int>& run_indices,
                                                const CandidateHints& hints = {});

}  // namespace vbi
