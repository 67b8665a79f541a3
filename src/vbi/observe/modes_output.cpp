// modes_output.cpp — frequency table, modes.csv, mode_shapes.csv and the gnuplot figure.
#include "vbi/observe/modes_output.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "vbi/bridge/fe_girder.hpp"
#include "vbi/bridge/modal_bridge.hpp"
#include "vbi/core/units.hpp"
#include "vbi/observe/gnuplot.hpp"

namespace vbi {
namespace {

// At most this many modes are drawn in mode_shapes.svg (one strip each); all are in the CSV.
constexpr int kMaxPlotted = 12;

// Sample stations: each span cut into intervals proportional to its length, >= 4 each.
std::vector<double> SampleStations(const BridgeSpec& spec) {
  const double L = spec.length();
  std::vector<double> x{0.0};
  double start = 0.0;
  for (const SpanSpec& s : spec.spans) {
    const int n = std::max(4, static_cast<int>(std::lround(kModeShapeIntervals * s.length / L)));
    for (int i = 1; i <= n; ++i) x.push_back(i == n ? start + s.length : start + s.length * i / n);
    start += s.length;
  }
  x.back() = L;
  return x;
}

void WritePlotScript(const BridgeSpec& spec, const ModeTable& mt, int plotted, const OutputUnits& u,
                     std::ostream& gp) {
  const double Lx = u.FromSi(OutQty::kStation, spec.length());
  const int height = 60 + 110 * plotted;
  fmt::print(gp, "# mode_shapes.gp — written by vbi modes; run: gnuplot mode_shapes.gp\n");
  fmt::print(gp, "set terminal svg size 900,{} dynamic enhanced font 'Helvetica,10' "
                 "background rgb 'white'\n", height);
  fmt::print(gp, "set output 'mode_shapes.svg'\n");
  fmt::print(gp, "set datafile separator ','\n");
  fmt::print(gp, "set key off\nset grid xtics lc rgb '#dddddd'\n");
  fmt::print(gp, "set xrange [0:{:.6g}]\n", Lx);
  // w is positive down: a reversed y axis draws a downward deflection downward.
  fmt::print(gp, "set yrange [1.25:-1.25]\nset ytics ('+1' 1, '0' 0, '-1' -1)\n");
  fmt::print(gp, "set lmargin 8\nset rmargin 3\nset style textbox opaque noborder\n");
  int a = 1;
  for (double xs : spec.support_stations())
    fmt::print(gp, "set arrow {} from first {:.6g}, graph 0 to first {:.6g}, graph 1 nohead "
                   "dt 2 lc rgb '#888888'\n", a++, u.FromSi(OutQty::kStation, xs), u.FromSi(OutQty::kStation, xs));
  fmt::print(gp, "set multiplot layout {},1 title \"{}: mode shapes, w / max|w| "
                 "(positive down)\"\n", plotted, GnuplotText(spec.name));
  for (int k = 0; k < plotted; ++k) {
    const bool last = k == plotted - 1;
    fmt::print(gp, "set format x '{}'\n", last ? "%g" : "");
    fmt::print(gp, "{}\n", last ? "set xlabel 'station [" + u.Symbol(OutQty::kStation) + "]'" : "unset xlabel");
    fmt::print(gp, "set label 1 \"mode {}: {:.4g} Hz\" at graph 0.995, graph 0.86 right front "
                   "boxed\n",
               k + 1, mt.frequencies_hz(k));
    // (column 1: station_ft, column 2: station_m)
    fmt::print(gp, "plot 'mode_shapes.csv' skip 1 using {}:{} with lines lw 2 lc rgb '#1f5fa8'\n",
               u.si() ? 2 : 1, k + 3);
  }
  fmt::print(gp, "unset multiplot\n");
}

}  // namespace

ModeTable ComputeModes(const BridgeSpec& spec, int n_modes) {
  const int n = n_modes > 0 ? n_modes : spec.n_modes;
  const double cutoff = n_modes > 0 ? 0.0 : spec.cutoff_hz;
  const ModalBridge mb(FeGirder(spec), n, cutoff);
  const int nm = mb.ndof();
  ModeTable mt;
  mt.frequencies_hz = mb.frequencies_hz();
  mt.damping_ratios = mb.damping_ratios();
  mt.effective_mass_fraction = mb.effective_mass_fraction();
  mt.model = mb.fe().Describe();
  mt.solver = mb.solver();
  mt.cutoff_hz = cutoff;
  // Each mode scaled to max |w| = 1 over the samples (sign kept).
  mt.stations = SampleStations(spec);
  const std::vector<double>& xs = mt.stations;
  Eigen::MatrixXd& w = mt.shapes;
  w.resize(static_cast<Eigen::Index>(xs.size()), nm);
  for (std::size_t i = 0; i < xs.size(); ++i)
    for (int k = 0; k < nm; ++k) w(static_cast<Eigen::Index>(i), k) = mb.ModeShape(k, xs[i]);
  for (int k = 0; k < nm; ++k) {
    const double peak = w.col(k).cwiseAbs().maxCoeff();
    if (peak > 0.0) w.col(k) /= peak;
  }
  return mt;
}

void WriteModes(const BridgeSpec& spec, int n_modes, OutputDir& out, std::ostream& console,
                UnitSystem units) {
  const ModeTable mt = ComputeModes(spec, n_modes);
  const int nm = static_cast<int>(mt.frequencies_hz.size());
  const Eigen::VectorXd& f = mt.frequencies_hz;
  const double cutoff = mt.cutoff_hz;
  const double L = spec.length();

  // Console table: frequency first.
  fmt::print(console, "Bridge \"{}\": {} span{}, {:.4g} m ({:.4g} ft)\n", spec.name,
             spec.spans.size(), spec.spans.size() == 1 ? "" : "s", L, L / unit::kFoot);
  fmt::print(console, "Model: {}\n", mt.model);
  if (cutoff > 0.0)
    fmt::print(console, "Modes: all {} below {:.4g} Hz ({})\n\n", nm, cutoff, mt.solver);
  else
    fmt::print(console, "Modes: lowest {} ({})\n\n", nm, mt.solver);
  fmt::print(console, "{:>10}  {:>9}  {:>13}  {:>8}  {:>7}  {:>4}\n", "f [Hz]", "T [s]",
             "eff. mass [%]", "cum. [%]", "ζ [%]", "mode");
  double cum = 0.0;
  for (int k = 0; k < nm; ++k) {
    cum += mt.effective_mass_fraction(k);
    fmt::print(console, "{:>10.4f}  {:>9.5f}  {:>13.2f}  {:>8.2f}  {:>7.3f}  {:>4}\n", f(k),
               1.0 / f(k), 100.0 * mt.effective_mass_fraction(k), 100.0 * cum,
               100.0 * mt.damping_ratios(k), k + 1);
  }
  fmt::print(console, "(eff. mass: share of the girder mass Σ m L moving with the mode in "
                      "uniform vertical motion)\n");

  // modes.csv
  {
    std::ofstream csv = out.Open("modes.csv");
    csv << "mode,frequency_hz,period_s,damping_ratio,effective_mass_fraction\n";
    for (int k = 0; k < nm; ++k)
      fmt::print(csv, "{},{:.10g},{:.10g},{:.10g},{:.10g}\n", k + 1, f(k), 1.0 / f(k),
                 mt.damping_ratios(k), mt.effective_mass_fraction(k));
  }

  // mode_shapes.csv
  const std::vector<double>& xs = mt.stations;
  const Eigen::MatrixXd& w = mt.shapes;
  {
    std::ofstream csv = out.Open("mode_shapes.csv");
    csv << "station_ft,station_m";
    for (int k = 0; k < nm; ++k) csv << ",mode_" << (k + 1);
    csv << "\n";
    for (std::size_t i = 0; i < xs.size(); ++i) {
      fmt::print(csv, "{:.10g},{:.10g}", xs[i] / unit::kFoot, xs[i]);
      for (int k = 0; k < nm; ++k) fmt::print(csv, ",{:.8g}", w(static_cast<Eigen::Index>(i), k));
      csv << "\n";
    }
  }

  // The figure: script always, SVG when gnuplot is available.
  const int plotted = std::min(nm, kMaxPlotted);
  {
    std::ofstream gp = out.Open("mode_shapes.gp");
    WritePlotScript(spec, mt, plotted, OutputUnits(units), gp);
  }
  const std::string failure = RunGnuplot(out.staging(), "mode_shapes.gp");
  if (failure.empty())
    fmt::print(console, "\nmode_shapes.svg: {} of {} mode{} plotted\n", plotted, nm,
               nm == 1 ? "" : "s");
  else
    fmt::print(console, "\nmode_shapes.svg skipped: {} (mode_shapes.gp is written)\n", failure);
}

}  // namespace vbi
