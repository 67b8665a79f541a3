// link_laws_crossing_test.cpp — the Brushy Creek crossing (pattern N, 30 mph, coupled, modal
// girder) with every nonlinear vehicle element on at once: Coulomb friction on the front
// springs, Fancher leaf hysteresis on the rear, bump stops that the three bumps engage, and
// a non-uniform rear wheel. Two independent integrators — Newmark's direct solve (exact
// stick/slip, exact stops) and CVODE (BDF, error-controlled; Coulomb regularised with
// v_ε = 1e-4 m/s, leaf as an ODE state) — must agree on the peaks within 1 %, and the
// Newmark result must converge as Δt shrinks. The elements are added through the overlay
// mechanism (`--set` keys), as a user or the diagnosis workflow would.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "vbi/core/overlay.hpp"
#include "vbi/integrate/cvode_crossing.hpp"
#include "vbi/integrate/newmark_crossing.hpp"
#include "vbi/study/study.hpp"

namespace vbi {
namespace {

ModelOverlay Elements() {
  ModelOverlay o;
  const std::string src = "link_laws_crossing_test";
  o.Set("vehicle.axle[0].friction.kind", "coulomb", src);
  o.Set("vehicle.axle[0].friction.force", "150 lbf", src);
  o.Set("vehicle.axle[1].friction.kind", "leaf", src);
  o.Set("vehicle.axle[1].friction.force", "500 lbf", src);
  o.Set("vehicle.axle[1].friction.rate_length", "0.1 in", src);
  for (const char* a : {"vehicle.axle[0]", "vehicle.axle[1]"}) {
    o.Set(std::string(a) + ".bump_stop.jounce_clearance", "0.6 in", src);
    o.Set(std::string(a) + ".bump_stop.rebound_clearance", "1.5 in", src);
    o.Set(std::string(a) + ".bump_stop.stiffness", "20000 lbf/in", src);
  }
  o.Set("vehicle.axle[1].nonuniformity.amplitude", "300 lbf", src);
  o.Set("vehicle.axle[1].nonuniformity.rolling_radius", "19 in", src);
  return o;
}

const StudyModel& Model() {
  static const StudyModel m = [] {
    StudyOverrides o;
    o.bridge_form = "modal";
    return LoadStudy(VBI_SOURCE_DIR "/experiments/brushy_creek.toml", o, Elements());
  }();
  return m;
}

struct Peaks {
  double tyre = 0, gauge = 0, frame = 0, friction = 0, stop = 0;
};
Peaks PeaksOf(const TimeHistory& h) {
  Peaks p;
  for (int c = 0; c < h.ncols(); ++c) {
    const std::string& n = h.channels[static_cast<std::size_t>(c)].stem;
    double* target = nullptr;
    if (n.starts_with("W") && n.ends_with("_force")) target = &p.tyre;
    else if (n.ends_with("_defl")) target = &p.gauge;
    else if (n.ends_with("_suspension")) target = &p.frame;
    else if (n.ends_with("_friction")) target = &p.friction;
    else if (n.ends_with("_bumpstop")) target = &p.stop;
    if (!target) continue;
    for (int r = 0; r < h.nrows(); ++r) *target = std::max(*target, std::abs(h.at(r, c)));
  }
  return p;
}

TimeHistory Newmark(double dt) {
  const StudyModel& m = Model();
  const Crossing c = MakeCrossing(m, *m.experiment.Run("N_30mph_coupled"));
  NewmarkOptions o;
  o.dt = dt;
  o.output_every = static_cast<int>(std::lround(2.5e-4 / dt));
  return RunNewmark(c, o);
}

double Rel(double a, double b) { return std::abs(a / b - 1); }

TEST(LinkLawsCrossing, NewmarkAndCvodeAgreeOnThePeaksWithEveryElementOn) {
  const StudyModel& m = Model();
  const Crossing c = MakeCrossing(m, *m.experiment.Run("N_30mph_coupled"));
  ASSERT_EQ(c.vehicle->link_laws().size(), 8u);  // per side: coulomb + stop front, leaf + stop rear
  const Peaks pn = PeaksOf(Newmark(2.5e-4));
  CvodeCrossingOptions co;
  co.output_dt = 2.5e-4;
  co.rtol = 1e-8;
  const Peaks pc = PeaksOf(RunCvode(c, co));
  std::printf("[measured] peaks Newmark / CVODE: tyre %.1f / %.1f lbf, gauge %.5f / %.5f in, "
              "axle-frame %.4f / %.4f in, friction %.1f / %.1f lbf, bump stop %.1f / %.1f lbf\n",
              pn.tyre, pc.tyre, pn.gauge, pc.gauge, pn.frame, pc.frame, pn.friction, pc.friction,
              pn.stop, pc.stop);
  EXPECT_GT(pn.stop, 0.0) << "the bumps must engage the stops for this test to mean anything";
  EXPECT_LT(Rel(pn.tyre, pc.tyre), 1e-2);
  EXPECT_LT(Rel(pn.gauge, pc.gauge), 1e-2);
  EXPECT_LT(Rel(pn.frame, pc.frame), 1e-2);
  EXPECT_LT(Rel(pn.stop, pc.stop), 5e-2);  // a stop's peak sits on a kink: 5 %
}

// Time-step convergence of the Newmark result: halving Δt shrinks the change of every peak.
TEST(LinkLawsCrossing, NewmarkConvergesAsTheStepShrinks) {
  const Peaks a = PeaksOf(Newmark(5e-4)), b = PeaksOf(Newmark(2.5e-4)), c = PeaksOf(Newmark(1.25e-4));
  const double d1 = std::max({Rel(a.tyre, c.tyre), Rel(a.gauge, c.gauge), Rel(a.frame, c.frame)});
  const double d2 = std::max({Rel(b.tyre, c.tyre), Rel(b.gauge, c.gauge), Rel(b.frame, c.frame)});
  std::printf("[measured] Newmark peaks vs dt = 0.125 ms: dt = 0.5 ms %.2e, 0.25 ms %.2e\n", d1, d2);
  EXPECT_LT(d2, d1);
  EXPECT_LT(d2, 1e-2);
}

}  // namespace
}  // namespace vbi
