// ih35_diagnosis.cpp — the diagnosis on the IH-35 scale readings (ih35_diagnosis.hpp).
#include "vbi/studies/ih35/ih35_diagnosis.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include "vbi/core/csv_table.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/json.hpp"
#include "vbi/core/units.hpp"
#include "vbi/observe/gnuplot.hpp"
#include "vbi/diagnose/candidate_fit.hpp"
#include "vbi/studies/ih35/ih35_study.hpp"
#include "vbi/road/profile_spec.hpp"

namespace vbi {
namespace fs = std::filesystem;
namespace {

constexpr double kIn = 0.0254;
const std::vector<std::string> kLeft{"1L", "2L", "4L", "5L", "6L", "7L"};
const std::vector<std::string> kRight{"1R", "3R", "4R"};
// The report's test speeds [mph] (Appendix C: every class at 10, 30 and 60 mph).
const int kSpeeds[3] = {10, 30, 60};

// DYMOL's Table 10 "within 10 %" over all classes (I-V) at `speed`, from the report's table as
// the comparison read it (summary_table10_11_model_vs_observed.csv: 92 / 82 / 53 %).
double DymolWithin10(const Ih35Comparison& c, int speed) {
  for (const Ih35ReportRow& r : c.report_table10)
    if (r.speed_mph == speed && r.vehicle_class == "I-V") return r.pct_within_10;
  return NAN;
}

bool SplitCsvLine(const std::string& line, std::vector<std::string>& out) {
  out.clear();
  std::string f;
  bool q = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (q) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') { f += '"'; ++i; }
      else if (c == '"') q = false;
      else f += c;
    } else if (c == '"') q = true;
    else if (c == ',') { out.push_back(f); f.clear(); }
    else f += c;
  }
  out.push_back(f);
  return !q;
}

bool Contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

int RoughnessOf(const std::string& profile) {
  if (profile.size() >= 2 && profile[0] == 'R' && std::isdigit(static_cast<unsigned char>(profile.back())))
    return profile.back() - '0';
  return 0;
}

std::string Num(double x) { return fmt::format("{:.8g}", x); }

struct Evaluator {
  fs::path experiment;
  StudyOverrides overrides;  // only_runs: the runs evaluated
  int threads = 0;
  int* evaluations = nullptr;
  int* crossings = nullptr;
  ScaleEvaluation operator()(const ModelOverlay& overlay) const {
    StudyModel m = LoadStudy(experiment, overrides, overlay);
    std::vector<RunOutcome> runs = RunStudy(m, threads);
    if (evaluations) ++*evaluations;
    if (crossings) *crossings += static_cast<int>(runs.size());
    ScaleEvaluation e;
    e.predictions = Ih35Predictions(m, runs);
    for (const auto& p : e.predictions)
      e.predicted_pct[{p.roughness, static_cast<int>(std::lround(p.speed_mph)), p.axle, p.scale}] =
          100.0 * (p.mean_lbf - p.static_lbf) / p.static_lbf;
    return e;
  }
};

// Mean static wheel load [N] of each [[axle]] and [[tandem]] of a loaded vehicle file: the
// elements' names from its document (overlay applied), the loads from its VehicleModel's tyres
// (an axle's tyres are <name>R/L, a tandem's <axle>R/L of its two axles).
void ElementLoads(const StudyModel& m, const std::string& file, std::vector<double>& axles,
                  std::vector<double>& tandems) {
  const VehicleModel* v = nullptr;
  for (const auto& [key, model] : m.vehicles)
    if (key.first == file) v = model.get();
  const ConfigDocument* doc = nullptr;
  for (const auto& d : m.documents)
    if (d.kind == "vehicle" && d.doc.path().string() == file) doc = &d.doc;
  VBI_CHECK(v && doc, "vehicle file not loaded: " + file);
  auto load = [&](const std::vector<std::string>& tyres) {
    double s = 0;
    int n = 0;
    for (const auto& t : v->tyres())
      if (std::find(tyres.begin(), tyres.end(), t.name) != tyres.end()) s += t.static_load, ++n;
    return n ? s / n : 0.0;
  };
  const ConfigTable root = doc->Root();
  for (const auto& t : root.Tables("axle")) {
    const std::string n = t.StringOr("name", "");
    axles.push_back(load({n + "R", n + "L"}));
  }
  for (const auto& t : root.Tables("tandem")) {
    std::vector<std::string> names;
    for (const auto& a : t.StringArray("axles")) names.push_back(a + "R"), names.push_back(a + "L");
    tandems.push_back(load(names));
  }
}

// A board appended to every profile at every scale (its wheel path): offset of its leading edge
// from the platform's, length and height [m] of scale k given by dlh(k).
ModelOverlay ScaleBoards(const std::vector<std::size_t>& nfeat, const std::vector<ScaleSpec>& scales,
                         const std::string& origin,
                         const std::function<std::array<double, 3>(std::size_t)>& dlh) {
  ModelOverlay o;
  for (std::size_t p = 0; p < nfeat.size(); ++p)
    for (std::size_t k = 0; k < scales.size(); ++k) {
      const auto [d, l, h] = dlh(k);
      const std::string key = fmt::format("experiment.profile[{}].feature[{}]", p, nfeat[p] + k);
      o.Set(key + ".kind", "\"board\"", origin);
      o.Set(key + ".path", "\"" + scales[k].path + "\"", origin);
      o.Set(key + ".position", Num(scales[k].position + d) + " m", origin);
      o.Set(key + ".length", Num(l) + " m", origin);
      o.Set(key + ".height", Num(h) + " m", origin);
    }
  return o;
}

