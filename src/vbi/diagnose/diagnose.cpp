// diagnose.cpp — the discrepancy workflow (diagnose.hpp).
#include "vbi/diagnose/diagnose.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "vbi/compare/measured_data.hpp"
#include "vbi/diagnose/candidate_fit.hpp"
#include "vbi/compare/metrics.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/json.hpp"
#include "vbi/coupling/crossing.hpp"
#include "vbi/diagnose/synthetic.hpp"
#include "vbi/observe/gnuplot.hpp"

namespace fs = std::filesystem;

namespace vbi {
namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One evaluation of a model against every measured run.
struct Evaluation {
  std::vector<double> residual;  // per run, per channel, per measured sample (0 where dropped)
  double kept = 0;               // Σ over runs and channels of kept samples
  std::vector<AlignedSignals> aligned;
  std::vector<Discrepancy> where;
  std::vector<std::vector<std::pair<int, int>>> segments;  // per run: per channel [begin, end) in residual
};

class Evaluator {
 public:
  Evaluator(fs::path experiment, StudyOverrides o, ModelOverlay base, std::vector<int> runs,
            std::vector<MeasuredData> data)
      : experiment_(std::move(experiment)), o_(std::move(o)), base_(std::move(base)),
        runs_(std::move(runs)), data_(std::move(data)) {}

  Evaluation Run(const ModelOverlay& extra, bool keep) {
    ModelOverlay o = base_;
    o.Merge(extra);
    StudyModel m = LoadStudy(experiment_, o_, o);
    Evaluation e;
    for (std::size_t k = 0; k < runs_.size(); ++k) {
      const RunSpec& spec = m.experiment.runs[static_cast<std::size_t>(runs_[k])];
      RunOutcome out = RunHistory(m, spec);
      UseGaugeReadings(out.history);
      ++crossings;
      const Crossing c = MakeCrossing(m, spec);
      const ModelChannels mc = ModelChannels::Of(c);
      AlignedSignals a = AlignToHistory(data_[k], out.history, mc);
      const int n = static_cast<int>(data_[k].t.size());
      // Each channel's residual is normalised by the RMS of its measured values over the samples
      // compared (those inside the simulated span), the one definition of NRMSE everywhere
      // (compare/metrics.hpp): a record longer than the simulation must not dilute it. (The set
      // compared moves only where the alignment moves a sample across the simulation's ends,
      // where the residual itself changes by that sample.)
      std::vector<double> rms_of;
      for (std::size_t ch = 0; ch < data_[k].channels.size(); ++ch) {
        const int ai = a.Index(data_[k].channels[ch].id);
        double ss = 0;
        if (ai >= 0)
          for (double v : a.measured[static_cast<std::size_t>(ai)]) ss += v * v;
        rms_of.push_back(ai >= 0 ? std::sqrt(ss / std::max(1, a.samples())) : 0.0);
      }
      std::vector<std::pair<int, int>> seg;
      for (std::size_t ch = 0; ch < data_[k].channels.size(); ++ch) {
        const int ai = a.Index(data_[k].channels[ch].id);
        const double rms = rms_of[ch] > 0 ? rms_of[ch] : 1.0;
        const int begin = static_cast<int>(e.residual.size());
        for (int i = 0; i < n; ++i) {
          const int j = i - a.alignment.dropped_before;
          if (ai >= 0 && j >= 0 && j < a.samples()) {
            e.residual.push_back((a.simulated[ai][j] - a.measured[ai][j]) / rms);
          } else {
            e.residual.push_back(0.0);
          }
        }
        seg.push_back({begin + a.alignment.dropped_before,
                       begin + a.alignment.dropped_before + a.samples()});
        e.kept += a.samples();
      }
      e.segments.push_back(seg);
      if (keep) {
        LocaliseOptions lo;
        const Eigen::VectorXd fv = m.VehicleOf(spec).NaturalFrequenciesHz();
        lo.vehicle_hz.assign(fv.data(), fv.data() + fv.size());
        lo.bridge_hz = m.bridge_frequencies_hz;
        std::vector<double> supports;
        if (m.bridge) supports = m.bridge_spec.support_stations();
        e.where.push_back(Localise(a, CrossingGeometry::Of(c, supports), lo));
        e.aligned.push_back(std::move(a));
      }
    }
    return e;
  }

  int crossings = 0;

