// study_plots.cpp — one gnuplot script for every plot of a study, over decimated data
// (study_plots.hpp). The time a study takes is the solver's, not the plotter's: gnuplot reads
// ~2000 rows per run once per plot instead of the full 14 000-row history 14 times.
#include "vbi/report/study_plots.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "vbi/core/output_units.hpp"
#include "vbi/core/units.hpp"
#include "vbi/observe/gnuplot.hpp"
#include "vbi/observe/run_metrics.hpp"

namespace vbi {
namespace fs = std::filesystem;

namespace {

// Distinct colours (Okabe–Ito, then a few more), cycled.
const std::vector<std::string> kColours = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00",
                                           "#56B4E9", "#000000", "#8C564B", "#7F7F7F", "#BCBD22"};
std::string Colour(std::size_t i) { return kColours[i % kColours.size()]; }
// Deck start/end markers: thick, dash-dot, orange; the grid is thin dotted gray.
constexpr const char* kDeckStyle = "nohead lw 2 dt 4 lc rgb '#E66100' front";

// A gnuplot single-quoted string (non-enhanced text: only the quote is special).
std::string Q(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string Join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

// Row r of `h` in the output units, as CSV cells.
void WriteRow(const TimeHistory& h, int r, const OutputUnits& u, std::ostream& os) {
  for (int c = 0; c < h.ncols(); ++c)
    os << (c ? "," : "") << fmt::format("{:.7g}", u.FromSi(h.channels[static_cast<std::size_t>(c)].quantity, h.at(r, c)));
}

// One plot, drawn into every format asked for.
struct Plot {
  std::string name;  // file stem
  int width = 1000, height = 700;
  std::string body;  // gnuplot commands after the output is set
};

void EmitPlot(const Plot& p, bool png, std::ostream& gp) {
  for (const std::string ext : {"svg", "png"}) {
    if (ext == "png" && !png) continue;
    gp << "reset\n";
    if (ext == "svg")
      gp << fmt::format("set terminal svg size {},{} dynamic noenhanced font 'sans,12'\n", p.width,
                        p.height);
    else
      gp << fmt::format("set terminal pngcairo size {},{} noenhanced font 'sans,10'\n", p.width,
                        p.height);
    gp << "set output " << Q(p.name + "." + ext) << "\n";
    gp << "set datafile separator ','\nset grid lw 0.5 dt 3 lc rgb '#BBBBBB'\n";
    gp << p.body << "unset multiplot\nunset output\n";
  }
}

// Style of a link's curve: one colour per axle (the name without its side letter), the left
// side dashed (a symmetric truck's left curve lies on its right one).
std::string LinkStyle(const std::string& name, std::map<std::string, std::size_t>& colours) {
  const bool left = name.size() > 1 && name.back() == 'L';
  const bool side = name.size() > 1 && (name.back() == 'L' || name.back() == 'R');
  const std::string axle = side ? name.substr(0, name.size() - 1) : name;
  const std::size_t ci = colours.try_emplace(axle, colours.size()).first->second;
  return fmt::format("lw 1.5 {}lc rgb '{}'", left ? "dt 2 " : "", Colour(ci));
}

// Time of the first row where channel `c` minus `offset` reaches `s` (NaN if never).
double TimeAt(const TimeHistory& h, int c, double offset, double s) {
  for (int r = 0; r < h.nrows(); ++r)
    if (h.at(r, c) - offset >= s) return h.at(r, h.layout.time);
  return NAN;
}

// Plain stride decimation of some columns (for x–y plots, where min/max per column would
// pair values of different rows).
void WriteStrided(const TimeHistory& h, const std::vector<int>& cols, int points, const OutputUnits& u,
                  std::ostream& os) {
  std::vector<std::string> names;
  for (int c : cols) {
    const Channel& ch = h.channels[static_cast<std::size_t>(c)];
    names.push_back(u.Column(ch.stem, ch.quantity));
  }
  os << Join(names, ",") << "\n";
  const int stride = std::max(1, h.nrows() / std::max(1, points));
  for (int r = 0; r < h.nrows(); r += stride) {
    for (std::size_t k = 0; k < cols.size(); ++k)
      os << (k ? "," : "")
         << fmt::format("{:.7g}", u.FromSi(h.channels[static_cast<std::size_t>(cols[k])].quantity, h.at(r, cols[k])));
    os << "\n";
  }
}

// The plots of one run; writes its data files, returns the plots.
std::vector<Plot> RunPlots(const StudyModel& m, const RunOutcome& r, const fs::path& dir) {
  const VehicleModel& v = m.VehicleOf(r.spec);
  const TimeHistory& h = r.history;
  const std::string& name = r.spec.name;
  const OutputUnits u(m.experiment.output_units);
  const std::string su = u.Symbol(OutQty::kStation);
  std::vector<Plot> out;
  if (h.nrows() == 0) return out;
  const HistoryLayout& lay = h.layout;
  const int cf = lay.front_station;  // the same channels in `d`
  const int ng = static_cast<int>(m.bridge_spec.gauges.size());

  // Decimated history plus the static-crawl deflection of each gauge at each kept row.
  const TimeHistory d = DecimateHistory(h, kPlotPoints);
  std::vector<int> gauge_col, static_col;
  for (int k = 0; k < ng; ++k)
    gauge_col.push_back(k < static_cast<int>(lay.gauge_deflection.size()) ? lay.gauge_deflection[static_cast<std::size_t>(k)] : -1);
  const std::string gauge_unit = u.Suffix(OutQty::kDisplacement);
  std::vector<std::vector<double>> crawl;  // per row, per gauge [m]
  if (ng > 0 && m.experiment.has_bridge() && cf >= 0) {
    const Crossing c = MakeCrossing(m, r.spec);
    const StaticCrawl sc(c, m.gauge_influence.get());
    for (int row = 0; row < d.nrows(); ++row) crawl.push_back(sc.Deflections(d.at(row, cf)));
  }
  {
    std::ofstream os(dir / "data" / (name + ".csv"));
    std::vector<std::string> cols = d.ColumnNames(u);
    for (int k = 0; k < ng && !crawl.empty(); ++k)
      cols.push_back(u.Column(m.bridge_spec.gauges[static_cast<std::size_t>(k)].name + "_static", OutQty::kDisplacement));
    os << Join(cols, ",") << "\n";
    for (int row = 0; row < d.nrows(); ++row) {
      WriteRow(d, row, u, os);
      for (double s : crawl.empty() ? std::vector<double>{} : crawl[static_cast<std::size_t>(row)])
        os << "," << fmt::format("{:.7g}", u.FromSi(OutQty::kDisplacement, s));
      os << "\n";
    }
  }
  for (int k = 0; k < ng && !crawl.empty(); ++k) static_col.push_back(d.ncols() + k);
  const std::string csv = Q("data/" + name + ".csv");

  const bool bridge = m.experiment.has_bridge();
  // Deck start and end [m], and in the output unit (plots over station).
  const double deck0_si = m.experiment.approach_length;
  const double deck1_si = m.experiment.approach_length + (bridge ? m.bridge->length() : 0);
  const double deck0 = u.FromSi(OutQty::kStation, m.experiment.approach_length);
  const double deck1 = u.FromSi(OutQty::kStation, m.experiment.approach_length + (bridge ? m.bridge->length() : 0));
  std::string deck_marks;
  if (bridge)
    deck_marks = fmt::format(
        "set arrow from {0},graph 0 to {0},graph 1 {2}\nset arrow from {1},graph 0 to {1},graph 1 {2}\n"
        "set label 'deck start' at {0},graph 1 offset 0.5,-0.8 tc rgb '#E66100' front\n"
        "set label 'deck end' at {1},graph 1 offset 0.5,-0.8 tc rgb '#E66100' front\n",
        deck0, deck1, kDeckStyle);

  // Tyre force vs station: ratio, absolute force, profile. Axles share a colour; left tyres
  // dashed with open circles (a symmetric truck's left curve lies on its right one).
  if (cf >= 0) {
    std::map<long long, std::size_t> axle_colour;
    double smin = 1e300, smax = -1e300;
    const double f0 = u.FromSi(OutQty::kStation, h.at(0, cf));
    const double f1 = u.FromSi(OutQty::kStation, h.at(h.nrows() - 1, cf));
    std::vector<std::string> ratio, force;
    const std::string force_unit = u.Suffix(OutQty::kForce);
    for (std::size_t ti = 0; ti < v.tyres().size(); ++ti) {
      const Tyre& t = v.tyres()[ti];
      const int c = ti < lay.tyre_force.size() ? lay.tyre_force[ti] : -1;
      if (c < 0) continue;
      const double x = u.FromSi(OutQty::kStation, t.point.x);
      smin = std::min(smin, f0 - x);
      smax = std::max(smax, f1 - x);
      const std::size_t ci =
          axle_colour.try_emplace(std::llround(x * 1000), axle_colour.size()).first->second;
      const bool left = t.path == "left";
      const std::string style =
          left ? fmt::format("with linespoints lw 1.5 dt 2 pt 6 ps 0.6 pi 60 lc rgb '{}'", Colour(ci))
               : fmt::format("with lines lw 1.5 lc rgb '{}'", Colour(ci));
      ratio.push_back(fmt::format("{} skip 1 using (${}-{:.6g}):(${}/{:.6g}) {} title {}", csv, cf + 1,
                                  x, c + 1, u.FromSi(OutQty::kForce, t.static_load), style, Q(t.name)));
      force.push_back(fmt::format("{} skip 1 using (${}-{:.6g}):{} {} title {}", csv, cf + 1, x,
                                  c + 1, style, Q(t.name)));
    }
    if (!ratio.empty()) {
      Plot p{name + "_forces", 1000, 900, ""};
      std::ostringstream b;
      b << "set multiplot title " << Q(name + ": tyre force vs station (left tyres dashed, open circles)") << "\n";
      b << fmt::format("set lmargin 12\nset rmargin 16\nset tmargin 0.5\nset bmargin 0.5\nset key outside right top\n"
                       "set xrange [{:.6g}:{:.6g}]\nset format x ''\n", smin, smax);
      b << deck_marks;
      int arrow = 10;
      for (const StudyUse& su : m.experiment.studies)  // the studies' instruments (scales)
        for (const double mark : su.study->RouteMarks(*su.settings)) {
          const double at = u.FromSi(OutQty::kStation, mark);
          b << fmt::format("set arrow {} from {},graph 0 to {},graph 1 nohead dt 3 lc 'gray40'\n", arrow++, at, at);
        }
      b << "set size 1,0.36\nset origin 0,0.58\nset ylabel 'tyre force / static'\n";
      b << "plot " << Join(ratio, ", \\\n     ") << "\n";
      b << "set size 1,0.26\nset origin 0,0.32\nset ylabel " << Q("tyre force [" + force_unit + "]") << "\n";
      b << "plot " << Join(force, ", \\\n     ") << "\n";
      b << "set size 1,0.30\nset origin 0,0.0\nset bmargin 3.5\nset format x '%g'\n";
      b << "set xlabel " << Q(bridge ? "station along the route [" + su + "] (deck between the orange lines)"
                                     : "station along the route [" + su + "]") << "\n";
      b << "set ylabel " << Q("profile [" + u.Symbol(OutQty::kDisplacement) + "]") << "\n";
      b << "plot " << Q("../profiles/" + r.spec.profile + ".csv")
        << " skip 1 using 1:3 with lines lc 'black' title 'right path', "
        << "'' skip 1 using 1:2 with lines dt 2 lc 'gray40' title 'left path'\n";
      p.body = b.str();
      out.push_back(std::move(p));
    }
  }

  // Gauges vs time: dynamic (solid) and static crawl (dashed), deck entry and exit times.
  if (ng > 0) {
    std::vector<std::string> g;
    for (int k = 0; k < ng; ++k) {
      const std::string& gn = m.bridge_spec.gauges[static_cast<std::size_t>(k)].name;
      if (gauge_col[static_cast<std::size_t>(k)] < 0) continue;
      g.push_back(fmt::format("{} skip 1 using 1:{} with lines lw 1.5 lc rgb '{}' title {}", csv,
                              gauge_col[static_cast<std::size_t>(k)] + 1, Colour(static_cast<std::size_t>(k)), Q(gn)));
      if (!static_col.empty())
        g.push_back(fmt::format("{} skip 1 using 1:{} with lines lw 1 dt 2 lc rgb '{}' title {}", csv,
                                static_col[static_cast<std::size_t>(k)] + 1, Colour(static_cast<std::size_t>(k)),
                                Q(gn + " static crawl")));
    }
    if (!g.empty()) {
      std::ostringstream b;
      b << "set title " << Q(name + ": girder deflection at the gauges (+ down); dashed: static crawl") << "\n";
      b << "set tmargin 3\nset key outside right top\nset xlabel 'time [s]'\n";
      b << "set ylabel " << Q("deflection [" + gauge_unit + "]") << "\n";
      if (bridge && cf >= 0) {
        double rear = 0;
        for (const Tyre& t : v.tyres()) rear = std::max(rear, t.point.x);
        const double on = TimeAt(h, cf, 0, deck0_si), off = TimeAt(h, cf, rear, deck1_si);
        int k = 0;
        for (const auto& [t, label] : {std::pair{on, "front axle on deck"}, std::pair{off, "last axle off deck"}})
          if (std::isfinite(t)) {
            b << fmt::format("set arrow {} from {},graph 0 to {},graph 1 {}\n", ++k, t, t, kDeckStyle);
            b << fmt::format("set label {} {} at {},graph 1 {} tc rgb '#E66100' front\n", k, Q(label), t,
                             k == 1 ? "offset 0.5,-0.8" : "right offset -0.5,-0.8");
          }
      }
      b << "plot " << Join(g, ", \\\n     ") << "\n";
      out.push_back({name + "_gauges", 1000, 620, b.str()});
    }
  }

  // Axle–frame displacements vs time.
  {
    std::vector<std::string> l;
    std::map<std::string, std::size_t> colours;
    for (std::size_t k = 0; k < v.links().size(); ++k) {
      const Link& ln = v.links()[k];
      const int c = k < lay.link_extension.size() ? lay.link_extension[k] : -1;
      if (c < 0) continue;
      l.push_back(fmt::format("{} skip 1 using 1:{} with lines {} title {}", csv, c + 1,
                              LinkStyle(ln.name, colours), Q(ln.name)));
    }
    if (!l.empty()) {
      std::ostringstream b;
      b << "set title " << Q(name + ": axle-frame relative displacement (+ = extension; left dashed)") << "\n";
      b << "set tmargin 3\nset key outside right top\nset xlabel 'time [s]'\n";
      b << "set ylabel " << Q("displacement [" + u.Suffix(OutQty::kDisplacement) + "]") << "\n";
      b << "plot " << Join(l, ", \\\n     ") << "\n";
      out.push_back({name + "_axle_frame", 1000, 620, b.str()});
    }
  }

  // Force–deflection loops of the suspensions with friction: spring + friction force against
  // the axle–frame displacement (the spring's own hysteresis; Fancher's envelopes for a leaf).
  {
    std::vector<int> cols;
    std::vector<std::string> loops;
    std::map<std::string, std::size_t> colours;
    for (std::size_t j = 0; j < v.link_laws().size(); ++j) {
      const auto& law = v.link_laws()[j];
      if (!law.law->friction()) continue;
      const Link& ln = v.links()[static_cast<std::size_t>(law.link)];
      const int ce = lay.link_extension.at(static_cast<std::size_t>(law.link));
      const int cfr = lay.law_force.at(j);
      cols.push_back(ce);
      cols.push_back(cfr);
      // spring force per displacement unit of the plot: lbf/in, or kN/mm
      const double k_plot = u.FromSi(OutQty::kStiffness, ln.stiffness) * (u.si() ? 1e-3 : 1.0);
      loops.push_back(fmt::format("{} skip 1 using {}:({:.8g}*${}+${}) with lines {} title {}",
                                  Q("data/" + name + "_loops.csv"), cols.size() - 1, k_plot,
                                  cols.size() - 1, cols.size(), LinkStyle(ln.name, colours), Q(ln.name)));
    }
    if (!loops.empty()) {
      std::ofstream os(dir / "data" / (name + "_loops.csv"));
      WriteStrided(h, cols, 4 * kPlotPoints, u, os);
      std::ostringstream b;
      b << "set title " << Q(name + ": suspension force-deflection loops (spring + friction, from static; left dashed)") << "\n";
      b << "set tmargin 3\nset key outside right top\n";
      b << "set xlabel " << Q("axle-frame displacement [" + u.Symbol(OutQty::kDisplacement) + "] (+ = extension)") << "\n";
      b << "set ylabel " << Q("spring + friction force [" + u.Symbol(OutQty::kForce) + "] (+ = pulls together)") << "\n";
      b << "plot " << Join(loops, ", \\\n     ") << "\n";
      out.push_back({name + "_suspension_loops", 1000, 620, b.str()});
    }
  }
  return out;
}

// Peak tyre force ratio vs speed: one colour per profile, one point type per coupling; the
// couplings other than "coupled" are drawn a little to the side of their speed so that the
// points of one speed do not stack in one column.
Plot SpeedPlot(const StudyModel& m, const std::vector<RunOutcome>& runs, const fs::path& dir) {
  std::vector<std::string> profiles, couplings;
  for (const auto& r : runs) {
    if (std::find(profiles.begin(), profiles.end(), r.spec.profile) == profiles.end())
      profiles.push_back(r.spec.profile);
    const std::string c = ToString(r.spec.coupling);
    if (std::find(couplings.begin(), couplings.end(), c) == couplings.end()) couplings.push_back(c);
  }
  const OutputUnits u(m.experiment.output_units);
  const std::string vu = u.Symbol(OutQty::kSpeed);
  double vmin = 1e300, vmax = -1e300;
  for (const auto& r : runs) {
    vmin = std::min(vmin, u.FromSi(OutQty::kSpeed, r.spec.speed));
    vmax = std::max(vmax, u.FromSi(OutQty::kSpeed, r.spec.speed));
  }
  const double step = std::max(0.5, (vmax - vmin) / 40);  // side offset [mph | km/h]
  std::ofstream dat(dir / "peak_force_vs_speed.dat");
  std::vector<std::string> plots;
  int idx = 0;
  auto point_type = [](const std::string& c) { return c == "coupled" ? 7 : c == "one-way" ? 6 : 4; };
  for (std::size_t pi = 0; pi < profiles.size(); ++pi)
    for (std::size_t ci = 0; ci < couplings.size(); ++ci) {
      std::vector<std::pair<double, double>> pts;
      for (const auto& r : runs)
        if (r.spec.profile == profiles[pi] && ToString(r.spec.coupling) == couplings[ci])
          pts.emplace_back(u.FromSi(OutQty::kSpeed, r.spec.speed), r.metrics.peak_wheel_force_ratio);
      if (pts.empty()) continue;
      std::sort(pts.begin(), pts.end());
      const double off = couplings[ci] == "coupled" ? 0 : (couplings[ci] == "one-way" ? -step : step);
      dat << "# " << profiles[pi] << " (" << couplings[ci] << "), drawn at speed " << fmt::format("{:+g}", off) << " " << vu << "\n";
      for (auto& [s, f] : pts) dat << s + off << "," << f << "\n";
      dat << "\n\n";
      const bool line = couplings[ci] == "coupled";
      plots.push_back(fmt::format("'peak_force_vs_speed.dat' index {} using 1:2 with {} lw 1.5 pt {} ps 1.1 "
                                  "lc rgb '{}' notitle", idx++, line ? "linespoints" : "points",
                                  point_type(couplings[ci]), Colour(pi)));
    }
  // Legend: profiles by colour, couplings by point type (not every combination).
  for (std::size_t pi = 0; pi < profiles.size(); ++pi)
    plots.push_back(fmt::format("keyentry with lines lw 3 lc rgb '{}' title {}", Colour(pi), Q("profile " + profiles[pi])));
  for (const auto& c : couplings)
    plots.push_back(fmt::format("keyentry with points pt {} ps 1.1 lc 'black' title {}", point_type(c),
                                Q(c == "coupled" ? c : fmt::format("{} (drawn {:+.1f} {})", c,
                                                                   c == "one-way" ? -step : step, vu))));
  std::ostringstream b;
  b << "set title " << Q(m.experiment.name + ": peak tyre force vs speed") << "\nset tmargin 3\n";
  b << "set key outside right top\nset xlabel " << Q("speed [" + vu + "]") << "\nset ylabel 'peak tyre force / static'\n";
  b << fmt::format("set xrange [{:.6g}:{:.6g}]\n", vmin - 4 * step, vmax + 4 * step);
  b << "plot " << Join(plots, ", \\\n     ") << "\n";
  return {"peak_force_vs_speed", 900, 560, b.str()};
}

}  // namespace

TimeHistory DecimateHistory(const TimeHistory& h, int points) {
  TimeHistory d;
  d.channels = h.channels;
  d.layout = h.layout;
  const int n = h.nrows(), nc = h.ncols();
  const int buckets = std::max(1, points / 2);
  if (n <= points) {
    d.data = h.data;
    return d;
  }
  d.data.reserve(static_cast<std::size_t>(2 * buckets * nc));
  std::vector<double> a(static_cast<std::size_t>(nc)), b(static_cast<std::size_t>(nc));
  for (int k = 0; k < buckets; ++k) {
    const int r0 = static_cast<int>(static_cast<long long>(n) * k / buckets);
    const int r1 = static_cast<int>(static_cast<long long>(n) * (k + 1) / buckets);
    if (r1 <= r0) continue;
    for (int c = 0; c < nc; ++c) {
      const auto cu = static_cast<std::size_t>(c);
      const OutQty q = h.channels[cu].quantity;
      if (q == OutQty::kTime || q == OutQty::kStation) {  // the bucket's first and last
        a[cu] = h.at(r0, c);
        b[cu] = h.at(r1 - 1, c);
        continue;
      }
      int rmin = r0, rmax = r0;
      for (int r = r0; r < r1; ++r) {
        if (h.at(r, c) < h.at(rmin, c)) rmin = r;
        if (h.at(r, c) > h.at(rmax, c)) rmax = r;
      }
      a[cu] = h.at(std::min(rmin, rmax), c);
      b[cu] = h.at(std::max(rmin, rmax), c);
    }
    d.data.insert(d.data.end(), a.begin(), a.end());
    d.data.insert(d.data.end(), b.begin(), b.end());
  }
  return d;
}

void WriteDecimatedHistory(const TimeHistory& h, int points, const OutputUnits& u, std::ostream& os) {
  const TimeHistory d = DecimateHistory(h, points);
  os << Join(d.ColumnNames(u), ",") << "\n";
  for (int r = 0; r < d.nrows(); ++r) {
    WriteRow(d, r, u, os);
    os << "\n";
  }
}

std::string WriteStudyPlots(const StudyModel& m, const std::vector<RunOutcome>& runs,
                            const std::vector<std::string>& plotted, bool png, const fs::path& dir) {
  return StartStudyPlots(m, runs, plotted, png, dir).get();
}

std::future<std::string> StartStudyPlots(const StudyModel& m, const std::vector<RunOutcome>& runs,
                                         const std::vector<std::string>& plotted, bool png,
                                         const fs::path& dir) {
  fs::create_directories(dir / "data");
  std::vector<Plot> plots;
  const std::set<std::string> want(plotted.begin(), plotted.end());
  for (const auto& r : runs)
    if (want.count(r.spec.name))
      for (Plot& p : RunPlots(m, r, dir)) plots.push_back(std::move(p));
  if (!runs.empty()) plots.push_back(SpeedPlot(m, runs, dir));
  {
    std::ofstream gp(dir / "plots.gp");
    gp << "# plots.gp — written by vbi run: every plot of this study; redraw: cd plots && gnuplot plots.gp\n";
    for (const Plot& p : plots) EmitPlot(p, png, gp);
  }
  return std::async(std::launch::async, [dir] { return RunGnuplot(dir, "plots.gp"); });
}

}  // namespace vbi
