// ih35_comparison.hpp — predicted against measured wheel loads of the 1969 IH-35 field study
// (report 108-1F, Al-Rashid, Lee & Dawkins 1972: ch. 7 "Validation of the model", Tables 10
// and 11, Figs 59–64; the measurements are Appendix C, Tables C.1–C.48). Independent of the
// solver: it takes one predicted passage per tyre and scale, however it was computed.
//
// The data (experiments/data/i35, see its README):
//   observations.csv                       Tables C.1–C.36: per roughness × replicate × speed ×
//                                          axle, the samples of six left-path scales (1L 2L 4L
//                                          5L 6L 7L) and three right-path ones, in 100 lb
//   dynamic_component_means.csv            Tables C.37–C.48: per roughness × speed × axle ×
//                                          left scale, the mean of the three replicates as a
//                                          dynamic component 100 (dynamic − static)/static
//   summary_table10_11_model_vs_observed.csv  the report's Tables 10 and 11 (DYMOL's values)
//   vehicles.csv                           Appendix A axle spacings: which axles are tandems
//
// Table 10/11 statistic — our reading of ch. 7 (docs/ih35.md gives the text behind each step):
//  * A cell is (roughness R-1..R-4, speed 10/30/60 mph, axle 1..17, left-path scale): 4 × 3 ×
//    17 × 6 = 1224 cells, 408 per speed (the OCR prints "418"; 1224/3 = 408). Only the six
//    left-path scales count ("12 runs × 17 axles × 6 sampling locations = 1,224").
//  * Each cell has one predicted range [min, max]: the predicted force while the tyre is fully
//    on the platform ("The range of predicted dynamic wheel loads was computed for the time
//    increments when the wheel would be supported by a transducer").
//  * Each cell has up to three observations (replicates). Default: the replicate closest to
//    the range is compared ("The difference between the closest observed value to the
//    predicted range was determined"); one difference per cell gives the 1,224. The replicate
//    mean (what C.37–C.48 tabulate, and what ch. 7 says it used for Figs 59–64 "in order to
//    equalize the number of samples") is the alternative, kReplicateMean.
//  * difference d = 0 if the observation is inside [min, max], else its distance to the
//    nearest end, in % of that end (default: "within 10 percent of the predicted range") or, as
//    the alternative kStatic, in % of the measured static wheel load.
//  * Classes, labelled as the report prints them: "0" d = 0 (inside); "5" 0 < d ≤ 5; "10"
//    5 < d ≤ 10; "15" 10 < d ≤ 15; "20" 15 < d ≤ 20; "≥25" d > 20. "Within 10 %" = the first
//    three classes; this reproduces the 92 / 82 / 53 % the text quotes from Table 10.
//  * Table 11 is the same statistic over the tandem axles only (Classes III, IV, V: axles 7–8,
//    11–12, 14–17; 576 cells), found from the axle spacings of vehicles.csv.
// A missing sample (an illegible cell of C.1–C.36) is skipped; every other sample is used as
// printed, whatever its row's `check` says (the README shows the samples themselves are
// consistent; mismatches are in the printed averages).
//
// Units: loads in lbf (the measured 100-lb values are multiplied by 100), speeds in mph,
// differences and dynamic components in percent.
#pragma once

#include <array>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "vbi/core/output.hpp"