 private:
  fs::path experiment_;
  StudyOverrides o_;
  ModelOverlay base_;
  std::vector<int> runs_;
  std::vector<MeasuredData> data_;
};

double EffectiveOf(const std::vector<double>& r, const std::vector<std::vector<std::pair<int, int>>>& seg) {
  double n_eff = 0;
  for (const auto& run : seg)
    for (const auto& [b, e] : run)
      if (e > b) n_eff += EffectiveSamples(std::vector<double>(r.begin() + b, r.begin() + e));
  return n_eff;
}

double SumSq(const std::vector<double>& r) {
  double s = 0;
  for (double v : r) s += v * v;
  return s;
}

// The phase where the residual sits: largest mean excess of energy share over time share.
std::string PhaseSummary(const Discrepancy& d, int* phase_index) {
  int best = -1;
  double excess = -1;
  for (std::size_t p = 0; p < d.phases.size(); ++p) {
    const auto& ph = d.phases[p];
    if (ph.share.empty() || ph.samples == 0) continue;
    double s = 0;
    for (double v : ph.share) s += v;
    s /= ph.share.size();
    if (s - ph.time_share > excess) {
      excess = s - ph.time_share;
      best = static_cast<int>(p);
    }
  }
  if (phase_index) *phase_index = best;
  if (best < 0) return "no phase stands out";
  const auto& ph = d.phases[best];
  double s = 0;
  for (double v : ph.share) s += v;
  s /= ph.share.size();
  return fmt::format("the residual sits in the {} ({:.0f} % of the residual energy in {:.0f} % of the record)",
                     ph.name, 100 * s, 100 * ph.time_share);
}

double PhaseEnergy(const Discrepancy& d, int p) {
  if (p < 0 || p >= static_cast<int>(d.phases.size())) return 0;
  double e = 0;
  for (std::size_t c = 0; c < d.phases[p].rms.size(); ++c) {
    const double rm = d.metrics.channels[c].rms_measured;
    const double r = rm > 0 ? d.phases[p].rms[c] / rm : 0;
    e += r * r;
  }
  return e;
}

// The low-amplitude tail of each channel: after the measured peak, the share of the residual
// energy where the measured envelope (max |m − median| over ±0.25 s) is below 30 % of its
// peak, beside the share of those samples; and the decay law of the motion after the peak
// (FitDecay, measured and simulated separately).
std::string TailSummary(const AlignedSignals& a) {
  std::vector<std::string> parts;
  for (int c = 0; c < a.channels(); ++c) {
    const auto& m = a.measured[c];
    const auto& s = a.simulated[c];
    const int n = a.samples();
    if (n < 20) continue;
    std::vector<double> sorted = m;
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
    const double med = sorted[n / 2];
    int ipk = 0;
    for (int i = 0; i < n; ++i)
      if (std::abs(m[i] - med) > std::abs(m[ipk] - med)) ipk = i;
    const double dt = (a.t.back() - a.t.front()) / (n - 1);
    const int w = std::max(1, static_cast<int>(0.25 / dt));
    double e_low = 0, e_all = 0, n_low = 0;
    const double peak = std::abs(m[ipk] - med);
    for (int i = ipk; i < n; ++i) {
      double env = 0;
      for (int k = std::max(0, i - w); k <= std::min(n - 1, i + w); ++k) env = std::max(env, std::abs(m[k] - med));
      const double e = (s[i] - m[i]) * (s[i] - m[i]);
      e_all += e;
      if (env < 0.3 * peak) {
        e_low += e;
        n_low += 1;
      }
    }
    if (!(e_all > 0) || n_low == 0) continue;
    std::vector<double> tt(a.t.begin() + ipk, a.t.end()), mm(m.begin() + ipk, m.end()), ss(s.begin() + ipk, s.end());
    for (double& t : tt) t -= a.t[ipk];
    const DecayFit dm = FitDecay(tt, mm), ds = FitDecay(tt, ss);
    std::string part = fmt::format("{}: {:.0f} % of the residual after the peak in the low-amplitude tail ({:.0f} % of those samples)",
                                   a.ids[c], 100 * e_low / e_all, 100 * n_low / (n - ipk));
    if (dm.law != DecayLaw::kTooFew || ds.law != DecayLaw::kTooFew)
      part += fmt::format(", decay measured {} / simulated {}", ToString(dm.law), ToString(ds.law));
    parts.push_back(part);
  }
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "; " : "") + parts[i];
  return out;
}

