// scale_diagnosis_test.cpp — `vbi diagnose --measured-scales` (studies/ih35/ih35_diagnosis.hpp):
// reading the Appendix C samples, the bias/scatter arithmetic of the localisation, and a reduced
// IH-35 diagnosis (one class, one speed): fitted on R-1 only, the named model must beat the
// nominal one on the held-out roughness conditions R-2..R-4.
#include "vbi/studies/ih35/ih35_diagnosis.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {
namespace fs = std::filesystem;
const fs::path kRoot = VBI_SOURCE_DIR;

fs::path TempFile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

TEST(ScaleDiagnosis, ReadsReplicateMeansOfBothPaths) {
  const fs::path f = TempFile("obs.csv",
      "roughness,replicate,speed_mph,vehicle_class,axle,L_1L,L_2L,L_static,R_1R,R_static,notes\n"
      "1,1,10,I,1,30,33,30,31,31,\"a, quoted\"\n"
      "1,2,10,I,1,33,,30,29,31,\n"
      "1,3,10,I,1,36,30,30,,31,\n");
  const auto obs = ReadScaleObservations(f);
  ASSERT_EQ(obs.size(), 3u);
  const auto& a = obs.at({1, 10, 1, "1L"});
  EXPECT_EQ(a.replicates, 3);
  EXPECT_NEAR(a.mean_pct, 10.0, 1e-9);  // mean 33 against 30
  EXPECT_EQ(obs.at({1, 10, 1, "2L"}).replicates, 2);  // the empty sample is skipped
  EXPECT_NEAR(obs.at({1, 10, 1, "1R"}).mean_pct, 100.0 * (30 - 31) / 31.0, 1e-9);
  EXPECT_EQ(a.vehicle_class, "I");
  EXPECT_NEAR(a.sd_pct, 10.0, 1e-9);  // replicates 30, 33, 36: sd 3 of static 30
  fs::remove(f);
}

TEST(ScaleDiagnosis, MissingColumnIsAnInputError) {
  const fs::path f = TempFile("bad.csv", "roughness,speed_mph\n1,10\n");
  EXPECT_THROW(ReadScaleObservations(f), InputError);
  fs::remove(f);
}

TEST(ScaleDiagnosis, BiasAndScatterAddUpToTheRms) {
  std::map<ScaleCellKey, ScaleObservation> obs;
  ScaleEvaluation e;
  obs[{1, 10, 1, "1L"}] = {"I", 3, 10};
  obs[{1, 10, 2, "1L"}] = {"I", 3, 20};
  obs[{2, 10, 1, "1L"}] = {"I", 3, 50};  // another roughness: not in the group
  e.predicted_pct[{1, 10, 1, "1L"}] = 0;   // −10
  e.predicted_pct[{1, 10, 2, "1L"}] = 16;  // −4
  e.predicted_pct[{2, 10, 1, "1L"}] = 0;
  const auto s = LocaliseScales(obs, e, {1});
  const ScaleGroupStat* all = nullptr;
  for (const auto& g : s)
    if (g.by == "all") all = &g;
  ASSERT_NE(all, nullptr);
  EXPECT_EQ(all->n, 2);
  EXPECT_NEAR(all->bias, -7, 1e-12);
  EXPECT_NEAR(all->scatter, 3, 1e-12);
  EXPECT_NEAR(all->rms, std::sqrt(58.0), 1e-12);
  EXPECT_NEAR(ScaleRms(obs, e, {1}), std::sqrt(58.0), 1e-12);
}

// The reduced diagnosis of the CI: Class I at 30 mph, one candidate, one effect at most, objective
// "cells" (one class at one speed leaves 9 scale x speed groups of 2 axles each, too few for the
// default "means" objective; the full run has 27 groups of 17 axles).
Ih35Diagnosis ReducedDiagnosis(const std::string& candidate, int max_iterations = 8) {
  Ih35DiagnoseOptions o;
  o.objective = "cells";
  o.observations = kRoot / "experiments/data/i35/observations.csv";
  o.only_classes = {"I"};
  o.only_speeds = {30};
  o.only_candidates = {candidate};
  o.max_effects = 1;
  o.max_iterations = max_iterations;
  o.threads = 2;
  return DiagnoseIh35(kRoot / "experiments/i35_pavement.toml", {}, o);
}