namespace vbi {

/// One predicted passage of one tyre over one scale (from a simulation).
struct WheelLoadPrediction {
  std::string vehicle_class;  ///< "I".."V"
  int roughness = 0;          ///< 1..4 (R-1..R-4)
  double speed_mph = 0;       ///< 10, 30, 60 [mph]
  int axle = 0;               ///< 1..17 as numbered in the C tables (Class I axles 1-2, II 3-5,
                              ///< III 6-8, IV 9-12, V 13-17)
  std::string side;           ///< "L" | "R"
  std::string scale;          ///< "1L","2L","4L","5L","6L","7L","1R","3R","4R"
  double min_lbf = 0;         ///< predicted range while the tyre is fully on the platform [lbf]
  double max_lbf = 0;
  double mean_lbf = 0;        ///< predicted transducer reading (average over the platform) [lbf]
  double static_lbf = 0;      ///< the model's static wheel load [lbf]
};

/// Which observation of a cell is compared with its predicted range.
enum class Ih35Observation {
  kClosestReplicate,  ///< the replicate closest to the range (default; ch. 7 "closest observed value")
  kReplicateMean,     ///< the mean of the available replicates
};
/// What the distance of an observation outside the range is expressed in.
enum class Ih35DifferenceBase {
  kRangeEnd,  ///< % of the nearest end of the predicted range (default)
  kStatic,    ///< % of the measured static wheel load
};
struct Ih35Options {
  Ih35Observation observation = Ih35Observation::kClosestReplicate;
  Ih35DifferenceBase base = Ih35DifferenceBase::kRangeEnd;
};
std::string ToString(Ih35Observation o);
std::string ToString(Ih35DifferenceBase b);

/// Number of difference classes of Tables 10 and 11 and their labels as printed.
inline constexpr int kIh35Bins = 6;
inline constexpr std::array<const char*, kIh35Bins> kIh35BinLabels{"0", "5", "10", "15", "20",
                                                                   "≥25"};
/// Upper edges of classes "5" .. "20" [%]; class "0" is d = 0 and "≥25" is d > 20.
inline constexpr std::array<double, kIh35Bins - 2> kIh35BinEdgesPct{5, 10, 15, 20};
/// Class index 0..5 of a difference d ≥ 0 [%] (d = +inf, a range of 0 lbf exceeded, is "≥25").
int Ih35Bin(double difference_pct);

/// One (roughness, speed, axle, left scale) cell: the measurements and, if predicted, the result.
struct Ih35Cell {
  int roughness = 0, speed_mph = 0, axle = 0;
  std::string vehicle_class, scale;    ///< "I".."V"; "1L".."7L"
  bool tandem = false;                 ///< the axle belongs to a tandem (Table 11)
  std::vector<double> samples_lbf;     ///< available replicate samples [lbf] (1..3)
  std::vector<int> replicates;         ///< their replicate numbers (1..3)
  double observed_static_lbf = 0;      ///< measured static wheel load (C tables) [lbf]
  double observed_mean_lbf = 0;        ///< mean of samples_lbf [lbf]
  bool predicted = false;              ///< a prediction exists for this cell
  double min_lbf = 0, max_lbf = 0;     ///< predicted range [lbf]
  double predicted_mean_lbf = 0;       ///< predicted transducer reading [lbf]
  double predicted_static_lbf = 0;     ///< the model's static wheel load [lbf]
  double observed_lbf = 0;             ///< the observation compared (per Ih35Options) [lbf]
  double difference_pct = 0;           ///< d [%] (see the file header)
  int bin = -1;                        ///< class 0..5 of d; -1 if not predicted
};

/// One row of Table 10 or 11: the share of cells in each difference class.
struct Ih35TableRow {
  std::string vehicle_class;  ///< "I".."V", or "I-V" / "III-V" for the classes combined
  int speed_mph = 0;          ///< 10, 30, 60; 0 = all speeds together
  int n = 0;                  ///< predicted cells counted
  std::array<double, kIh35Bins> pct{};  ///< % of n in each class (NaN when n = 0)
  double pct_within_10() const { return pct[0] + pct[1] + pct[2]; }
};

/// One row of the report's Table 10 or 11 (DYMOL against the same observations).
struct Ih35ReportRow {
  std::string vehicle_class;  ///< as in the data file ("I-V", "III-V" for combined)
  int speed_mph = 0;          ///< 0 = "10,30,60"
  std::array<double, kIh35Bins> pct{};
  bool ge25_implied = false;  ///< the "≥25" cell is illegible; 100 − the other five
  double pct_within_10 = 0;   ///< 0 + 5 + 10 classes, as the text quotes them
};

/// A cell's mean dynamic component: predicted vs C.37–C.48.
struct Ih35ScaleMean {
  int roughness = 0, speed_mph = 0, axle = 0;
  std::string vehicle_class, scale;
  bool predicted = false;
  double predicted_pct = 0;      ///< 100 (mean_lbf − static_lbf) / static_lbf, model's static [%]
  double printed_pct = 0;        ///< the C.37–C.48 value [%]; NaN where the OCR lost it
  std::string printed_status;    ///< read | split | unrecoverable (from the data file)
  double recomputed_pct = 0;     ///< the same from the available C.1–C.36 samples [%]
  /// C.37–C.48 value, or the recomputed one where the printed value is lost [%].
  double observed_pct() const;
};

/// One sample of the cumulative distributions of Figs 59–64 (absolute dynamic components).
struct Ih35CdfSample {
  std::string vehicle_class;
  int roughness = 0, speed_mph = 0, axle = 0;
  std::string scale;
  double predicted_abs_pct = 0;  ///< |predicted mean − model static| / model static [%]
  double observed_abs_pct = 0;   ///< |replicate mean − static| / static (C.37–C.48) [%]
};

/// Share within 10 % at each speed under one reading of ch. 7 (sensitivity of the result).
struct Ih35Reading {
  Ih35Options options;
  std::array<double, 3> pct_within_10{};  ///< at 10, 30, 60 mph, all classes [%]
  double pct_within_10_all = 0;           ///< all speeds [%]
};

struct Ih35Comparison {
  Ih35Options options;
  std::vector<Ih35Cell> cells;                 ///< every left-path cell with a measurement
  std::vector<Ih35TableRow> table10, table11;  ///< per class and combined, per speed and all
  std::vector<Ih35ReportRow> report_table10, report_table11;
  std::vector<Ih35ScaleMean> scale_means;      ///< per cell (same order as `cells`)
  std::vector<Ih35CdfSample> cdf;              ///< per predicted cell
  std::vector<Ih35Reading> readings;           ///< the four readings (options first)
  std::vector<int> tandem_axles;               ///< axles counted in Table 11
  int n_predictions = 0;        ///< predictions given
  int n_right_path = 0;         ///< of which right-path (not used by Tables 10/11)
  int n_predicted_cells = 0;    ///< left-path cells with a prediction
  int n_missing_samples = 0;    ///< left-path replicate samples absent from C.1–C.36
};

/// Reads and checks the measured data of `data_dir` (the four files CompareIh35 reads) without
/// comparing: what `vbi check` and `vbi run` do before any run, so that a corrupt file is
/// found before the runs, not after them. Throws InputError as CompareIh35 does.
void CheckIh35Data(const std::filesystem::path& data_dir);

/// Reads the measured data from `data_dir` (observations.csv, dynamic_component_means.csv,
/// summary_table10_11_model_vs_observed.csv, vehicles.csv) and compares `predictions` with it
/// as described in the file header. Malformed data is an InputError naming file, line, column
/// and value (all problems of a file at once); so are inconsistent predictions (unknown class,
/// roughness, speed, axle or scale, a class that does not own the axle, min > max, static ≤ 0,
/// two predictions for one cell). Cells without a prediction are kept but not counted.
Ih35Comparison CompareIh35(const std::vector<WheelLoadPrediction>& predictions,
                           const std::filesystem::path& data_dir, const Ih35Options& options = {});

/// Writes into `out` (not committed):
///   table10.csv          vehicle_class, speed_mph, pct_0, pct_5, pct_10, pct_15, pct_20,
///                        pct_ge25 — one row per class I–V and "I-V", per speed 10/30/60
///   table10_report.csv   ours beside the report's (DYMOL), incl. the all-speeds "I-V" row
///   table11.csv          as table10.csv for the tandem axles, classes III–V and "III-V"
///   table11_report.csv   ours beside the report's Table 11
///   readings.csv         % within 10 at each speed under the four readings of ch. 7
///   cells.csv            every cell: samples, observation used, range, difference, class
///   scale_means.csv      per roughness × speed × axle × left scale: predicted mean dynamic
///                        component vs C.37–C.48
///   cdf_10mph.csv, cdf_30mph.csv, cdf_60mph.csv, cdf_all.csv   cumulative % of cells with
///                        |dynamic component| ≤ x, predicted and observed, all classes and
///                        each class (Figs 59–64 are cdf_all); .gp scripts and .svg figures
/// and to `markdown` a report section: the goal line, our Table 10 and 11 beside the report's,
/// the readings, the dynamic-component means and the figures.
/// `folder` (relative, "" = the top): the sub-folder of `out` the files go into.
void WriteIh35Comparison(const Ih35Comparison& c, OutputDir& out, std::ostream& markdown,
                         const std::string& folder = "");

}  // namespace vbi