// Where the baseline residual sets in (for the profile_feature position search): per run,
// the moving RMS (±0.05 s) of the normalised residual summed over channels; the first sample
// above half its peak, as the simulated front-axle station then.
CandidateHints OnsetHints(Evaluator& ev, const StudyModel& m0, const std::vector<int>& run_index) {
  CandidateHints hints;
  Evaluation b0 = ev.Run({}, true);
  double best_peak = 0;
  for (std::size_t k = 0; k < b0.aligned.size(); ++k) {
    const AlignedSignals& a = b0.aligned[k];
    const int n = a.samples();
    if (n < 10) continue;
    std::vector<double> e2(n, 0.0);
    for (int c = 0; c < a.channels(); ++c) {
      double ss = 0;
      for (double v : a.measured[c]) ss += v * v;
      const double rms = std::sqrt(ss / n) > 0 ? std::sqrt(ss / n) : 1.0;
      for (int i = 0; i < n; ++i) e2[i] += std::pow((a.simulated[c][i] - a.measured[c][i]) / rms, 2);
    }
    const double dt = (a.t.back() - a.t.front()) / (n - 1);
    const int w = std::max(1, static_cast<int>(0.05 / dt));
    std::vector<double> cum(n + 1, 0.0);
    for (int i = 0; i < n; ++i) cum[i + 1] = cum[i] + e2[i];
    std::vector<double> env(n);
    double peak = 0;
    for (int i = 0; i < n; ++i) {
      const int lo = std::max(0, i - w), hi = std::min(n, i + w + 1);
      env[i] = std::sqrt((cum[hi] - cum[lo]) / (hi - lo));
      peak = std::max(peak, env[i]);
    }
    if (peak <= best_peak || a.front_station.size() != static_cast<std::size_t>(n)) continue;
    best_peak = peak;
    for (int i = 0; i < n; ++i)
      if (env[i] >= 0.5 * peak) {
        hints.onset_station = a.front_station[i];
        break;
      }
  }
  const RunSpec& spec0 = m0.experiment.runs[static_cast<std::size_t>(run_index.front())];
  const Crossing c0 = MakeCrossing(m0, spec0);
  std::vector<double> supports;
  if (m0.bridge) supports = m0.bridge_spec.support_stations();
  const CrossingGeometry g = CrossingGeometry::Of(c0, supports);
  if (!g.supports.empty()) hints.route_end = g.bridge_start + g.supports.back();
  else if (!b0.aligned.empty() && !b0.aligned.front().front_station.empty())
    hints.route_end = b0.aligned.front().front_station.back();
  return hints;
}

// One candidate fitted to every measured run: its fit, uncertainties (inflated for correlated
// residuals, N/N_eff, and the model-form level in quadrature), NRMSE, or the solver's error.
// The residual segments and kept-sample count are filled by the first evaluation.
CandidateOutcome FitOutcome(const CandidateEffect& eff, Evaluator& ev, const DiagnoseOptions& opt,
                            std::vector<std::vector<std::pair<int, int>>>& segments, double& kept) {
  CandidateOutcome co;
  co.effect = eff;
  const auto tc = std::chrono::steady_clock::now();
  const int before = ev.crossings;
  try {
    std::vector<double> last_x;
    std::vector<double> last_r;
    const ResidualFn residual = [&](const std::vector<double>& x) {
      if (!last_r.empty() && x == last_x) return last_r;
      std::vector<double> r;
      try {
        Evaluation e = ev.Run(eff.overlay(x), false);
        if (segments.empty()) segments = e.segments, kept = e.kept;
        r = std::move(e.residual);
      } catch (const SolverError&) {
        r.clear();  // a step the solver cannot take: the optimizer rejects it
      }
      last_x = x;
      last_r = r;
      return r;
    };
    co.fit = FitCandidate(eff, residual, {opt.max_iterations, {opt.scan_points, 1, true}});
    if (co.fit.residual.empty()) throw SolverError("the candidate's model could not be simulated");
    co.n_eff = EffectiveOf(co.fit.residual, segments);
    const double n = static_cast<double>(co.fit.residual.size()) * kept / co.fit.residual.size();
    co.fit.sigma = StandardUncertainty(co.fit.jacobian, co.fit.residual, kept / std::max(1.0, co.n_eff));
    for (std::size_t j = 0; j < co.fit.sigma.size(); ++j) {
      const double sens = std::sqrt(SumSq(co.fit.jacobian[j]) / std::max(1.0, kept));
      const double mf = sens > 0 ? opt.model_form_nrmse / sens : INFINITY;
      co.fit.sigma[j] = std::hypot(co.fit.sigma[j], mf);
    }
    co.nrmse = std::sqrt(SumSq(co.fit.residual) / n);
  } catch (const SolverError& e) {
    co.error = e.what();
  }
  co.fit.evaluations = ev.crossings - before;
  co.seconds = Seconds(tc);
  return co;
}

}  // namespace

