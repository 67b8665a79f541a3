// modes_output.hpp — natural frequencies and mode shapes of a bridge, for `vbi modes`.
//
// Console: a table whose first column is the natural frequency [Hz], then period [s],
// effective modal mass for uniform vertical motion [% of the girder mass], its running
// sum, the damping ratio [%] and the mode number.
// Files (into the caller's OutputDir; the caller commits it):
//   modes.csv        mode, frequency_hz, period_s, damping_ratio, effective_mass_fraction
//   mode_shapes.csv  station_ft, station_m, mode_1, mode_2, ... — deflection (positive down)
//                    normalized to max |w| = 1 over the samples, ~200 stations including
//                    every support
//   mode_shapes.gp   the gnuplot script (stations in ft or m: `--units`), and mode_shapes.svg
//                    when gnuplot is on PATH
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/core/output.hpp"
#include "vbi/core/output_units.hpp"

namespace vbi {

/// Number of intervals the deck is sampled into for mode_shapes.csv (distributed over the
/// spans by length, at least 4 per span, so every support is a sample).
inline constexpr int kModeShapeIntervals = 200;

/// The modes of a bridge as numbers (what WriteModes writes; the Python module's vbi.modes).
struct ModeTable {
  Eigen::VectorXd frequencies_hz;           ///< natural frequencies [Hz], ascending
  Eigen::VectorXd damping_ratios;           ///< modal damping ratios [-]
  Eigen::VectorXd effective_mass_fraction;  ///< share of the girder mass Σ m L in uniform vertical motion [-]
  std::vector<double> stations;             ///< sample stations [m] (every support among them)
  Eigen::MatrixXd shapes;                   ///< stations × modes: deflection, positive down, max |w| = 1 per mode [-]
  std::string model;                        ///< the FE model ("FE, 30 elements, ...")
  std::string solver;                       ///< the eigen solver used
  double cutoff_hz = 0;                     ///< > 0: all modes below it were asked [Hz]
};

/// The modes of `spec`: the lowest `n_modes` when n_modes > 0, otherwise the spec's own choice
/// (its n_modes, or all below its cutoff). Throws as WriteModes.
ModeTable ComputeModes(const BridgeSpec& spec, int n_modes);

/// Writes the modes of `spec`: the lowest `n_modes` when n_modes > 0, otherwise the spec's
/// own choice (its n_modes, or all below its cutoff). Modes from ModalBridge (Spectra).
/// Throws InputError for a bad spec or too many modes, SolverError if the solve fails.
/// The plot's stations are in `units` (ft or m; mode_shapes.csv has both columns).
void WriteModes(const BridgeSpec& spec, int n_modes, OutputDir& out, std::ostream& console,
                UnitSystem units = UnitSystem::kUS);

}  // namespace vbi
