// impact.cpp — the impact Monte Carlo, its statistics, code values and outputs.
#include "vbi/studies/impact/impact.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <set>

#include <fmt/format.h>

#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/parallel.hpp"
#include "vbi/core/overlay.hpp"
#include "vbi/core/units.hpp"
#include "vbi/observe/gnuplot.hpp"
#include "vbi/study/study.hpp"

namespace fs = std::filesystem;

namespace vbi {
namespace {

std::string N6(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "nan"; }
std::string Rel(const fs::path& target, const fs::path& from_dir) {
  return fs::relative(fs::absolute(target), fs::absolute(from_dir)).generic_string();
}
const std::vector<std::string> kGirder = {"deflection", "moment", "shear", "reaction"};

// Seed of sample s (and class k): splitmix64 of the base seed, s and k.
unsigned long long Mix(unsigned long long x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

double AashtoLoadedLengthFt(const std::string& loc, double x, const std::vector<double>& supports,
                            const std::string& response) {
  const int n = static_cast<int>(supports.size()) - 1;
  VBI_CHECK(n >= 1, "AashtoLoadedLengthFt: a girder needs two supports");
  auto span = [&](int s) { return supports[static_cast<std::size_t>(s + 1)] - supports[static_cast<std::size_t>(s)]; };
  const bool left = loc.ends_with(" left"), right = loc.ends_with(" right");
  for (int k = 0; k <= n; ++k)
    if (std::abs(x - supports[static_cast<std::size_t>(k)]) < 1e-6) {
      if (k == 0) return span(0) / unit::kFoot;
      if (k == n) return span(n - 1) / unit::kFoot;
      if (response == "shear" && left) return span(k - 1) / unit::kFoot;
      if (response == "shear" && right) return span(k) / unit::kFoot;
      return 0.5 * (span(k - 1) + span(k)) / unit::kFoot;
    }
  int s = n - 1;  // the span holding x (the last one beyond the girder's end)
  for (int k = 0; k < n; ++k)
    if (x <= supports[static_cast<std::size_t>(k + 1)]) {
      s = k;
      break;
    }
  if (response == "shear" && std::isfinite(x))  // to the far reaction of the span
    return std::max(x - supports[static_cast<std::size_t>(s)], supports[static_cast<std::size_t>(s + 1)] - x) /
           unit::kFoot;
  return span(s) / unit::kFoot;
}

double AashtoStandardImpact(double loaded_length_ft) { return std::min(0.30, 50.0 / (loaded_length_ft + 125.0)); }

double CsaS6Allowance(int axles) { return axles >= 3 ? 0.25 : axles == 2 ? 0.30 : 0.40; }

std::vector<ImpactCode> DeckImpactCodes() {
  return {{"AASHTO LRFD Table 3.6.2.1-1 deck joints", 0.75},
          {"AASHTO LRFD Table 3.6.2.1-1 all other limit states", 0.33},
          {"EN 1991-2 4.6.1(6) fatigue near an expansion joint (dphi_fat = 1.3)", 1.30 - 1.0},
          {"report 108-1F deck wheel-load impact, lower end (150 %)", 1.50},
          {"report 108-1F deck wheel-load impact, upper end (200 %)", 2.00}};
}

std::vector<ImpactCode> GirderImpactCodes(const std::string& response, const std::string& location, double x,
                                          const std::vector<double>& supports, int axles, UnitSystem units) {
  const double Lft = AashtoLoadedLengthFt(location, x, supports, response);
  // (the formula takes L in ft; in SI outputs the metres are given beside)
  const std::string in_m = units == UnitSystem::kSI ? fmt::format(" ({:.4g} m)", Lft * unit::kFoot) : "";
  return {{fmt::format("AASHTO Standard Specifications 3.8.2.1 I = 50/(L+125) <= 0.30, L = {:.4g} ft{}", Lft, in_m),
           AashtoStandardImpact(Lft)},
          {"AASHTO LRFD Table 3.6.2.1-1 all other limit states", 0.33},
          {"AASHTO LRFD Table 3.6.2.1-1 fatigue and fracture", 0.15},
          {fmt::format("CSA S6-14 3.8.4.5.3 ({} axle{})", axles, axles == 1 ? "" : "s"), CsaS6Allowance(axles)}};
}

std::pair<double, double> QuantileConfidence(std::vector<double> v, double p, double confidence) {
  const int n = static_cast<int>(v.size());
  if (n == 0) return {NAN, NAN};
  std::sort(v.begin(), v.end());
  const double tail = 0.5 * (1.0 - confidence);
  // cdf[k] = P(B <= k), B ~ Binomial(n, p), by the pmf's recurrence (in logs: n may be large).
  std::vector<double> cdf(static_cast<std::size_t>(n) + 1);
  double acc = 0;
  for (int k = 0; k <= n; ++k) {
    const double logpmf = std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
                          k * std::log(p) + (n - k) * std::log1p(-p);
    acc += std::exp(logpmf);
    cdf[static_cast<std::size_t>(k)] = acc;
  }
  int l = 0;  // largest rank l with P(B < l) = cdf[l-1] <= tail (0: none)
  for (int r = 1; r <= n; ++r)
    if (cdf[static_cast<std::size_t>(r - 1)] <= tail) l = r;
  int u = n + 1;  // smallest rank u with P(B >= u) = 1 - cdf[u-1] <= tail (n + 1: none)
  for (int r = n; r >= 1; --r)
    if (1.0 - cdf[static_cast<std::size_t>(r - 1)] <= tail) u = r;
  return {l >= 1 ? v[static_cast<std::size_t>(l - 1)] : NAN, u <= n ? v[static_cast<std::size_t>(u - 1)] : NAN};
}

double Quantile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

ImpactResult RunImpact(const ImpactOptions& o, const fs::path& experiment_file,
                       const std::function<void(int, int)>& progress) {
  if (o.samples < 1) throw InputError(fmt::format("--samples {}: must be >= 1", o.samples));
  if (o.classes.empty()) throw InputError("--classes: give at least one ISO 8608 class (A..H)");
  for (const auto& c : o.classes)
    if (c.size() != 1 || c[0] < 'A' || c[0] > 'H')
      throw InputError(fmt::format("--classes: \"{}\" is not an ISO 8608 class A..H", c));
  if (!(o.cov >= 0 && o.cov < 0.4)) throw InputError(fmt::format("--scatter {} %: must be in [0, 40) %", 100 * o.cov));
  std::vector<double> speeds = o.speeds;
  std::vector<std::string> texts = o.speed_texts;
  if (speeds.empty()) {
    speeds = {30 * unit::kMph, 50 * unit::kMph, 70 * unit::kMph};
    texts = {"30 mph", "50 mph", "70 mph"};
  }
  const long long crossings = static_cast<long long>(o.samples) * static_cast<long long>(o.classes.size()) *
                              static_cast<long long>(speeds.size());
  if (o.samples > kMaxImpactSamples || crossings > kMaxImpactCrossings)
    throw InputError(fmt::format("--samples {}: {} samples x {} classes x {} speeds = {} crossings; at most {} "
                                 "samples and {} crossings (every value is kept for the quantiles)",
                                 o.samples, o.samples, o.classes.size(), speeds.size(), crossings,
                                 kMaxImpactSamples, kMaxImpactCrossings));
  const BridgeSpec bspec = LoadBridgeFile(o.bridge);
  double L = 0;
  for (const auto& s : bspec.spans) L += s.length;

  // The generated experiment: one iso8608 profile per class, a sweep of them × the speeds.
  const fs::path dir = experiment_file.parent_path();
  fs::create_directories(dir);
  std::string t = fmt::format(
      "# generated by vbi impact: the Monte Carlo's experiment (seeds and vehicle values are\n"
      "# overlay entries per sample, see impact.md)\nschema = 1\nkind = \"experiment\"\n"
      "name = \"impact\"\nbridge = \"{}\"\nvehicle = \"{}\"\ntyre_envelope = \"{} m\"\n\n"
      "[route]\napproach_length = \"{} m\"\n\n[solver]\nintegrator = \"newmark\"\nnewmark = \"average\"\n"
      "time_step = \"{} s\"\nfree_vibration = \"0.5 s\"\noutput_every = 2\n\n"
      "[output]\ntime_series = false\nplots = false\n",
      Rel(o.bridge, dir), Rel(o.vehicle, dir), o.tyre_envelope, o.approach, o.time_step);
  const double road = o.approach + L + 60.0;  // the last axle leaves the deck well inside it
  for (const auto& c : o.classes)
    t += fmt::format("\n[[profile]]\nname = \"iso_{0}\"\ndescription = \"ISO 8608 class {0}\"\n"
                     "[[profile.feature]]\nkind = \"iso8608\"\nclass = \"{0}\"\nlength = \"{1:.1f} m\"\n"
                     "seed = 0\npaths = \"coherent\"\ntrack = \"1.8 m\"\n",
                     c, road);
  std::string profs, sp;
  for (const auto& c : o.classes) profs += (profs.empty() ? "\"iso_" : ", \"iso_") + c + "\"";
  for (double v : speeds) sp += (sp.empty() ? "" : ", ") + fmt::format("\"{:.17g} m/s\"", v);
  t += fmt::format("\n[[sweep]]\nprofiles = [{}]\nspeeds = [{}]\ncouplings = [\"coupled\"]\n", profs, sp);
  { std::ofstream(experiment_file) << t; }

  // Vehicle parameters to scatter: read once from the vehicle file.
  struct Param { std::string key, unit; double value; };
  std::vector<Param> params;
  {
    ConfigDocument vd = ConfigDocument::Load(o.vehicle);
    const auto axles = vd.Root().Tables("axle");
    for (std::size_t i = 0; i < axles.size(); ++i) {
      if (axles[i].Has("suspension_stiffness"))
        params.push_back({fmt::format("vehicle.axle[{}].suspension_stiffness", i), "N/m",
                          axles[i].Quantity("suspension_stiffness", dim::kStiffness)});
      if (axles[i].Has("tyre_stiffness"))
        params.push_back({fmt::format("vehicle.axle[{}].tyre_stiffness", i), "N/m",
                          axles[i].Quantity("tyre_stiffness", dim::kStiffness)});
      if (axles[i].Has("suspension_damping")) {
        const std::string text = axles[i].TomlText("suspension_damping");
        if (text.find('%') != std::string::npos)
          params.push_back({fmt::format("vehicle.axle[{}].suspension_damping", i), "%",
                            100 * axles[i].Quantity("suspension_damping", dim::kNone)});
      }
    }
  }
  // Track of the vehicle (coherent wheel paths): from the loaded model.
  ModelOverlay base;
  double track = 1.8;
  {
    const StudyModel m0 = LoadStudy(experiment_file, {}, base);
    double ymin = INFINITY, ymax = -INFINITY;
    for (const auto& ty : m0.vehicle->tyres()) {
      ymin = std::min(ymin, ty.point.y);
      ymax = std::max(ymax, ty.point.y);
    }
    if (ymax > ymin) track = ymax - ymin;
  }

  ImpactResult res;
  res.bridge_name = bspec.name;
  res.experiment_text = t;
  for (const auto& s : bspec.spans) res.span_lengths.push_back(s.length);
  const int ns = o.samples, nc = static_cast<int>(o.classes.size()), nv = static_cast<int>(speeds.size());
  // values[s][(c*nv + v)] = list of (response, location, value)
  struct Val { std::string response, location; double value; double x; double static_peak; };
  std::vector<std::vector<std::vector<Val>>> values(static_cast<std::size_t>(ns));
  std::vector<double> supports;
  int done = 0;
  std::mutex mu;
  std::string vehicle_name;
  ParallelFor(ns, o.threads, [&](int s) {
    ModelOverlay ov;
    for (int k = 0; k < nc; ++k) {
      ov.Set(fmt::format("experiment.profile[{}].feature[0].seed", k),
             std::to_string(Mix(Mix(o.seed) ^ Mix(static_cast<unsigned long long>(s) * 64 + k)) % 2147483647ull),
             "vbi impact");
      ov.Set(fmt::format("experiment.profile[{}].feature[0].track", k), fmt::format("{:.6g} m", track),
             "vbi impact");
    }
    std::mt19937_64 rng(Mix(o.seed * 0x100000001B3ull + static_cast<unsigned long long>(s)));
    std::normal_distribution<double> z(0.0, 1.0);
    for (const Param& p : params) {
      const double f = 1.0 + o.cov * std::clamp(z(rng), -2.5, 2.5);
      ov.Set(p.key, fmt::format("{:.10g} {}", p.value * f, p.unit), "vbi impact");
    }
    const StudyModel m = LoadStudy(experiment_file, {}, ov);
    auto& out = values[static_cast<std::size_t>(s)];
    out.resize(static_cast<std::size_t>(nc * nv));
    for (const RunSpec& r : m.experiment.runs) {
      const RunOutcome ro = RunOne(m, r);
      int c = 0, v = 0;
      for (int k = 0; k < nc; ++k)
        if (r.profile == "iso_" + o.classes[static_cast<std::size_t>(k)]) c = k;
      for (int k = 0; k < nv; ++k)
        if (std::abs(r.speed - speeds[static_cast<std::size_t>(k)]) < 1e-9 * r.speed) v = k;
      auto& cell = out[static_cast<std::size_t>(c * nv + v)];
      cell.push_back({"deck_impact", "deck", ro.metrics.peak_deck_force_ratio - 1, NAN, NAN});
      std::map<std::string, double> xs;
      for (const auto& sec : m.responses->sections()) xs[sec.name] = sec.station;
      for (const auto& g : m.bridge_spec.gauges) xs[g.name] = g.station;
      for (const auto& nm : m.responses->support_names()) {
        const std::size_t k = static_cast<std::size_t>(&nm - &m.responses->support_names()[0]);
        xs[nm] = m.responses->support_stations()[k];
      }
      for (const auto& p : ro.responses.peaks) {
        if (p.response == "acceleration") continue;
        std::string base_loc = p.location.substr(0, p.location.find(' '));
        cell.push_back({p.response, p.location, p.daf - 1, xs.count(base_loc) ? xs[base_loc] : NAN, p.peak_static});
      }
    }
    std::lock_guard<std::mutex> lock(mu);
    if (supports.empty()) {
      const RunOutcome& any = RunOne(m, m.experiment.runs.front());
      for (const auto& rs : kGirder)
        if (const ResponsePeak* g = any.responses.GoverningStatic(rs)) res.governing[rs] = g->location;
      supports = m.responses->support_stations();
      vehicle_name = m.vehicle->name();
    }
    ++done;
    if (progress) progress(done, ns);
  });
  res.vehicle_name = vehicle_name;

  // Statistics per (class, speed, response, location), in the order of the first sample.
  std::set<double> axle_x;
  {
    const StudyModel m0 = LoadStudy(experiment_file, {}, base);
    for (const auto& ty : m0.vehicle->tyres()) axle_x.insert(std::round(ty.point.x * 1e6) / 1e6);
  }
  const int axles = static_cast<int>(axle_x.size());
  for (int c = 0; c < nc; ++c)
    for (int v = 0; v < nv; ++v) {
      const auto& first = values[0][static_cast<std::size_t>(c * nv + v)];
      for (std::size_t j = 0; j < first.size(); ++j) {
        std::vector<double> xs;
        for (int s = 0; s < ns; ++s) {
          const auto& vv = values[static_cast<std::size_t>(s)][static_cast<std::size_t>(c * nv + v)];
          xs.push_back(vv[j].value);
          res.samples.push_back({vv[j].response, vv[j].location, o.classes[static_cast<std::size_t>(c)], v, s, vv[j].value});
        }
        double mean = 0;
        for (double x : xs) mean += x / static_cast<double>(xs.size());
        if (!std::isfinite(mean)) continue;  // no static value there (deflection at a support)
        const double p95 = Quantile(xs, 0.95);
        const auto [p95_low, p95_high] = QuantileConfidence(xs, 0.95, 0.95);
        const std::string sense =
            first[j].response != "moment" ? "" : first[j].static_peak < 0 ? "hogging" : "sagging";
        const std::vector<ImpactCode> codes =
            first[j].response == "deck_impact"
                ? DeckImpactCodes()
                : GirderImpactCodes(first[j].response, first[j].location, first[j].x, supports, axles, o.units);
        for (const ImpactCode& cd : codes)
          res.rows.push_back({first[j].response, first[j].location, o.classes[static_cast<std::size_t>(c)],
                              speeds[static_cast<std::size_t>(v)], texts[static_cast<std::size_t>(v)], mean, p95,
                              p95_low, p95_high, sense, cd.name, cd.value, p95 > cd.value});
      }
    }
  return res;
}

std::string ImpactGoverningMarkdown(const std::vector<ImpactRow>& rows) {
  // A code's column header: its clause without the loaded length ("... I = 50/(L+125) ...").
  auto header = [](const std::string& code) {
    const std::size_t cut = std::min(code.find(" I = "), code.find(" ("));
    return cut == std::string::npos ? code : code.substr(0, cut);
  };
  auto ci = [](double lo, double hi) {
    return fmt::format("[{}, {}]", std::isfinite(lo) ? fmt::format("{:.3f}", lo) : "—",
                       std::isfinite(hi) ? fmt::format("{:.3f}", hi) : "above the largest sample");
  };
  const std::pair<const char*, const char*> kinds[] = {{"deck_impact", ""}, {"deflection", ""}, {"moment", "sagging"},
                                                      {"moment", "hogging"}, {"shear", ""}, {"reaction", ""}};
  std::string md;
  for (const auto& [resp, sense] : kinds) {
    // (class, speed) groups in the rows' order; per group the location with the largest p95.
    std::vector<std::pair<std::string, std::string>> groups;
    std::map<std::pair<std::string, std::string>, std::string> best;  // -> location
    std::map<std::pair<std::string, std::string>, double> best_p95;
    for (const ImpactRow& x : rows) {
      if (x.response != resp || x.sense != sense) continue;
      const auto g = std::make_pair(x.roughness, x.speed_text);
      if (!best.count(g)) groups.push_back(g);
      if (!best.count(g) || x.p95 > best_p95[g]) {
        best[g] = x.location;
        best_p95[g] = x.p95;
      }
    }
    if (groups.empty()) continue;
    std::vector<std::string> codes;
    for (const ImpactRow& x : rows)
      if (x.response == resp && x.sense == sense && x.location == best[groups[0]] &&
          x.roughness == groups[0].first && x.speed_text == groups[0].second)
        codes.push_back(header(x.code));
    md += fmt::format("### {}{}\n\n| class | speed | location | mean | p95 | p95, 95 % interval |", resp == std::string("deck_impact") ? "deck impact (tyre force on the deck)" : resp,
                      *sense ? std::string(", ") + sense : "");
    for (const auto& c : codes) md += " " + c + " |";
    md += "\n|---|---|---|---|---|---|" + [&] { std::string s; for (std::size_t k = 0; k < codes.size(); ++k) s += "---|"; return s; }() + "\n";
    for (const auto& g : groups) {
      bool first = true;
      for (const ImpactRow& x : rows) {
        if (x.response != resp || x.sense != sense || x.location != best[g] || x.roughness != g.first ||
            x.speed_text != g.second)
          continue;
        if (first)
          md += fmt::format("| {} | {} | {} | {:.3f} | {:.3f} | {} |", x.roughness, x.speed_text, x.location, x.mean,
                            x.p95, ci(x.p95_low, x.p95_high));
        first = false;
        md += fmt::format(" {:.3f}{} |", x.code_value, x.exceeds ? " **exceeded**" : "");
      }
      md += "\n";
    }
    md += "\n";
  }
  return md;
}

void WriteImpact(const ImpactResult& r, const ImpactOptions& o, const fs::path& dir) {
  const OutputUnits u(o.units);
  {
    std::ofstream os(dir / "impact.csv");
    os << "response,location,roughness,speed,mean,p95,code,code_value,exceeds,sense,p95_ci_low,p95_ci_high\n";
    for (const auto& x : r.rows)
      os << fmt::format("{},\"{}\",{},\"{}\",{},{},\"{}\",{},{},{},{},{}\n", x.response, x.location, x.roughness,
                        x.speed_text, N6(x.mean), N6(x.p95), x.code, N6(x.code_value), x.exceeds ? "yes" : "no",
                        x.sense, N6(x.p95_low), N6(x.p95_high));
  }
  std::vector<std::string> texts;
  for (const auto& x : r.rows)
    if (std::find(texts.begin(), texts.end(), x.speed_text) == texts.end()) texts.push_back(x.speed_text);
  {
    std::ofstream os(dir / "samples.csv");
    os << "response,location,roughness,speed,sample,impact_factor\n";
    for (const auto& s : r.samples)
      os << fmt::format("{},\"{}\",{},\"{}\",{},{}\n", s.response, s.location, s.roughness,
                        texts[static_cast<std::size_t>(s.speed)], s.sample, N6(s.value));
  }
  // The governing location per girder response: the largest static-crawl peak.
  std::map<std::string, std::string> gov = r.governing;
  gov["deck_impact"] = "deck";
  // Distribution plot: per response (governing location), per class, sorted sample values
  // (empirical CDF) at the highest speed, and mean / p95 vs speed.
  std::ofstream gp(dir / "impact.gp");
  gp << "# impact.gp — written by vbi impact; run: gnuplot impact.gp\n"
        "set terminal svg size 1200,900 dynamic font 'sans,11'\nset output 'impact.svg'\nset grid\n"
        "set multiplot layout 3,2 title 'impact factor (peak / static - 1): mean (solid), 95th percentile (dashed)'\n"
        "set key outside right top font ',8' samplen 2\n";  // beside the panel, never over its curves
  const std::vector<std::string> resp = {"deck_impact", "deflection", "moment", "shear", "reaction"};
  int blk = 0;
  for (const auto& rs : resp) {
    if (!gov.count(rs)) continue;
    std::set<std::string> classes;
    for (const auto& x : r.rows) classes.insert(x.roughness);
    std::vector<std::string> names;
    for (const auto& c : classes) {
      gp << "$B" << blk << " << EOD\n";
      std::set<std::string> seen;
      for (const auto& x : r.rows)
        if (x.response == rs && x.location == gov[rs] && x.roughness == c && seen.insert(x.speed_text).second)
          gp << N6(u.FromSi(OutQty::kSpeed, x.speed)) << " " << N6(x.mean) << " " << N6(x.p95) << "\n";
      gp << "EOD\n";
      names.push_back(c);
      ++blk;
    }
    gp << "set title \"" << GnuplotText(rs + " at " + gov[rs]) << "\"\nset xlabel 'speed [" << u.Symbol(OutQty::kSpeed) << "]'\nset ylabel 'impact factor [-]'\n"
       << "plot " << (rs == "deck_impact" ? "0.75 dt 3 lc 'black' title 'LRFD joints 0.75', " : "")
       << "0.33 dt 2 lc 'black' title 'LRFD 0.33'";
    for (std::size_t k = 0; k < names.size(); ++k) {
      const int b = blk - static_cast<int>(names.size()) + static_cast<int>(k);
      gp << ", $B" << b << " using 1:2 with linespoints lc " << k + 1 << " title 'class " << names[k] << " mean'"
         << ", $B" << b << " using 1:3 with linespoints dt 2 lc " << k + 1 << " title 'class " << names[k] << " p95'";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  const std::string note = RunGnuplot(dir, "impact.gp");

  std::ofstream md(dir / "impact.md");
  md << fmt::format("# Impact factors — {} / {}\n\n", r.bridge_name, r.vehicle_name);
  md << fmt::format("Monte Carlo: {} samples per roughness class and speed (ISO 8608 classes {}; "
                    "coherent wheel paths), vehicle parameters scattered with a coefficient of "
                    "variation of {:g} % (suspension and tyre stiffness, suspension damping of every "
                    "axle), seed {}, {:g} {} of rough approach. Impact factor = peak / static-crawl peak − 1 "
                    "(girder responses at every section; deck: peak tyre force on the deck / static − 1). "
                    "`exceeds` = the 95th percentile is above the code value.\n\n",
                    o.samples, fmt::join(o.classes, ", "), 100 * o.cov, o.seed,
                    u.FromSi(OutQty::kStation, o.approach), u.Symbol(OutQty::kStation));
  if (note.empty()) md << "![impact factors](impact.svg)\n\n";
  else md << "Plot not drawn: " << note << "\n\n";
  md << fmt::format("## Governing values\n\nPer response kind (the moment's sagging and hogging apart), class and "
                    "speed: the location with the largest 95th percentile of the {} samples, and every code value "
                    "beside it. The interval is the 95th percentile's distribution-free 95 % confidence interval "
                    "from the order statistics.\n\n",
                    o.samples)
     << ImpactGoverningMarkdown(r.rows);
  md << "Every location: `impact.csv`; every sample: `samples.csv`; the experiment run: "
        "`model/impact_experiment.toml` (per sample the seeds and vehicle values are overlay entries). "
        "Codes and what they mean: docs/bridge_impact.md.\n";
}

}  // namespace vbi
