#include "vbi/report/study_output.hpp"

#include <cmath>
#include <fstream>
#include <future>
#include <map>
#include <set>
#include <sstream>

#include <fnmatch.h>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "vbi/compare/discrepancy.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/estimates.hpp"
#include "vbi/core/output_units.hpp"
#include "vbi/core/parallel.hpp"
#include "vbi/core/units.hpp"
#include "vbi/observe/gnuplot.hpp"
#include "vbi/report/response_output.hpp"
#include "vbi/report/model_record.hpp"
#include "vbi/report/study_plots.hpp"

namespace vbi {
namespace fs = std::filesystem;

namespace {

std::string Num(double v, int digits = 6) {
  if (!std::isfinite(v)) return "nan";
  return fmt::format("{:.{}g}", v, digits);
}

const RunOutcome* FindRun(const std::vector<RunOutcome>& runs, const std::string& name) {
  for (const auto& r : runs)
    if (r.spec.name == name) return &r;
  return nullptr;
}

std::string Join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

// Formatted into one buffer and written at once (38 MB for the Brushy Creek study: a string
// and a stream insertion per value took longer than the solve).
// Columns in the output units (output_units.hpp; the history is SI).
void WriteTimeHistory(const TimeHistory& h, const OutputUnits& u, std::ostream& os) {
  fmt::memory_buffer buf;
  fmt::format_to(std::back_inserter(buf), "{}\n", Join(h.ColumnNames(u), ","));
  for (int r = 0; r < h.nrows(); ++r) {
    for (int c = 0; c < h.ncols(); ++c) {
      if (c) buf.push_back(',');
      fmt::format_to(std::back_inserter(buf), "{:.7g}", u.FromSi(h.channels[static_cast<std::size_t>(c)].quantity, h.at(r, c)));
    }
    buf.push_back('\n');
  }
  os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

// Samples both wheel paths of a profile for plotting [ft, in | m, mm].
void WriteProfileSamples(const std::pair<RoadProfile, RoadProfile>& p, double s0, double s1,
                         const OutputUnits& u, std::ostream& os) {
  os << u.Column("station", OutQty::kStation) << "," << u.Column("left_elevation", OutQty::kDisplacement)
     << "," << u.Column("right_elevation", OutQty::kDisplacement) << "\n";
  const int n = 4000;
  for (int k = 0; k <= n; ++k) {
    const double s = s0 + (s1 - s0) * k / n;
    os << fmt::format("{:.6g},{:.6g},{:.6g}\n", u.FromSi(OutQty::kStation, s),
                      u.FromSi(OutQty::kDisplacement, p.first.Elevation(s)),
                      u.FromSi(OutQty::kDisplacement, p.second.Elevation(s)));
  }
}

// Decay of the axle–frame motion after the vehicle has left the deck (or the route): the
// envelope of each suspension's free vibration, fitted linear (dry friction: amplitude falls
// by a constant 4F/k per cycle) and exponential (viscous), as compare/ fits measured data.
void WriteDecayTable(const StudyModel& m, const std::vector<RunOutcome>& runs,
                     const std::set<std::string>& shown, std::ostream& md) {
  const OutputUnits u(m.experiment.output_units);
  const std::string du = u.Symbol(OutQty::kDisplacement);
  bool header = false;
  for (const auto& r : runs) {
    if (!shown.count(r.spec.name) || r.history.nrows() == 0) continue;
    const VehicleModel& v = m.VehicleOf(r.spec);
    const TimeHistory& h = r.history;
    const double t_end = h.end_time();
    const double t_free = t_end - m.experiment.solver.free_vibration;
    const int ct = h.layout.time;
    for (std::size_t l = 0; l < v.links().size(); ++l) {
      const Link& ln = v.links()[l];
      if (ln.kind != "suspension") continue;
      const int c = h.layout.link_extension.at(l);
      std::vector<double> t, x;
      for (int row = 0; row < h.nrows(); ++row)
        if (h.at(row, ct) >= t_free) {
          t.push_back(h.at(row, ct) - t_free);
          x.push_back(h.at(row, c));
        }
      const DecayFit d = FitDecay(t, x);
      if (!header) {
        fmt::print(md, "## Axle–frame free vibration: decay envelopes\n\nAfter the last axle "
                       "leaves, per suspension: the half-cycle peak-to-peak amplitudes of the "
                       "axle–frame displacement fitted by a linear envelope A₀ − r·t (dry "
                       "friction) and an exponential one A₀·e^(−σt) (viscous damping); the law "
                       "is named when one fits clearly better (`docs/effects.md`).\n\n"
                       "| run | suspension | cycles | first / last amplitude [{0}] | linear rate "
                       "[{0}/s] | σ [1/s] | envelope |\n|---|---|---|---|---|---|---|\n", du);
        header = true;
      }
      const double a0 = d.amplitude.empty() ? NAN : u.FromSi(OutQty::kDisplacement, d.amplitude.front());
      const double a1 = d.amplitude.empty() ? NAN : u.FromSi(OutQty::kDisplacement, d.amplitude.back());
      fmt::print(md, "| {} | {} | {} | {:.4f} / {:.4f} | {:.4f} | {:.3f} | {} |\n", r.spec.name,
                 ln.name, d.amplitude.size() / 2, a0, a1, u.FromSi(OutQty::kDisplacement, d.rate), d.sigma,
                 ToString(d.law));
    }
  }
  if (header) fmt::print(md, "\n");
}

// The runs the report shows with plots, in run order: those `[report] runs` names (names or
// globs), else those the findings name, else (no findings) every run, at most kDefaultShown.
constexpr std::size_t kDefaultShown = 12;
template <class Run>
std::vector<std::string> ShownRuns(const ExperimentSpec& e, const std::vector<Run>& runs,
                                   const std::string& (*name_of)(const Run&)) {
  std::set<std::string> named;
  for (const auto& f : e.findings)
    for (const std::string& n : {f.run, f.versus})
      if (!n.empty()) named.insert(n);
  std::vector<std::string> out;
  for (const auto& r : runs) {
    const std::string& n = name_of(r);
    bool take = false;
    if (!e.report.runs.empty()) {
      for (const auto& p : e.report.runs) take = take || fnmatch(p.c_str(), n.c_str(), 0) == 0;
    } else if (!e.findings.empty()) {
      take = named.count(n) > 0;
    } else {
      take = out.size() < kDefaultShown;
    }
    if (take) out.push_back(n);
  }
  return out;
}
std::vector<std::string> ShownRuns(const ExperimentSpec& e, const std::vector<RunOutcome>& runs) {
  return ShownRuns<RunOutcome>(e, runs, [](const RunOutcome& r) -> const std::string& { return r.spec.name; });
}

}  // namespace

RunFinisher::RunFinisher(const StudyModel& m, OutputDir& out) : m_(m), out_(out) {
  const ExperimentSpec& e = m.experiment;
  for (const std::string& n : ShownRuns<RunSpec>(e, e.runs, [](const RunSpec& r) -> const std::string& { return r.name; }))
    keep_.insert(n);
  if (e.report.plots == "all" && e.solver.write_plots && e.solver.write_time_series)
    for (const RunSpec& r : e.runs) keep_.insert(r.name);
}

void RunFinisher::operator()(RunOutcome& r) const {
  if (m_.experiment.solver.write_time_series) {
    std::ofstream f;
    {
      std::lock_guard<std::mutex> lock(mu_);  // (Open creates the runs/ folder)
      f = out_.Open("runs/" + r.spec.name + ".csv");
    }
    WriteTimeHistory(r.history, OutputUnits(m_.experiment.output_units), f);
    r.history_written = true;
  }
  if (!keep_.count(r.spec.name)) r.history = TimeHistory{};
}

double FindingValue(const StudyModel& m, const std::vector<RunOutcome>& runs, const FindingSpec& f) {
  if (f.metric == "first_frequency_hz")
    return m.bridge_frequencies_hz.empty() ? NAN : m.bridge_frequencies_hz.front();
  const RunOutcome* r = FindRun(runs, f.run);
  if (!r) return NAN;
  if (f.metric == "peak_wheel_force_ratio") return r->metrics.peak_wheel_force_ratio;
  if (f.metric == "peak_deck_force_ratio") return r->metrics.peak_deck_force_ratio;
  // (a finding's range is in the unit its metric names)
  if (f.metric == "peak_deflection_in") return r->metrics.peak_deflection / unit::kInch;
  if (f.metric == "peak_axle_frame_in") return r->metrics.peak_axle_frame / unit::kInch;
  if (f.metric == "peak_force_change_pct") {
    const RunOutcome* b = FindRun(runs, f.versus);
    if (!b) return NAN;
    return 100.0 * (r->metrics.peak_wheel_force_ratio - b->metrics.peak_wheel_force_ratio) /
           b->metrics.peak_wheel_force_ratio;
  }
  return NAN;
}

namespace {
// summary.csv's columns: name stem and quantity (text and plain numbers: kNone).
std::vector<Channel> SummaryColumns(const StudyModel& m) {
  constexpr OutQty kNo = OutQty::kNone;
  std::vector<Channel> h = {{"run", kNo}, {"profile", kNo}, {"speed", OutQty::kSpeed},
                            {"coupling", kNo}, {"integrator", kNo},
                            {"peak_wheel_force_ratio", kNo}, {"peak_wheel", kNo},
                            {"peak_wheel_station", OutQty::kStation},
                            {"peak_wheel_force", OutQty::kForce}, {"peak_deck_force_ratio", kNo},
                            {"peak_deflection", OutQty::kDisplacement}, {"peak_gauge", kNo},
                            {"peak_axle_frame", OutQty::kDisplacement}};
  for (const auto& g : m.bridge_spec.gauges) {
    h.push_back({g.name + "_peak", OutQty::kDisplacement});
    h.push_back({g.name + "_static", OutQty::kDisplacement});
    h.push_back({g.name + "_dynamic_amplification", kNo});
  }
  if (m.single_vehicle())  // per-wheel columns; with several vehicles: wheels.csv
    for (const auto& t : m.vehicle->tyres()) {
      h.push_back({"W" + t.name + "_impact_factor", kNo});
      h.push_back({"W" + t.name + "_deck_impact_factor", kNo});
    }
  h.push_back({"steps", kNo});
  AppendResponseHeader(m, h);  // girder responses (response_output.hpp), after every older column
  return h;
}
}  // namespace

std::vector<std::string> SummaryHeader(const StudyModel& m) {
  const OutputUnits u(m.experiment.output_units);
  std::vector<std::string> h;
  for (const Channel& c : SummaryColumns(m)) h.push_back(u.Column(c.stem, c.quantity));
  return h;
}

std::vector<std::string> SummaryRow(const StudyModel& m, const RunOutcome& r) {
  const RunMetrics& x = r.metrics;
  // Each SI value in its column's output unit.
  const OutputUnits u(m.experiment.output_units);
  const std::vector<Channel> cols = SummaryColumns(m);
  std::vector<std::string> row;
  auto num = [&](double si) { row.push_back(Num(u.FromSi(cols.at(row.size()).quantity, si))); };
  row = {r.spec.name, r.spec.profile};
  num(r.spec.speed);
  row.push_back(ToString(r.spec.coupling));
  row.push_back(r.spec.integrator.value_or(m.experiment.solver.integrator));
  num(x.peak_wheel_force_ratio);
  row.push_back(x.peak_wheel);
  num(x.peak_wheel_station);
  num(x.peak_wheel_force);
  num(x.peak_deck_force_ratio);
  num(x.peak_deflection);
  row.push_back(x.peak_gauge);
  num(x.peak_axle_frame);
  for (std::size_t g = 0; g < x.gauge_peak.size(); ++g) {
    num(x.gauge_peak[g]);
    num(x.gauge_static[g]);
    num(x.gauge_daf[g]);
  }
  for (std::size_t i = 0; m.single_vehicle() && i < x.wheel_impact.size(); ++i) {
    num(x.wheel_impact[i]);
    num(x.wheel_deck_impact[i]);
  }
  row.push_back(std::to_string(r.summary.steps));
  AppendResponseRow(m, r, cols, row);
  return row;
}

void WriteStudy(const StudyModel& m, const std::vector<RunOutcome>& runs, OutputDir& out,
                std::ostream& console) {
  const ExperimentSpec& e = m.experiment;
  const OutputUnits u(e.output_units);
  // Summary.
  {
    std::ofstream os = out.Open("summary.csv");
    os << Join(SummaryHeader(m), ",") << "\n";
    for (const auto& r : runs) os << Join(SummaryRow(m, r), ",") << "\n";
  }
  // Findings.
  struct Row {
    const FindingSpec* f;
    double value;
    bool within;
  };
  std::vector<Row> findings;
  {
    std::ofstream os = out.Open("findings.csv");
    os << "finding,source,metric,run,versus,model_value,min,max,within\n";
    for (const auto& f : e.findings) {
      const double v = FindingValue(m, runs, f);
      const bool ok = std::isfinite(v) && v >= f.min && v <= f.max;
      findings.push_back({&f, v, ok});
      os << fmt::format("\"{}\",\"{}\",{},{},{},{},{},{},{}\n", f.text, f.source, f.metric, f.run,
                        f.versus, Num(v), Num(f.min), Num(f.max), ok ? "yes" : "no");
    }
  }
  // Per-wheel impact factors in long form (every vehicle).
  {
    std::ofstream os = out.Open("wheels.csv");
    os << "run,vehicle,tyre," << u.Column("static", OutQty::kForce) << ",impact_factor,deck_impact_factor\n";
    for (const auto& r : runs) {
      const VehicleModel& v = m.VehicleOf(r.spec);
      for (std::size_t i = 0; i < r.metrics.wheel_impact.size(); ++i)
        os << fmt::format("{},{},{},{},{},{}\n", r.spec.name, v.name(), v.tyres()[i].name,
                          Num(u.FromSi(OutQty::kForce, v.tyres()[i].static_load)), Num(r.metrics.wheel_impact[i]),
                          Num(r.metrics.wheel_deck_impact[i]));
    }
  }
  // Wheel-load transducer readings.
  // The studies' files and report sections (study_plugin.hpp).
  std::vector<StudyReport> study_reports;
  for (const StudyUse& su : e.studies) study_reports.push_back(su.study->Write(m, *su.settings, runs, out));
  // What was run: the input files, the overlay, the effective model (model/).
  WriteModelRecord(m, out);
  // Profiles (for plots) and plots.
  std::set<std::string> used_profiles;
  for (const auto& r : runs) used_profiles.insert(r.spec.profile);
  double s0 = -60 * unit::kFoot,
         s1 = std::max(e.approach_length + m.bridge->length(), e.route_length) + 60 * unit::kFoot;
  for (const auto& r : runs) s1 = std::max(s1, r.spec.speed * r.history_end);
  for (const auto& p : used_profiles) {
    std::ofstream os = out.Open("profiles/" + p + ".csv");
    WriteProfileSamples(m.paths.at(p), s0, s1, u, os);
  }
  // Plots: one gnuplot process over decimated data, for the runs the report shows
  // (study_plots.hpp); which runs: PlottedRuns.
  std::vector<std::string> plotted = ShownRuns(e, runs);
  if (e.report.plots == "all") {
    plotted.clear();
    for (const auto& r : runs) plotted.push_back(r.spec.name);
  }
  // (gnuplot draws while the time series and the report are written; waited for at the end)
  std::future<std::string> plot_note;
  if (e.solver.write_plots && e.report.plots != "none")
    plot_note = StartStudyPlots(m, runs, e.solver.write_time_series ? plotted : std::vector<std::string>{},
                                e.report.png, out.File("plots/x").parent_path());
  // Time series.
  // (formatted side by side on all cores: the files are independent)
  // (those a RunFinisher wrote as the runs ended are done)
  if (e.solver.write_time_series) {
    std::vector<const RunOutcome*> left;
    std::vector<std::ofstream> files;
    for (const auto& r : runs)
      if (!r.history_written) {
        left.push_back(&r);
        files.push_back(out.Open("runs/" + r.spec.name + ".csv"));
      }
    ParallelFor(static_cast<int>(left.size()), 0, [&](int i) {
      WriteTimeHistory(left[static_cast<std::size_t>(i)]->history, u, files[static_cast<std::size_t>(i)]);
    });
  }

  // Girder responses (responses.csv, DAF vs speed).
  const std::string responses_md = WriteResponseOutputs(m, runs, out, e.solver.write_plots);
  // Report.
  std::ofstream md = out.Open("report.md");
  fmt::print(md, "# {} — vbi report\n\n", e.name);
  if (!e.description.empty()) fmt::print(md, "{}\n\n", e.description);
  fmt::print(md, "## The model\n\n");
  if (e.has_bridge()) {
    fmt::print(md, "- Bridge: **{}** ({}), {} span{}: ", m.bridge_spec.name, m.bridge->Describe(),
               m.bridge_spec.spans.size(), m.bridge_spec.spans.size() == 1 ? "" : "s");
    std::vector<std::string> spans;
    for (const auto& s : m.bridge_spec.spans)
      spans.push_back(fmt::format("{:.1f} {}", u.FromSi(OutQty::kStation, s.length), u.Symbol(OutQty::kStation)));
    fmt::print(md, "{}; girder load fraction {:.0f} %.\n", Join(spans, " + "),
               100 * m.bridge_spec.girder_load_fraction);
    std::vector<std::string> fr;
    for (double f : m.bridge_frequencies_hz) fr.push_back(fmt::format("{:.2f}", f));
    fmt::print(md, "- Bridge natural frequencies [Hz]: {}\n", Join(fr, ", "));
  } else {
    fmt::print(md, "- No bridge: the vehicle runs on the road profile over {:.0f} {}.\n",
               u.FromSi(OutQty::kStation, e.route_length), u.Symbol(OutQty::kStation));
  }
  for (const StudyReport& r : study_reports)
    if (!r.model_line.empty()) fmt::print(md, "{}\n", r.model_line);
  const VehicleModel& v = *m.vehicle;
  double total = 0;
  for (const auto& t : v.tyres()) total += t.static_load;
  fmt::print(md, "- Vehicle: **{}**, {} degrees of freedom, {} tyres, gross weight {:.{}f} {}.\n",
             v.name(), v.ndof(), v.ntyres(), u.FromSi(OutQty::kForce, total), u.si() ? 1 : 0,
             u.Symbol(OutQty::kForce));
  std::vector<std::string> vf;
  Eigen::VectorXd f = v.NaturalFrequenciesHz();
  for (int i = 0; i < f.size(); ++i) vf.push_back(fmt::format("{:.2f}", f(i)));
  fmt::print(md, "- Vehicle natural frequencies on rigid ground [Hz]: {}\n", Join(vf, ", "));
  fmt::print(md, "- Integrator: {}; tyre enveloping over {:.{}f} {}; approach {:.{}f} {}; {:.2f} s of "
                 "free vibration after the last axle leaves the {}.\n\n",
             runs.empty() ? e.solver.integrator : runs.front().summary.integrator,
             u.FromSi(OutQty::kDisplacement, e.tyre_envelope), u.si() ? 0 : 1, u.Symbol(OutQty::kDisplacement),
             u.FromSi(OutQty::kStation, e.approach_length), u.si() ? 1 : 0, u.Symbol(OutQty::kStation),
             e.solver.free_vibration, e.has_bridge() ? "deck" : "route");

  // Estimates: the [[estimate]] entries of the files that were run (core/estimates.hpp).
  {
    std::vector<Estimate> est;
    for (const ModelDocument& d : m.documents)
      for (Estimate& x : ReadEstimates(d.doc.Root())) est.push_back(std::move(x));
    if (!est.empty()) {
      fmt::print(md, "## Estimates in the model\n\nThese values are estimates, not measured or given by "
                     "the source (`[[estimate]]` entries of the files; reasoning in "
                     "[docs/estimates.md](../../docs/estimates.md)):\n\n| file | key | value | why |\n"
                     "|---|---|---|---|\n");
      for (const Estimate& x : est)
        fmt::print(md, "| {} | `{}` | {} | {} |\n",
                   (x.file.lexically_normal().parent_path().filename() / x.file.filename()).string(),
                   x.key, x.value.starts_with("{") ? "(the whole table)" : "`" + x.value + "`", x.note);
      fmt::print(md, "\n");
    }
  }
  if (!findings.empty()) {
    fmt::print(md, "## The report's findings beside the model\n\n");
    fmt::print(md, "| finding (source) | run | model | accepted range | inside |\n|---|---|---|---|---|\n");
    for (const auto& r : findings)
      fmt::print(md, "| {} ({}) | {} | **{}** {} | {} to {} | {} |\n", r.f->text, r.f->source,
                 r.f->run.empty() ? "—" : r.f->run + (r.f->versus.empty() ? "" : " vs " + r.f->versus),
                 Num(r.value, 4), r.f->metric, Num(r.f->min, 4), Num(r.f->max, 4),
                 std::isnan(r.value) ? "not run" : (r.within ? "yes" : "**no**"));
    fmt::print(md, "\n");
  }
  fmt::print(md, "## Runs\n\n| run | peak tyre force / static (tyre, station {}) | on deck | "
                 "peak deflection [{}] (gauge) | peak axle–frame [{}] | steps |\n|---|---|---|---|---|---|\n",
             u.Symbol(OutQty::kStation), u.Symbol(OutQty::kDisplacement), u.Symbol(OutQty::kDisplacement));
  // (mm are shown with one decimal less than in: 0.0001 in = 0.0025 mm)
  const int dd = u.si() ? 3 : 4, da = u.si() ? 2 : 3;
  for (const auto& r : runs)
    fmt::print(md, "| {} | {:.3f} ({}, {:.1f}) | {:.3f} | {:.{}f} ({}) | {:.{}f} | {} |\n", r.spec.name,
               r.metrics.peak_wheel_force_ratio, r.metrics.peak_wheel,
               u.FromSi(OutQty::kStation, r.metrics.peak_wheel_station), r.metrics.peak_deck_force_ratio,
               u.FromSi(OutQty::kDisplacement, r.metrics.peak_deflection), dd, r.metrics.peak_gauge,
               u.FromSi(OutQty::kDisplacement, r.metrics.peak_axle_frame), da, r.summary.steps);
  fmt::print(md, "\nPer-gauge dynamic amplification and per-wheel impact factors: `summary.csv`.\n\n");
  fmt::print(md, "{}", responses_md);
  for (const StudyReport& r : study_reports) fmt::print(md, "{}", r.section);
  if (e.solver.write_plots && e.report.plots != "none")
    fmt::print(md, "## Plots\n\n![peak force vs speed](plots/peak_force_vs_speed.svg)\n\n");
  const std::vector<std::string> shown_runs = ShownRuns(e, runs);
  const std::set<std::string> shown(shown_runs.begin(), shown_runs.end());
  const bool drawn = e.solver.write_plots && e.solver.write_time_series && e.report.plots != "none";
  for (const std::string& name : drawn ? shown_runs : std::vector<std::string>{}) {
    const RunSpec* rs = e.Run(name);
    fmt::print(md, "### {}\n\n![forces](plots/{}_forces.svg)\n\n", name, name);
    if (!m.bridge_spec.gauges.empty()) fmt::print(md, "![gauges](plots/{}_gauges.svg)\n\n", name);
    fmt::print(md, "![axle-frame](plots/{}_axle_frame.svg)\n\n", name);
    if (rs && !m.VehicleOf(*rs).link_laws().empty())
      fmt::print(md, "![suspension loops](plots/{}_suspension_loops.svg)\n\n", name);
  }
  if (drawn && shown_runs.size() < runs.size())
    fmt::print(md, "{}\n\n", e.report.plots == "all"
                                 ? "Every run is plotted (`[report] plots = \"all\"`): `plots/<run>_forces.svg`, "
                                   "`_gauges.svg`, `_axle_frame.svg`."
                                 : "Plots of other runs: `[report] runs = [\"NAME\", \"N_*\"]` chooses the "
                                   "runs shown, `vbi run --plots all` draws every run.");
  WriteDecayTable(m, runs, shown, md);
  if (plot_note.valid())
    if (const std::string note = plot_note.get(); !note.empty())
      fmt::print(console, "plots skipped: {}\n", note);
}

}  // namespace vbi