std::vector<CandidateEffect> ScaleCandidates(const StudyModel& m) {
  std::vector<CandidateEffect> c;
  const std::string origin = "vbi diagnose --measured-scales";
  c.push_back({"none", "the model as it is", {}, [](const std::vector<double>&) { return ModelOverlay{}; }});
  std::vector<std::size_t> nfeat;
  for (const auto& p : m.experiment.profiles) nfeat.push_back(p.features.size());
  const Ih35Settings* st = Ih35SettingsOf(m.experiment);
  if (!st) throw InputError(fmt::format("{}: vbi diagnose --measured-scales needs the experiment's [[scale]] tables",
                                        m.experiment.file.string()));
  const auto scales = st->scales;

  // A patch or settlement of one shape at every scale, on the pavement (every profile).
  c.push_back({"scale_frame_patch",
               "a board-shaped patch (h > 0) or settlement (h < 0) of height h and length L at every "
               "scale, its leading edge d from the platform's leading edge, in every profile",
               {{"height", "in", 1 / kIn, -0.5 * kIn, 0.75 * kIn, 0.1 * kIn},
                {"length", "in", 1 / kIn, 6 * kIn, 48 * kIn, 18 * kIn},
                {"offset", "in", 1 / kIn, -36 * kIn, 12 * kIn, 0.0}},
               [=](const std::vector<double>& x) {
                 return ScaleBoards(nfeat, scales, origin, [&](std::size_t) { return std::array{x[2], x[1], x[0]}; });
               }});
  // The report's own explanation (ch. 11): "the wheel load transducers were standing slightly
  // above the surrounding pavement by perhaps 1/8 to 1/4 inch in the wheel paths" — the flexible
  // pavement rutted ~1/4 in around the rigid, grouted frames. One height h for every transducer;
  // the geometry is not fitted: the transducer's top along travel, centred on its platform
  // ([comparison] transducer_top; the Model 880's is 22 in, ch. 5: 22 x 54 in in plan).
  {
    const double top = st->comparison.transducer_top;
    CandidateEffect e{"transducer_proud",
                      fmt::format("every transducer's {:.0f}-in top ([comparison] transducer_top) standing h above "
                                  "the rutted pavement around it (ch. 11: 'perhaps 1/8 to 1/4 inch'), both paths, "
                                  "every profile", (top > 0 ? top : scales.front().platform) / kIn),
                      {{"height", "in", 1 / kIn, -0.25 * kIn, 0.5 * kIn, 0.125 * kIn}},
                      [=](const std::vector<double>& x) {
                        return ScaleBoards(nfeat, scales, origin, [&](std::size_t k) {
                          const double frame = top > 0 ? top : scales[k].platform;
                          return std::array{-0.5 * (frame - scales[k].platform), frame, x[0]};
                        });
                      }};
    c.push_back(std::move(e));
  }
  // One height per scale: the platform (its own length, at its own station) proud of (h > 0) or
  // below (h < 0) the pavement around it, each scale its own h, the same in every profile and run
  // (the frames were grouted in one by one, ch. 5-6). Starts: flat, and a common height of
  // 0.1 / 0.25 in (proud) and -0.1 in (low).
  {
    std::vector<CandidateParameter> ps;
    for (const auto& sc : scales) ps.push_back({"h_" + sc.name, "in", 1 / kIn, -0.5 * kIn, 0.5 * kIn, 0.0});
    CandidateEffect e{"scale_heights",
                      "each scale's platform (its 18 in) proud of (h > 0) or below (h < 0) the pavement "
                      "by its own height h, in every profile",
                      ps, [=](const std::vector<double>& x) {
                        return ScaleBoards(nfeat, scales, origin,
                                           [&](std::size_t k) { return std::array{0.0, scales[k].platform, x[k]}; });
                      }};
    for (double h : {0.1, 0.25, -0.1}) e.scan.push_back(std::vector<double>(scales.size(), h * kIn));
    c.push_back(std::move(e));
  }
  // Platform dynamics: every platform a mass on its load cells, one natural frequency and damping
  // ratio for all (Model 880, ch. 5: one design). Bounds from ch. 5: the centre plate (18 x 18 x
  // 1 in, 90 lb) on four load cells, each a clamped steel diaphragm 1.000 in across and 0.150 in
  // thick loaded at its centre: k = 16 pi D / r^2 = 3.2e8 N/m per cell, f_p = 0.9 kHz; the lower
  // bound 300 Hz allows the bosses, screws and pads to make it 9 times softer (docs/ih35.md: a
  // free fit goes to 38 Hz, a platform sinking 0.4 in under a wheel).
  {
    CandidateEffect e{"scale_platform",
                      "every scale's platform a mass on its load cells (natural frequency f_p, damping ratio "
                      "zeta); the transducer reads the cells, not the tyre force",
                      {{"frequency", "Hz", 1, 300.0, 2000.0, 900.0}, {"damping", "%", 100, 0.0, 1.0, 0.05}},
                      [=](const std::vector<double>& x) {
                        ModelOverlay o;
                        for (std::size_t k = 0; k < scales.size(); ++k) {
                          const std::string key = fmt::format("experiment.scale[{}]", k);
                          o.Set(key + ".platform_frequency", Num(x[0]) + " Hz", origin);
                          o.Set(key + ".platform_damping", Num(100 * x[1]) + " %", origin);
                        }
                        return o;
                      }};
    e.scan = {{300, 0.02}, {400, 0.02}};
    c.push_back(std::move(e));
  }
  // The unevenness in advance of scale 5L (ch. 8): one half-sine, its end `gap` before 5L.
  const ScaleSpec* s5 = nullptr;
  for (const auto& s : scales)
    if (s.name == "5L") s5 = &s;
  if (s5) {
    const double p5 = s5->position;
    c.push_back({"unevenness_5L",
                 "a half-sine bump (h > 0) or settlement (h < 0) of length L ending `gap` before scale 5L, "
                 "left path, every profile",
                 {{"height", "in", 1 / kIn, -1.0 * kIn, 1.0 * kIn, 0.25 * kIn},
                  {"length", "in", 1 / kIn, 12 * kIn, 120 * kIn, 36 * kIn},
                  {"gap", "in", 1 / kIn, 0.0, 120 * kIn, 12 * kIn}},
                 [=](const std::vector<double>& x) {
                   ModelOverlay o;
                   for (std::size_t p = 0; p < nfeat.size(); ++p) {
                     const std::string key = fmt::format("experiment.profile[{}].feature[{}]", p, nfeat[p]);
                     o.Set(key + ".kind", "\"half_sine\"", origin);
                     o.Set(key + ".path", "\"left\"", origin);
                     o.Set(key + ".position", Num(p5 - x[2] - x[1]) + " m", origin);
                     o.Set(key + ".length", Num(x[1]) + " m", origin);
                     o.Set(key + ".height", Num(x[0]) + " m", origin);
                   }
                   return o;
                 }});
  }
  // Amplitude of the natural profile: every measured feature's elevations times a factor, set
  // in memory as the feature's `scale` (no scaled copy of a file anywhere).
  struct Measured { std::size_t p, f; double scale; };
  std::vector<Measured> measured;
  for (std::size_t p = 0; p < m.experiment.profiles.size(); ++p)
    for (std::size_t f = 0; f < m.experiment.profiles[p].features.size(); ++f) {
      const auto& ft = m.experiment.profiles[p].features[f];
      if (ft.kind == "measured") measured.push_back({p, f, ft.scale});
    }
  if (!measured.empty()) {
    c.push_back({"roughness_amplitude",
                 "every measured profile elevation (R-1's natural profile, under the boards too) times a factor",
                 {{"factor", "-", 1, 0.25, 3.0, 1.0}},
                 [=](const std::vector<double>& x) {
                   ModelOverlay o;
                   for (const auto& mf : measured)
                     o.Set(fmt::format("experiment.profile[{}].feature[{}].scale", mf.p, mf.f),
                           fmt::format("\"{:.8g} %\"", 100 * mf.scale * x[0]), origin);
                   return o;
                 }});
  }
  // Tyre stiffness per speed: the sweep's factors, each times a fitted factor.
  for (std::size_t i = 0; i < m.experiment.sweeps.size(); ++i) {
    const std::vector<double>& base = m.experiment.sweeps[i].tyre_stiffness_factors;
    if (base.empty() || base.size() > 3) continue;
    std::vector<CandidateParameter> ps;
    for (std::size_t k = 0; k < base.size(); ++k)
      ps.push_back({fmt::format("factor_{}", k + 1), "-", 1, 0.75, 1.5, 1.0});
    c.push_back({"speed_tyre_stiffness",
                 "each of the sweep's speed-dependent tyre-stiffness factors (tyre_stiffness_speeds) times a fitted factor",
                 ps, [=](const std::vector<double>& x) {
                   ModelOverlay o;
                   std::string v = "[";
                   for (std::size_t k = 0; k < base.size(); ++k)
                     v += fmt::format("{}\"{:.8g} %\"", k ? ", " : "", 100 * base[k] * x[k]);
                   o.Set(fmt::format("experiment.sweep[{}].tyre_stiffness_factors", i), v + "]", origin);
                   return o;
                 }});
    break;
  }
  // Friction and non-uniformity on every element of every vehicle file.
  struct Elements { std::string stem; std::vector<double> axles, tandems; };
  std::vector<Elements> vehicles;
  std::set<fs::path> seen;
  for (const auto& [key, v] : m.vehicles) {
    if (!seen.insert(key.first).second) continue;
    Elements e{fs::path(key.first).stem().string(), {}, {}};
    ElementLoads(m, key.first, e.axles, e.tandems);
    vehicles.push_back(e);
  }
  // Tyre enveloping: the contact length over which the profile is averaged (ch. 9: "about 4 to
  // 10 inches"; the model's 8 in). It is also the contact length of the scale reading (fully on
  // the 18-in platform), so 0 — the point contact of the original model, with which ch. 7's
  // Table 10 was computed ("originally configured to receive profile elevations on a
  // point-by-point basis", ch. 9) — reads the force over the whole platform.
  c.push_back(TyreEnvelopingCandidate(m.experiment.tyre_envelope, origin,
                                      "tyre envelope length (the profile averaged over the contact length; "
                                      "also the contact length of the scale reading)",
                                      OutputUnits(m.experiment.output_units)));
  // Friction on every element: slip force (Coulomb) or envelope (Fancher's leaf law, approached
  // over the rate length beta) = ratio x the element's static wheel load. Both forms are
  // "suspension_friction" (two forms of one effect are not rivals); the leaf form is the one the
  // report's trucks have (leaf springs on every class, ch. 12) and pays for beta in the BIC.
  auto friction = [=](double ratio, double beta) {
    ModelOverlay o;
    for (const auto& v : vehicles) {
      auto put = [&](const std::string& el, std::size_t k, double load) {
        const std::string key = fmt::format("vehicle:{}.{}[{}].friction", v.stem, el, k);
        o.Set(key + ".kind", beta > 0 ? "\"leaf\"" : "\"coulomb\"", origin);
        o.Set(key + ".force", fmt::format("{:.6g} N", ratio * load), origin);
        if (beta > 0) o.Set(key + ".rate_length", fmt::format("{:.6g} m", beta), origin);
      };
      for (std::size_t k = 0; k < v.axles.size(); ++k) put("axle", k, v.axles[k]);
      for (std::size_t k = 0; k < v.tandems.size(); ++k) put("tandem", k, v.tandems[k]);
    }
    return o;
  };
  c.push_back({"suspension_friction",
               "Coulomb friction on every suspension spring of every axle and tandem of every vehicle, "
               "slip force = ratio x the element's static wheel load",
               {{"ratio", "%", 100, 0.0, 0.15, 0.03}},
               [=](const std::vector<double>& x) { return friction(x[0], 0.0); }});
  std::vector<CandidateParameter> leaf = LeafFrictionParameters(OutputUnits(m.experiment.output_units));
  leaf[0].start = 0.05;  // the IH-35 trucks' leaf springs: a middle start
  c.push_back({"suspension_friction",
               "leaf-spring friction (Fancher) on every axle and tandem of every vehicle: envelope "
               "+-ratio x the element's static wheel load, approached over the rate length",
               leaf, [=](const std::vector<double>& x) { return friction(x[0], x[1]); }, LeafFrictionStarts()});
  c.push_back({"wheel_nonuniformity",
               "once-per-revolution radial force of every wheel, amplitude = ratio x static wheel load "
               "(rolling radius 20 in, phase 0 at the start)",
               {{"ratio", "%", 100, 0.0, 0.10, 0.02}},
               [=](const std::vector<double>& x) {
                 ModelOverlay o;
                 for (const auto& v : vehicles) {
                   auto put = [&](const std::string& el, std::size_t k, double load) {
                     const std::string key = fmt::format("vehicle:{}.{}[{}].nonuniformity", v.stem, el, k);
                     o.Set(key + ".amplitude", fmt::format("{:.6g} N", x[0] * load), origin);
                     o.Set(key + ".rolling_radius", "20 in", origin);
                   };
                   for (std::size_t k = 0; k < v.axles.size(); ++k) put("axle", k, v.axles[k]);
                   for (std::size_t k = 0; k < v.tandems.size(); ++k) put("tandem", k, v.tandems[k]);
                 }
                 return o;
               }});
  return c;
}

