// candidates_test.cpp — the candidates of `vbi diagnose` (diagnose/candidates.hpp): parameters
// shown in the experiment's output units, whether a candidate applies.
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "vbi/diagnose/candidates.hpp"

namespace vbi {
namespace {

const std::filesystem::path kRoot = VBI_SOURCE_DIR;

// Every parameter's unit, by "<candidate>.<parameter>" (the last candidate of a name wins).
std::map<std::string, std::string> Units(const char* experiment, const CandidateHints& hints = {}) {
  const StudyModel m = LoadStudy(kRoot / "experiments" / experiment);
  std::map<std::string, std::string> u;
  for (const CandidateEffect& c : StandardCandidates(m, {0}, hints))
    for (const CandidateParameter& p : c.parameters) u[c.name + "." + p.name] = p.unit;
  return u;
}

TEST(Candidates, ParametersAreShownInTheExperimentsUnits) {
  // An SI experiment (issue 16: its diagnosis spoke ft, in, lbf): m, mm, kN.
  auto si = Units("two_span_si.toml");
  EXPECT_EQ(si.at("profile_feature.position"), "m");
  EXPECT_EQ(si.at("profile_feature.height"), "mm");
  EXPECT_EQ(si.at("profile_feature.length"), "m");
  EXPECT_EQ(si.at("tyre_enveloping.length"), "mm");
  EXPECT_EQ(si.at("wheel_nonuniformity.a"), "kN");
  EXPECT_EQ(si.at("suspension_friction.rate_length"), "mm");
  EXPECT_EQ(si.at("bridge_damping.ratio"), "%");
  // A US one keeps its units (and its answer files).
  auto us = Units("brushy_creek_diagnosis.toml");
  EXPECT_EQ(us.at("profile_feature.position"), "ft");
  EXPECT_EQ(us.at("profile_feature.height"), "in");
  EXPECT_EQ(us.at("wheel_nonuniformity.a"), "lbf");
}

TEST(Candidates, GaugeComplianceDoesNotApplyWithoutAMeasuredGauge) {
  const StudyModel m = LoadStudy(kRoot / "experiments" / "brushy_creek_diagnosis.toml");
  CandidateHints hints;
  for (const bool gauge : {true, false}) {
    hints.gauge_measured = gauge;
    bool found = false;
    for (const CandidateEffect& c : StandardCandidates(m, {0}, hints))
      if (c.name == "gauge_compliance") {
        found = true;
        EXPECT_EQ(c.not_applicable.empty(), gauge) << c.not_applicable;
      }
    EXPECT_TRUE(found);  // listed either way: `--candidates gauge_compliance` stays a valid name
  }
}

}  // namespace
}  // namespace vbi
