// ih35_study.cpp — the IH-35 study's keys, per-run readings, data check and outputs.
#include "vbi/studies/ih35/ih35_study.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/output.hpp"
#include "vbi/core/output_units.hpp"
#include "vbi/core/units.hpp"

namespace vbi {
namespace {

constexpr KeyDoc kKeys[] = {
    {"scale", "tables", "—", "wheel-load scales (transducers) in the road"},
    {"scale[].name", "string", "required", "scale name"},
    {"scale[].path", "choice", "required", "`\"left\"` or `\"right\"` wheel path"},
    {"scale[].position", "length", "required", "**route station** of the platform's start"},
    {"scale[].platform", "length", "18 in", "platform length along the road"},
    {"scale[].platform_frequency", "frequency", "0 Hz", "platform dynamics: natural frequency f_p of the platform on its load cells (0 = rigid; `docs/ih35.md`)"},
    {"scale[].platform_damping", "dimensionless value", "0", "platform dynamics: damping ratio ζ (with `platform_frequency`)"},
    {"comparison", "table", "—", "compare scale readings with measured wheel loads"},
    {"comparison.kind", "choice", "required", "`\"ih35\"`: report 108-1F Appendix C (`docs/ih35.md`)"},
    {"comparison.data", "file", "required", "folder of the measured tables"},
    {"comparison.axle_offsets", "table", "required", "first axle number of each vehicle class in the C tables"},
    {"comparison.axle_offsets.I", "integer", "required", "class I"},
    {"comparison.axle_offsets.II", "integer", "required", "class II"},
    {"comparison.axle_offsets.III", "integer", "required", "class III"},
    {"comparison.axle_offsets.IV", "integer", "required", "class IV"},
    {"comparison.axle_offsets.V", "integer", "required", "class V"},
    {"comparison.transducer_top", "length", "the platform length", "length of a transducer's top along travel, centred on its platform (the `transducer_proud` candidate of `vbi diagnose --measured-scales` raises it)"},
};

std::string Num(double v) {
  if (!std::isfinite(v)) return "nan";
  return fmt::format("{:.6g}", v);
}

class Ih35Study final : public Study {
 public:
  std::string_view name() const override { return kIh35Study; }

  std::vector<KeyTable> KeyTables() const override {
    return {{"experiment", "Experiment keys of the IH-35 study (`src/vbi/studies/ih35/`)",
             "Wheel-load scales in the road and the comparison of their readings with the measured "
             "wheel loads of report 108-1F, Appendix C (`docs/ih35.md`).",
             kKeys}};
  }

  std::shared_ptr<const StudySettings> Read(const ConfigTable& root, const ExperimentSpec&) const override {
    auto s = std::make_shared<Ih35Settings>();
    for (const auto& t : root.Tables("scale")) {
      ScaleSpec sc;
      sc.name = t.String("name");
      sc.path = t.Choice("path", {"left", "right"});
      sc.position = t.Quantity("position", dim::kLength);
      sc.platform = t.QuantityOr("platform", dim::kLength, sc.platform, Check::kPositive);
      sc.platform_frequency = t.QuantityOr("platform_frequency", dim::kFrequency, 0.0, Check::kNonNegative);
      sc.platform_damping = t.QuantityOr("platform_damping", dim::kNone, 0.0, Check::kNonNegative);
      for (const auto& o : s->scales)
        if (o.name == sc.name) t.Error("name", "two scales with one name");
      s->scales.push_back(sc);
    }
    if (auto ct = root.OptionalTable("comparison")) {
      s->comparison.kind = ct->Choice("kind", {"ih35"});
      s->comparison.data_dir = ct->Path("data");
      if (auto ot = ct->OptionalTable("axle_offsets"))
        for (const std::string cls : {"I", "II", "III", "IV", "V"})
          s->comparison.axle_offsets[cls] = static_cast<int>(ot->Integer(cls));
      else
        ct->Error("axle_offsets", "missing; expected a table { I = 0, II = 2, ... }");
      s->comparison.transducer_top = ct->QuantityOr("transducer_top", dim::kLength, 0.0, Check::kNonNegative);
      if (s->scales.empty()) ct->Error("kind", "a comparison needs [[scale]] entries");
    }
    if (s->scales.empty() && s->comparison.kind.empty()) return nullptr;
    return s;
  }

  void Check(const StudyModel&, const StudySettings& st) const override {
    const auto& s = static_cast<const Ih35Settings&>(st);
    if (s.comparison.kind == "ih35") CheckIh35Data(s.comparison.data_dir);
  }

  std::shared_ptr<const StudyRunResult> ObserveRun(const StudyModel& m, const StudySettings& st,
                                                   const Crossing& c, const TimeHistory& h) const override {
    const auto& s = static_cast<const Ih35Settings&>(st);
    auto r = std::make_shared<ScaleReadings>();
    r->readings = ReadScales(c, h, s.scales, m.experiment.tyre_envelope);
    return r;
  }

