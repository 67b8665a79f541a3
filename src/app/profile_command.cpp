// profile_command.cpp — `vbi profile`: sample a profile's wheel paths on a uniform grid, write
// them, estimate their PSD (linear detrend, Hann window, one-sided periodogram, third-octave
// bands), fit the ISO 8608 class, compute the ASTM E1926 IRI, plot through gnuplot.
#include "profile_command.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <iostream>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/compare/fft.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/output.hpp"
#include "vbi/observe/gnuplot.hpp"
#include "vbi/road/iri.hpp"
#include "vbi/road/iso8608.hpp"
#include "vbi/road/road_profile.hpp"
#include "vbi/study/experiment.hpp"

namespace fs = std::filesystem;

namespace vbi {
namespace {

constexpr double kFinestGrid = 0.05;         // [m] the coarsest grid used (20 samples per m)
constexpr double kFinestResolved = 1e-3;     // [m] the finest grid used (a tyre resolves no finer)
constexpr std::size_t kMaxSamples = 4000000;  // 4e6 samples: 200 km at 5 cm
constexpr std::size_t kMinSamples = 16;       // a periodogram and an IRI need a record
constexpr double kIsoLow = 0.011, kIsoHigh = 2.83;  // ISO 8608's classification band [cycles/m]

struct Track {
  std::string name;
  std::vector<double> z;  // [m]
  std::vector<double> psd;  // [m^3], at n_
  PsdBands bands;
  IsoClassEstimate iso;
  double iri = NAN;  // [m/km]
  std::string iri_note;
};

// Largest 2^a 3^b 5^c <= n (a fast FFT length).
std::size_t SmoothLength(std::size_t n) {
  std::size_t best = 1;
  for (std::size_t p2 = 1; p2 <= n; p2 *= 2)
    for (std::size_t p3 = p2; p3 <= n; p3 *= 3)
      for (std::size_t p5 = p3; p5 <= n; p5 *= 5) best = std::max(best, p5);
  return best;
}

// One-sided PSD [m^3] at n_k = k/(M dx), k = 1 .. M/2 - 1, of the first M samples: linear
// trend removed, periodic Hann window w, G_k = 2 |X_k|² dx / (M·mean(w²)).
std::vector<double> Periodogram(const std::vector<double>& z, std::size_t m, double dx) {
  std::vector<double> y(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(m));
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const double x = static_cast<double>(j);
    sx += x, sy += y[j], sxx += x * x, sxy += x * y[j];
  }
  const double md = static_cast<double>(m);
  const double slope = (md * sxy - sx * sy) / (md * sxx - sx * sx), icpt = (sy - slope * sx) / md;
  double u = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const double w = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(j) / md));
    y[j] = (y[j] - icpt - slope * static_cast<double>(j)) * w;
    u += w * w;
  }
  u /= md;
  const std::vector<std::complex<double>> x = ForwardFft(y);
  std::vector<double> g(m / 2);
  for (std::size_t k = 1; k < m / 2; ++k) g[k] = 2.0 * std::norm(x[k]) * dx / (md * u);
  return g;
}

void WriteProfilePlot(const OutputDir& out, const std::string& title, const std::vector<Track>& t) {
  std::ofstream gp = out.Open("profile.gp");
  fmt::print(gp, "set terminal svg size 1000,420 dynamic enhanced font 'Helvetica,11' background rgb 'white'\n"
                 "set output 'profile.svg'\nset datafile separator ','\n"
                 "set title \"{}\"\nset xlabel 'station [m]'\nset ylabel 'elevation [mm]'\n"
                 "set grid\nset key top left\n",
             GnuplotText(title));
  std::vector<std::string> items;
  const char* colours[] = {"#1f5fa8", "#b03a2e", "#2e7d32"};
  for (std::size_t i = 0; i < t.size(); ++i)
    items.push_back(fmt::format("'profile.csv' skip 1 using 1:{} with lines lw 1 lc rgb '{}' title '{}'",
                                i + 2, colours[i % 3], t[i].name));
  fmt::print(gp, "plot {}\n", fmt::join(items, ", \\\n     "));
}

