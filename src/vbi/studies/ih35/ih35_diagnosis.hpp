// ih35_diagnosis.hpp — `vbi diagnose EXPERIMENT --measured-scales observations.csv --fit R-1
// --validate ,R-4` (issue 7, docs/ih35.md): the diagnosis workflow on scalar wheel-load
// readings instead of time histories.
//
//   1. Localise: the predicted scale readings of every run against the measured replicate means
//      (Appendix C, both wheel paths: 1L 2L 4L 5L 6L 7L, 1R 3R 4R), split by scale, speed,
//      class, axle and roughness, into bias (mean of predicted − measured dynamic component)
//      and scatter (RMS about that mean).
//   2. Candidates: few parameters with physical bounds, every one shared by every run (no tuning
//      per run), as overlay entries (core/overlay.hpp):
//        scale_frame_patch    a patch/settlement of one shape at EVERY scale (both paths):
//                             height h, length L, leading edge d from the platform's leading edge;
//                             a `board` feature added to every profile, i.e. to the pavement;
//        unevenness_5L        one half-sine bump/settlement ahead of scale 5L (ch. 8): h, L, gap;
//        roughness_amplitude  a factor on every measured elevation (R-1's stand-in in every
//                             profile: the boards of R-2..R-4 lie on the same pavement);
//        speed_tyre_stiffness the sweep's tyre-stiffness factors at <= 30 mph and at 60 mph;
//        suspension_friction  Coulomb friction on every axle and tandem of every vehicle file,
//                             slip force = ratio x the element's static wheel load;
//        wheel_nonuniformity  once-per-revolution force amplitude = ratio x static wheel load,
//                             every wheel (rolling radius 20 in, phase 0).
//        scale_heights        one height per scale: its platform proud of / below the pavement;
//        scale_platform       every platform a mass on its load cells: f_p, ζ (ReadScales reads
//                             them through a second-order stage; f_p >= 300 Hz from ch. 5).
//   3. Fit (diagnose/fit.hpp) on the runs of the fit profiles only. Objective "means" (default):
//      one residual per scale × speed group, (mean predicted − mean measured dynamic component)
//      over the group mean's standard error; "cells": one per measured cell (profile × speed ×
//      axle × scale) over the RMS of the measured ones. Naming by criterion.hpp (BIC with N_eff,
//      floor, ΔBIC against none), effects in sequence (the named one added to the base, again).
//   4. Validate on the other profiles' runs, never seen by the fit: Table 10/11, per-scale means
//      vs C.37–C.48, CDFs, before and after (ih35_comparison.hpp), and per cell group the RMS of
//      predicted − measured mean dynamic component.
#pragma once

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "vbi/core/output.hpp"
#include "vbi/core/overlay.hpp"
#include "vbi/diagnose/candidates.hpp"
#include "vbi/diagnose/criterion.hpp"
#include "vbi/diagnose/fit.hpp"
#include "vbi/studies/ih35/ih35_comparison.hpp"
#include "vbi/study/study.hpp"