  std::vector<double> RouteMarks(const StudySettings& st) const override {
    std::vector<double> x;
    for (const auto& s : static_cast<const Ih35Settings&>(st).scales) x.push_back(s.position + s.platform / 2);
    return x;
  }

  StudyReport Write(const StudyModel& m, const StudySettings& st, const std::vector<RunOutcome>& runs,
                    OutputDir& out) const override {
    const auto& s = static_cast<const Ih35Settings&>(st);
    const OutputUnits u(m.experiment.output_units);
    StudyReport rep;
    if (!s.scales.empty()) {
      std::ofstream os = out.Open("scales.csv");
      const std::string fu = u.Suffix(OutQty::kForce);
      os << fmt::format("run,profile,{0},scale,tyre,samples,mean_{1},min_{1},max_{1},static_{1},"
                        "dynamic_component_pct\n", u.Column("speed", OutQty::kSpeed), fu);
      auto force = [&](double n) { return Num(u.FromSi(OutQty::kForce, n)); };
      for (const auto& r : runs)
        for (const auto& x : ScaleReadingsOf(r))
          os << fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", r.spec.name, r.spec.profile,
                            Num(u.FromSi(OutQty::kSpeed, r.spec.speed)), x.scale, x.tyre, x.samples,
                            force(x.mean), force(x.min), force(x.max), force(x.static_load),
                            Num(100.0 * (x.mean - x.static_load) / x.static_load));
      rep.model_line = fmt::format("- {} wheel-load scales (`scales.csv`).", s.scales.size());
    }
    if (s.comparison.kind == "ih35") {
      std::ostringstream md;
      md << "\n";
      WriteIh35Comparison(CompareIh35(Ih35Predictions(m, runs), s.comparison.data_dir), out, md);
      md << "\n";
      rep.section = md.str();
    }
    return rep;
  }
};

}  // namespace

std::unique_ptr<Study> MakeIh35Study() { return std::make_unique<Ih35Study>(); }

const Ih35Settings* Ih35SettingsOf(const ExperimentSpec& e) {
  return FindStudySettings<Ih35Settings>(e.studies, kIh35Study);
}

const std::vector<ScaleReading>& ScaleReadingsOf(const RunOutcome& r) {
  static const std::vector<ScaleReading> kNone;
  auto it = r.study_results.find(kIh35Study);
  if (it == r.study_results.end()) return kNone;
  return static_cast<const ScaleReadings&>(*it->second).readings;
}

// The scale readings of the runs as predictions of the report's Appendix C cells. Runs name
// their roughness by profile ("R1".."R4"); tyres are "<axle><side>" (e.g. "2L").
std::vector<WheelLoadPrediction> Ih35Predictions(const StudyModel& m,
                                                 const std::vector<RunOutcome>& runs) {
  const ExperimentSpec& e = m.experiment;
  const Ih35Settings* st = Ih35SettingsOf(e);
  if (!st || st->comparison.kind.empty())
    throw InputError(fmt::format("{}: the IH-35 comparison needs [[scale]] tables and a [comparison] table",
                                 e.file.string()));
  std::vector<WheelLoadPrediction> out;
  for (const auto& r : runs) {
    const VehicleModel& v = m.VehicleOf(r.spec);
    auto off = st->comparison.axle_offsets.find(v.vehicle_class());
    if (off == st->comparison.axle_offsets.end())
      throw InputError(fmt::format("{}: run {}: vehicle {} has class \"{}\", which [comparison] "
                                   "axle_offsets does not list", e.file.string(), r.spec.name, v.name(),
                                   v.vehicle_class()));
    const std::string& p = r.spec.profile;
    if (p.size() < 2 || p[0] != 'R' || !std::isdigit(static_cast<unsigned char>(p[1])))
      throw InputError(fmt::format("{}: run {}: profile \"{}\" must be named R1..R4 for the "
                                   "comparison", e.file.string(), r.spec.name, p));
    for (const auto& s : ScaleReadingsOf(r)) {
      WheelLoadPrediction w;
      w.vehicle_class = v.vehicle_class();
      w.roughness = std::stoi(p.substr(1));
      w.speed_mph = std::round(r.spec.speed / unit::kMph * 1000) / 1000;
      w.axle = off->second + std::stoi(s.tyre);
      w.side = s.tyre.substr(s.tyre.size() - 1);
      w.scale = s.scale;
      // (the report's tables are in lb: the comparison's own unit)
      w.min_lbf = s.min / unit::kPoundForce;
      w.max_lbf = s.max / unit::kPoundForce;
      w.mean_lbf = s.mean / unit::kPoundForce;
      w.static_lbf = s.static_load / unit::kPoundForce;
      out.push_back(w);
    }
  }
  return out;
}

}  // namespace vbi