// The fit cells: measured cells of the fit roughness that the nominal model predicts.
std::vector<ScaleCellKey> CellsOf(const std::map<ScaleCellKey, ScaleObservation>& obs,
                                  const ScaleEvaluation& e, const std::vector<int>& roughness) {
  std::vector<ScaleCellKey> out;
  for (const auto& [k, o] : obs)
    if (Contains(roughness, k.roughness) && e.predicted_pct.count(k)) out.push_back(k);
  return out;
}

double Mean(const std::vector<double>& v) {
  return v.empty() ? NAN : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

std::string Pct(double x) { return std::isfinite(x) ? fmt::format("{:.0f}", x) : "–"; }
std::string Pct1(double x) { return std::isfinite(x) ? fmt::format("{:+.1f}", x) : "–"; }

double Within10(const Ih35Comparison& c, int speed, const std::string& cls = "I-V") {
  for (const auto& r : c.table10)
    if (r.vehicle_class == cls && r.speed_mph == speed) return r.n ? r.pct_within_10() : NAN;
  return NAN;
}

// Mean measured / predicted dynamic component of the cells of `roughness` at a speed (0 = all).
std::pair<double, double> MeanDynamic(const std::map<ScaleCellKey, ScaleObservation>& obs,
                                      const ScaleEvaluation& e, const std::vector<int>& roughness,
                                      int speed, bool left_only = true) {
  std::vector<double> o, p;
  for (const auto& [k, ob] : obs) {
    if (!Contains(roughness, k.roughness) || (speed && k.speed_mph != speed)) continue;
    if (left_only && k.scale.back() != 'L') continue;
    auto it = e.predicted_pct.find(k);
    if (it == e.predicted_pct.end()) continue;
    o.push_back(ob.mean_pct);
    p.push_back(it->second);
  }
  return {Mean(o), Mean(p)};
}

}  // namespace

std::map<ScaleCellKey, ScaleObservation> ReadScaleObservations(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("--measured-scales {}: cannot open", file.string()));
  std::string line;
  std::vector<std::string> h, f;
  std::map<std::string, int> col;
  int n = 0;
  struct Acc { std::string cls; std::vector<double> samples; };
  std::map<ScaleCellKey, Acc> acc;
  std::map<std::pair<int, char>, std::map<double, int>> static_votes;  // (axle, side) -> value counts
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!SplitCsvLine(line, f))
      throw InputError(fmt::format("{}:{}: unterminated quoted field", file.string(), n));
    if (h.empty()) {
      h = f;
      for (std::size_t i = 0; i < h.size(); ++i) col[h[i]] = static_cast<int>(i);
      for (const char* c : {"roughness", "speed_mph", "vehicle_class", "axle", "L_static", "R_static"})
        if (!col.count(c))
          throw InputError(fmt::format("{}:{}: missing column '{}' (expected the Appendix C "
                                       "observations.csv of shared/data/i35)", file.string(), n, c));
      continue;
    }
    if (f.size() != h.size())
      throw InputError(fmt::format("{}:{}: {} fields, the header has {}", file.string(), n, f.size(), h.size()));
    auto num = [&](const std::string& c) -> double {
      auto it = col.find(c);
      if (it == col.end() || f[it->second].empty()) return NAN;
      double x = 0;  // decimal only (std::stod took "0x26" as 38 and "12abc" as 12)
      if (const std::string bad = ParseCsvNumber(f[it->second], x); !bad.empty())
        throw InputError(fmt::format("{}:{}: {} = \"{}\" {}", file.string(), n, c, CutForMessage(f[it->second]), bad));
      return x;
    };
    const int rough = static_cast<int>(num("roughness")), speed = static_cast<int>(num("speed_mph"));
    const int axle = static_cast<int>(num("axle"));
    const std::string cls = f[col["vehicle_class"]];
    for (char side : {'L', 'R'}) {
      const double st = num(std::string(1, side) + "_static");
      if (std::isfinite(st) && st > 0) ++static_votes[{axle, side}][st];
      for (const auto& s : side == 'L' ? kLeft : kRight) {
        const double v = num(std::string(1, side) + "_" + s);
        if (!std::isfinite(v)) continue;
        auto& a = acc[{rough, speed, axle, s}];
        a.cls = cls;
        a.samples.push_back(v);
      }
    }
  }
  std::map<ScaleCellKey, ScaleObservation> out;
  for (auto& [k, a] : acc) {
    const auto& votes = static_votes[{k.axle, k.scale.back()}];
    if (votes.empty() || a.samples.empty()) continue;
    const double st = std::max_element(votes.begin(), votes.end(), [](auto& x, auto& y) {
                        return x.second < y.second;
                      })->first;
    double sd = NAN;
    if (a.samples.size() > 1) {
      const double mu = Mean(a.samples);
      double ss = 0;
      for (double x : a.samples) ss += (x - mu) * (x - mu);
      sd = 100.0 * std::sqrt(ss / static_cast<double>(a.samples.size() - 1)) / st;
    }
    out[k] = {a.cls, static_cast<int>(a.samples.size()), 100.0 * (Mean(a.samples) - st) / st, sd};
  }
  if (out.empty()) throw InputError(fmt::format("{}: no scale samples read", file.string()));
  return out;
}

