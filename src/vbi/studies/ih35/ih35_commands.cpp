// ih35_commands.cpp — the IH-35 study's command line: `vbi diagnose --measured-scales` (the
// diagnosis of the scale readings, ih35_diagnosis.hpp) and its options.
#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "vbi/commandline/option_checks.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/output.hpp"
#include "vbi/studies/ih35/ih35_commands.hpp"
#include "vbi/studies/ih35/ih35_diagnosis.hpp"

namespace vbi {
namespace fs = std::filesystem;
namespace {
using cli::SplitList;

// vbi diagnose --measured-scales: the IH-35 scale readings (ih35_diagnosis.hpp).
int DiagnoseScales(const fs::path& experiment, const ModelOverlay& overlay, const std::string& measured,
                   const std::string& fit, const std::string& validate, const std::string& classes,
                   const std::string& speeds, std::string out_dir, bool force, const StudyOverrides& o,
                   const std::vector<std::string>& only, const std::string& objective) {
  auto roughness = [](const std::string& list, const char* opt) {
    std::vector<int> v;
    for (const auto& x : SplitList(list)) {
      const char c = x.empty() ? '?' : x.back();
      if (c < '1' || c > '4') throw InputError(fmt::format("{} {}: expected profiles R-1..R-4, e.g. R-2,R-3", opt, x));
      v.push_back(c - '0');
    }
    return v;
  };
  Ih35DiagnoseOptions opt;
  opt.observations = measured;
  opt.fit_roughness = roughness(fit, "--fit");
  opt.validate_roughness = roughness(validate, "--validate");
  // Held-out data must be held out: a profile both fitted and validated on would score the fit
  // on its own data (issue 16).
  for (int r : opt.validate_roughness)
    if (std::find(opt.fit_roughness.begin(), opt.fit_roughness.end(), r) != opt.fit_roughness.end())
      throw InputError(fmt::format("--validate R-{}: the profile is also in --fit {}; held-out "
                                   "profiles must not be fitted on (e.g. --fit R-1 --validate R-2,R-3,R-4)", r, fit));
  opt.only_classes = SplitList(classes);
  for (const auto& s : SplitList(speeds)) opt.only_speeds.push_back(std::stoi(s));  // checked: --speeds
  opt.only_candidates = only;
  opt.objective = objective;
  opt.overrides = o;
  if (out_dir.empty()) out_dir = (fs::path("out") / ("diagnose_" + experiment.stem().string())).string();
  OutputDir out(out_dir, force);
  const Ih35Diagnosis d = DiagnoseIh35(experiment, overlay, opt);
  WriteIh35Diagnosis(d, out);
  out.Commit();
  fmt::print("effect: {}\n", d.effects.empty() ? "none" : fmt::format("{}", fmt::join(d.effects, " + ")));
  fmt::print("NRMSE (fit cells) {:.4f} -> {:.4f}; {} evaluations, {} crossings, {:.1f} s; wrote {}\n",
             d.baseline_nrmse, d.final_nrmse, d.evaluations, d.crossings, d.seconds,
             (fs::path(out_dir) / "report.md").string());
  return 0;
}


class Ih35Commands final : public StudyCommands {
 public:
  void Add(CLI::App&, CLI::App& diagnose) override {
    diagnose.add_option("--measured-scales", measured_scales, "IH-35 scale readings (Appendix C observations.csv): diagnose the scale readings")->check(cli::ExistingFile());
    const CLI::Validator roughness = cli::List(CLI::IsMember({"R-1", "R-2", "R-3", "R-4"}), "R-2,R-3");
    diagnose.add_option("--fit", fit_profiles, "with --measured-scales: roughness profiles to fit on (default R-1)")->check(roughness);
    diagnose.add_option("--validate", validate_profiles, "with --measured-scales: held-out profiles (default R-2,R-3,R-4)")->check(roughness);
    diagnose.add_option("--classes", scale_classes, "with --measured-scales: only these vehicle classes (I,II,...)")
        ->check(cli::List(cli::AnyText(), "I,II"));
    diagnose.add_option("--speeds", scale_speeds, "with --measured-scales: only these speeds in mph (10,30,60)")
        ->check(cli::List(cli::Integer(1, 200, "a speed in mph"), "10,30,60"));
    diagnose.add_option("--objective", scale_objective, "with --measured-scales: fit the scale x speed means (means, default) or every cell (cells)")
        ->check(CLI::IsMember({"means", "cells"}));
  }

  std::optional<int> Diagnose(const DiagnoseCommand& a) override {
    if (measured_scales.empty()) return std::nullopt;
    return DiagnoseScales(a.experiment, a.overlay, measured_scales, fit_profiles, validate_profiles, scale_classes,
                          scale_speeds, a.out_dir, a.force, a.overrides, a.candidates, scale_objective);
  }

 private:
  std::string measured_scales, fit_profiles = "R-1", validate_profiles = "R-2,R-3,R-4", scale_classes, scale_speeds;
  std::string scale_objective = "means";
};

}  // namespace

std::unique_ptr<StudyCommands> MakeIh35Commands() { return std::make_unique<Ih35Commands>(); }

}  // namespace vbi
