// impact.hpp — `vbi impact`: Monte Carlo of deck impact factors and girder DAFs over random
// ISO 8608 roads and vehicle-parameter scatter, beside the code values (docs/impact.md).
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
  int samples = 20;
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

/// Runs the Monte Carlo. `progress(done, total)` after each sample (serialized). Writes the
/// generated experiment to `experiment_file` (its paths relative to it). Throws InputError
/// for bad options or files.
ImpactResult RunImpact(const ImpactOptions& o, const std::filesystem::path& experiment_file,
                       const std::function<void(int, int)>& progress = {});

/// Empirical quantile (linear between order statistics, Hyndman & Fan type 7).
double Quantile(std::vector<double> v, double p);

/// Writes impact.csv, samples.csv, plots and impact.md into `dir`.
void WriteImpact(const ImpactResult& r, const ImpactOptions& o, const std::filesystem::path& dir);

}  // namespace vbi