namespace vbi {

/// One measured scale cell: the replicate mean of one axle's wheel on one scale.
struct ScaleCellKey {
  int roughness = 0, speed_mph = 0, axle = 0;
  std::string scale;
  auto operator<=>(const ScaleCellKey&) const = default;
};
struct ScaleObservation {
  std::string vehicle_class;
  int replicates = 0;
  double mean_pct = 0;  ///< 100 (mean − static)/static, measured static [%]
  double sd_pct = NAN;  ///< sample standard deviation of the replicates [% of static] (NaN: one)
};
/// Appendix C samples (observations.csv, both wheel paths) as replicate means per cell.
std::map<ScaleCellKey, ScaleObservation> ReadScaleObservations(const std::filesystem::path& file);

struct Ih35DiagnoseOptions {
  std::filesystem::path observations;        ///< observations.csv (its folder: the other tables)
  std::vector<int> fit_roughness{1};         ///< R-1
  std::vector<int> validate_roughness{2, 3, 4};
  std::vector<std::string> only_classes;     ///< "I".."V" (empty: all) — the CI's reduced version
  std::vector<int> only_speeds;              ///< mph (empty: all)
  std::vector<std::string> only_candidates;  ///< empty: all
  StudyOverrides overrides;
  NamingOptions naming;
  int threads = 0;
  int max_iterations = 8;
  int max_effects = 2;                       ///< effects named in sequence at most
  /// What the fit and the naming compare: "means" (default) = the systematic part, one residual
  /// per scale × speed group of the fit cells, (mean predicted − mean measured dynamic component)
  /// over the group mean's standard error; "cells" = every cell, over RMS(measured).
  std::string objective = "means";
};

struct Ih35Candidate {
  CandidateEffect effect;
  FitResult fit;
  double nrmse = 0, bic = 0, seconds = 0;
  std::string error;
  /// At its fitted values, on the validation cells at 10/30/60 mph (reported, never fitted):
  /// Table 10 within 10 %, mean dynamic component (left scales) and RMS per cell [%].
  double validation_within10[3] = {NAN, NAN, NAN}, validation_mean[3] = {NAN, NAN, NAN},
         validation_rms[3] = {NAN, NAN, NAN};
};
struct Ih35Round {
  std::vector<Ih35Candidate> candidates;  ///< none first
  NamingDecision decision;
  std::string effect;
};

/// A model evaluated on a set of runs: predictions and the per-cell residuals.
struct ScaleEvaluation {
  std::vector<WheelLoadPrediction> predictions;
  std::map<ScaleCellKey, double> predicted_pct;  ///< predicted mean dynamic component [%]
};

/// A group of cells (by what): bias and scatter of predicted − measured [% points].
struct ScaleGroupStat {
  std::string by, key;
  int n = 0;
  double observed = 0, predicted = 0;  ///< mean dynamic components [%]
  double bias = 0, scatter = 0, rms = 0;
};

struct Ih35Diagnosis {
  std::filesystem::path experiment;
  ModelOverlay base_overlay, updated_overlay;
  std::vector<Ih35Round> rounds;
  std::vector<std::string> effects;      ///< named, in sequence (empty: none)
  std::map<ScaleCellKey, ScaleObservation> observed;
  ScaleEvaluation nominal, fitted;       ///< all runs (fit and validation profiles)
  Ih35Comparison nominal_fit, nominal_validation, fitted_fit, fitted_validation;
  double baseline_nrmse = 0, final_nrmse = 0;  ///< on the fit cells (groups for "means")
  double samples = 0, effective_samples = 0;  ///< residuals of the objective (cells or groups)
  int evaluations = 0, crossings = 0;
  double seconds = 0;
  Ih35DiagnoseOptions options;
};

Ih35Diagnosis DiagnoseIh35(const std::filesystem::path& experiment, const ModelOverlay& base,
                           const Ih35DiagnoseOptions& o);

/// Localisation tables: by scale, speed, class, axle, roughness (and scale × speed), on the cells
/// whose roughness is in `roughness`.
std::vector<ScaleGroupStat> LocaliseScales(const std::map<ScaleCellKey, ScaleObservation>& obs,
                                           const ScaleEvaluation& e,
                                           const std::vector<int>& roughness);
/// RMS of predicted − measured mean dynamic component over the cells of `roughness` [% points].
double ScaleRms(const std::map<ScaleCellKey, ScaleObservation>& obs, const ScaleEvaluation& e,
                const std::vector<int>& roughness, int speed_mph = 0);

/// report.md, diagnosis.json, overlay.toml, table10_validation.csv, cell_rms.csv,
/// localisation.csv and the four comparisons in nominal/{fit,validation}/ and fitted/{…}/.
void WriteIh35Diagnosis(const Ih35Diagnosis& d, OutputDir& out);

}  // namespace vbi
