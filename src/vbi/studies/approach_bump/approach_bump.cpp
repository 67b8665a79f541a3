// approach_bump.cpp — bump tables, the largest tolerable bump height and contour plots.
#include "vbi/studies/approach_bump/approach_bump.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "vbi/core/config.hpp"
#include "vbi/core/key_reference.hpp"
#include "vbi/core/output_units.hpp"
#include "vbi/core/units.hpp"
#include "vbi/observe/gnuplot.hpp"

namespace vbi {
namespace {

std::string N6(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "nan"; }
const std::vector<std::string> kDafs = {"deflection", "moment", "shear"};

struct Bump {
  bool ok = false;
  std::string family;  // "step", "ramp_20ft"; "" for the level road (height 0, every family)
  double height = 0;   // [m]
  double length = 0;   // ramp length [m]
};

Bump BumpOf(const ProfileSpec& p, const OutputUnits& u) {
  Bump b;
  if (p.features.empty()) {
    b.ok = true;
    return b;
  }
  if (p.features.size() != 1) return b;
  const ProfileFeature& f = p.features.front();
  if (f.path != "both" || (f.kind != "step" && f.kind != "ramp")) return b;
  b.ok = true;
  b.height = f.height;
  b.length = f.kind == "ramp" ? f.length : 0;
  b.family = f.kind == "step" ? "step"
                              : fmt::format("ramp_{:g}{}", u.FromSi(OutQty::kStation, f.length),
                                            u.Suffix(OutQty::kStation));
  return b;
}

struct Point {
  double h, speed, deck_if;  // height [in | mm], speed [mph | km/h]
  std::vector<double> daf;
  double crit = 0;           // what the limits bound: deck_if or a DAF − 1
};

// Profiles that hold a step or ramp among other features (not a bump study's profile).
std::vector<std::string> MixedBumpProfiles(const StudyModel& m) {
  std::vector<std::string> out;
  for (const auto& r : m.experiment.runs) {
    const ProfileSpec& p = m.experiment.Profile(r.profile);
    if (p.features.size() < 2 || std::find(out.begin(), out.end(), p.name) != out.end()) continue;
    for (const ProfileFeature& f : p.features)
      if (f.kind == "step" || f.kind == "ramp") {
        out.push_back(p.name);
        break;
      }
  }
  return out;
}

}  // namespace

bool IsApproachBumpStudy(const StudyModel& m) {
  if (!m.responses) return false;
  std::set<double> heights;
  std::set<std::string> families;
  for (const auto& r : m.experiment.runs) {
    const Bump b = BumpOf(m.experiment.Profile(r.profile), OutputUnits(m.experiment.output_units));
    if (!b.ok) return false;
    heights.insert(b.height);
    if (!b.family.empty()) families.insert(b.family);
  }
  return heights.size() >= 3 && !families.empty();
}

std::string WriteApproachBumpOutputs(const StudyModel& m, const std::vector<RunOutcome>& runs,
                                     OutputDir& out, bool plots, const BumpLimits& lim) {
  if (!IsApproachBumpStudy(m)) {
    const std::vector<std::string> mixed = m.responses ? MixedBumpProfiles(m) : std::vector<std::string>{};
    if (mixed.empty()) return "";
    return fmt::format("## Approach bump\n\nNo bump tables (`bump.csv`, `max_bump_height.csv`): profile{} {} "
                       "hold{} a step or ramp among other features (e.g. on an iso8608 road). The study reads "
                       "a bump height from profiles that are level or ONE step or ramp on both paths, at least "
                       "three heights (docs/approach_bump.md, \"What turns the study on\"); run the rough road's "
                       "effect as its own sweep, or read this experiment's DAFs in `summary.csv`.\n\n",
                       mixed.size() == 1 ? "" : "s", fmt::join(mixed, ", "), mixed.size() == 1 ? "s" : "");
  }
  const OutputUnits u(m.experiment.output_units);
  const std::string hu = u.Symbol(OutQty::kDisplacement), vu = u.Symbol(OutQty::kSpeed);
  std::set<std::string> families;
  for (const auto& r : runs) {
    const Bump b = BumpOf(m.experiment.Profile(r.spec.profile), u);
    if (!b.family.empty()) families.insert(b.family);
  }
  // (vehicle, family) → points; the level road joins every family.
  std::map<std::pair<std::string, std::string>, std::vector<Point>> data;
  std::map<std::string, double> family_length;
  {
    std::ofstream os = out.Open("bump.csv");
    os << "run,vehicle,bump," << u.Column("height", OutQty::kDisplacement) << ",slope_1_in_N,"
       << u.Column("speed", OutQty::kSpeed)
       << ",coupling,deck_impact_factor,deflection_daf,moment_daf,shear_daf,reaction_daf\n";
    for (const auto& r : runs) {
      const Bump b = BumpOf(m.experiment.Profile(r.spec.profile), u);
      const std::string veh = m.VehicleOf(r.spec).name();
      Point p{u.FromSi(OutQty::kDisplacement, b.height), u.FromSi(OutQty::kSpeed, r.spec.speed),
              r.metrics.peak_deck_force_ratio - 1, {}};
      for (const auto& d : kDafs) {
        const ResponsePeak* g = r.responses.Governing(d);
        p.daf.push_back(g ? g->daf : NAN);
      }
      const ResponsePeak* rr = r.responses.Governing("reaction");
      if (lim.criterion == "deck_impact") {
        p.crit = p.deck_if;
      } else {
        const ResponsePeak* g = r.responses.Governing(lim.criterion);
        p.crit = g ? g->daf - 1 : NAN;
      }
      const double slope_n = b.length > 0 && b.height != 0 ? b.length / std::abs(b.height) : NAN;
      os << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", r.spec.name, veh,
                        b.family.empty() ? "level" : b.family, N6(p.h), N6(slope_n), N6(p.speed),
                        ToString(r.spec.coupling), N6(p.deck_if), N6(p.daf[0]), N6(p.daf[1]),
                        N6(p.daf[2]), N6(rr ? rr->daf : NAN));
      for (const auto& f : families)
        if (b.family.empty() || b.family == f) data[{veh, f}].push_back(p);
      if (!b.family.empty()) family_length[b.family] = b.length;
    }
  }
  // Largest height under each limit, per vehicle, family and speed.
  const bool aashto = lim.limits == BumpLimits{}.limits;
  std::string md = "## Approach bump\n\n" +
                   (lim.criterion == "deck_impact"
                        ? std::string("Deck impact factor = peak tyre force on the deck / static − 1 (over all tyres).")
                        : fmt::format("Criterion: the girder's {} DAF − 1 at its governing section "
                                      "(`[approach_bump] criterion`).", lim.criterion)) +
                   " Largest bump height keeping it at or under each limit (`max_bump_height.csv`; limits: " +
                   (aashto ? std::string("AASHTO LRFD dynamic load allowances 15 % fatigue, 33 % other limit states, "
                                         "75 % deck joints")
                           : std::string("`[approach_bump] limits`")) +
                   "):\n\n| vehicle | bump | speed [" + vu + "] |";
  for (double l : lim.limits) md += fmt::format(" ≤ {:g} |", l);
  md += "\n|---|---|---|" + [&] { std::string s; for (std::size_t k = 0; k < lim.limits.size(); ++k) s += "---|"; return s; }() + "\n";
  {
    std::ofstream os = out.Open("max_bump_height.csv");
    os << "vehicle," << u.Column("speed", OutQty::kSpeed) << ",limit,"
       << u.Column("max_height", OutQty::kDisplacement) << ",bump,slope_1_in_N,note\n";
    for (const auto& [key, pts] : data) {
      std::map<double, std::vector<const Point*>> by_speed;
      for (const auto& p : pts) by_speed[p.speed].push_back(&p);
      for (auto& [v, ps] : by_speed) {
        if (ps.size() < 2) continue;  // one height (a level-road run alone at its speed): no answer
        std::sort(ps.begin(), ps.end(), [](const Point* a, const Point* b) { return a->h < b->h; });
        std::string cells;
        for (double limit : lim.limits) {
          double hmax = NAN;
          std::string note;
          if (ps.front()->crit > limit) {
            hmax = 0;
            note = fmt::format("exceeded at the lowest height tested ({:g} {})", ps.front()->h, hu);
          } else {
            std::size_t k = 1;
            while (k < ps.size() && ps[k]->crit <= limit) ++k;
            if (k == ps.size()) {
              hmax = ps.back()->h;
              note = "not exceeded up to the largest height tested";
            } else {
              const Point &a = *ps[k - 1], &b = *ps[k];
              hmax = a.h + (limit - a.crit) * (b.h - a.h) / (b.crit - a.crit);
              note = "linear between the tested heights";
            }
          }
          const double L = family_length[key.second];
          const double n = L > 0 && hmax > 0 ? L / u.ToSi(OutQty::kDisplacement, hmax) : NAN;
          os << fmt::format("{},{},{},{},{},{},{}\n", key.first, N6(v), N6(limit), N6(hmax), key.second,
                            N6(n), note);
          cells += fmt::format(" {}{} |", note.rfind("not", 0) == 0 ? "≥ " : "", N6(std::round(hmax * 100) / 100));
        }
        md += fmt::format("| {} | {} | {} |{}\n", key.first, key.second, N6(v), cells);
      }
    }
  }
  md += u.si() ? "\nHeights in millimetres; ≥: the limit is not reached in the tested range.\n\n"
              : "\nHeights in inches; ≥: the limit is not reached in the tested range.\n\n";
  // Contour plots over (height, speed).
  if (plots) {
    const auto dir = out.File("plots/x").parent_path();
    std::string note;
    for (const auto& [key, pts] : data) {
      std::string name = "bump_" + key.first + "_" + key.second;
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
      std::ofstream gp(dir / (name + ".gp"));
      gp << "# " << name << ".gp — written by vbi run\nset terminal svg size 1100,850 dynamic font 'sans,11'\n"
         << "set output '" << name << ".svg'\nset view map\nset pm3d map\n"
         << "set contour base\nset cntrparam levels auto 8\nset xlabel 'bump height [" << hu << "]'\n"
         << "set ylabel 'speed [" << vu << "]'\nunset key\n"
         << "set multiplot layout 2,2 title \"" << GnuplotText(key.first + ", " + key.second) << "\"\n$D << EOD\n";
      // pm3d needs scans: one block per height (blank line between), speeds ascending.
      std::vector<const Point*> grid;
      for (const auto& p : pts) grid.push_back(&p);
      std::sort(grid.begin(), grid.end(), [](const Point* a, const Point* b) {
        return a->h != b->h ? a->h < b->h : a->speed < b->speed;
      });
      for (std::size_t i = 0; i < grid.size(); ++i) {
        const Point& p = *grid[i];
        if (i > 0 && p.h != grid[i - 1]->h) gp << "\n";
        gp << N6(p.h) << " " << N6(p.speed) << " " << N6(p.deck_if) << " " << N6(p.daf[0]) << " "
           << N6(p.daf[1]) << " " << N6(p.daf[2]) << "\n";
      }
      gp << "EOD\n";
      const char* titles[] = {"deck impact factor", "deflection DAF", "moment DAF", "shear DAF"};
      for (int j = 0; j < 4; ++j)
        gp << "set title '" << titles[j] << "'\nsplot $D using 1:2:" << j + 3 << " with pm3d\n";
      gp << "unset multiplot\n";
      gp.close();
      const std::string n = RunGnuplot(dir, name + ".gp");
      if (!n.empty() && note.empty()) note = n;
      if (n.empty()) md += fmt::format("![{}](plots/{}.svg)\n\n", name, name);
    }
    if (!note.empty()) md += "Contour plots not drawn: " + note + "\n\n";
  }
  return md;
}