Diagnosis Diagnose(const fs::path& experiment, const ModelOverlay& base,
                   const std::vector<MeasuredRun>& measured, const DiagnoseOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (measured.empty()) throw InputError("vbi diagnose: no measured run given (--measured FILE)");
  Diagnosis d;
  d.experiment = experiment;
  d.base_overlay = base;
  d.measured = measured;

  // The model as it is: its runs, their [[run]] indices and the measured records. A run from a
  // [[sweep]] has no table an overlay can change; it is copied into an appended [[run]] table
  // named "<run>_diagnosed" (its profile, speed, coupling, vehicle, tyre factor, integrator), and
  // the candidates change that copy. The copy stays in the updated overlay.
  StudyModel m_first = LoadStudy(experiment, opt.overrides, base);
  const std::size_t n_tables0 = m_first.documents.front().doc.Root().Tables("run").size();
  ModelOverlay work = base;
  std::vector<std::string> lookup;  // the run name diagnosed in the model (the copy's for a sweep run)
  {
    std::size_t appended = 0;
    for (const auto& mr : measured) {
      int idx = -1;
      for (std::size_t i = 0; i < m_first.experiment.runs.size(); ++i)
        if (m_first.experiment.runs[i].name == mr.run) idx = static_cast<int>(i);
      if (idx < 0) {
        std::string names;
        for (const auto& r : m_first.experiment.runs) names += " " + r.name;
        throw InputError(fmt::format("{}: no run \"{}\"; its runs are:{}", experiment.string(), mr.run, names));
      }
      for (const auto& l : lookup)
        if (l == mr.run || l == mr.run + "_diagnosed")
          throw InputError(fmt::format("run \"{}\" is given twice (--measured)", mr.run));
      if (static_cast<std::size_t>(idx) < n_tables0) {
        lookup.push_back(mr.run);
        continue;
      }
      const RunSpec& r = m_first.experiment.runs[idx];
      const std::string key = fmt::format("experiment.run[{}]", n_tables0 + appended++);
      const std::string origin = "vbi diagnose (run from a [[sweep]])";
      const std::string copy = mr.run + "_diagnosed";
      for (const auto& other : m_first.experiment.runs)
        if (other.name == copy)
          throw InputError(fmt::format("{}: run \"{}\" comes from a [[sweep]] and its copy's name \"{}\" is taken",
                                       experiment.string(), mr.run, copy));
      work.Set(key + ".name", fmt::format("\"{}\"", copy), origin);
      work.Set(key + ".profile", fmt::format("\"{}\"", r.profile), origin);
      work.Set(key + ".speed", fmt::format("{:.10g} m/s", r.speed), origin);
      work.Set(key + ".coupling", fmt::format("\"{}\"", ToString(r.coupling)), origin);
      work.Set(key + ".tyre_stiffness_factor", fmt::format("{:.10g}", r.tyre_stiffness_factor), origin);
      if (r.integrator) work.Set(key + ".integrator", fmt::format("\"{}\"", *r.integrator), origin);
      if (!r.vehicle.empty() && r.vehicle != m_first.experiment.vehicle_file)
        work.Set(key + ".vehicle", fmt::format("\"{}\"", fs::absolute(r.vehicle).generic_string()), origin);
      lookup.push_back(copy);
    }
  }
  StudyModel m0 = LoadStudy(experiment, opt.overrides, work);
  std::vector<int> run_index;
  std::vector<MeasuredData> data;
  for (std::size_t k = 0; k < measured.size(); ++k) {
    int idx = -1;
    for (std::size_t i = 0; i < m0.experiment.runs.size(); ++i)
      if (m0.experiment.runs[i].name == lookup[k]) idx = static_cast<int>(i);
    if (idx < 0) throw InputError(fmt::format("vbi diagnose: run \"{}\" not found after its copy", lookup[k]));
    run_index.push_back(idx);
    const Crossing c = MakeCrossing(m0, m0.experiment.runs[idx]);
    data.push_back(ReadMeasuredData(measured[k].file, ModelChannels::Of(c)));
    if (data.back().channels.empty())
      throw InputError(fmt::format("{}: no channel to compare (only time/position)", measured[k].file.string()));
    CheckComparable(data.back());
  }
  Evaluator ev(experiment, opt.overrides, work, run_index, data);

  CandidateHints hints = OnsetHints(ev, m0, run_index);

  // Candidates, each fitted.
  for (const auto& dd : data)
    for (const auto& ch : dd.channels) hints.gauge_measured |= ch.kind == ChannelKind::kGauge;
  std::vector<CandidateEffect> effects = StandardCandidates(m0, run_index, hints);
  CheckCandidateNames(opt.only, effects);
  double best_rss = INFINITY;
  std::vector<double> best_residual;
  std::vector<std::vector<std::pair<int, int>>> segments;
  double kept = 0;
  for (const auto& eff : effects) {
    if (!eff.not_applicable.empty() || !CandidateSelected(opt.only, eff.name)) continue;
    CandidateOutcome co = FitOutcome(eff, ev, opt, segments, kept);
    const double rss = co.error.empty() ? SumSq(co.fit.residual) : INFINITY;
    if (rss < best_rss) {
      best_rss = rss;
      best_residual = co.fit.residual;
    }
    d.candidates.push_back(std::move(co));
  }

  // Naming.
  d.samples = kept;
  d.effective_samples = EffectiveOf(best_residual, segments);
  std::vector<CandidateScore> scores;
  std::vector<int> score_of;
  int none_score = -1;
  for (std::size_t i = 0; i < d.candidates.size(); ++i) {
    const auto& c = d.candidates[i];
    if (!c.error.empty()) continue;
    if (c.effect.name == "none") none_score = static_cast<int>(scores.size());
    scores.push_back({c.effect.name, static_cast<int>(c.effect.parameters.size()),
                      SumSq(c.fit.residual), c.nrmse, 0});
    score_of.push_back(static_cast<int>(i));
  }
  if (none_score < 0) throw SolverError("vbi diagnose: the model as it is could not be simulated");
  d.decision = NameEffect(scores, none_score, kept, d.effective_samples, opt.naming);
  for (std::size_t s = 0; s < scores.size(); ++s) d.candidates[score_of[s]].bic = scores[s].bic;
  const CandidateOutcome& named = d.candidates[score_of[d.decision.named]];
  d.effect = named.effect.name;
  // Map decision indices onto candidates.
  d.decision.best = score_of[d.decision.best];
  d.decision.named = score_of[d.decision.named];
  if (d.decision.runner_up >= 0) d.decision.runner_up = score_of[d.decision.runner_up];
  if (d.decision.suggested >= 0) d.decision.suggested = score_of[d.decision.suggested];

  // Closing the loop: the updated overlay, rerun; before/after.
  d.updated_overlay = work;
  d.updated_overlay.Merge(named.effect.overlay(named.fit.x));
  d.updated_overlay.set_experiment(fs::absolute(experiment));
  d.updated_overlay.set_description(
      named.effect.name == "none" ? "vbi diagnose: no effect named; the model as it was"
                                  : fmt::format("vbi diagnose: {} added ({})", named.effect.name,
                                                named.effect.description));
  Evaluation before = ev.Run({}, true);
  Evaluation after = ev.Run(named.effect.overlay(named.fit.x), true);
  d.baseline_nrmse = std::sqrt(SumSq(before.residual) / before.kept);
  d.final_nrmse = std::sqrt(SumSq(after.residual) / after.kept);
  for (std::size_t k = 0; k < measured.size(); ++k) {
    RunComparison rc;
    rc.run = measured[k].run;
    rc.file = measured[k].file.string();
    rc.where = before.where[k];
    rc.where_after = after.where[k];
    for (const auto& ch : rc.where.metrics.channels) {
      const ChannelMetrics* a = rc.where_after.metrics.Find(ch.id);
      d.channels.push_back({rc.run, ch.id, ch.nrmse, a ? a->nrmse : NAN});
    }
    rc.before = std::move(before.aligned[k]);
    rc.after = std::move(after.aligned[k]);
    d.runs.push_back(std::move(rc));
  }

  // Evidence in words.
  std::string ev_text;
  for (const auto& rc : d.runs) {
    int phase = -1;
    ev_text += fmt::format("{}: {}", rc.run, PhaseSummary(rc.where, &phase));
    const double e0 = PhaseEnergy(rc.where, phase), e1 = PhaseEnergy(rc.where_after, phase);
    if (phase >= 0 && e0 > 0 && d.effect != "none")
      ev_text += fmt::format("; with {} its residual energy there falls by {:.0f} %", d.effect,
                             100 * (1 - e1 / e0));
    std::vector<std::string> decay;
    for (const auto& env : rc.where.envelopes)
      if (env.measured.law != env.simulated.law && env.measured.law != DecayLaw::kTooFew &&
          env.simulated.law != DecayLaw::kTooFew)
        decay.push_back(fmt::format("{} measured {} vs simulated {}", env.id, ToString(env.measured.law),
                                    ToString(env.simulated.law)));
    if (!decay.empty()) {
      ev_text += "; free-vibration decay: ";
      for (std::size_t i = 0; i < decay.size(); ++i) ev_text += (i ? ", " : "") + decay[i];
    }
    const std::string tail = TailSummary(rc.before);
    if (!tail.empty()) ev_text += ". Tails of the model as it was: " + tail;
    ev_text += ". ";
  }
  ev_text += d.decision.reason;
  if (d.decision.runner_up >= 0)
    ev_text += fmt::format("; runner-up {} at ΔBIC {:.1f}", d.candidates[d.decision.runner_up].effect.name,
                           d.decision.margin);
  ev_text += ".";
  d.evidence = ev_text;
  d.crossings = ev.crossings;
  d.seconds = Seconds(t0);
  return d;
}