double ScaleRms(const std::map<ScaleCellKey, ScaleObservation>& obs, const ScaleEvaluation& e,
                const std::vector<int>& roughness, int speed_mph) {
  double s = 0;
  int n = 0;
  for (const auto& [k, o] : obs) {
    if (!Contains(roughness, k.roughness) || (speed_mph && k.speed_mph != speed_mph)) continue;
    auto it = e.predicted_pct.find(k);
    if (it == e.predicted_pct.end()) continue;
    s += (it->second - o.mean_pct) * (it->second - o.mean_pct);
    ++n;
  }
  return n ? std::sqrt(s / n) : NAN;
}

std::vector<ScaleGroupStat> LocaliseScales(const std::map<ScaleCellKey, ScaleObservation>& obs,
                                           const ScaleEvaluation& e, const std::vector<int>& roughness) {
  std::map<std::pair<std::string, std::string>, std::vector<std::pair<double, double>>> g;
  for (const auto& [k, o] : obs) {
    if (!Contains(roughness, k.roughness)) continue;
    auto it = e.predicted_pct.find(k);
    if (it == e.predicted_pct.end()) continue;
    const std::pair<double, double> v{o.mean_pct, it->second};
    g[{"all", "all"}].push_back(v);
    g[{"scale", k.scale}].push_back(v);
    g[{"speed", fmt::format("{} mph", k.speed_mph)}].push_back(v);
    g[{"class", o.vehicle_class}].push_back(v);
    g[{"axle", fmt::format("{:02d}", k.axle)}].push_back(v);
    g[{"roughness", fmt::format("R-{}", k.roughness)}].push_back(v);
    g[{"scale x speed", fmt::format("{} {:02d} mph", k.scale, k.speed_mph)}].push_back(v);
    g[{"class x speed", fmt::format("{} {:02d} mph", o.vehicle_class, k.speed_mph)}].push_back(v);
  }
  std::vector<ScaleGroupStat> out;
  for (const auto& [key, v] : g) {
    ScaleGroupStat s{key.first, key.second};
    s.n = static_cast<int>(v.size());
    double so = 0, sp = 0, sd = 0, sd2 = 0;
    for (auto [o, p] : v) { so += o; sp += p; sd += p - o; sd2 += (p - o) * (p - o); }
    s.observed = so / s.n;
    s.predicted = sp / s.n;
    s.bias = sd / s.n;
    s.rms = std::sqrt(sd2 / s.n);
    s.scatter = std::sqrt(std::max(0.0, s.rms * s.rms - s.bias * s.bias));
    out.push_back(s);
  }
  return out;
}

