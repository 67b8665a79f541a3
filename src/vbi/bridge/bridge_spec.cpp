// bridge_spec.cpp — reading and checking a bridge data file (format in bridge_spec.hpp).
#include "vbi/bridge/bridge_spec.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "vbi/core/config.hpp"
#include "vbi/core/estimates.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/names.hpp"
#include "vbi/core/units.hpp"

namespace vbi {
namespace {

// Upper bound on elements per span: beyond this the dense frequency solves and the
// consistent-mass FE system grow without improving any result a vehicle can excite.
constexpr int kMaxElementsPerSpan = 10000;
// Sections [sections] every may generate (each one adds columns to every run's history).
constexpr int kMaxGeneratedSections = 1000;

std::string ShowLength(double m) {
  return fmt::format("{:.6g} m ({:.6g} ft)", m, m / unit::kFoot);
}

// [gauge.instrument]: gain, lag, optional second-order stage (GaugeInstrumentSpec).
GaugeInstrumentSpec ReadGaugeInstrument(const ConfigTable& t) {
  GaugeInstrumentSpec s;
  s.gain = t.QuantityOr("gain", dim::kNone, 1.0, Check::kPositive);
  s.time_constant = t.QuantityOr("time_constant", dim::kTime, 0.0, Check::kNonNegative);
  const auto fn = t.OptionalQuantity("natural_frequency", dim::kFrequency, Check::kPositive);
  const auto zeta = t.OptionalQuantity("damping_ratio", dim::kNone, Check::kNonNegative);
  if (fn && std::isfinite(*fn) && *fn > 0) s.natural_frequency = *fn;
  if (zeta && std::isfinite(*zeta) && *zeta >= 0) s.damping_ratio = *zeta;
  if (t.Has("natural_frequency") && !t.Has("damping_ratio"))
    t.Error("natural_frequency", "a second-order stage needs damping_ratio too, e.g. \"60 %\"");
  if (t.Has("damping_ratio") && !t.Has("natural_frequency"))
    t.Error("damping_ratio", "only with natural_frequency (the second-order stage)");
  return s;
}

}  // namespace

double BridgeSpec::length() const {
  double L = 0.0;
  for (const auto& s : spans) L += s.length;
  return L;
}

std::vector<double> BridgeSpec::support_stations() const {
  std::vector<double> x{0.0};
  for (const auto& s : spans) x.push_back(x.back() + s.length);
  return x;
}

int BridgeSpec::total_elements() const {
  int n = 0;
  for (const auto& s : spans) n += s.elements;
  return n;
}

BridgeSpec ReadBridge(const ConfigTable& root) {
  BridgeSpec b;

  if (!root.Has("schema"))
    root.Error("schema", "missing; a bridge file starts with schema = 1");
  else if (root.NumberOr("schema", 1.0) != 1.0)
    root.Error("schema", "this version of vbi reads schema = 1");
  root.Choice("kind", {"bridge"});
  ReadEstimates(root);  // [[estimate]]: checked here, listed by the report
  b.name = root.StringOr("name", root.file().stem().string());
  b.form = root.Choice("form", {"fe", "modal"}, std::string("fe"));

  // Modal reduction: lowest n modes, or all below a cutoff frequency.
  const long long modes = root.IntegerOr("modes", b.n_modes);
  if (modes < 1) root.Error("modes", "must be >= 1 (number of modes kept)");
  b.n_modes = static_cast<int>(modes);
  if (auto cutoff = root.OptionalQuantity("cutoff", dim::kFrequency, Check::kPositive)) {
    b.cutoff_hz = *cutoff;
    if (root.Has("modes")) root.Error("cutoff", "give either modes or cutoff, not both");
  }

  b.girder_load_fraction =
      root.QuantityOr("girder_load_fraction", dim::kNone, 1.0, Check::kPositive);
  if (b.girder_load_fraction > 1.0)
    root.Error("girder_load_fraction", "must be <= 100 % (share of each wheel force)");

  // Damping.
  const ConfigTable damping = root.Table("damping");
  b.damping_kind = damping.Choice("kind", {"rayleigh", "modal"}, std::string("rayleigh"));
  b.damping_ratio = damping.Quantity("ratio", dim::kNone, Check::kNonNegative);
  if (b.damping_ratio >= 1.0)
    damping.Error("ratio", "must be < 100 % (an underdamped bridge)");
  const std::vector<double> freqs =
      damping.QuantityArray("frequencies", dim::kFrequency, Check::kPositive);
  if (damping.Has("frequencies")) {
    if (b.damping_kind != "rayleigh")
      damping.Error("frequencies", "only for kind = \"rayleigh\" (modal damping has one ratio)");
    else if (freqs.size() != 2)
      damping.Error("frequencies", "must be two frequencies, e.g. [\"10 Hz\", \"40 Hz\"]");
    else if (freqs[0] == freqs[1])
      damping.Error("frequencies", "the two frequencies must differ");
    else if (std::isfinite(freqs[0]) && std::isfinite(freqs[1]))
      b.rayleigh_freqs_hz = {freqs[0], freqs[1]};
  }

  // Spans.
  const std::vector<ConfigTable> spans = root.Tables("span");
  if (spans.empty() && !root.Has("span"))
    root.Error("span", "missing; a bridge needs at least one [[span]]");
  for (const ConfigTable& t : spans) {
    SpanSpec s;
    s.length = t.Quantity("length", dim::kLength, Check::kPositive);
    s.EI = t.Quantity("EI", dim::kFlexuralRigidity, Check::kPositive);
    s.mass_per_length = t.Quantity("mass_per_length", dim::kMassPerLength, Check::kPositive);
    const long long e = t.Integer("elements");
    if (t.Has("elements") && (e < 1 || e > kMaxElementsPerSpan))
      t.Error("elements", fmt::format("must be from 1 to {} (FE elements in the span)",
                                      kMaxElementsPerSpan));
    s.elements = static_cast<int>(e);
    b.spans.push_back(s);
  }

  // Gauges: named, unique, on the deck.
  const double L = b.length();
  std::set<std::string> names;
  for (const ConfigTable& t : root.Tables("gauge")) {
    GaugeSpec g;
    g.name = t.String("name");
    if (t.Has("name")) CheckName(t, "name", g.name);
    if (!g.name.empty() && !names.insert(g.name).second)
      t.Error("name", "another gauge has this name");
    g.station = t.Quantity("station", dim::kLength, Check::kNonNegative);
    if (std::isfinite(L) && std::isfinite(g.station) && g.station > L * (1.0 + 1e-12))
      t.Error("station", fmt::format("must lie on the deck, 0 to {}", ShowLength(L)));
    if (auto it = t.OptionalTable("instrument")) g.instrument = ReadGaugeInstrument(*it);
    b.gauges.push_back(g);
  }
  // Generated sections: the defaults (every support and midspan) unless turned off, and one
  // every `every` metres; their names are taken before the file's own sections.
  std::set<std::string> generated;
  if (auto secs = root.OptionalTable("sections")) {
    b.default_sections = secs->BoolOr("defaults", true);
    if (auto every = secs->OptionalQuantity("every", dim::kLength, Check::kPositive)) {
      if (std::isfinite(L) && std::isfinite(*every) && L / *every > kMaxGeneratedSections)
        secs->Error("every", fmt::format("gives more than {} sections on a {} deck", kMaxGeneratedSections,
                                         ShowLength(L)));
      else
        b.section_every = *every;
    }
  }
  if (b.default_sections)
    for (std::size_t k = 0; k <= b.spans.size(); ++k) {
      generated.insert(k == 0 ? "A1" : k == b.spans.size() ? "A2" : fmt::format("P{}", k));
      if (k < b.spans.size()) generated.insert(fmt::format("M{}", k + 1));
    }
  if (b.section_every > 0 && std::isfinite(L))
    for (int k = 1; k * b.section_every < L * (1.0 - 1e-12); ++k) generated.insert(fmt::format("S{}", k));
  // Response sections: named (unique among sections and gauges), on the deck.
  for (const ConfigTable& t : root.Tables("section")) {
    const std::string name = t.String("name");
    if (!NameProblem(name).empty()) CheckName(t, "name", name);
    else if (generated.count(name))
      t.Error("name", "a default section has this name (A1, M1, P1 ... A2 and the S<k> of "
                      "[sections] every); choose another or set [sections] defaults = false");
    else if (!names.insert(name).second) t.Error("name", "another gauge or section has this name");
    const double x = t.Quantity("station", dim::kLength, Check::kNonNegative);
    if (std::isfinite(L) && std::isfinite(x) && x > L * (1.0 + 1e-12))
      t.Error("station", fmt::format("must lie on the deck, 0 to {}", ShowLength(L)));
    b.sections.emplace_back(name, std::min(x, L));
  }
  return b;
}

BridgeSpec LoadBridgeFile(const std::filesystem::path& path) {
  ConfigDocument doc = ConfigDocument::Load(path);
  BridgeSpec b = ReadBridge(doc.Root());
  doc.Finish();
  return b;
}

BridgeSpec ParseBridge(std::string_view text, const std::filesystem::path& name) {
  ConfigDocument doc = ConfigDocument::Parse(text, name);
  BridgeSpec b = ReadBridge(doc.Root());
  doc.Finish();
  return b;
}

void ValidateBridge(const BridgeSpec& b) {
  std::vector<std::string> problems;
  auto bad = [&](const std::string& what, const std::string& rule) {
    problems.push_back(fmt::format("bridge \"{}\": {}: {}", b.name, what, rule));
  };
  auto positive = [&](const std::string& what, double v, const char* unit) {
    if (!(v > 0) || !std::isfinite(v)) bad(fmt::format("{} = {} {}", what, v, unit), "must be > 0");
  };

  if (b.spans.empty()) bad("span", "a bridge needs at least one span");
  for (std::size_t i = 0; i < b.spans.size(); ++i) {
    const SpanSpec& s = b.spans[i];
    positive(fmt::format("span[{}].length", i), s.length, "m");
    positive(fmt::format("span[{}].EI", i), s.EI, "N*m^2");
    positive(fmt::format("span[{}].mass_per_length", i), s.mass_per_length, "kg/m");
    if (s.elements < 1 || s.elements > kMaxElementsPerSpan)
      bad(fmt::format("span[{}].elements = {}", i, s.elements),
          fmt::format("must be from 1 to {}", kMaxElementsPerSpan));
  }
  if (b.damping_kind != "rayleigh" && b.damping_kind != "modal")
    bad(fmt::format("damping.kind = \"{}\"", b.damping_kind), "must be rayleigh or modal");
  if (!(b.damping_ratio >= 0.0 && b.damping_ratio < 1.0))
    bad(fmt::format("damping.ratio = {}", b.damping_ratio), "must be in [0, 1)");
  const auto& f = b.rayleigh_freqs_hz;
  const bool given = f[0] != 0.0 || f[1] != 0.0;
  if (given && !(f[0] > 0 && f[1] > 0 && f[0] != f[1] && std::isfinite(f[0]) && std::isfinite(f[1])))
    bad(fmt::format("damping.frequencies = [{} Hz, {} Hz]", f[0], f[1]),
        "must be two different positive frequencies (or both 0 for f1 and f3)");
  if (b.form != "fe" && b.form != "modal")
    bad(fmt::format("form = \"{}\"", b.form), "must be fe or modal");
  if (b.n_modes < 1) bad(fmt::format("modes = {}", b.n_modes), "must be >= 1");
  if (!(b.cutoff_hz >= 0.0)) bad(fmt::format("cutoff = {} Hz", b.cutoff_hz), "must be >= 0");
  if (!(b.girder_load_fraction > 0.0 && b.girder_load_fraction <= 1.0))
    bad(fmt::format("girder_load_fraction = {}", b.girder_load_fraction), "must be in (0, 1]");
  const double L = b.length();
  std::set<std::string> names;
  for (std::size_t i = 0; i < b.gauges.size(); ++i) {
    const GaugeSpec& g = b.gauges[i];
    if (const std::string p = NameProblem(g.name); !p.empty()) bad(fmt::format("gauge[{}].name", i), p);
    if (!names.insert(g.name).second)
      bad(fmt::format("gauge[{}].name = \"{}\"", i, g.name), "another gauge has this name");
    if (!(g.station >= 0.0 && g.station <= L * (1.0 + 1e-12)))
      bad(fmt::format("gauge[{}].station = {} m", i, g.station),
          fmt::format("must lie on the deck, 0 to {}", ShowLength(L)));
    if (!g.instrument) continue;
    const GaugeInstrumentSpec& s = *g.instrument;
    if (!(s.gain > 0.0) || !std::isfinite(s.gain))
      bad(fmt::format("gauge[{}].instrument.gain = {}", i, s.gain), "must be > 0");
    if (!(s.time_constant >= 0.0) || !std::isfinite(s.time_constant))
      bad(fmt::format("gauge[{}].instrument.time_constant = {} s", i, s.time_constant),
          "must be >= 0 (0 = no lag)");
    if (!(s.natural_frequency >= 0.0) || !std::isfinite(s.natural_frequency))
      bad(fmt::format("gauge[{}].instrument.natural_frequency = {} Hz", i, s.natural_frequency),
          "must be > 0 (or 0 for no second-order stage)");
    if (!(s.damping_ratio >= 0.0) || !std::isfinite(s.damping_ratio))
      bad(fmt::format("gauge[{}].instrument.damping_ratio = {}", i, s.damping_ratio),
          "must be >= 0");
  }
  if (problems.empty()) return;
  std::string msg;
  for (const auto& p : problems) msg += (msg.empty() ? "" : "\n") + p;
  throw InputError(msg);
}

}  // namespace vbi