namespace {
// "ratio = 4.907 ± 1.3 %, ..." of a fitted candidate ("" without parameters); `mark` follows
// each parameter (the report's table: " (at bound)").
std::string ParameterText(const CandidateOutcome& c, const char* mark = "") {
  std::string ps;
  for (std::size_t k = 0; k < c.effect.parameters.size() && k < c.fit.x.size(); ++k)
    ps += fmt::format("{}{} = {:.4g} ± {:.2g} {}{}", k ? ", " : "", c.effect.parameters[k].name,
                      c.fit.x[k] * c.effect.parameters[k].display,
                      k < c.fit.sigma.size() ? c.fit.sigma[k] * c.effect.parameters[k].display : NAN,
                      c.effect.parameters[k].unit, mark);
  return ps;
}

// The fitted parameters of a candidate for diagnosis.json: name, value, uncertainty, unit.
Json ParametersJson(const CandidateOutcome& c) {
  Json a = Json::array();
  for (std::size_t k = 0; k < c.effect.parameters.size() && k < c.fit.x.size(); ++k) {
    const auto& p = c.effect.parameters[k];
    a.push_back({{"name", p.name}, {"value", JsonFigure(c.fit.x[k] * p.display)},
                 {"uncertainty", JsonFigure(k < c.fit.sigma.size() ? c.fit.sigma[k] * p.display : NAN)},
                 {"unit", p.unit}});
  }
  return a;
}
}  // namespace