Ih35Diagnosis DiagnoseIh35(const fs::path& experiment, const ModelOverlay& base,
                           const Ih35DiagnoseOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Ih35Diagnosis d;
  d.experiment = experiment;
  d.base_overlay = base;
  d.options = o;
  if (o.objective != "cells" && o.objective != "means")
    throw InputError(fmt::format("--objective {}: expected cells or means", o.objective));
  d.observed = ReadScaleObservations(o.observations);
  const fs::path data_dir = o.observations.parent_path().empty() ? fs::path(".") : o.observations.parent_path();

  // Which runs: by profile (R<k>), class and speed.
  StudyModel m0 = LoadStudy(experiment, o.overrides, base);
  std::vector<std::string> fit_runs, all_runs;
  std::set<std::string> classes;
  std::set<int> speeds;
  for (const auto& r : m0.experiment.runs) {
    classes.insert(m0.VehicleOf(r).vehicle_class());
    speeds.insert(static_cast<int>(std::lround(r.speed / unit::kMph)));
  }
  for (const auto& c : o.only_classes)
    if (!classes.count(c))
      throw InputError(fmt::format("--classes {}: no run's vehicle has this class (the classes: {})", c,
                                   fmt::join(classes, ",")));
  for (int v : o.only_speeds)
    if (!speeds.count(v))
      throw InputError(fmt::format("--speeds {}: no run has this speed (the speeds in mph: {})", v,
                                   fmt::join(speeds, ",")));
  for (const auto& r : m0.experiment.runs) {
    const int rough = RoughnessOf(r.profile);
    const int mph = static_cast<int>(std::lround(r.speed / unit::kMph));
    const std::string cls = m0.VehicleOf(r).vehicle_class();
    if (!o.only_classes.empty() && std::find(o.only_classes.begin(), o.only_classes.end(), cls) == o.only_classes.end()) continue;
    if (!o.only_speeds.empty() && !Contains(o.only_speeds, mph)) continue;
    if (Contains(o.fit_roughness, rough)) fit_runs.push_back(r.name), all_runs.push_back(r.name);
    else if (Contains(o.validate_roughness, rough)) all_runs.push_back(r.name);
  }
  if (fit_runs.empty())
    throw InputError(fmt::format("{}: no run on the fit profile(s) (profiles named R1..R4)", experiment.string()));
  Evaluator fit_eval{experiment, o.overrides, o.threads, &d.evaluations, &d.crossings};
  fit_eval.overrides.only_runs = fit_runs;
  Evaluator all_eval = fit_eval;
  all_eval.overrides.only_runs = all_runs;

  d.nominal = all_eval(base);
  const std::vector<ScaleCellKey> cells = CellsOf(d.observed, d.nominal, o.fit_roughness);
  if (cells.empty()) throw InputError("no measured cell of the fit profile(s) is predicted");
  double so2 = 0;
  for (const auto& k : cells) so2 += d.observed.at(k).mean_pct * d.observed.at(k).mean_pct;
  const double scale = std::sqrt(so2 / cells.size());  // RMS of the measured dynamic components
  auto cell_pct = [&](const ScaleEvaluation& e, const ScaleCellKey& k) {
    auto it = e.predicted_pct.find(k);
    return it == e.predicted_pct.end() ? d.observed.at(k).mean_pct : it->second;
  };
  // "means": one residual per scale x speed group of the fit cells, (mean predicted − mean
  // measured) / se, se = the larger of the group mean's standard error from the nominal model's
  // cell residuals (the scatter the stand-in profile cannot place, replicate noise included) and
  // from the replicate scatter alone (sd of each cell's replicates / sqrt(replicates)), at least
  // 0.5 %; divided by the RMS of measured mean / se over the groups (NRMSE 1 = "no dynamic part").
  struct Group { std::vector<std::size_t> cells; double measured = 0, se = 1; };
  std::vector<Group> groups;
  {
    std::map<std::pair<std::string, int>, Group> g;
    for (std::size_t i = 0; i < cells.size(); ++i) g[{cells[i].scale, cells[i].speed_mph}].cells.push_back(i);
    for (auto& [key, gr] : g) {
      const double n = static_cast<double>(gr.cells.size());
      double sm = 0, sr = 0, sr2 = 0, rep = 0;
      for (std::size_t i : gr.cells) {
        const ScaleObservation& ob = d.observed.at(cells[i]);
        const double r = cell_pct(d.nominal, cells[i]) - ob.mean_pct;
        sm += ob.mean_pct, sr += r, sr2 += r * r;
        if (std::isfinite(ob.sd_pct)) rep += ob.sd_pct * ob.sd_pct / ob.replicates;
      }
      gr.measured = sm / n;
      const double var = n > 1 ? std::max(0.0, (sr2 - sr * sr / n) / (n - 1)) : 0.0;
      gr.se = std::max({std::sqrt(var / n), std::sqrt(rep) / n, 0.5});
      groups.push_back(gr);
    }
  }
  double sw2 = 0;
  for (const auto& gr : groups) sw2 += gr.measured * gr.measured / (gr.se * gr.se);
  const double wscale = std::sqrt(sw2 / groups.size());
  auto residual_of = [&](const ScaleEvaluation& e) {
    std::vector<double> r;
    if (o.objective == "cells") {
      r.reserve(cells.size());
      for (const auto& k : cells) r.push_back((cell_pct(e, k) - d.observed.at(k).mean_pct) / scale);
    } else {
      r.reserve(groups.size());
      for (const auto& gr : groups) {
        double sp = 0;
        for (std::size_t i : gr.cells) sp += cell_pct(e, cells[i]);
        r.push_back((sp / gr.cells.size() - gr.measured) / gr.se / wscale);
      }
    }
    return r;
  };
  auto nrmse_of = [&](const std::vector<double>& r) {
    double s = 0;
    for (double x : r) s += x * x;
    return std::sqrt(s / r.size());  // residual normalised by RMS(measured)
  };
  d.samples = static_cast<double>(o.objective == "cells" ? cells.size() : groups.size());
  d.baseline_nrmse = nrmse_of(residual_of(d.nominal));

  ModelOverlay current = base;
  std::set<std::string> used;
  for (int round = 0; round < std::max(1, o.max_effects); ++round) {
    StudyModel m = LoadStudy(experiment, o.overrides, current);
    Ih35Round R;
    std::vector<CandidateEffect> candidates = ScaleCandidates(m);
    if (round == 0) CheckCandidateNames(o.only_candidates, candidates);
    for (auto& eff : candidates) {
      if (used.count(eff.name) || !eff.not_applicable.empty() || !CandidateSelected(o.only_candidates, eff.name))
        continue;
      Ih35Candidate c;
      c.effect = eff;
      const auto tc = std::chrono::steady_clock::now();
      auto eval = [&, eff](const std::vector<double>& x) {
        ModelOverlay ov = current;
        ov.Merge(eff.overlay(x));
        return residual_of(fit_eval(ov));
      };
      try {
        // Start points: a coarse grid over the first parameter (side minima) for candidates of up
        // to 3 parameters, the others at their start, and the candidate's own start vectors.
        int scanned = 0;
        c.fit = FitCandidate(eff, eval, {o.max_iterations, {5, 3, false}}, &scanned);
        c.fit.evaluations += scanned;
        double rss = 0;
        for (double r : c.fit.residual) rss += r * r;
        c.nrmse = nrmse_of(c.fit.residual);
      } catch (const std::exception& e) {
        c.error = e.what();
        c.nrmse = INFINITY;
      }
      c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - tc).count();
      // What the candidate at its fitted values does on the held-out profiles (reported only;
      // the fit and the naming never see it).
      if (c.error.empty()) {
        try {
          ModelOverlay ov = current;
          ov.Merge(eff.overlay(c.fit.x));
          const ScaleEvaluation e = all_eval(ov);
          std::vector<WheelLoadPrediction> p;
          for (const auto& w : e.predictions)
            if (Contains(o.validate_roughness, w.roughness)) p.push_back(w);
          const Ih35Comparison cv = CompareIh35(p, data_dir);
          for (int si = 0; si < 3; ++si) {
            c.validation_within10[si] = Within10(cv, kSpeeds[si]);
            c.validation_mean[si] = MeanDynamic(d.observed, e, o.validate_roughness, kSpeeds[si]).second;
            c.validation_rms[si] = ScaleRms(d.observed, e, o.validate_roughness, kSpeeds[si]);
          }
        } catch (const std::exception&) {
        }
      }
      R.candidates.push_back(std::move(c));
    }
    // Naming: BIC with the effective samples of the best candidate's residual.
    std::vector<CandidateScore> scores;
    int best = 0;
    for (std::size_t i = 0; i < R.candidates.size(); ++i) {
      const auto& c = R.candidates[i];
      double rss = 0;
      for (double r : c.fit.residual) rss += r * r;
      if (!c.error.empty()) rss = INFINITY;
      scores.push_back({c.effect.name, static_cast<int>(c.effect.parameters.size()), rss, c.nrmse, 0});
      if (rss < scores[best].rss) best = static_cast<int>(i);
    }
    const double neff = EffectiveSamples(R.candidates[best].fit.residual);
    if (round == 0) d.effective_samples = neff;
    R.decision = NameEffect(scores, 0, d.samples, neff, o.naming);
    for (std::size_t i = 0; i < R.candidates.size(); ++i) R.candidates[i].bic = scores[i].bic;
    // Inflate the uncertainties for correlated residuals (N/N_eff).
    for (auto& c : R.candidates)
      if (!c.fit.jacobian.empty()) c.fit.sigma = StandardUncertainty(c.fit.jacobian, c.fit.residual, d.samples / neff);
    R.effect = R.candidates[R.decision.named].effect.name;
    const bool named = R.decision.named != 0;
    if (named) {
      const auto& c = R.candidates[R.decision.named];
      current.Merge(c.effect.overlay(c.fit.x));
      used.insert(c.effect.name);
      d.effects.push_back(c.effect.name);
    }
    d.rounds.push_back(std::move(R));
    if (!named) break;
  }
  d.updated_overlay = current;
  d.fitted = d.effects.empty() ? d.nominal : all_eval(current);
  d.final_nrmse = nrmse_of(residual_of(d.fitted));

  auto compare = [&](const ScaleEvaluation& e, const std::vector<int>& rough) {
    std::vector<WheelLoadPrediction> p;
    for (const auto& w : e.predictions)
      if (Contains(rough, w.roughness)) p.push_back(w);
    return CompareIh35(p, data_dir);
  };
  d.nominal_fit = compare(d.nominal, o.fit_roughness);
  d.nominal_validation = compare(d.nominal, o.validate_roughness);
  d.fitted_fit = compare(d.fitted, o.fit_roughness);
  d.fitted_validation = compare(d.fitted, o.validate_roughness);
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

// ---------------------------------------------------------------------------------------------
// Output.

