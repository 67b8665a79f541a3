// newmark_vs_cvode_test.cpp — two independent integrators of the same coupled crossing:
// Newmark average acceleration with its direct monolithic contact solve (Δt = 0.25 ms)
// against SUNDIALS CVODE BDF with error control (rtol 1e-8), whose tyre forces are explicit
// functions of the state (P = max(0, ...)). Brushy Creek study (experiments/brushy_creek.toml),
// the truck over pattern N at 30 mph (three boards on span 1, tyres lift off) and over
// pattern K at 60 mph (one board on the approach), COUPLED, on the MODAL form of the girder
// (10 modes, 10–160 Hz), so that CVODE stays fast.
//
// Both write their outputs at the same times (every 0.25 ms), so the histories are compared
// row by row and the peak tyre force ratios are taken over the same instants.
//
// This test also guards a bug found while writing it: RunCvode let CVODE choose its largest
// step; from rest on the flat approach the step grew to seconds and CVODE stepped over the
// whole crossing of pattern N at 30 mph (7 steps in 6.9 s, gauges 0, peak tyre ratio 1.98
// instead of 2.91). RunCvode now bounds the step by the output interval by default.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "vbi/core/units.hpp"
#include "vbi/integrate/cvode_crossing.hpp"
#include "vbi/integrate/newmark_crossing.hpp"
#include "vbi/study/study.hpp"