void WritePsdPlot(const OutputDir& out, const std::string& title, const std::vector<Track>& t,
                  double n_lo, double n_hi) {
  std::ofstream gp = out.Open("psd.gp");
  fmt::print(gp, "set terminal svg size 900,640 dynamic enhanced font 'Helvetica,11' background rgb 'white'\n"
                 "set output 'psd.svg'\nset datafile separator ','\n"
                 "set title \"{}\"\nset logscale xy\nset format y '10^{{%L}}'\n"
                 "set xlabel 'spatial frequency n [cycles/m]'\n"
                 "set ylabel 'displacement PSD G_d(n) [m^3]'\nset grid\nset key bottom left\n"
                 "set xrange [{:g}:{:g}]\n",
             GnuplotText(title), n_lo, n_hi);
  // ISO 8608 class bounds (w = 2) and the class letters between them.
  const auto& classes = IsoRoughnessClasses();
  double ymin = std::numeric_limits<double>::infinity(), ymax = 0;
  for (const auto& c : classes) {
    if (c.lower > 0)
      fmt::print(gp, "b{} = {:g}\n", c.name, c.lower);
    const double nl = std::sqrt(n_lo * n_hi) * 0.35;
    fmt::print(gp, "set label '{}' at {:g},{:g} center tc rgb '#555555'\n", c.name, nl,
               IsoPsd(c.mean, 2.0, nl));
    ymin = std::min(ymin, IsoPsd(classes.front().mean, 2.0, n_hi) / 4);
    ymax = std::max(ymax, IsoPsd(classes.back().mean, 2.0, n_lo) * 4);
  }
  fmt::print(gp, "set yrange [{:g}:{:g}]\n", ymin, ymax);
  std::vector<std::string> items;
  const char* colours[] = {"#1f5fa8", "#b03a2e", "#2e7d32"};
  const char* light[] = {"#a9c4e8", "#e8b3ad", "#b6dbb8"};
  for (std::size_t i = 0; i < t.size(); ++i)
    items.push_back(fmt::format("'psd.csv' skip 1 using 1:{} with lines lw 0.5 lc rgb '{}' title '{} periodogram'",
                                i + 2, light[i % 3], t[i].name));
  for (std::size_t i = 0; i < t.size(); ++i)
    items.push_back(fmt::format("'psd_bands.csv' skip 1 using 1:{} with linespoints pt 7 ps 0.6 lw 2 "
                                "lc rgb '{}' title '{} third-octave bands'",
                                i + 2, colours[i % 3], t[i].name));
  for (const auto& c : classes)
    if (c.lower > 0)
      items.push_back(fmt::format("b{}*(x/{:g})**-2 with lines dt 2 lw 1 lc rgb '#777777' {}", c.name,
                                  kIsoN0, c.name == 'B' ? "title 'ISO 8608 class bounds (w = 2)'" : "notitle"));
  fmt::print(gp, "plot {}\n", fmt::join(items, ", \\\n     "));
}

}  // namespace