// The CI version of issue 7: Class I at 30 mph, the scale-frame patch alone, fitted on R-1; on
// R-2..R-4 (never seen by the fit) the fitted model's cell RMS and mean bias must be smaller.
TEST(ScaleDiagnosis, ReducedIh35FitOnR1BeatsNominalOnHeldOutRoughness) {
  const Ih35Diagnosis d = ReducedDiagnosis("scale_frame_patch", 5);
  ASSERT_EQ(d.effects.size(), 1u);
  EXPECT_EQ(d.effects[0], "scale_frame_patch");
  EXPECT_LT(d.final_nrmse, d.baseline_nrmse);
  const double before = ScaleRms(d.observed, d.nominal, {2, 3, 4}, 30);
  const double after = ScaleRms(d.observed, d.fitted, {2, 3, 4}, 30);
  EXPECT_LT(after, before) << "held-out RMS " << before << " -> " << after;
  // Every prediction of the fit cells came from the fit profile only; the validation cells exist.
  EXPECT_GT(d.fitted_validation.n_predicted_cells, 0);
  EXPECT_LT(d.evaluations, 200);
}

// The report's own explanation (ch. 11): the transducers stood "slightly above the surrounding
// pavement by perhaps 1/8 to 1/4 inch". Fitted on the Class I R-1 readings at 30 mph alone (one
// parameter, the 22-in transducer top of ch. 5), the height must land in that band — the fit
// knows nothing of the text — and, unchanged, lower the RMS on the held-out R-2..R-4 cells.
// (2026-12-16: 0.172 +- 0.029 in; held-out RMS 26.5 -> 23.2 %; 0.135 +- 0.033 in on all classes
// and speeds with the objective "means", docs/ih35.md.)
TEST(ScaleDiagnosis, TransducerHeightFittedOnR1FallsInTheReportsBand) {
  const Ih35Diagnosis d = ReducedDiagnosis("transducer_proud");
  ASSERT_EQ(d.effects.size(), 1u);
  EXPECT_EQ(d.effects[0], "transducer_proud");
  const Ih35Candidate* c = nullptr;
  for (const auto& k : d.rounds.at(0).candidates)
    if (k.effect.name == "transducer_proud") c = &k;
  ASSERT_NE(c, nullptr);
  const double h_in = c->fit.x.at(0) / 0.0254;
  EXPECT_GE(h_in, 0.125);
  EXPECT_LE(h_in, 0.25);
  EXPECT_LT(c->fit.sigma.at(0) / 0.0254, 0.06);  // determined, not a trade-off
  EXPECT_LT(ScaleRms(d.observed, d.fitted, {2, 3, 4}, 30), ScaleRms(d.observed, d.nominal, {2, 3, 4}, 30));
  // Its geometry: one 22-in board per scale, 2 in ahead of the 18-in platform, in every profile.
  int boards = 0;
  for (const auto& e : d.updated_overlay.entries())
    if (e.key.find(".length") != std::string::npos) {
      ++boards;
      EXPECT_EQ(e.value, "0.5588 m");
    }
  EXPECT_EQ(boards, 4 * 9);  // four profiles x nine scales
}

TEST(ScaleDiagnosis, UnknownObjectiveIsAnInputError) {
  Ih35DiagnoseOptions o;
  o.observations = kRoot / "experiments/data/i35/observations.csv";
  o.only_classes = {"I"};
  o.only_speeds = {30};
  o.only_candidates = {"scale_frame_patch"};
  o.objective = "median";
  EXPECT_THROW(DiagnoseIh35(kRoot / "experiments/i35_pavement.toml", {}, o), InputError);
}

}  // namespace
}  // namespace vbi