namespace vbi {
namespace {

constexpr double kDt = 2.5e-4;  // Newmark step and output interval of both [s]

const StudyModel& Model() {
  static const StudyModel m = [] {
    StudyOverrides o;
    o.bridge_form = "modal";
    o.time_step = kDt;
    return LoadStudy(VBI_SOURCE_DIR "/experiments/brushy_creek.toml", o);
  }();
  return m;
}

struct Differences {
  double peak_ratio_newmark = 0, peak_ratio_cvode = 0;
  double gauge_max = 0;  // max |Δ defl| over gauges and times / max |defl| of CVODE
  double tyre_rms = 0;   // RMS of ΔP over tyres and times / RMS of CVODE's P − P_static
  long liftoff_steps = 0;
  long cvode_steps = 0;
};

Differences Compare(const std::string& run_name) {
  const StudyModel& m = Model();
  const RunSpec* r = m.experiment.Run(run_name);
  EXPECT_NE(r, nullptr) << run_name;
  if (!r) return {};
  const Crossing c = MakeCrossing(m, *r);
  EXPECT_EQ(c.coupling, Coupling::kCoupled);

  NewmarkOptions no;
  no.dt = kDt;
  RunSummary ns;
  const TimeHistory hn = RunNewmark(c, no, &ns);
  CvodeCrossingOptions co;
  co.output_dt = kDt;
  co.rtol = 1e-8;  // atol: the default 1e-9 m (deflections ~2e-3 m, vehicle ~1e-2 m)
  RunSummary cs;
  const TimeHistory hc = RunCvode(c, co, &cs);

  Differences d;
  d.peak_ratio_newmark = ns.peak_force_ratio;
  d.peak_ratio_cvode = cs.peak_force_ratio;
  d.liftoff_steps = ns.liftoff_steps;
  d.cvode_steps = cs.steps;
  EXPECT_EQ(hn.channels, hc.channels);
  EXPECT_EQ(hn.nrows(), hc.nrows());
  const int n = std::min(hn.nrows(), hc.nrows());
  const int nt = c.vehicle->ntyres();
  const int ng = static_cast<int>(c.gauge_names.size());
  const HistoryLayout& lay = hn.layout;
  const Eigen::VectorXd Ps = c.vehicle->StaticTyreLoads();
  double gmax = 0, gpeak = 0, dP2 = 0, P2 = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(hn.at(i, 0), hc.at(i, 0), 1e-12);
    for (int g = 0; g < ng; ++g) {
      const int gc = lay.gauge_deflection[static_cast<std::size_t>(g)];
      gmax = std::max(gmax, std::abs(hn.at(i, gc) - hc.at(i, gc)));
      gpeak = std::max(gpeak, std::abs(hc.at(i, gc)) / unit::kInch);
    }
    for (int k = 0; k < nt; ++k) {
      const int tc = lay.tyre_force[static_cast<std::size_t>(k)];
      const double dp = hn.at(i, tc) - hc.at(i, tc);
      const double dyn = hc.at(i, tc) - Ps(k);
      dP2 += dp * dp;
      P2 += dyn * dyn;
    }
  }
  d.gauge_max = gmax / unit::kInch / gpeak;
  d.tyre_rms = std::sqrt(dP2 / P2);
  std::printf("[measured] %s: peak P/Ps Newmark %.5f, CVODE %.5f (rel diff %.2e); gauges max "
              "diff %.2e of peak %.4f in; tyre RMS diff %.2e of dynamic RMS; %ld lift-off "
              "steps; CVODE %ld steps\n",
              run_name.c_str(), d.peak_ratio_newmark, d.peak_ratio_cvode,
              std::abs(d.peak_ratio_newmark / d.peak_ratio_cvode - 1), d.gauge_max, gpeak,
              d.tyre_rms, d.liftoff_steps, d.cvode_steps);
  return d;
}

// Tolerances. The integrators differ by Newmark's phase error ((ωΔt)²/12 per radian: at
// Δt = 0.25 ms 1.6e-4 per radian for the 10-Hz bridge, 4e-3 for its 10th mode at 160 Hz)
// and by CVODE's local error control at rtol 1e-8; at the board edges the tyre force has
// kinks (enveloped edges, lift-off), where both lose an order. Measured:
//   N 30 mph: peak ratio 2.90706 vs 2.90689 (6e-5), gauges 8.5e-4 of the peak (0.096 in),
//             tyre RMS difference 4.3e-4 of the RMS dynamic force;
//   K 60 mph: peak ratio 1.96683 vs 1.96670 (6e-5), gauges 2.7e-4 (of 0.055 in), tyre 6.0e-4.
// Bounds: 3–5× the measured values (they were 1 % / 5e-3 / 1 %, 17–160× measured, too loose to
// catch a change of the tyre law or of the damping of the order of the integrators' own
// difference). The step-over bug above violated them by orders of magnitude.
constexpr double kPeakRatioTol = 3e-4;  // both runs 6e-5: 5×
constexpr double kGaugeTolN = 3e-3;     // N 8.5e-4: 3.5×
constexpr double kGaugeTolK = 1e-3;     // K 2.7e-4: 3.7×
constexpr double kTyreRmsTol = 2e-3;    // K 6.0e-4: 3.3×; N 4.3e-4: 4.7×

TEST(newmark_vs_cvode, PatternN30MphCoupled) {
  const Differences d = Compare("N_30mph_coupled");
  EXPECT_NEAR(d.peak_ratio_newmark / d.peak_ratio_cvode, 1.0, kPeakRatioTol);
  EXPECT_LT(d.gauge_max, kGaugeTolN);
  EXPECT_LT(d.tyre_rms, kTyreRmsTol);
  // The run exercises lift-off (the active set in Newmark, max(0, ·) in CVODE).
  EXPECT_GT(d.liftoff_steps, 0);
  // Pattern N gives the largest forces of the study (report: > 2.5 × static).
  EXPECT_GT(d.peak_ratio_cvode, 2.5);
}

TEST(newmark_vs_cvode, PatternK60MphCoupled) {
  const Differences d = Compare("K_60mph_coupled");
  EXPECT_NEAR(d.peak_ratio_newmark / d.peak_ratio_cvode, 1.0, kPeakRatioTol);
  EXPECT_LT(d.gauge_max, kGaugeTolK);
  EXPECT_LT(d.tyre_rms, kTyreRmsTol);
}

TEST(newmark_vs_cvode, StudyRunnerWithCvodeSeesTheBoards) {
  // The study path (RunOne with integrator = "cvode": the experiment's rtol 1e-7, outputs
  // every 0.5 ms) must also resolve the crossing: before the fix above it returned peak
  // ratio 1.98 for N at 30 mph. Measured 2.90689 vs Newmark 2.90706 (5.8e-5); bound 3e-4 (5×).
  constexpr double kStudyPeakRatioTol = 3e-4;
  const StudyModel& m = Model();
  RunSpec r = *m.experiment.Run("N_30mph_coupled");
  const RunOutcome nm = RunOne(m, r);
  r.integrator = "cvode";
  const RunOutcome cv = RunOne(m, r);
  std::printf("[measured] study runner, N 30 mph: peak P/Ps Newmark %.5f, CVODE %.5f\n",
              nm.summary.peak_force_ratio, cv.summary.peak_force_ratio);
  EXPECT_NEAR(cv.summary.peak_force_ratio / nm.summary.peak_force_ratio, 1.0, kStudyPeakRatioTol);
}

}  // namespace
}  // namespace vbi
