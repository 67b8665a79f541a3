// bridge_spec.hpp — a bridge data file (kind = "bridge") read into a plain struct.
//
// The bridge is a straight continuous girder: spans in order from the bridge start, each
// with uniform EI and mass per length, pinned (vertical deflection fixed, rotation free) at
// every span end. Stations are measured along the deck from the bridge start [m]. All
// values are SI (m, kg, s, N); the reader converts the units written in the file.
//
// File format (every quantity a string with its unit):
//   schema = 1
//   kind = "bridge"
//   name = "..."
//   form = "fe"                      # or "modal"
//   modes = 10                       # modal form: lowest n (integer) ...
//   cutoff = "60 Hz"                 # ... or all modes below a frequency (not both)
//   girder_load_fraction = "60 %"    # share of each wheel force on the modelled girder
//   [damping]
//   kind = "rayleigh"                # or "modal"
//   ratio = "2 %"
//   frequencies = ["10 Hz", "40 Hz"] # optional, rayleigh only; default f1 and f3
//   [[span]]
//   length = "50 ft"
//   EI = "1.1e7 kip*in^2"
//   mass_per_length = "1500 kg/m"
//   elements = 10
//   [[gauge]]
//   name = "G1"
//   station = "12.5 ft"
//   [gauge.instrument]               # optional: the gauge's own dynamics (absent = ideal)
//   gain = "97 %"                    # G, default 100 %
//   time_constant = "5 ms"           # first-order lag τ, default 0 (no lag)
//   natural_frequency = "40 Hz"      # optional second-order stage f_n ...
//   damping_ratio = "60 %"           # ... and its ζ (both or neither)
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vbi {

class ConfigTable;

/// One span between two pinned supports.
struct SpanSpec {
  double length = 0.0;           ///< span length between supports [m]
  double EI = 0.0;               ///< bending stiffness [N·m²]
  double mass_per_length = 0.0;  ///< mass per length of the girder [kg/m]
  int elements = 0;              ///< number of FE beam elements in this span [-], >= 1
};

/// The dynamics of a deflection gauge as an instrument. Report 108-1F ch. 10: a strain-gaged
/// cantilever beam at ground level pulled by a 0.014 in music wire from the girder's lower
/// flange, calibrated as "two springs connected in series"; the report gives no measured
/// dynamics of the gauges, so every value here is the user's. Reading y of the deflection w:
///   lag only:      τ ẏ + y = G w
///   second order:  ÿ + 2ζω ẏ + ω² y = ω² G w                 (ω = 2π f_n)
///   both:          τ v̇ + v = G w,  ÿ + 2ζω ẏ + ω² y = ω² v  (the lag in series)
/// Filtered by GaugeInstrument (coupling/gauge_instrument.hpp) in the crossing recorder.
struct GaugeInstrumentSpec {
  double gain = 1.0;               ///< G [-], > 0 (static calibration error: 0.97 reads 3 % low)
  double time_constant = 0.0;      ///< τ [s], >= 0; 0 = no first-order lag
  double natural_frequency = 0.0;  ///< f_n [Hz], > 0 when given; 0 = no second-order stage
  double damping_ratio = 0.0;      ///< ζ [-], >= 0, of the second-order stage

  bool has_lag() const { return time_constant > 0.0; }
  bool has_second_order() const { return natural_frequency > 0.0; }
};

/// A measuring point on the deck (deflection/strain gauge), part of the bridge file.
struct GaugeSpec {
  std::string name;      ///< label used in output headers ("G1")
  double station = 0.0;  ///< station from the bridge start [m], 0 <= station <= length
  /// The gauge's dynamics; absent = an ideal gauge (reads the deflection, no reading column).
  std::optional<GaugeInstrumentSpec> instrument;
};

/// A bridge as written in its data file, converted to SI.
struct BridgeSpec {
  std::string name;
  std::vector<SpanSpec> spans;  ///< in order from the bridge start; pinned at every span end
  std::string damping_kind = "rayleigh";  ///< "rayleigh" (C = a0 M + a1 K) or "modal"
  double damping_ratio = 0.0;             ///< ζ [-], 0 <= ζ < 1
  /// The two frequencies [Hz] at which Rayleigh damping equals damping_ratio.
  /// {0, 0} means "not given": the model's 1st and 3rd natural frequencies are used.
  std::array<double, 2> rayleigh_freqs_hz{0.0, 0.0};
  std::string form = "fe";  ///< "fe" (full FE girder) or "modal" (modal reduction)
  int n_modes = 10;         ///< modal form: number of lowest modes kept [-]
  double cutoff_hz = 0.0;   ///< modal form: keep all modes below this [Hz]; 0 = not given
  std::vector<GaugeSpec> gauges;
  /// `[[section]]` name + station: where moment, shear, deflection and acceleration are
  /// recovered (bridge/girder_responses.hpp), besides the default sections and those of
  /// `section_every` (all of them together: ResponseSectionsOf).
  std::vector<std::pair<std::string, double>> sections;
  /// `[sections] defaults`: keep every support and every midspan (A1, M1, P1, …, A2) [-].
  bool default_sections = true;
  /// `[sections] every`: a section S<k> at every k·every from the deck start [m]; 0 = none.
  double section_every = 0.0;
  /// Share of each wheel's force carried by the modelled girder [-], 0 < fraction <= 1.
  /// Applied by the coupling (the Structure itself carries whatever force it is given).
  double girder_load_fraction = 1.0;

  /// Deck length: sum of the span lengths [m].
  double length() const;
  /// Stations of the supports [m]: 0, end of span 1, ..., length() (spans + 1 values).
  std::vector<double> support_stations() const;
  /// Total number of FE elements over all spans.
  int total_elements() const;
};

/// Reads a bridge from the root table of a parsed file. Problems (missing keys, units,
/// physics: positive lengths/EI/mass, elements >= 1, 0 <= ζ < 1, gauges on the deck, gauge
/// instruments: gain > 0, τ >= 0, f_n > 0 with ζ >= 0) are
/// recorded in the document; call ConfigDocument::Finish() afterwards to throw them all,
/// together with unknown keys.
BridgeSpec ReadBridge(const ConfigTable& root);

/// Loads, reads and finishes a bridge file. Throws InputError listing every problem.
BridgeSpec LoadBridgeFile(const std::filesystem::path& path);

/// Parses TOML text as a bridge file (tests, embedded examples); `name` is used in messages.
BridgeSpec ParseBridge(std::string_view text, const std::filesystem::path& name);

/// Checks a spec built in code (not from a file) with the same physical rules as the reader.
/// Throws InputError listing every problem, naming the bridge and the field.
void ValidateBridge(const BridgeSpec& spec);

}  // namespace vbi