std::string DiagnosisJson(const Diagnosis& d, const fs::path& folder) {
  const CandidateOutcome& named = d.candidates[d.decision.named];
  Json j;
  j["effect"] = d.effect;
  j["evidence"] = d.evidence;
  j["parameters"] = Json::array();
  for (std::size_t i = 0; i < named.effect.parameters.size(); ++i) {
    const auto& p = named.effect.parameters[i];
    j["parameters"].push_back({{"name", p.name}, {"value", JsonFigure(named.fit.x[i] * p.display)},
                               {"uncertainty", JsonFigure(named.fit.sigma[i] * p.display)}, {"unit", p.unit},
                               {"lower", JsonFigure(p.lower * p.display)}, {"upper", JsonFigure(p.upper * p.display)}});
  }
  j["candidates"] = Json::array();
  for (const auto& c : d.candidates) {
    const bool ok = c.error.empty();
    Json cj = {{"effect", c.effect.name}, {"nrmse", JsonFigure(ok ? c.nrmse : NAN)},
               {"bic", JsonFigure(ok ? c.bic : NAN)},
               {"delta_bic", JsonFigure(ok ? c.bic - d.candidates[d.decision.best].bic : NAN)},
               {"crossings", c.fit.evaluations}, {"seconds", JsonFigure(c.seconds)}, {"at_bound", c.fit.at_bound},
               {"parameters", ParametersJson(c)}};
    if (!ok) cj["error"] = c.error;
    j["candidates"].push_back(std::move(cj));
  }
  j["best_by_bic"] = d.candidates[d.decision.best].effect.name;
  j["runner_up"] = d.decision.runner_up >= 0 ? d.candidates[d.decision.runner_up].effect.name : "";
  j["margin_delta_bic"] = JsonFigure(d.decision.margin);
  j["decision"] = d.decision.reason;
  if (d.decision.suggested >= 0) {
    const CandidateOutcome& c = d.candidates[d.decision.suggested];
    j["suggested"] = {{"effect", c.effect.name}, {"nrmse", JsonFigure(c.nrmse)}, {"parameters", ParametersJson(c)}};
  }
  j["baseline_nrmse"] = JsonFigure(d.baseline_nrmse);
  j["final_nrmse"] = JsonFigure(d.final_nrmse);
  j["channels"] = Json::array();
  for (const auto& c : d.channels)
    j["channels"].push_back({{"run", c.run}, {"channel", c.id}, {"baseline_nrmse", JsonFigure(c.before)},
                             {"final_nrmse", JsonFigure(c.after)}});
  j["measured"] = Json::array();
  for (const auto& m : d.measured)
    j["measured"].push_back({{"run", m.run}, {"file", fs::proximate(m.file, folder).generic_string()}});
  j["samples"] = JsonFigure(d.samples);
  j["effective_samples"] = JsonFigure(d.effective_samples);
  j["crossings"] = d.crossings;
  j["seconds"] = JsonFigure(d.seconds);
  j["updated_model"] = "overlay.toml";
  return JsonText(j);
}

