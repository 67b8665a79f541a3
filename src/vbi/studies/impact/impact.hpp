// impact.hpp — `vbi impact`: Monte Carlo of deck impact factors and girder DAFs over random
// ISO 8608 roads and vehicle-parameter scatter, beside the code values (docs/bridge_impact.md).
//
// Each sample s is one road realisation per roughness class (kind = "iso8608", seed from the
// base seed, s and the class; the same road at every speed: common random numbers) and one
// scattered vehicle: every [[axle]]'s suspension_stiffness, suspension_damping and
// tyre_stiffness times an independent factor 1 + cov·z, z standard normal (mt19937_64 seeded
// from the base seed and s; z clipped to ±2.5). A sample is a pure function of (inputs, s), so
// results are identical whatever the number of threads.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "vbi/core/output_units.hpp"

namespace vbi {

/// Size limits, checked before anything runs (every sample's values are held for the
/// quantiles and written to samples.csv): samples per class and speed, and crossings in all
/// (samples x classes x speeds).
inline constexpr int kMaxImpactSamples = 100000;
inline constexpr long long kMaxImpactCrossings = 200000;

struct ImpactOptions {
  std::filesystem::path bridge, vehicle;
  std::vector<std::string> classes = {"A", "B", "C"};  ///< ISO 8608 classes
  std::vector<double> speeds;                         ///< [m/s]; default 30, 50, 70 mph
  std::vector<std::string> speed_texts;               ///< as typed ("60 km/h"), for names
  /// Samples per class and speed. 100: the 95th percentile is then the 95th of 100 values, not
  /// (as with 20: the 19th to 20th) nearly the largest, and its 95 % confidence interval has a
  /// finite upper end (QuantileConfidence needs 0.95^n <= 0.025, n >= 72).
  int samples = 100;
  unsigned long long seed = 1;
  double cov = 0.10;               ///< coefficient of variation of the vehicle parameters [-]
  double approach = 60.0;          ///< rough approach before the deck [m]
  double tyre_envelope = 0.2032;   ///< tyre contact length for enveloping [m] (8 in)
  double time_step = 5e-4;         ///< [s]
  int threads = 0;                 ///< 0 = all cores
  UnitSystem units = UnitSystem::kUS;  ///< of impact.md and the plot (`--units`)
};

/// One Monte Carlo statistic beside one code value.
struct ImpactRow {
  std::string response, location, roughness;
  double speed = 0;        ///< [m/s]
  std::string speed_text;  ///< as typed
  double mean = 0, p95 = 0;
  /// Distribution-free 95 % confidence interval of p95 (QuantileConfidence); NaN at an end the
  /// samples cannot bound (too few of them).
  double p95_low = 0, p95_high = 0;
  /// A moment: "sagging" or "hogging", the sign of its static-crawl peak there; else "".
  std::string sense;
  std::string code;
  double code_value = 0;
  bool exceeds = false;    ///< p95 > code_value
};

struct ImpactResult {
  std::vector<ImpactRow> rows;
  /// Every sample value: response, location, roughness, speed index, sample, impact factor.
  struct Sample {
    std::string response, location, roughness;
    int speed = 0, sample = 0;
    double value = 0;
  };
  std::vector<Sample> samples;
  std::string bridge_name, vehicle_name, experiment_text;
  std::vector<double> span_lengths;  ///< [m]
  /// Per response, its governing location: the largest static-crawl peak (as summary.csv).
  std::map<std::string, std::string> governing;
};

/// One code value and the clause it comes from (docs/bridge_impact.md has the table).
struct ImpactCode {
  std::string name;  ///< clause and, for AASHTO Standard, the loaded length ("L = 50 ft")
  double value = 0;  ///< dynamic allowance (impact factor) [-]
};

/// Loaded length L [ft] of AASHTO Standard Specifications Art. 3.8.2.2 for `response` at a
/// location at station x [m] of a girder on `supports` (stations [m], ascending):
///  - at an interior support: the mean of the two adjacent spans (3.8.2.2(e), negative moment;
///    used for the reaction too), except the shear beside it (location "... left" / "... right"):
///    the span on that side (3.8.2.2(d), the loaded portion from the support to the far one);
///  - at an end support: its span;
///  - inside a span: the span (3.8.2.2(c), (e) positive moment; deflection likewise), except the
///    shear: the distance from the section to the farther support of its span (3.8.2.2(d),
///    "the length of the loaded portion of span from the point under consideration to the far
///    reaction").
double AashtoLoadedLengthFt(const std::string& location, double x, const std::vector<double>& supports,
                            const std::string& response);

/// AASHTO Standard Specifications Art. 3.8.2.1: I = 50/(L + 125) ≤ 0.30, L [ft] (the cap binds
/// for L < 41.67 ft).
double AashtoStandardImpact(double loaded_length_ft);

/// CSA S6-14 cl. 3.8.4.5.3 dynamic load allowance by the number of axles: 0.40 one, 0.30 two,
/// 0.25 three or more.
double CsaS6Allowance(int axles);

/// The code values beside the deck impact factor (peak tyre force on the deck / static − 1):
/// LRFD deck joints 0.75 and all other limit states 0.33, EN 1991-2 4.6.1(6) Δφ_fat − 1 = 0.30,
/// report 108-1F 1.50 and 2.00.
std::vector<ImpactCode> DeckImpactCodes();

/// The code values beside a girder response's impact factor at a location (station x [m]):
/// AASHTO Standard with its loaded length (in ft; in SI outputs the metres beside), LRFD 0.33
/// and fatigue 0.15, CSA S6 for `axles` axles.
std::vector<ImpactCode> GirderImpactCodes(const std::string& response, const std::string& location, double x,
                                          const std::vector<double>& supports, int axles, UnitSystem units);

/// Runs the Monte Carlo. `progress(done, total)` after each sample (serialized). Writes the
/// generated experiment to `experiment_file` (its paths relative to it). Throws InputError
/// for bad options or files.
ImpactResult RunImpact(const ImpactOptions& o, const std::filesystem::path& experiment_file,
                       const std::function<void(int, int)>& progress = {});

/// Empirical quantile (linear between order statistics, Hyndman & Fan type 7).
double Quantile(std::vector<double> v, double p);

/// Distribution-free confidence interval of the p-quantile from the order statistics of `v`
/// (e.g. Conover, Practical Nonparametric Statistics, 3.2): X_(l) <= ξ_p <= X_(u) with
/// l the largest rank with P(B < l) <= α/2 and u the smallest with P(B >= u) <= α/2,
/// B ~ Binomial(n, p), α = 1 − confidence. An end the samples cannot reach (l < 1, u > n) is NaN.
std::pair<double, double> QuantileConfidence(std::vector<double> v, double p, double confidence);

/// impact.md's governing tables: one per response kind (deck impact, deflection, moment
/// sagging, moment hogging, shear, reaction), one row per class and speed: the location whose
/// p95 is the largest of that kind, its mean, p95 and the p95's confidence interval, and every
/// code value beside (a column each, "**exceeded**" where the p95 is above it).
std::string ImpactGoverningMarkdown(const std::vector<ImpactRow>& rows);

/// Writes impact.csv, samples.csv, plots and impact.md into `dir`.
void WriteImpact(const ImpactResult& r, const ImpactOptions& o, const std::filesystem::path& dir);

}  // namespace vbi