namespace {
// by_scale.csv / .gp / .svg: the mean dynamic component of each scale, measured against the
// nominal and the fitted model, per speed, fit cells (top row) and held-out cells (bottom row) —
// where along the section the model misses and what the named effect changes. Returns the
// report's line (the figure, or why it is missing).
std::string WriteByScale(const Ih35Diagnosis& d, OutputDir& out) {
  const auto& o = d.options;
  std::vector<std::string> scales = kLeft;
  scales.insert(scales.end(), kRight.begin(), kRight.end());
  struct Row { double obs = 0, nom = 0, fit = 0; int n = 0; };
  const std::vector<std::pair<std::string, std::vector<int>>> sets{{"fit", o.fit_roughness},
                                                                   {"validation", o.validate_roughness}};
  std::map<std::tuple<std::string, int, std::string>, Row> rows;
  for (const auto& [which, rough] : sets)
    for (const auto& [k, ob] : d.observed) {
      if (!Contains(rough, k.roughness)) continue;
      auto n = d.nominal.predicted_pct.find(k);
      auto f = d.fitted.predicted_pct.find(k);
      if (n == d.nominal.predicted_pct.end() || f == d.fitted.predicted_pct.end()) continue;
      Row& r = rows[{which, k.speed_mph, k.scale}];
      r.obs += ob.mean_pct, r.nom += n->second, r.fit += f->second, ++r.n;
    }
  std::vector<int> speeds;
  for (int s : kSpeeds)
    for (const auto& [key, r] : rows)
      if (std::get<1>(key) == s && std::find(speeds.begin(), speeds.end(), s) == speeds.end()) speeds.push_back(s);
  {
    std::ofstream f(out.File("by_scale.csv"));
    f << "cells,speed_mph,scale,index,n,measured_pct,nominal_pct,fitted_pct\n";
    for (const auto& [which, rough] : sets)
      for (int s : speeds)
        for (std::size_t i = 0; i < scales.size(); ++i) {
          auto it = rows.find({which, s, scales[i]});
          if (it == rows.end() || !it->second.n) continue;
          const Row& r = it->second;
          f << fmt::format("{},{},{},{},{},{:.2f},{:.2f},{:.2f}\n", which, s, scales[i], i, r.n, r.obs / r.n,
                           r.nom / r.n, r.fit / r.n);
        }
  }
  if (speeds.empty()) return "by_scale.csv: no cells, no figure";
  const std::string effect = d.effects.empty() ? "none named" : fmt::format("{}", fmt::join(d.effects, " + "));
  {
    std::ofstream gp(out.File("by_scale.gp"));
    fmt::print(gp, "# by_scale.gp — written by vbi diagnose --measured-scales; run: gnuplot by_scale.gp\n");
    fmt::print(gp, "set terminal svg size {},{} dynamic enhanced font 'Helvetica,10' background rgb 'white'\n",
               360 * speeds.size(), 720);
    fmt::print(gp, "set output 'by_scale.svg'\nset datafile separator ','\nset grid lc rgb '#dddddd'\n");
    fmt::print(gp, "set key below horizontal\nset xrange [-0.5:{}]\nset ylabel 'mean dynamic component [% of static]'\n",
               scales.size() - 0.5);
    std::string tics;
    for (std::size_t i = 0; i < scales.size(); ++i) tics += fmt::format("{}'{}' {}", i ? ", " : "", scales[i], i);
    fmt::print(gp, "set xtics ({})\nset xlabel 'scale (left path 1L-7L, right 1R-4R)'\n", tics);
    fmt::print(gp, "set multiplot layout 2,{} title \"{}\"\n", speeds.size(),
               GnuplotText("IH-35 scale readings: measured vs model, mean over the axles (fitted: " + effect + ")"));
    for (const auto& [which, rough] : sets)
      for (int s : speeds) {
        fmt::print(gp, "set title \"{}\"\n",
                   GnuplotText(fmt::format("{} mph, {} cells (R-{})", s, which == "fit" ? "fit" : "held-out",
                                           fmt::join(rough, ", R-"))));
        // The left and the right path as separate lines (7L and 1R are not neighbours).
        std::string plot;
        const std::array<std::array<const char*, 4>, 3> series{{{"6", "pt 7 lw 2", "#b03a2e", "measured"},
                                                                {"7", "pt 6 lw 1 dt 2", "#7f7f7f", "nominal"},
                                                                {"8", "pt 5 lw 2", "#1f5fa8", "fitted"}}};
        for (const auto& [col, style, colour, title] : series)
          for (const char path : {'L', 'R'})
            plot += fmt::format("{}'by_scale.csv' skip 1 using (strcol(1) eq '{}' && $2 == {} && strcol(3)[2:2] eq '{}' "
                                "? $4 : NaN):{} with linespoints {} lc rgb '{}' {}",
                                plot.empty() ? "plot " : ", ", which, s, path, col, style, colour,
                                path == 'L' ? fmt::format("title '{}'", title) : std::string("notitle"));
        fmt::print(gp, "{}\n", plot);
      }
    fmt::print(gp, "unset multiplot\n");
  }
  const std::string failure = RunGnuplot(out.staging(), "by_scale.gp");
  return failure.empty() ? "![by_scale.svg](by_scale.svg)"
                         : fmt::format("by_scale.svg skipped: {} (by_scale.gp is written)", failure);
}
}  // namespace

