// envelope_output.cpp — envelopes.csv and plots/envelopes.svg.
#include "vbi/report/envelope_output.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "vbi/core/output_units.hpp"
#include "vbi/observe/gnuplot.hpp"

namespace vbi {
namespace {
std::string N6(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "nan"; }
const char* const kEnvelopeResponses[] = {"deflection", "moment", "shear", "reaction"};

// The envelope of one location over all runs.
struct Hull {
  double station = 0;
  double dmax = -INFINITY, dmin = INFINITY, smax = -INFINITY, smin = INFINITY;
};
}  // namespace

std::string WriteEnvelopes(const StudyModel& m, const std::vector<RunOutcome>& runs, OutputDir& out, bool plots) {
  if (!m.responses) return "";
  const OutputUnits u(m.experiment.output_units);
  // Per response, per location (in the order of the first run): the hull over all runs.
  std::map<std::string, std::vector<std::pair<std::string, Hull>>> hulls;
  {
    std::ofstream os = out.Open("envelopes.csv");
    os << "run,vehicle,profile," << u.Column("speed", OutQty::kSpeed) << ",coupling,response,location,"
       << u.Column("station", OutQty::kStation)
       << ",unit,static_max,static_min,dynamic_max,dynamic_min,daf\n";
    for (const auto& r : runs)
      for (const auto& p : r.responses.peaks) {
        if (std::find(std::begin(kEnvelopeResponses), std::end(kEnvelopeResponses), p.response) ==
            std::end(kEnvelopeResponses))
          continue;
        const OutQty q = p.quantity;
        os << fmt::format("{},{},{},{},{},{},\"{}\",{},{},{},{},{},{},{}\n", r.spec.name, m.VehicleOf(r.spec).name(),
                          r.spec.profile, N6(u.FromSi(OutQty::kSpeed, r.spec.speed)), ToString(r.spec.coupling),
                          p.response, p.location, N6(u.FromSi(OutQty::kStation, p.station)), u.Expr(q),
                          N6(u.FromSi(q, p.static_max)), N6(u.FromSi(q, p.static_min)),
                          N6(u.FromSi(q, p.dynamic_max)), N6(u.FromSi(q, p.dynamic_min)), N6(p.daf));
        auto& list = hulls[p.response];
        auto it = std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.first == p.location; });
        if (it == list.end()) {
          list.push_back({p.location, Hull{p.station}});
          it = list.end() - 1;
        }
        if (!std::isfinite(p.dynamic_max)) continue;
        Hull& h = it->second;
        h.dmax = std::max(h.dmax, p.dynamic_max);
        h.dmin = std::min(h.dmin, p.dynamic_min);
        h.smax = std::max(h.smax, p.static_max);
        h.smin = std::min(h.smin, p.static_min);
      }
  }
  std::string md =
      "`envelopes.csv`: per run, response and location (gauges, sections, supports) its station, "
      "the largest and smallest value of the run and of its static crawl, and the DAF there "
      "(sections along the girder: `[sections] every` in the bridge file).\n\n";
  if (!plots) return md;
  const auto dir = out.File("plots/x").parent_path();
  {
    std::ofstream gp(dir / "envelopes.gp");
    gp << "# envelopes.gp — written by vbi run; run: gnuplot envelopes.gp\n"
          "set terminal svg size 1200,900 dynamic font 'sans,11'\nset output 'envelopes.svg'\n"
       << fmt::format("set multiplot layout 2,2 title 'envelopes over the {} run{} (dynamic over the static "
                      "crawl)'\n",
                      runs.size(), runs.size() == 1 ? "" : "s")
       << "set grid\nset key outside right top font ',9'\nset xlabel 'station ["
       << u.Symbol(OutQty::kStation) << "]'\n";
    for (const char* resp : kEnvelopeResponses) {
      std::vector<std::pair<std::string, Hull>> list = hulls[resp];
      // Zero where the girder's statics make it zero (a support's deflection, an end's
      // moment), so that a line through few sections is not drawn as if it went on.
      const std::vector<double>& sup = m.responses->support_stations();
      const std::string r(resp);
      for (std::size_t k = 0; k < sup.size(); ++k)
        if (r == "deflection" || (r == "moment" && (k == 0 || k + 1 == sup.size())))
          list.push_back({"", Hull{sup[k], 0, 0, 0, 0}});
      std::stable_sort(list.begin(), list.end(),
                       [](const auto& a, const auto& b) { return a.second.station < b.second.station; });
      const OutQty q = ResponseQuantity(resp);
      gp << "$" << resp << " << EOD\n";
      for (const auto& [loc, h] : list)
        if (std::isfinite(h.dmax))
          gp << N6(u.FromSi(OutQty::kStation, h.station)) << " " << N6(u.FromSi(q, h.smax)) << " "
             << N6(u.FromSi(q, h.smin)) << " " << N6(u.FromSi(q, h.dmax)) << " " << N6(u.FromSi(q, h.dmin)) << "\n";
      gp << "EOD\n";
      const std::string sign = std::string(resp) == "deflection" ? " (down +)"
                               : std::string(resp) == "moment"   ? " (sagging +)"
                               : std::string(resp) == "reaction" ? " (up +)"
                                                                 : "";
      gp << "set title '" << resp << "'\nset ylabel '" << resp << " [" << u.Symbol(q) << "]" << sign << "'\n";
      const char* style = r == "reaction" ? "points pt 7 ps 0.8" : "lines";
      if (r == "reaction") gp << "set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06\n";  // no point on the frame
      gp << "plot $" << resp << " using 1:4 with " << style << " lw 2 lc rgb '#c0392b' title 'dynamic max', "
         << "$" << resp << " using 1:5 with " << style << " lw 2 lc rgb '#2471a3' title 'dynamic min', "
         << "$" << resp << " using 1:2 with " << style << " lw 1 dt 2 lc rgb '#7b241c' title 'static max', "
         << "$" << resp << " using 1:3 with " << style << " lw 1 dt 2 lc rgb '#1b4f72' title 'static min'\n";
    }
    gp << "unset multiplot\n";
  }
  const std::string note = RunGnuplot(dir, "envelopes.gp");
  if (note.empty()) md += "![envelopes](plots/envelopes.svg)\n\n";
  else md += "Envelope plot not drawn: " + note + "\n\n";
  return md;
}

}  // namespace vbi