int CmdProfile(const std::string& file, const std::string& profile, std::string out_dir, bool force) {
  // A query: without --out it replaces its own previous answer (out/profile_...); an explicit
  // --out keeps the --force rule of every output folder (as vbi modes).
  if (out_dir.empty()) force = true;
  ProfileSpec spec;
  std::vector<Track> tracks;
  std::vector<RoadProfile> roads;
  double s_begin = std::numeric_limits<double>::infinity(), s_end = -s_begin;
  std::string what;
  if (fs::path(file).extension() == ".csv") {
    ProfileSamples samples = ReadProfileCsv(file);
    ProfileFeature f;
    f.kind = "measured";
    f.path = "both";
    f.file = file;
    f.s = std::move(samples.s);
    f.z = std::move(samples.z);
    spec.name = fs::path(file).stem().string();
    spec.features.push_back(std::move(f));
    roads.emplace_back(spec, "left", 0.0);
    tracks.push_back({"profile"});
    what = fmt::format("measured profile {}", file);
    if (out_dir.empty()) out_dir = (fs::path("out") / ("profile_" + spec.name)).string();
  } else {
    const ExperimentSpec e = LoadExperimentFile(file);
    std::vector<std::string> names;
    for (const auto& p : e.profiles) names.push_back(p.name);
    std::string name = profile;
    if (name.empty() && names.size() == 1) name = names.front();
    if (name.empty() || std::find(names.begin(), names.end(), name) == names.end())
      throw InputError(fmt::format("{}: {}; the profiles are: {}", file,
                                   name.empty() ? "which profile? give --profile NAME"
                                                : fmt::format("--profile {}: no such profile", name),
                                   fmt::join(names, ", ")));
    spec = e.Profile(name);
    roads.emplace_back(spec, "left", 0.0);
    roads.emplace_back(spec, "right", 0.0);
    tracks.push_back({"left"});
    tracks.push_back({"right"});
    // The route: from station 0 to the deck's end (or the route's length).
    s_begin = 0.0;
    s_end = e.has_bridge() ? e.approach_length + LoadBridgeFile(e.bridge_file).length() : e.route_length;
    what = fmt::format("profile \"{}\" of {}", name, file);
    if (out_dir.empty()) out_dir = (fs::path("out") / ("profile_" + e.name + "_" + name)).string();
  }

  // Grid: the route and every feature; spacing 0.25 m / k, at most the finest sample spacing,
  // but not below 1 mm: a tyre (and a profilometer) resolves nothing finer, and a finer
  // spacing is most often a unit mistake in the stations.
  double finest = kFinestGrid;
  for (const auto& f : spec.features)
    if (f.s.size() >= 2)
      finest = std::min(finest, (f.s.back() - f.s.front()) / static_cast<double>(f.s.size() - 1));
  if (finest < kFinestResolved) {
    fmt::print(std::cerr, "warning: {}: samples {:.3g} m apart, finer than a tyre resolves; sampled at {:g} m "
                          "(check the stations' unit)\n", what, finest, kFinestResolved);
    finest = kFinestResolved;
  }
  for (const auto& r : roads)
    if (!r.empty()) {
      s_begin = std::min(s_begin, r.extent().first);
      s_end = std::max(s_end, r.extent().second);
    }
  if (!(s_end > s_begin)) throw InputError(fmt::format("{}: the profile has no extent to sample", what));
  const double dx = kIriBaseLength / std::ceil(kIriBaseLength / finest - 1e-9);
  const double samples = std::floor((s_end - s_begin) / dx + 1e-9) + 1;
  if (samples > static_cast<double>(kMaxSamples))
    throw InputError(fmt::format("{}: {:.0f} samples at {:g} m; at most {}", what, samples, dx, kMaxSamples));
  if (samples < static_cast<double>(kMinSamples))
    throw InputError(fmt::format("{}: {:.3g} m long: too short to sample (at least {} samples of {:g} m; "
                                 "check the stations' unit)", what, s_end - s_begin, kMinSamples, dx));
  const auto n_samples = static_cast<std::size_t>(samples);
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    tracks[i].z.resize(n_samples);
    for (std::size_t j = 0; j < n_samples; ++j)
      tracks[i].z[j] = roads[i].Elevation(s_begin + static_cast<double>(j) * dx);
  }

  // PSD and class over ISO 8608's band (within a generated profile's own band), IRI.
  const std::size_t m = SmoothLength(n_samples);
  const double record = static_cast<double>(m) * dx, dn = 1.0 / record;
  double fit_lo = std::max(kIsoLow, 4.0 * dn), fit_hi = std::min(kIsoHigh, 0.25 / dx);
  for (const auto& f : spec.features)
    if (f.kind == "iso8608") {
      fit_lo = std::max(fit_lo, f.iso.n_min);
      fit_hi = std::min(fit_hi, f.iso.n_max);
    }
  std::vector<double> n(m / 2);
  for (std::size_t k = 0; k < n.size(); ++k) n[k] = static_cast<double>(k) * dn;
  const std::vector<double> n_used(n.begin() + 1, n.end());
  for (auto& t : tracks) {
    t.psd = Periodogram(t.z, m, dx);
    const std::vector<double> g(t.psd.begin() + 1, t.psd.end());
    if (fit_lo < fit_hi) {  // else the record is too short for the band: no class
      t.bands = OctaveBands(n_used, g, fit_lo, fit_hi);
      t.iso = EstimateIsoClass(t.bands);
    }
    try {
      t.iri = InternationalRoughnessIndex(t.z, dx);
    } catch (const InputError& e) {
      t.iri_note = e.what();
    }
  }

  OutputDir out(out_dir, force);
  {
    std::ofstream csv = out.Open("profile.csv");
    csv << "station_m";
    for (const auto& t : tracks) csv << "," << t.name << "_elevation_mm";
    csv << "\n";
    for (std::size_t j = 0; j < n_samples; ++j) {
      fmt::print(csv, "{:.6f}", s_begin + static_cast<double>(j) * dx);
      for (const auto& t : tracks) fmt::print(csv, ",{:.6g}", t.z[j] * 1e3);
      csv << "\n";
    }
  }
  {
    std::ofstream csv = out.Open("psd.csv");
    csv << "n_cycles_per_m";
    for (const auto& t : tracks) csv << "," << t.name << "_psd_m3";
    csv << "\n";
    for (std::size_t k = 1; k < n.size(); ++k) {
      fmt::print(csv, "{:.8g}", n[k]);
      for (const auto& t : tracks) fmt::print(csv, ",{:.6g}", t.psd[k]);
      csv << "\n";
    }
  }
  {
    std::ofstream csv = out.Open("psd_bands.csv");
    csv << "n_cycles_per_m";
    for (const auto& t : tracks) csv << "," << t.name << "_psd_m3";
    for (const auto& t : tracks) csv << "," << t.name << "_bins";
    csv << "\n";
    for (std::size_t b = 0; b < tracks.front().bands.n.size(); ++b) {
      fmt::print(csv, "{:.8g}", tracks.front().bands.n[b]);
      for (const auto& t : tracks) fmt::print(csv, ",{:.6g}", b < t.bands.psd.size() ? t.bands.psd[b] : NAN);
      for (const auto& t : tracks) fmt::print(csv, ",{}", b < t.bands.count.size() ? t.bands.count[b] : 0);
      csv << "\n";
    }
  }
  WriteProfilePlot(out, what, tracks);
  WritePsdPlot(out, what, tracks, std::max(n[1], 0.005), std::max(2.0 * n[1], std::min(n.back(), 10.0)));
  std::vector<std::string> failures;
  for (const char* gp : {"profile.gp", "psd.gp"})
    if (const std::string f = RunGnuplot(out.staging(), gp); !f.empty())
      failures.push_back(fmt::format("{} not rendered: {}", gp, f));
  out.Commit();

  fmt::print("{}: stations {:.3f} to {:.3f} m at {:.4g} m ({} samples); PSD over {:.1f} m, class "
             "fit {}\n",
             what, s_begin, s_begin + static_cast<double>(n_samples - 1) * dx, dx, n_samples, record,
             fit_lo < fit_hi ? fmt::format("{:.3g} to {:.3g} cycles/m", fit_lo, fit_hi) : std::string("none"));
  for (const auto& t : tracks) {
    const std::string iri = std::isnan(t.iri) ? "IRI n/a (" + (t.iri_note.empty() ? "not finite" : t.iri_note) + ")"
                                              : fmt::format("IRI {:.3f} m/km ({:.1f} in/mi)", t.iri,
                                                            t.iri * kInPerMiPerMPerKm);
    const std::string iso = t.iso.roughness_class.empty()
                                ? fit_lo < fit_hi ? "ISO 8608 class n/a (fewer than 2 bands)"
                                                  : fmt::format("ISO 8608 class n/a (the {:.3g} m record is too "
                                                                "short for the band from {:g} cycles/m)", record, kIsoLow)
                                : fmt::format("Gd(n0) {:.3g}e-6 m^3 (w = 2; free fit w = {:.2f}, {} bands): "
                                              "ISO 8608 class {}",
                                              t.iso.gd_n0 * 1e6, t.iso.waviness, t.iso.bands,
                                              t.iso.roughness_class);
    fmt::print("  {:<7} {}; {}\n", t.name, iri, iso);
  }
  for (const auto& f : failures) fmt::print(std::cerr, "{}\n", f);
  fmt::print("wrote {}\n", out_dir);
  return 0;
}

}  // namespace vbi
