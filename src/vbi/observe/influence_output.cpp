// influence_output.cpp — influence.csv, its plot and the console table of `vbi influence`.
#include "vbi/observe/influence_output.hpp"

#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "vbi/bridge/fe_girder.hpp"
#include "vbi/bridge/influence_lines.hpp"
#include "vbi/observe/gnuplot.hpp"

namespace vbi {
namespace {

// One column of influence.csv: a response at a section or support.
struct Line {
  std::string column;   // CSV column name
  std::string label;    // legend text
  int panel = 0;        // 0 deflection, 1 moment, 2 shear, 3 reaction
  OutQty quantity = OutQty::kNone;  // of the ordinate × the unit force (kNone: a ratio)
  std::size_t index = 0;            // section or support index
  int side = 0;                     // shear: 0 right, 1 left
  std::vector<double> ordinates;    // per load station, in output units per unit force
};

const char* const kPanels[] = {"deflection", "moment", "shear", "reaction"};

double Value(const GirderResponseValues& v, const Line& l) {
  switch (l.panel) {
    case 0: return v.deflection[l.index];
    case 1: return v.moment[l.index];
    case 2: return l.side ? v.shear_left[l.index] : v.shear_right[l.index];
    default: return v.reaction[l.index];
  }
}

std::vector<Line> Lines(const GirderResponses& rec, const OutputUnits& u) {
  const std::string per = "_per_" + u.Suffix(OutQty::kLargeForce);
  std::vector<Line> out;
  auto add = [&](std::string column, std::string label, int panel, OutQty q, std::size_t index, int side) {
    Line l;
    l.column = std::move(column);
    l.label = std::move(label);
    l.panel = panel;
    l.quantity = q;
    l.index = index;
    l.side = side;
    out.push_back(std::move(l));
  };
  const auto& secs = rec.sections();
  for (std::size_t i = 0; i < secs.size(); ++i) {
    const int ii = static_cast<int>(i);
    const bool end = rec.at_deck_start(ii) || rec.at_deck_end(ii);
    const std::string& n = secs[i].name;
    if (!end && !rec.at_interior_support(ii))
      add(u.Column(n + "_defl", OutQty::kDisplacement) + per, n, 0, OutQty::kDisplacement, i, 0);
    if (!end) add(u.Column(n + "_moment", OutQty::kMoment) + per, n, 1, OutQty::kMoment, i, 0);
    if (rec.at_interior_support(ii)) {
      add(n + "_shear_left", n + " left", 2, OutQty::kNone, i, 1);
      add(n + "_shear_right", n + " right", 2, OutQty::kNone, i, 0);
    } else {
      add(n + "_shear", n, 2, OutQty::kNone, i, rec.at_deck_end(ii) ? 1 : 0);
    }
  }
  for (std::size_t k = 0; k < rec.support_names().size(); ++k)
    add(rec.support_names()[k] + "_reaction", rec.support_names()[k], 3, OutQty::kNone, k, 0);
  return out;
}

void WritePlot(const std::vector<Line>& lines, const OutputUnits& u, std::ostream& gp) {
  const std::string force = u.Symbol(OutQty::kLargeForce);
  const std::string ylabel[] = {fmt::format("deflection [{}/{}]  (down +)", u.Symbol(OutQty::kDisplacement), force),
                                fmt::format("moment [{}/{}]  (sagging +)", u.Symbol(OutQty::kMoment), force),
                                "shear [-]  (V = dM/dx)", "reaction [-]  (up +)"};
  gp << "# influence.gp — written by vbi influence; run: gnuplot influence.gp\n"
        "set terminal svg size 1200,900 dynamic font 'sans,11'\nset output 'influence.svg'\n"
        "set datafile separator ','\nset grid\n"
        "set colorsequence podo\n"
        "set multiplot layout 2,2 title 'influence lines: response to a unit downward force at the "
        "station'\n"
     << "set xlabel 'load station [" << u.Symbol(OutQty::kStation) << "]'\n"
     << "set key outside right top font ',9' samplen 2\n";
  for (int p = 0; p < 4; ++p) {
    gp << "set title '" << kPanels[p] << "'\nset ylabel '" << ylabel[p] << "'\nplot ";
    int drawn = 0;
    for (std::size_t c = 0; c < lines.size(); ++c) {
      if (lines[c].panel != p || drawn >= kMaxInfluencePlotted) continue;
      gp << (drawn ? ", " : "") << "'influence.csv' using 1:" << c + 2 << " with lines lw 1.5 dt "
         << 1 + drawn / 8 << " title \"" << GnuplotText(lines[c].label) << "\"";
      ++drawn;
    }
    if (drawn == 0) gp << "0 notitle";
    gp << "\n";
  }
  gp << "unset multiplot\n";
}

}  // namespace

void WriteInfluenceLines(const BridgeSpec& spec, int per_element, OutputDir& out, std::ostream& console,
                         UnitSystem units) {
  const OutputUnits u(units);
  const FeGirder fe(spec);
  const GirderResponses rec(fe, ResponseSectionsOf(spec));
  const InfluenceLines il = ComputeInfluenceLines(rec, InfluenceStations(fe, per_element));
  std::vector<Line> lines = Lines(rec, u);
  const double unit_force = u.ToSi(OutQty::kLargeForce, 1.0);  // 1 kN or 1 kip [N]
  for (Line& l : lines)
    for (const GirderResponseValues& v : il.values) {
      const double si = Value(v, l) * unit_force;  // response to the unit force, SI
      l.ordinates.push_back(l.quantity == OutQty::kNone ? si / unit_force : u.FromSi(l.quantity, si));
    }
  {
    std::ofstream csv = out.Open("influence.csv");
    csv << u.Column("station", OutQty::kStation);
    for (const Line& l : lines) csv << "," << l.column;
    csv << "\n";
    for (std::size_t k = 0; k < il.stations.size(); ++k) {
      fmt::print(csv, "{:.10g}", u.FromSi(OutQty::kStation, il.stations[k]));
      for (const Line& l : lines) fmt::print(csv, ",{:.8g}", l.ordinates[k]);
      csv << "\n";
    }
  }
  // Console: the extremes of every line and where the force gives them (+ 0.0: no "-0").
  const std::string st = u.Symbol(OutQty::kStation);
  fmt::print(console, "influence lines of {} ({} load stations, unit force 1 {}; sections: {})\n",
             spec.name, il.stations.size(), u.Symbol(OutQty::kLargeForce), rec.sections().size());
  fmt::print(console, "{:<10} {:<16} {:>12} {:>10} {:>12} {:>10}  unit\n", "response", "location", "max",
             "at [" + st + "]", "min", "at [" + st + "]");
  for (const Line& l : lines) {
    std::size_t kmax = 0, kmin = 0;
    for (std::size_t k = 0; k < l.ordinates.size(); ++k) {
      if (l.ordinates[k] > l.ordinates[kmax]) kmax = k;
      if (l.ordinates[k] < l.ordinates[kmin]) kmin = k;
    }
    const std::string unit = l.quantity == OutQty::kNone
                                 ? "-"
                                 : u.Symbol(l.quantity) + "/" + u.Symbol(OutQty::kLargeForce);
    fmt::print(console, "{:<10} {:<16} {:>12.5g} {:>10.2f} {:>12.5g} {:>10.2f}  {}\n", kPanels[l.panel], l.label,
               l.ordinates[kmax] + 0.0, u.FromSi(OutQty::kStation, il.stations[kmax]), l.ordinates[kmin] + 0.0,
               u.FromSi(OutQty::kStation, il.stations[kmin]), unit);
  }
  {
    std::ofstream gp = out.Open("influence.gp");
    WritePlot(lines, u, gp);
  }
  const std::string failure = RunGnuplot(out.staging(), "influence.gp");
  if (failure.empty())
    fmt::print(console, "\ninfluence.svg drawn\n");
  else
    fmt::print(console, "\ninfluence.svg skipped: {} (influence.gp is written)\n", failure);
}

}  // namespace vbi
