// profile_spec.cpp — reading profiles from TOML and measured profiles from CSV.
#include "vbi/road/profile_spec.hpp"

#include <cmath>
#include <map>
#include <string_view>

#include <fmt/format.h>

#include "vbi/core/config.hpp"
#include "vbi/core/csv_table.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/units.hpp"

namespace vbi {

const std::vector<std::string>& ProfileFeatureKinds() {
  static const std::vector<std::string> kinds = {"board", "step",     "half_sine", "full_sine",
                                                 "ramp",  "measured", "iso8608"};
  return kinds;
}

namespace {

const std::vector<std::string> kPaths = {"left", "right", "both"};

// A required choice, with the options listed also when it is missing. Returns "" when the
// value is missing or not one of `allowed` (the error is recorded).
std::string RequiredChoice(const ConfigTable& t, std::string_view key,
                           const std::vector<std::string>& allowed) {
  const std::string rule = fmt::format("one of: {}", fmt::join(allowed, ", "));
  if (!t.Has(key)) {
    t.Error(key, "missing; expected " + rule);
    return {};
  }
  const std::string v = t.String(key);
  for (const auto& a : allowed)
    if (a == v) return v;
  t.Error(key, "must be " + rule);
  return {};
}

// kind = "iso8608": the parameters, checked, then the generated tracks (only when every
// value is valid, so that a bad one never costs a generation).
void ReadIso8608(const ConfigTable& t, ProfileFeature& f) {
  Iso8608Params& p = f.iso;
  bool ok = true;
  auto fail = [&](std::string_view key, const std::string& rule) {
    t.Error(key, rule);
    ok = false;
  };
  f.s0 = t.QuantityOr("position", dim::kLength, 0.0);
  const bool by_class = t.Has("class"), by_value = t.Has("gd_n0");
  if (by_class && by_value) {
    t.String("class");
    t.OptionalQuantity("gd_n0", dim::kDisplacementPsd);
    fail("gd_n0", "give class or gd_n0, not both");
  } else if (by_class) {
    std::vector<std::string> names;
    for (const auto& c : IsoRoughnessClasses()) names.emplace_back(1, c.name);
    p.roughness_class = RequiredChoice(t, "class", names);
    ok &= !p.roughness_class.empty();
    for (const auto& c : IsoRoughnessClasses())
      if (p.roughness_class == std::string(1, c.name)) p.gd_n0 = c.mean;
  } else if (by_value) {
    p.gd_n0 = t.Quantity("gd_n0", dim::kDisplacementPsd, Check::kPositive);
  } else {
    fail("class", "missing; expected class = \"A\" .. \"H\" (ISO 8608) or gd_n0 = \"16e-6 m^3\" "
                  "(Gd at n0 = 0.1 cycles/m)");
  }
  ok &= p.gd_n0 > 0 && std::isfinite(p.gd_n0);

  p.waviness = t.NumberOr("waviness", 2.0);
  if (!(p.waviness > 0 && p.waviness <= 6))
    fail("waviness", "must be in (0, 6] (ISO 8608: 2; measured roads 1.5 to 3.5)");
  p.length = t.Quantity("length", dim::kLength, Check::kPositive);
  ok &= p.length > 0 && std::isfinite(p.length);
  if (!t.Has("seed")) {
    fail("seed", "missing; expected an integer >= 0 (the same seed gives the same road)");
  } else {
    const long long seed = t.Integer("seed");
    if (seed < 0) fail("seed", "must be >= 0");
    p.seed = static_cast<std::uint64_t>(std::max(0LL, seed));
  }
  p.paths = RequiredChoice(t, "paths", {"identical", "independent", "coherent"});
  ok &= !p.paths.empty();
  if (p.paths == "coherent") {
    p.track = t.Quantity("track", dim::kLength, Check::kPositive);
    ok &= p.track > 0 && std::isfinite(p.track);
  } else if (t.Has("track")) {
    t.OptionalQuantity("track", dim::kLength);
    fail("track", "only for paths = \"coherent\" (the distance of the wheel paths)");
  }
  p.n_min = t.QuantityOr("n_min", dim::kSpatialFrequency, p.n_min, Check::kPositive);
  p.n_max = t.QuantityOr("n_max", dim::kSpatialFrequency, p.n_max, Check::kPositive);
  ok &= p.n_min > 0 && p.n_max > 0;
  if (ok && !(p.n_max > p.n_min))
    fail("n_max", fmt::format("n_max {:g} cycles/m must be > n_min {:g} cycles/m", p.n_max, p.n_min));
  p.spacing = t.QuantityOr("spacing", dim::kLength, ok ? Iso8608DefaultSpacing(p.n_max) : 0.05,
                           Check::kPositive);
  ok &= p.spacing > 0 && std::isfinite(p.spacing);
  if (ok && p.spacing > 0.25 / p.n_max * (1 + 1e-9))
    fail("spacing", fmt::format("must be <= 1/(4 n_max) = {:g} m (4 samples per shortest "
                                "wavelength; default {:g} m)",
                                0.25 / p.n_max, Iso8608DefaultSpacing(p.n_max)));
  if (ok && p.length / p.spacing > 4194304.0)  // 2^22 samples
    fail("length", fmt::format("{:g} m at spacing {:g} m is {:.0f} samples; at most 4194304",
                               p.length, p.spacing, std::ceil(p.length / p.spacing)));
  if (ok && p.n_max * p.length < 1.0)
    fail("length", fmt::format("{:g} m holds no harmonic of the band (needs > 1/n_max = {:g} m)",
                               p.length, 1.0 / p.n_max));
  if (!ok) return;

  // One period of N samples; the feature keeps stations 0 .. M·dx >= length.
  const std::size_t n = Iso8608PeriodSamples(p.length, p.spacing);
  const std::size_t m = static_cast<std::size_t>(std::ceil(p.length / p.spacing - 1e-9));
  Iso8608Tracks tracks = GenerateIso8608(p, n);
  f.s.resize(m + 1);
  f.z.resize(m + 1);
  f.z_right.resize(m + 1);
  for (std::size_t j = 0; j <= m; ++j) {
    f.s[j] = static_cast<double>(j) * p.spacing;
    f.z[j] = tracks.left[j % n];
    f.z_right[j] = tracks.right[j % n];
  }
}

ProfileFeature ReadFeature(const ConfigTable& t) {
  ProfileFeature f;
  f.origin = t.Origin();
  f.by_program = t.SetByProgram();
  f.kind = RequiredChoice(t, "kind", ProfileFeatureKinds());
  f.path = f.kind == "iso8608" && !t.Has("path") ? "both" : RequiredChoice(t, "path", kPaths);

  if (f.kind == "iso8608") {
    ReadIso8608(t, f);
    return f;
  }

  if (f.kind.empty()) {
    // Kind missing or unknown (already reported): check the keys it could have had, without
    // requiring any, so that the one mistake is not buried under "unknown key" noise.
    for (const char* key : {"position", "length", "height", "offset"})
      t.OptionalQuantity(key, dim::kLength);
    t.StringOr("file", "");
    return f;
  }

  if (f.kind == "measured") {
    f.s0 = t.QuantityOr("offset", dim::kLength, 0.0);
    f.scale = t.QuantityOr("scale", dim::kNone, 1.0, Check::kNonNegative);
    std::filesystem::path p = t.Path("file");
    std::error_code ec;
    if (p.empty() || !std::filesystem::exists(p, ec)) return f;  // Path() reported it
    if (!std::filesystem::is_regular_file(p, ec)) {
      t.Error("file", fmt::format("{} is not a file; expected a CSV file", p.string()));
      return f;
    }
    f.file = p;
    try {
      ProfileSamples samples = ReadProfileCsv(p);
      f.s = std::move(samples.s);
      f.z = std::move(samples.z);
      for (double& z : f.z) z *= f.scale;
    } catch (const InputError& e) {
      std::string lines = e.what();
      for (std::size_t i = 0; (i = lines.find('\n', i)) != std::string::npos; i += 3)
        lines.replace(i, 1, "\n  ");
      t.Error("file", "malformed profile file:\n  " + lines);
    }
    return f;
  }

  f.s0 = t.Quantity("position", dim::kLength);
  f.height = t.Quantity("height", dim::kLength);
  if (f.kind != "step") f.length = t.Quantity("length", dim::kLength, Check::kPositive);
  return f;
}

}  // namespace

ProfileSpec ReadProfile(const ConfigTable& t) {
  ProfileSpec spec;
  spec.name = t.String("name");
  spec.description = t.StringOr("description", "");
  for (const ConfigTable& ft : t.Tables("feature")) spec.features.push_back(ReadFeature(ft));
  return spec;
}

std::vector<ProfileSpec> ReadProfiles(const ConfigTable& parent) {
  std::vector<ProfileSpec> out;
  std::map<std::string, std::size_t> seen;
  const std::vector<ConfigTable> tables = parent.Tables("profile");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    out.push_back(ReadProfile(tables[i]));
    const std::string& name = out.back().name;
    if (name.empty()) continue;
    auto [it, inserted] = seen.emplace(name, i);
    if (!inserted)
      tables[i].Error("name", fmt::format("a profile of this name is already defined ({}, line {})",
                                          tables[it->second].key_path(), tables[it->second].line()));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// CSV

namespace {

constexpr std::string_view kUnitsAccepted = "m, mm, ft, in";

// Length factor [m per unit] of a header unit, or NaN.
double UnitFactor(std::string_view u) {
  if (u == "m") return 1.0;
  if (u == "mm") return 1e-3;
  if (u == "ft") return unit::kFoot;
  if (u == "in") return unit::kInch;
  return NAN;
}

}  // namespace

// The generic reader (core/csv_table.hpp) splits the file into located records; this adds
// what a profile is: the two-column header with its units, finite numbers, increasing
// stations, at least two rows.
ProfileSamples ReadProfileCsv(const std::filesystem::path& file) {
  const std::string name = file.string();
  const std::string text = ReadTextFile(file, "profile file");
  CsvProblems problems(name);
  const CsvTable t = ParseCsvTable(text, name, problems);
  if (t.header_line == 0)
    throw InputError(fmt::format(
        "{}: no header; expected \"station_<unit>,elevation_<unit>\" and at least two rows", name));

  // The header: its problems alone (rows read against a wrong header would only add noise).
  CsvProblems header(name);
  const std::string expected = fmt::format(
      "expected the header \"station_<unit>,elevation_<unit>\" with unit one of {}, e.g. "
      "\"station_ft,elevation_in\"",
      kUnitsAccepted);
  double factors[2] = {NAN, NAN};
  if (t.header.size() != 2) {
    header.Add(t.header_line, fmt::format("header \"{}\" has {} column{}; {}", fmt::join(t.header, ","),
                                          t.header.size(), t.header.size() == 1 ? "" : "s", expected));
  } else {
    const std::string_view names[2] = {"station_", "elevation_"};
    for (int c = 0; c < 2; ++c) {
      const std::string& col = t.header[static_cast<std::size_t>(c)];
      if (!col.starts_with(names[c])) {
        header.Add(t.header_line, fmt::format("column {} is \"{}\"; {}", c + 1, col, expected));
        continue;
      }
      const std::string_view u = std::string_view(col).substr(names[c].size());
      factors[c] = UnitFactor(u);
      if (std::isnan(factors[c]))
        header.Add(t.header_line, fmt::format("unknown unit \"{}\" in column \"{}\"; accepted units: {}",
                                              u, col, kUnitsAccepted));
    }
  }
  header.ThrowIfAny();

  ProfileSamples out;
  double prev_station = NAN;  // in the file's unit, from the previous good row
  int prev_line = 0;
  for (const CsvTable::Row& r : t.rows) {  // every row has two fields (others are problems)
    double station = 0.0, elevation = 0.0;
    const std::string bad_s = ParseCsvNumber(r.fields[0], station);
    const std::string bad_z = ParseCsvNumber(r.fields[1], elevation);
    if (!bad_s.empty()) problems.Add(r.line, fmt::format("station \"{}\" {}", r.fields[0], bad_s));
    if (!bad_z.empty()) problems.Add(r.line, fmt::format("elevation \"{}\" {}", r.fields[1], bad_z));
    if (!bad_s.empty() || !bad_z.empty()) continue;
    if (prev_line > 0 && !(station > prev_station)) {
      problems.Add(r.line, fmt::format("station {} is not greater than {} (line {}); stations must "
                                       "strictly increase",
                                       r.fields[0], prev_station, prev_line));
      continue;
    }
    // Bounds that no road breaks (a wrong unit or a corrupt value does): beyond them the
    // periodogram and the IRI overflow.
    if (!(std::abs(elevation * factors[1]) <= kMaxProfileElevation)) {
      problems.Add(r.line, fmt::format("elevation {} is beyond ±{:g} m; check the value and the column's unit",
                                       r.fields[1], kMaxProfileElevation));
      continue;
    }
    if (!(std::abs(station * factors[0]) <= kMaxProfileStation)) {
      problems.Add(r.line, fmt::format("station {} is beyond ±{:g} m; check the value and the column's unit",
                                       r.fields[0], kMaxProfileStation));
      continue;
    }
    prev_station = station;
    prev_line = r.line;
    out.s.push_back(station * factors[0]);
    out.z.push_back(elevation * factors[1]);
  }
  if (problems.empty() && out.s.size() < 2)
    problems.Add(t.header_line, fmt::format("{} data row(s) after the header; expected at least 2",
                                            out.s.size()));
  problems.ThrowIfAny();
  return out;
}

}  // namespace vbi
