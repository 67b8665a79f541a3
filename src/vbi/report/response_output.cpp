// response_output.cpp — summary columns, responses.csv and the DAF-vs-speed plot.
#include "vbi/report/response_output.hpp"

#include <cmath>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "vbi/core/units.hpp"
#include "vbi/observe/gnuplot.hpp"
#include "vbi/report/envelope_output.hpp"
#include "vbi/report/plot_style.hpp"

namespace vbi {
namespace {
std::string N6(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "nan"; }
const std::vector<std::string> kDafResponses = {"deflection", "moment", "shear", "reaction"};
}  // namespace

void AppendResponseHeader(const StudyModel& m, std::vector<Channel>& h) {
  if (!m.responses) return;
  for (const auto& r : kDafResponses) {
    h.push_back({r + "_location", OutQty::kNone});
    h.push_back({r + "_peak", ResponseQuantity(r)});
    h.push_back({r + "_static", ResponseQuantity(r)});
    h.push_back({r + "_daf", OutQty::kNone});
  }
  h.push_back({"acceleration_location", OutQty::kNone});
  h.push_back({"acceleration_peak", OutQty::kAcceleration});
}

void AppendResponseRow(const StudyModel& m, const RunOutcome& r, const std::vector<Channel>& header,
                       std::vector<std::string>& row) {
  if (!m.responses) return;
  const OutputUnits u(m.experiment.output_units);
  auto num = [&](double si) { row.push_back(N6(u.FromSi(header.at(row.size()).quantity, si))); };
  for (const auto& name : kDafResponses) {
    const ResponsePeak* p = r.responses.Governing(name);
    row.push_back(p ? p->location : "");
    num(p ? p->peak_dynamic : NAN);
    num(p ? p->peak_static : NAN);
    num(p ? p->daf : NAN);
  }
  const ResponsePeak* a = r.responses.Governing("acceleration");
  row.push_back(a ? a->location : "");
  num(a ? a->peak_dynamic : NAN);
}

std::string WriteResponseOutputs(const StudyModel& m, const std::vector<RunOutcome>& runs,
                                 OutputDir& out, bool plots) {
  if (!m.responses) return "";
  const OutputUnits u(m.experiment.output_units);
  {
    std::ofstream os = out.Open("responses.csv");
    os << "run,vehicle,profile," << u.Column("speed", OutQty::kSpeed)
       << ",coupling,response,location,unit,peak_dynamic,peak_static,daf,impact_factor\n";
    for (const auto& r : runs)
      for (const auto& p : r.responses.peaks) {
        const OutQty q = p.quantity;
        os << fmt::format("{},{},{},{},{},{},\"{}\",{},{},{},{},{}\n", r.spec.name,
                          m.VehicleOf(r.spec).name(), r.spec.profile,
                          N6(u.FromSi(OutQty::kSpeed, r.spec.speed)), ToString(r.spec.coupling),
                          p.response, p.location, u.Expr(q),
                          N6(u.FromSi(q, p.peak_dynamic)), N6(u.FromSi(q, p.peak_static)), N6(p.daf),
                          N6(p.daf - 1));
      }
  }
  // Governing DAF vs speed, one line per vehicle/profile/coupling, in natural order
  // (step_5mm before step_40mm), each its own colour and dash pattern (plot_style.hpp).
  struct Natural {
    bool operator()(const std::string& a, const std::string& b) const { return NaturalLess(a, b); }
  };
  std::map<std::string, std::vector<const RunOutcome*>, Natural> groups;
  for (const auto& r : runs)
    groups[fmt::format("{} {} {}", m.VehicleOf(r.spec).name(), r.spec.profile, ToString(r.spec.coupling))]
        .push_back(&r);
  std::string note;
  if (plots) {
    const auto dir = out.File("plots/x").parent_path();
    std::ofstream gp(dir / "daf_vs_speed.gp");
    gp << "# daf_vs_speed.gp — written by vbi run; run: gnuplot daf_vs_speed.gp\n"
          "set terminal svg size 1250,800 dynamic font 'sans,11'\nset output 'daf_vs_speed.svg'\n"
          "set multiplot layout 2,2 margins 0.07,0.70,0.08,0.9 spacing 0.09,0.12 title 'dynamic "
          "amplification (peak / static crawl) at the governing section'\nset grid\n"
          "set xlabel 'speed [" << u.Symbol(OutQty::kSpeed) << "]'\n";
    int k = 0;
    for (const auto& [g, rs] : groups) {
      gp << "$G" << k++ << " << EOD\n";
      std::vector<const RunOutcome*> sorted = rs;
      std::sort(sorted.begin(), sorted.end(),
                [](const RunOutcome* a, const RunOutcome* b) { return a->spec.speed < b->spec.speed; });
      for (const RunOutcome* r : sorted) {
        gp << N6(u.FromSi(OutQty::kSpeed, r->spec.speed));
        for (const auto& name : kDafResponses) {
          const ResponsePeak* p = r->responses.Governing(name);
          gp << " " << N6(p ? p->daf : NAN);
        }
        gp << "\n";
      }
      gp << "EOD\n";
    }
    for (std::size_t j = 0; j < kDafResponses.size(); ++j) {
      // A DAF axis of at least 0.95 to 1.05: a 0.3 % spread is not drawn as a slope.
      double lo = INFINITY, hi = -INFINITY;
      for (const auto& r : runs)
        if (const ResponsePeak* p = r.responses.Governing(kDafResponses[j]); p && std::isfinite(p->daf)) {
          lo = std::min(lo, p->daf);
          hi = std::max(hi, p->daf);
        }
      const auto [y0, y1] = DafAxisRange(lo, hi);
      gp << "set title '" << kDafResponses[j] << "'\nset ylabel 'DAF [-]'\n"
         << fmt::format("set yrange [{:.4g}:{:.4g}]\n", y0, y1);
      // One legend, right of the four panels (it never covers a curve).
      if (j == 0) gp << "set key outside right top font ',8' samplen 3\n";  // the page's right margin
      else gp << "unset key\n";
      gp << "plot ";
      int i = 0;
      for (const auto& [g, rs] : groups) {
        gp << (i ? ", " : "") << "$G" << i << " using 1:" << j + 2 << " with linespoints " << SeriesStyle(i)
           << " pt " << 1 + i % 13 << " title \"" << GnuplotText(g) << "\"";
        ++i;
      }
      gp << "\n";
    }
    gp << "unset multiplot\n";
    gp.close();
    note = RunGnuplot(dir, "daf_vs_speed.gp");
  }
  std::string md =
      "## Girder responses\n\nPer run, `summary.csv` gives for each response (deflection, bending "
      "moment, shear, support reaction) the governing location (largest peak of the run), its "
      "peak, the static-crawl peak and the dynamic amplification DAF = peak dynamic / peak static "
      "(impact factor = DAF − 1), and the peak deck acceleration; `responses.csv` has every "
      "location (docs/bridge_responses.md).\n\n";
  if (plots && note.empty()) md += "![DAF vs speed](plots/daf_vs_speed.svg)\n\n";
  else if (plots) md += "DAF plot not drawn: " + note + "\n\n";
  return md + WriteEnvelopes(m, runs, out, plots);
}

}  // namespace vbi