void WriteIh35Diagnosis(const Ih35Diagnosis& d, OutputDir& out) {
  const auto& o = d.options;
  // The comparisons, each into its own sub-folder of the output.
  auto sub = [&](const Ih35Comparison& c, const std::string& name) {
    std::stringstream md;
    WriteIh35Comparison(c, out, md, name);
    return md.str();
  };
  const std::string md_nf = sub(d.nominal_fit, "nominal/fit");
  const std::string md_nv = sub(d.nominal_validation, "nominal/validation");
  const std::string md_ff = sub(d.fitted_fit, "fitted/fit");
  const std::string md_fv = sub(d.fitted_validation, "fitted/validation");

  // The overlay (every change in memory: no file of its own).
  ModelOverlay ov;
  ov.set_experiment(d.updated_overlay.experiment().empty() ? fs::absolute(d.experiment) : d.updated_overlay.experiment());
  ov.set_description("vbi diagnose --measured-scales: the named effect(s) " +
                     (d.effects.empty() ? std::string("none") : fmt::format("{}", fmt::join(d.effects, " + "))));
  for (const auto& e : d.updated_overlay.entries()) {
    if (e.unset)
      ov.Unset(e.FullKey(), e.origin);
    else
      ov.Set(e.FullKey(), e.value, e.origin);
  }
  {
    // experiment relative to the output folder's target
    std::ofstream f(out.File("overlay.toml"));
    f << OverlayFileText(ov, out.target());
  }

  // table10_validation.csv
  {
    std::ofstream f(out.File("table10_validation.csv"));
    f << "vehicle_class,speed_mph,pct_0,pct_5,pct_10,pct_15,pct_20,pct_ge25,model\n";
    for (const auto& [name, c] : {std::pair{"nominal", &d.nominal_validation}, std::pair{"fitted", &d.fitted_validation}})
      for (const auto& r : c->table10) {
        if (!r.n) continue;
        f << r.vehicle_class << "," << r.speed_mph;
        for (double p : r.pct) f << "," << fmt::format("{:.1f}", p);
        f << "," << name << "\n";
      }
  }
  // cell_rms.csv: per class and speed, RMS of predicted − measured mean dynamic component.
  const std::vector<std::string> classes{"I", "II", "III", "IV", "V", "I-V"};
  auto rms_cls = [&](const ScaleEvaluation& e, const std::vector<int>& rough, const std::string& cls, int speed) {
    double s = 0;
    int n = 0;
    for (const auto& [k, ob] : d.observed) {
      if (!Contains(rough, k.roughness) || k.speed_mph != speed || k.scale.back() != 'L') continue;
      if (cls != "I-V" && ob.vehicle_class != cls) continue;
      auto it = e.predicted_pct.find(k);
      if (it == e.predicted_pct.end()) continue;
      s += (it->second - ob.mean_pct) * (it->second - ob.mean_pct);
      ++n;
    }
    return std::pair{n, n ? std::sqrt(s / n) : NAN};
  };
  {
    std::ofstream f(out.File("cell_rms.csv"));
    f << "cells,vehicle_class,speed_mph,n,rms_nominal_pct,rms_fitted_pct\n";
    for (const auto& [which, rough] : {std::pair{"fit", o.fit_roughness}, std::pair{"validation", o.validate_roughness}})
      for (const auto& cls : classes)
        for (int s : kSpeeds) {
          auto [n, a] = rms_cls(d.nominal, rough, cls, s);
          auto [n2, b] = rms_cls(d.fitted, rough, cls, s);
          if (!n) continue;
          f << fmt::format("{},{},{},{},{:.2f},{:.2f}\n", which, cls, s, n, a, b);
        }
  }
  // localisation.csv
  {
    std::ofstream f(out.File("localisation.csv"));
    f << "cells,model,by,group,n,observed_pct,predicted_pct,bias_pct,scatter_pct,rms_pct\n";
    for (const auto& [which, rough] : {std::pair{"fit", o.fit_roughness}, std::pair{"validation", o.validate_roughness}})
      for (const auto& [model, e] : {std::pair{"nominal", &d.nominal}, std::pair{"fitted", &d.fitted}})
        for (const auto& s : LocaliseScales(d.observed, *e, rough))
          f << fmt::format("{},{},{},{},{},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f}\n", which, model, s.by, s.key, s.n,
                           s.observed, s.predicted, s.bias, s.scatter, s.rms);
  }

  // diagnosis.json
  std::vector<const Ih35Candidate*> named;
  for (const auto& r : d.rounds)
    if (r.decision.named > 0) named.push_back(&r.candidates[r.decision.named]);
  const Ih35Round& first = d.rounds.front();
  {
    Json j;
    j["effect"] = d.effects.empty() ? "none" : fmt::format("{}", fmt::join(d.effects, " + "));
    j["effects"] = d.effects;
    std::string evidence;
    for (std::size_t i = 0; i < d.rounds.size(); ++i)
      evidence += fmt::format("{}round {}: {}", i ? " " : "", i + 1, d.rounds[i].decision.reason);
    j["evidence"] = evidence;
    j["parameters"] = Json::array();
    for (const auto* c : named)
      for (std::size_t i = 0; i < c->effect.parameters.size(); ++i) {
        const auto& p = c->effect.parameters[i];
        j["parameters"].push_back({{"effect", c->effect.name}, {"name", p.name},
                                   {"value", JsonFigure(c->fit.x[i] * p.display)},
                                   {"uncertainty", JsonFigure(i < c->fit.sigma.size() ? c->fit.sigma[i] * p.display : NAN)},
                                   {"unit", p.unit}, {"lower", JsonFigure(p.lower * p.display)},
                                   {"upper", JsonFigure(p.upper * p.display)}});
      }
    auto three = [](const double (&v)[3]) { return Json::array({JsonFigure(v[0]), JsonFigure(v[1]), JsonFigure(v[2])}); };
    j["rounds"] = Json::array();
    for (const auto& r : d.rounds) {
      Json rj = {{"named", r.effect}, {"best_by_bic", r.candidates[r.decision.best].effect.name},
                 {"runner_up", r.decision.runner_up >= 0 ? r.candidates[r.decision.runner_up].effect.name : ""},
                 {"margin_delta_bic", JsonFigure(r.decision.margin)}, {"decision", r.decision.reason},
                 {"candidates", Json::array()}};
      for (const auto& c : r.candidates) {
        Json cj = {{"effect", c.effect.name}, {"nrmse", JsonFigure(c.nrmse)}, {"bic", JsonFigure(c.bic)},
                   {"delta_bic", JsonFigure(c.bic - r.candidates[r.decision.best].bic)},
                   {"crossings_evaluations", c.fit.evaluations}, {"seconds", JsonFigure(c.seconds)},
                   {"at_bound", c.fit.at_bound}, {"parameters", Json::array()}};
        for (std::size_t k = 0; k < c.effect.parameters.size() && k < c.fit.x.size(); ++k) {
          const auto& p = c.effect.parameters[k];
          cj["parameters"].push_back({{"name", p.name}, {"value", JsonFigure(c.fit.x[k] * p.display)},
                                      {"uncertainty", JsonFigure(k < c.fit.sigma.size() ? c.fit.sigma[k] * p.display : NAN)},
                                      {"unit", p.unit}});
        }
        cj["validation"] = {{"within_10", three(c.validation_within10)}, {"mean_dynamic", three(c.validation_mean)},
                            {"rms", three(c.validation_rms)}};
        if (!c.error.empty()) cj["error"] = c.error;
        rj["candidates"].push_back(std::move(cj));
      }
      j["rounds"].push_back(std::move(rj));
    }
    j["best_by_bic"] = first.candidates[first.decision.best].effect.name;
    j["runner_up"] = first.decision.runner_up >= 0 ? first.candidates[first.decision.runner_up].effect.name : "";
    j["margin_delta_bic"] = JsonFigure(first.decision.margin);
    j["decision"] = first.decision.reason;
    j["objective"] = o.objective;
    j["baseline_nrmse"] = JsonFigure(d.baseline_nrmse);
    j["final_nrmse"] = JsonFigure(d.final_nrmse);
    j["measured"] = o.observations.generic_string();
    j["fit_roughness"] = o.fit_roughness;
    j["validate_roughness"] = o.validate_roughness;
    j["samples"] = JsonFigure(d.samples);
    j["effective_samples"] = JsonFigure(d.effective_samples);
    j["validation"] = Json::object();
    for (int s : kSpeeds) {
      const auto [obs_n, pred_n] = MeanDynamic(d.observed, d.nominal, o.validate_roughness, s);
      const auto pred_f = MeanDynamic(d.observed, d.fitted, o.validate_roughness, s).second;
      j["validation"][fmt::format("{}mph", s)] = {
          {"within_10_nominal", JsonFigure(Within10(d.nominal_validation, s))},
          {"within_10_fitted", JsonFigure(Within10(d.fitted_validation, s))},
          {"within_10_dymol", JsonFigure(DymolWithin10(d.nominal_validation, s))},
          {"mean_dynamic_measured", JsonFigure(obs_n)}, {"mean_dynamic_nominal", JsonFigure(pred_n)},
          {"mean_dynamic_fitted", JsonFigure(pred_f)},
          {"rms_nominal", JsonFigure(ScaleRms(d.observed, d.nominal, o.validate_roughness, s))},
          {"rms_fitted", JsonFigure(ScaleRms(d.observed, d.fitted, o.validate_roughness, s))}};
    }
    j["evaluations"] = d.evaluations;
    j["crossings"] = d.crossings;
    j["seconds"] = JsonFigure(d.seconds);
    j["updated_model"] = "overlay.toml";
    std::ofstream f(out.File("diagnosis.json"));
    f << JsonText(j);
  }

  // report.md
  std::ofstream md(out.File("report.md"));
  fmt::print(md, "# IH-35 scale readings: diagnosis (fit on R-{}, validation on R-{})\n\n",
             fmt::join(o.fit_roughness, ", R-"), fmt::join(o.validate_roughness, ", R-"));
  fmt::print(md, "Experiment `{}`; measured `{}`; {} model evaluations ({} crossings) in {:.1f} s.\n\n",
             d.experiment.generic_string(), o.observations.generic_string(), d.evaluations, d.crossings, d.seconds);
  fmt::print(md, "**Named effect(s):** {}.\n\n", d.effects.empty() ? "none" : fmt::format("{}", fmt::join(d.effects, ", then ")));
  for (const auto* c : named) {
    fmt::print(md, "- `{}` ({}):", c->effect.name, c->effect.description);
    for (std::size_t i = 0; i < c->effect.parameters.size(); ++i) {
      const auto& p = c->effect.parameters[i];
      fmt::print(md, " {} = {:.3g} ± {:.2g} {}{}", p.name, c->fit.x[i] * p.display,
                 i < c->fit.sigma.size() ? c->fit.sigma[i] * p.display : NAN, p.unit,
                 i + 1 < c->effect.parameters.size() ? ";" : "");
    }
    fmt::print(md, "\n");
  }
  if (o.objective == "cells")
    fmt::print(md, "\nObjective `cells`: NRMSE of the mean dynamic components on the fit cells (RMS of predicted − "
                   "measured over RMS of measured, {} cells, N_eff {:.0f}): {:.3f} → {:.3f}.\n\n",
               d.samples, d.effective_samples, d.baseline_nrmse, d.final_nrmse);
  else
    fmt::print(md, "\nObjective `means`: NRMSE of the scale × speed means of the fit cells (mean predicted − mean "
                   "measured dynamic component over the group mean's standard error, normalised so that "
                   "\"no dynamic component\" scores 1; {} groups, N_eff {:.0f}): {:.3f} → {:.3f}.\n\n",
               d.samples, d.effective_samples, d.baseline_nrmse, d.final_nrmse);

  // Localisation.
  fmt::print(md, "## 1. Where the disagreement sits (nominal model)\n\n");
  fmt::print(md, "Per group: measured and predicted mean dynamic component, bias = mean (predicted − measured), "
                 "scatter = RMS about the bias, all in % of static; replicate means of Appendix C, both paths.\n\n");
  for (const auto& [which, rough] : {std::pair{"fit", o.fit_roughness}, std::pair{"validation", o.validate_roughness}}) {
    const auto stats = LocaliseScales(d.observed, d.nominal, rough);
    for (const std::string by : {"all", "speed", "scale", "class", "roughness", "axle"}) {
      fmt::print(md, "**{} cells, by {}**\n\n| {} | n | measured | predicted | bias | scatter | RMS |\n|---|---:|---:|---:|---:|---:|---:|\n",
                 which, by, by);
      for (const auto& s : stats)
        if (s.by == by)
          fmt::print(md, "| {} | {} | {:+.1f} | {:+.1f} | {:+.1f} | {:.1f} | {:.1f} |\n", s.key, s.n, s.observed, s.predicted,
                     s.bias, s.scatter, s.rms);
      fmt::print(md, "\n");
    }
    // scale × speed as a matrix of biases
    fmt::print(md, "**{} cells: bias by scale × speed (predicted − measured, %)**\n\n| scale | 10 mph | 30 mph | 60 mph |\n|---|---:|---:|---:|\n", which);
    for (const auto& sc : {"1L", "2L", "4L", "5L", "6L", "7L", "1R", "3R", "4R"}) {
      fmt::print(md, "| {} ", sc);
      for (int s : kSpeeds) {
        std::string cell = "–";
        for (const auto& st : stats)
          if (st.by == "scale x speed" && st.key == fmt::format("{} {:02d} mph", sc, s))
            cell = fmt::format("{:+.1f} (meas. {:+.1f})", st.bias, st.observed);
        fmt::print(md, "| {} ", cell);
      }
      fmt::print(md, "|\n");
    }
    fmt::print(md, "\n");
  }

  // Candidates.
  fmt::print(md, "## 2. Candidates (fit on R-{} only)\n\n", fmt::join(o.fit_roughness, ", R-"));
  for (std::size_t ri = 0; ri < d.rounds.size(); ++ri) {
    const auto& r = d.rounds[ri];
    std::string runner;
    if (r.decision.runner_up >= 0) {
      const std::string& ru = r.candidates[r.decision.runner_up].effect.name;
      runner = fmt::format("; runner-up {} at ΔBIC {:.1f}", ru, r.decision.margin);
      // Two effects within 2 BIC points fit the readings equally well: say so, whichever is named.
      if (r.decision.margin < 2 && r.decision.named >= 0 && r.candidates[r.decision.named].effect.name != "none")
        runner += fmt::format(" — within 2 BIC points: the readings do not tell {} from {}; other evidence "
                              "(a survey, the report's text) must", r.candidates[r.decision.best].effect.name, ru);
    }
    fmt::print(md, "**Round {}** — {}{}\n\n| candidate | parameters | NRMSE | BIC | ΔBIC | evaluations | s |\n|---|---|---:|---:|---:|---:|---:|\n",
               ri + 1, r.decision.reason, runner);
    for (const auto& c : r.candidates) {
      std::string ps;
      for (std::size_t k = 0; k < c.effect.parameters.size() && k < c.fit.x.size(); ++k)
        ps += fmt::format("{}{} = {:.3g} ± {:.2g} {}", k ? "; " : "", c.effect.parameters[k].name,
                          c.fit.x[k] * c.effect.parameters[k].display,
                          k < c.fit.sigma.size() ? c.fit.sigma[k] * c.effect.parameters[k].display : NAN,
                          c.effect.parameters[k].unit);
      if (c.fit.at_bound) ps += " (at a bound)";
      if (!c.error.empty()) ps = "failed: " + c.error;
      fmt::print(md, "| {} | {} | {:.4f} | {:.1f} | {:.1f} | {} | {:.1f} |\n", c.effect.name, ps, c.nrmse, c.bic,
                 c.bic - r.candidates[r.decision.best].bic, c.fit.evaluations, c.seconds);
    }
    fmt::print(md, "\n");
    fmt::print(md, "Each candidate at its R-1 fit, on the held-out cells (reported, never fitted): within 10 %% and "
                   "mean dynamic component (left scales) and RMS per cell, at 10 / 30 / 60 mph\n\n"
                   "| candidate | within 10 % | mean dynamic % | RMS per cell % |\n|---|---|---|---|\n");
    for (const auto& c : r.candidates)
      fmt::print(md, "| {} | {} / {} / {} | {} / {} / {} | {:.1f} / {:.1f} / {:.1f} |\n", c.effect.name,
                 Pct(c.validation_within10[0]), Pct(c.validation_within10[1]), Pct(c.validation_within10[2]),
                 Pct1(c.validation_mean[0]), Pct1(c.validation_mean[1]), Pct1(c.validation_mean[2]),
                 c.validation_rms[0], c.validation_rms[1], c.validation_rms[2]);
    fmt::print(md, "\n");
  }
  fmt::print(md, "`scale_platform` is the platform's own dynamics (a mass on its load cells, read through a "
                 "second-order stage), bounded by the Model 880 of ch. 5 (f_p >= 300 Hz); a platform sitting "
                 "proud of or below the pavement is `transducer_proud` (every transducer's 22-in top, one height: "
                 "the report's own explanation, ch. 11), `scale_heights` (one height per platform) or "
                 "`scale_frame_patch` (any shape).\n\n");

  // Before / after.
  fmt::print(md, "## 3. Before and after\n\n| cells | speed | within 10 %: nominal | fitted | DYMOL | mean dynamic: measured | nominal | fitted | RMS per cell: nominal | fitted |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& [which, rough, cn, cf] :
       {std::tuple{"fit", o.fit_roughness, &d.nominal_fit, &d.fitted_fit},
        std::tuple{"validation", o.validate_roughness, &d.nominal_validation, &d.fitted_validation}})
    for (int si = 0; si < 3; ++si) {
      const int s = kSpeeds[si];
      const auto [ob, pn] = MeanDynamic(d.observed, d.nominal, rough, s);
      const auto [ob2, pf] = MeanDynamic(d.observed, d.fitted, rough, s);
      (void)ob2;
      if (!std::isfinite(ob)) continue;
      fmt::print(md, "| {} | {} mph | {} | {} | {} | {} | {} | {} | {:.1f} | {:.1f} |\n", which, s, Pct(Within10(*cn, s)),
                 Pct(Within10(*cf, s)), which == std::string("validation") ? Pct(DymolWithin10(*cn, s)) : "(all R)",
                 Pct1(ob), Pct1(pn), Pct1(pf), ScaleRms(d.observed, d.nominal, rough, s),
                 ScaleRms(d.observed, d.fitted, rough, s));
    }
  fmt::print(md, "\nWithin 10 %: Table 10's statistic (closest replicate, % of the nearest range end, six left "
                 "scales). Mean dynamic: left scales, replicate means (Appendix C) and the model's platform "
                 "averages. RMS per cell: predicted − measured mean dynamic component, % points. DYMOL's "
                 "92 / 82 / 53 are over all four roughnesses. Per class: `cell_rms.csv`, `table10_validation.csv`.\n\n");
  fmt::print(md, "Mean dynamic component per scale (`by_scale.csv`), measured, nominal and fitted:\n\n{}\n\n",
             WriteByScale(d, out));
  fmt::print(md, "## 4. Validation cells: Table 10 and the means (nominal)\n\n{}\n\n## 5. Validation cells (fitted)\n\n{}\n\n"
                 "## 6. Fit cells (nominal)\n\n{}\n\n## 7. Fit cells (fitted)\n\n{}\n",
             md_nv, md_fv, md_nf, md_ff);
}

}  // namespace vbi
