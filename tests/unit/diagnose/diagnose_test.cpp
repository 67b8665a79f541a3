// diagnose_test.cpp — the workflow end to end on the shipped demonstration (Brushy Creek N at
// 30 mph against the synthetic record with hidden leaf friction), its outputs (overlay that
// `vbi run` accepts, diagnosis.json fields), and a malformed measured file leaving no output.
#include "vbi/diagnose/diagnose.hpp"
#include "vbi/diagnose/fit.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vbi/core/error.hpp"
#include "vbi/diagnose/synthetic.hpp"

namespace fs = std::filesystem;

namespace vbi {
namespace {

const fs::path kRoot = VBI_SOURCE_DIR;
const fs::path kExperiment = kRoot / "experiments/brushy_creek_diagnosis.toml";

std::string Slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(Diagnose, ShippedDemonstrationNamesSuspensionFriction) {
  const Diagnosis d = Diagnose(kExperiment, {}, {{"N_30mph", kRoot / "experiments/data/diagnosis/N_30mph.csv"}});
  EXPECT_EQ(d.effect, "suspension_friction");
  EXPECT_LT(d.final_nrmse, 0.5 * d.baseline_nrmse);  // issue 6: the gap shrinks by ≥ 50 %
  EXPECT_GT(d.decision.margin, 10);                   // very strong against the runner-up
  EXPECT_NE(d.evidence.find("low-amplitude tail"), std::string::npos);
  // The axle–frame channels carry the disagreement and shrink most.
  for (const auto& c : d.channels)
    if (c.id == "S1" || c.id == "S2") EXPECT_LT(c.after, 0.3 * c.before) << c.id;
  // The records carry leaf friction 8 % of the static load, β = 0.05 in, and 3 % noise
  // (experiments/data/diagnosis/README.md): the leaf form is named, its parameters found within
  // two standard uncertainties, the NRMSE down to the noise.
  const CandidateOutcome& named = d.candidates[d.decision.named];
  ASSERT_EQ(named.fit.x.size(), 2u);
  EXPECT_NEAR(named.fit.x[0], 0.08, 2 * named.fit.sigma[0]);
  EXPECT_NEAR(named.fit.x[1], 0.05 * 0.0254, 2 * named.fit.sigma[1]);
  EXPECT_LT(d.final_nrmse, 0.035);
  // Every candidate's σ is the documented one (docs/diagnose.md, step 3): σ² = σ_noise² +
  // σ_model², σ_noise from its own residual inflated by κ = N/N_eff of that residual, σ_model =
  // ε/‖J_j‖_rms. The unnamed candidates leave a smooth misfit: κ ≫ 1.
  double largest_kappa = 0;
  for (const auto& c : d.candidates) {
    if (!c.error.empty() || c.fit.x.empty()) continue;
    const double kappa = d.samples / std::max(1.0, c.n_eff);
    const std::vector<double> noise = StandardUncertainty(c.fit.jacobian, c.fit.residual, kappa);
    for (std::size_t j = 0; j < c.fit.x.size(); ++j) {
      double jj = 0;
      for (double v : c.fit.jacobian[j]) jj += v * v;
      const double model = DiagnoseOptions{}.model_form_nrmse / std::sqrt(jj / d.samples);
      EXPECT_NEAR(c.fit.sigma[j], std::hypot(noise[j], model), 1e-9 * c.fit.sigma[j]) << c.effect.description;
    }
    if (&c != &named) largest_kappa = std::max(largest_kappa, kappa);
  }
  std::printf("demonstration: N = %.0f, N_eff = %.0f; largest N/N_eff of another candidate %.1f\n", d.samples,
              d.effective_samples, largest_kappa);
  EXPECT_GT(largest_kappa, 4.0);

  const fs::path out = fs::temp_directory_path() / fmt::format("vbi_diagnose_test_{}", ::getpid());
  {
    OutputDir dir(out, true);
    WriteDiagnosis(d, dir);
    dir.Commit();
  }
  // The overlay names the experiment and `vbi run` (LoadStudy) accepts it unchanged.
  const ModelOverlay o = ReadOverlayFile(out / "overlay.toml");
  EXPECT_EQ(fs::canonical(o.experiment()), fs::canonical(kExperiment));
  const StudyModel m = LoadStudy(o.experiment(), {}, o);
  ASSERT_FALSE(m.VehicleOf(m.experiment.runs[0]).links()[0].laws.empty());
  EXPECT_EQ(m.VehicleOf(m.experiment.runs[0]).links()[0].laws[0]->name(), "leaf");
  // Diagnosed again from its updated model it finds nothing further (both friction forms run
  // over the leaf friction now in the model).
  {
    DiagnoseOptions again;
    again.only = {"suspension_friction", "speed_tyre_stiffness"};
    const Diagnosis d2 = Diagnose(o.experiment(), o, {{"N_30mph", kRoot / "experiments/data/diagnosis/N_30mph.csv"}}, again);
    EXPECT_EQ(d2.effect, "none") << d2.decision.reason;
    EXPECT_NEAR(d2.baseline_nrmse, d.final_nrmse, 1e-6);
    // Every friction form ran (Coulomb, leaf, Coulomb per axle): the Coulomb forms remove the
    // leaf's rate length (overlay unset).
    int friction_forms = 0;
    for (const auto& c : d2.candidates)
      if (c.effect.name == "suspension_friction") {
        ++friction_forms;
        EXPECT_EQ(c.error, "") << c.effect.description;
      }
    EXPECT_EQ(friction_forms, 3);
  }
  const std::string json = Slurp(out / "diagnosis.json");
  for (const char* key : {"\"effect\"", "\"evidence\"", "\"parameters\"", "\"uncertainty\"", "\"unit\"",
                          "\"candidates\"", "\"baseline_nrmse\"", "\"final_nrmse\"", "\"channels\"",
                          "\"updated_model\"", "\"margin_delta_bic\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_TRUE(fs::exists(out / "report.md"));
  fs::remove_all(out);
}

TEST(Diagnose, MalformedMeasuredFileIsLocatedAndLeavesNoOutput) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("vbi_diagnose_bad_{}", ::getpid());
  fs::create_directories(dir);
  const fs::path bad = dir / "bad.csv";
  std::ofstream(bad) << "# synthetic\nt_s,G1[mm],S1[mm]\n0.0,0.1,0.2\n0.1,,0.3\n0.2,0.1,nan\n";
  const fs::path out = dir / "out";
  try {
    OutputDir o(out, false);
    (void)Diagnose(kExperiment, {}, {{"N_30mph", bad}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.csv:4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bad.csv:5"), std::string::npos) << msg;
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_THROW((void)Diagnose(kExperiment, {}, {{"X_99mph", bad}}), InputError);
  fs::remove_all(dir);
}


// A run from a [[sweep]] is diagnosed through an appended [[run]] copy "<run>_diagnosed" that the
// candidates change and the updated overlay keeps.
// A misspelt --candidates name is an error listing the names (issue 16: it was dropped
// silently and the diagnosis named `none`), raised before any candidate is fitted.
TEST(Diagnose, AnUnknownCandidateNameIsAnErrorListingTheNames) {
  DiagnoseOptions o;
  o.only = {"suspension_frictoin"};
  try {
    (void)Diagnose(kExperiment, {}, {{"N_30mph", kRoot / "experiments/data/diagnosis/N_30mph.csv"}}, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("\"suspension_frictoin\" is not a candidate"), std::string::npos) << m;
    EXPECT_NE(m.find("suspension_friction, bridge_damping"), std::string::npos) << m;
  }
}

// The headline NRMSE is normalised over the samples compared (issue 16: the RMS over the whole
// file made 7 s of quiet padding turn 0.924 into 1.32). The demonstration record with 7 s of its
// at-rest first row prepended gives the record's own baseline NRMSE.
TEST(Diagnose, QuietPaddingBeyondTheSimulationLeavesTheNrmse) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("vbi_diagnose_pad_{}", ::getpid());
  fs::create_directories(dir);
  const fs::path src = kRoot / "experiments/data/diagnosis/N_30mph.csv";
  std::istringstream in(Slurp(src));
  std::ostringstream out;
  std::string line, header;
  std::vector<std::string> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') out << line << "\n";
    else if (header.empty()) header = line;
    else rows.push_back(line);
  }
  ASSERT_GE(rows.size(), 2u);
  const double t0 = std::stod(rows[0]), dt = std::stod(rows[1]) - t0;
  const std::string values = rows[0].substr(rows[0].find(','));
  out << header << "\n";
  const int n = static_cast<int>(7.0 / dt);
  for (int i = n; i > 0; --i) out << fmt::format("{:.6f}", t0 - i * dt) << values << "\n";
  for (const auto& r : rows) out << r << "\n";
  const fs::path padded = dir / "N_30mph.csv";
  std::ofstream(padded) << out.str();
  DiagnoseOptions o;
  o.only = {"bridge_damping"};  // (the baseline is what this test is about)
  const Diagnosis plain = Diagnose(kExperiment, {}, {{"N_30mph", src}}, o);
  const Diagnosis pad = Diagnose(kExperiment, {}, {{"N_30mph", padded}}, o);
  fs::remove_all(dir);
  EXPECT_NEAR(pad.baseline_nrmse, plain.baseline_nrmse, 2e-3 * plain.baseline_nrmse);
  EXPECT_NEAR(plain.baseline_nrmse, 0.924, 0.002);
}

TEST(Diagnose, RunFromASweep) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("vbi_diag_sweep_{}", ::getpid());
  fs::create_directories(dir);
  const fs::path exp = dir / "sweep.toml";
  std::ofstream(exp) << fmt::format(R"(schema = 1
kind = "experiment"
name = "sweep_diag"
bridge = "{}"
vehicle = "{}"
tyre_envelope = "8 in"
[route]
approach_length = "50 ft"
[solver]
integrator = "newmark"
time_step = "1 ms"
free_vibration = "2 s"
steps_per_period = 6
[[profile]]
name = "L"
[[profile.feature]]
kind = "board"
path = "both"
position = "60 ft"
length = "24 in"
height = "0.75 in"
[[sweep]]
profiles = ["L"]
speeds = ["30 mph"]
couplings = ["one-way"]
)", (kRoot / "bridges/brushy_creek.toml").generic_string(), (kRoot / "vehicles/brushy_creek_truck.toml").generic_string());
  const StudyModel nominal = LoadStudy(exp);
  ASSERT_EQ(nominal.experiment.runs.size(), 1u);
  const std::string run = nominal.experiment.runs[0].name;
  ModelOverlay hidden;
  hidden.Set("experiment.tyre_envelope", "1 in", "hidden");
  StudyModel m = LoadStudy(exp, {}, hidden);
  const RunOutcome out = RunOne(m, m.experiment.runs[0], true);
  SyntheticOptions so;
  so.channels = {"G1", "S1", "S2"};
  so.noise = 0.02;
  so.rate = 300;
  so.clock_offset = 1.5;
  const fs::path csv = dir / "m.csv";
  std::ofstream(csv) << SyntheticCsv(m, out, so);
  DiagnoseOptions o;
  o.only = {"tyre_enveloping", "speed_tyre_stiffness"};
  const Diagnosis d = Diagnose(exp, {}, {{run, csv}}, o);
  EXPECT_EQ(d.effect, "tyre_enveloping");
  bool copy = false;
  for (const auto& e : d.updated_overlay.entries())
    copy |= e.key == "run[0].name" && e.value.find(run + "_diagnosed") != std::string::npos;
  EXPECT_TRUE(copy);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vbi
