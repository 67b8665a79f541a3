// synthetic.hpp — "measured" records made by vbi itself, for blind tests of the diagnosis and
// for the shipped demonstration files (which are labelled synthetic in their `#` header).
// One simulated run (any overlay: the hidden effect; any integrator or step) is sampled at
// another rate on another clock and gets Gaussian noise:
//   t_written = t_sim + clock_offset,  t_sim = t_begin + k / rate (k = 0, 1, …, inside the run),
//   value = simulated (linear interpolation) + noise · RMS(channel) · N(0, 1),
// channels written as <id>[mm] (lengths) or <id>[kN] (forces), time as t_s.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vbi/study/study.hpp"

namespace vbi {

/// The first header line of every synthetic record (after "# "): `vbi synthesize --force`
/// replaces only a file that begins with it (core/output.hpp, OutputFile).
inline constexpr const char* kSyntheticSignature = "SYNTHETIC record, not a measurement: made by vbi synthesize";
inline constexpr double kMaxSyntheticRate = 1e6;   ///< [Hz]: times are written to 1 µs
inline constexpr double kMaxSyntheticClock = 1e6;  ///< [s]: |clock_offset|, |t_begin|, so 1 µs stays distinct
inline constexpr double kMaxSyntheticNoise = 100;  ///< noise / channel RMS

struct SyntheticOptions {
  std::vector<std::string> channels;  ///< channel ids ("G1", "S1", "W1R")
  double noise = 0.03;        ///< noise standard deviation / channel RMS [-]
  double clock_offset = 0;    ///< added to the simulated time [s]
  double rate = 500;          ///< sample rate [Hz]
  double t_begin = 0;         ///< first sample on the simulation's clock [s]
  std::uint64_t seed = 1;
  std::vector<std::string> header;  ///< `#` lines (without the `#`) written first
};

/// A measured gauge channel is what the instrument reads: where the history has a reading
/// column `<g>_reading_in` (the gauge has a [gauge.instrument], coupling/crossing.hpp), its
/// values replace `<g>_defl_in`, so the compare/ channel G<g> is the reading. In place.
void UseGaugeReadings(TimeHistory& h);

/// Checks `o` for run `run` of model `m` before it is simulated, each rule naming its option:
/// finite values within the limits above, channels of the model listed once each, at least 2
/// samples in the run (--rate, --t-begin), and the record's size (estimated) at most the
/// experiment's [solver] max_history_mb (the limit of `vbi run`'s histories). Throws InputError.
void CheckSyntheticOptions(const StudyModel& m, const RunSpec& run, const SyntheticOptions& o);

/// The CSV text of a synthetic record of the simulated run `outcome` of model `m`.
std::string SyntheticCsv(const StudyModel& m, const RunOutcome& outcome, const SyntheticOptions& o);

}  // namespace vbi