namespace {
struct BumpSettings : StudySettings {
  BumpLimits limits;
};

constexpr KeyDoc kBumpKeys[] = {
    {"approach_bump", "table", "—", "the approach-bump study's limits (the runs' profiles turn the study on: docs/approach_bump.md)"},
    {"approach_bump.limits", "array of dimensionless value", "`[\"15 %\", \"33 %\", \"75 %\"]`", "limits the largest bump height is found for: AASHTO LRFD Table 3.6.2.1-1 by default; e.g. EN 1991-2 4.6.1(6) near a joint `[\"30 %\"]`, or your own"},
    {"approach_bump.criterion", "choice", "`\"deck_impact\"`", "what the limits bound: `\"deck_impact\"` (peak tyre force on the deck / static − 1) or the girder's DAF − 1 at its governing section: `\"deflection\"`, `\"moment\"`, `\"shear\"`, `\"reaction\"`"},
};

class ApproachBumpStudy final : public Study {
 public:
  std::string_view name() const override { return "approach_bump"; }
  std::vector<KeyTable> KeyTables() const override {
    return {{"experiment", "Experiment keys of the approach-bump study (`src/vbi/studies/approach_bump/`)",
             "The study is on when every profile the runs use is level or one step or ramp on both "
             "paths, with at least three heights (`docs/approach_bump.md`); these keys choose its limits.",
             kBumpKeys}};
  }
  // The runs' profiles say whether an experiment is one; [approach_bump] chooses the limits.
  std::shared_ptr<const StudySettings> Read(const ConfigTable& root, const ExperimentSpec&) const override {
    auto s = std::make_shared<BumpSettings>();
    if (auto t = root.OptionalTable("approach_bump")) {
      if (t->Has("limits")) {
        std::vector<double> l = t->QuantityArray("limits", dim::kNone, Check::kPositive);
        if (l.empty()) t->Error("limits", "give at least one limit, e.g. [\"33 %\"]");
        std::sort(l.begin(), l.end());
        if (std::adjacent_find(l.begin(), l.end()) != l.end()) t->Error("limits", "a limit is given twice");
        s->limits.limits = l;
      }
      s->limits.criterion = t->Choice("criterion", {"deck_impact", "deflection", "moment", "shear", "reaction"},
                                      std::string("deck_impact"));
    }
    return s;
  }
  StudyReport Write(const StudyModel& m, const StudySettings& s, const std::vector<RunOutcome>& runs,
                    OutputDir& out) const override {
    const auto& settings = dynamic_cast<const BumpSettings&>(s);
    return {"", WriteApproachBumpOutputs(m, runs, out, m.experiment.solver.write_plots, settings.limits)};
  }
};
}  // namespace

std::unique_ptr<Study> MakeApproachBumpStudy() { return std::make_unique<ApproachBumpStudy>(); }

}  // namespace vbi