void WriteDiagnosis(const Diagnosis& d, const OutputDir& out) {
  const fs::path target = fs::absolute(out.target());
  // overlay.toml: the effect added; `vbi run DIR/overlay.toml` runs it.
  WriteOverlayFile(d.updated_overlay, out.File("overlay.toml"));
  {
    auto f = out.Open("diagnosis.json");
    f << DiagnosisJson(d, target);
  }
  // Plots: measured, baseline and final per channel.
  std::vector<std::string> plot_notes;
  for (const auto& rc : d.runs) {
    const AlignedSignals& a = rc.before;
    const AlignedSignals& b = rc.after;
    auto f = out.Open(fmt::format("plots/{}.dat", rc.run));
    f << "# t_s";
    for (const auto& id : a.ids) f << " " << id << "_measured " << id << "_baseline " << id << "_final";
    f << "\n";
    for (int i = 0; i < a.samples(); ++i) {
      f << fmt::format("{:.6f}", a.t[i]);
      for (int c = 0; c < a.channels(); ++c) {
        const double sc = a.kinds[c] == ChannelKind::kTyreForce || a.kinds[c] == ChannelKind::kAxleForce ? 1e-3 : 1e3;
        const int bc = b.Index(a.ids[c]);
        // After: interpolate the final simulation onto this sample's measured time.
        double fin = NAN;
        if (bc >= 0) fin = InterpolateLinear(b.t, b.simulated[bc], a.t[i]);
        f << fmt::format(" {:.7g} {:.7g} {:.7g}", a.measured[c][i] * sc, a.simulated[c][i] * sc, fin * sc);
      }
      f << "\n";
    }
    f.close();
    std::string script = "set terminal pngcairo size 1000,420 font ',10'\nset grid\nset key top right\n";
    for (int c = 0; c < a.channels(); ++c) {
      const bool force = a.kinds[c] == ChannelKind::kTyreForce || a.kinds[c] == ChannelKind::kAxleForce;
      script += fmt::format(
          "set output '{0}_{1}.png'\nset title \"{2}\"\nset xlabel 'measured time [s]'\nset ylabel '{1} [{3}]'\n"
          "plot '{0}.dat' u 1:{4} w l lc rgb '#000000' t 'measured', '' u 1:{5} w l lc rgb '#d62728' t 'model as it was', "
          "'' u 1:{6} w l lc rgb '#1f77b4' t \"with {7}\"\n",
          rc.run, a.ids[c], GnuplotText(fmt::format("{}: {}", rc.run, a.ids[c])), force ? "kN" : "mm",
          2 + 3 * c, 3 + 3 * c, 4 + 3 * c, GnuplotText(d.effect));
    }
    {
      auto g = out.Open(fmt::format("plots/{}.gp", rc.run));
      g << script;
    }
    const std::string err = RunGnuplot(out.File("plots/x").parent_path(), fmt::format("{}.gp", rc.run));
    if (!err.empty()) plot_notes.push_back(err);
  }

  auto r = out.Open("report.md");
  const CandidateOutcome& named = d.candidates[d.decision.named];
  r << fmt::format("# Diagnosis of {}\n\n", d.experiment.filename().string());
  for (const auto& m : d.measured) r << fmt::format("- run `{}` against `{}`\n", m.run, m.file.string());
  r << fmt::format("\n**Effect named: `{}`**", d.effect);
  for (std::size_t i = 0; i < named.effect.parameters.size(); ++i) {
    const auto& p = named.effect.parameters[i];
    r << fmt::format(" — {} = {:.4g} ± {:.2g} {}", p.name, named.fit.x[i] * p.display,
                     named.fit.sigma[i] * p.display, p.unit);
  }
  r << fmt::format("\n\nOverall NRMSE {:.4f} → {:.4f} ({:+.0f} %).\n\n", d.baseline_nrmse, d.final_nrmse,
                   100 * (d.final_nrmse / d.baseline_nrmse - 1));
  if (d.decision.suggested >= 0) {
    const CandidateOutcome& c = d.candidates[d.decision.suggested];
    const std::string ps = ParameterText(c);
    r << fmt::format("**Suggested, not named: `{}`** — {}: NRMSE {:.4f} → {:.4f}, ΔBIC {:.0f} over none; the "
                     "improvement ({:.4f}) is below the floor for honest model-form differences, so it is not "
                     "named (`vbi run {}/overlay.toml` stays the model as it was).\n\n",
                     c.effect.name, ps.empty() ? "no parameter" : ps, d.baseline_nrmse, c.nrmse,
                     d.candidates.front().bic - c.bic,
                     d.baseline_nrmse - c.nrmse, out.target().filename().string());
  }
  r << "## Evidence\n\n" << d.evidence << "\n\n";
  r << fmt::format("Samples {:.0f}, effective independent samples {:.0f} (correlation length {:.1f} samples).\n\n",
                   d.samples, d.effective_samples, d.samples / std::max(1.0, d.effective_samples));
  r << "## Candidates\n\n| effect | parameters | NRMSE | BIC | ΔBIC | crossings | s |\n|---|---|---|---|---|---|---|\n";
  for (const auto& c : d.candidates) {
    const std::string ps = ParameterText(c, c.fit.at_bound ? " (at bound)" : "");
    if (!c.error.empty()) {
      r << fmt::format("| {} | failed: {} | | | | {} | {:.1f} |\n", c.effect.name, c.error, c.fit.evaluations, c.seconds);
      continue;
    }
    r << fmt::format("| {} | {} | {:.4f} | {:.1f} | {:.1f} | {} | {:.1f} |\n", c.effect.name, ps.empty() ? "—" : ps,
                     c.nrmse, c.bic, c.bic - d.candidates[d.decision.best].bic, c.fit.evaluations, c.seconds);
  }
  r << "\n## Before and after, per channel\n\n| run | channel | NRMSE before | NRMSE after |\n|---|---|---|---|\n";
  for (const auto& c : d.channels)
    r << fmt::format("| {} | {} | {:.4f} | {:.4f} |\n", c.run, c.id, c.before, c.after);
  for (const auto& rc : d.runs) {
    r << fmt::format("\n## Run {}\n\n{}\n\nWhere the model as it was disagrees:\n\n{}\n\nMetrics before:\n\n{}\n"
                     "Metrics after:\n\n{}\n",
                     rc.run, rc.before.alignment.Describe(), rc.where.text, rc.where.metrics.Table(),
                     rc.where_after.metrics.Table());
    for (const auto& id : rc.before.ids) r << fmt::format("![{0} {1}](plots/{0}_{1}.png)\n", rc.run, id);
  }
  for (const auto& n : plot_notes) r << "\n(plots: " << n << ")\n";
  r << fmt::format("\n## Updated model\n\n`overlay.toml` ({}): `vbi run overlay.toml` runs the experiment with it; "
                   "`vbi diagnose overlay.toml …` looks for a further effect.\n\n"
                   "{} crossings simulated in {:.1f} s.\n",
                   d.effect == "none" ? "the model as it was" : "the effect added", d.crossings, d.seconds);
}

}  // namespace vbi
