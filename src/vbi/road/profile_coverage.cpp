// profile_coverage.cpp — a profile must fit the road it is used on. A measured or generated
// profile must cover the route: outside its samples a profile holds its end value
// (profile_spec.hpp), which on the route would be a made-up flat road, so a short file is an
// error here, not a silent hold. A closed-form feature (board, step, ramp, sine) must lie where
// the tyres roll: one that no tyre reaches would change nothing, silently, so it is an error;
// one partly off the rolled stretch is a warning.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "vbi/core/error.hpp"
#include "vbi/road/profile_spec.hpp"

namespace vbi {

void CheckProfilesCoverRoute(const std::vector<ProfileSpec>& profiles, double route_begin,
                             double route_end, const std::string& route) {
  constexpr double kRounding = 1e-3;  // [m]: stations typed in ft or in, converted
  std::vector<std::string> problems;
  for (const ProfileSpec& spec : profiles)
    for (const ProfileFeature& f : spec.features) {
      if ((f.kind != "measured" && f.kind != "iso8608") || f.s.size() < 2) continue;
      const double first = f.s.front() + f.s0, last = f.s.back() + f.s0;
      if (first <= route_begin + kRounding && last >= route_end - kRounding) continue;
      const std::string what = f.kind == "measured"
                                   ? fmt::format("measured profile {}", f.file.string())
                                   : fmt::format("iso8608 profile (length {:g} m)", f.iso.length);
      std::string short_side;
      if (first > route_begin + kRounding)
        short_side += fmt::format("starts {:.3f} m after the route's start", first - route_begin);
      if (last < route_end - kRounding)
        short_side += fmt::format("{}ends {:.3f} m before the route's end",
                                  short_side.empty() ? "" : " and ", route_end - last);
      problems.push_back(fmt::format(
          "{}{}(profile \"{}\"): the {} covers stations {:.3f} to {:.3f} m, the route is {:.3f} "
          "to {:.3f} m ({}): it {}; a profile shorter than the route would hold its end value "
          "there. Extend the profile, move it (offset/position) or shorten the route.",
          f.origin, f.origin.empty() ? "" : " ", spec.name, what, first, last, route_begin,
          route_end, route, short_side));
    }
  if (!problems.empty()) throw InputError(fmt::format("{}", fmt::join(problems, "\n")));
}

namespace {

// Where a closed-form feature changes the road: [s0, s0 + L] (a step: its edge s0). Beyond
// it a ramp or a step holds its height, which changes nothing under a vehicle that starts in
// equilibrium on it.
bool ClosedFormExtent(const ProfileFeature& f, double& a, double& b) {
  if (f.kind == "step") {
    a = b = f.s0;
    return true;
  }
  if (f.kind == "board" || f.kind == "half_sine" || f.kind == "full_sine" || f.kind == "ramp") {
    a = f.s0;
    b = f.s0 + f.length;
    return true;
  }
  return false;  // measured, iso8608: CheckProfilesCoverRoute
}

}  // namespace

std::vector<std::string> CheckFeaturesOnRoad(const std::vector<ProfileSpec>& profiles,
                                             const std::vector<RolledStretch>& rolled,
                                             const std::string& route) {
  constexpr double kRounding = 1e-3;  // [m]: stations typed in ft or in, converted
  std::vector<std::string> errors, warnings;
  for (const ProfileSpec& spec : profiles) {
    // The runs on this profile and the union of what their tyres roll over.
    std::vector<const RolledStretch*> runs;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const RolledStretch& r : rolled)
      if (r.profile == spec.name) {
        runs.push_back(&r);
        lo = std::min(lo, r.begin);
        hi = std::max(hi, r.end);
      }
    if (runs.empty()) continue;
    for (const ProfileFeature& f : spec.features) {
      double a = 0, b = 0;
      if (!ClosedFormExtent(f, a, b)) continue;
      const std::string where = fmt::format("{}position = {:.3f} m (profile \"{}\", {} at {:.3f} to {:.3f} m)",
                                            f.origin.empty() ? "" : f.origin + ".", f.s0, spec.name,
                                            f.kind, a, b);
      const bool before = b < lo - kRounding, beyond = a > hi + kRounding;
      if (before || beyond) {
        errors.push_back(fmt::format(
            "{}: {} the road: the tyres of the {} run{} on this profile roll over stations {:.3f} "
            "to {:.3f} m ({}), so no tyre reaches it and it would change nothing. Stations are "
            "measured from the route's start, where the first axle starts (docs/reference.md); "
            "move it (position) or lengthen the route.",
            where, before ? "lies before the start of" : "lies beyond the end of", runs.size(),
            runs.size() == 1 ? "" : "s", lo, hi, route));
        continue;
      }
      // Partly off: the run that rolls over the least of it.
      const RolledStretch* worst = nullptr;
      double worst_off = kRounding;
      for (const RolledStretch* r : runs) {
        const double off = std::max(0.0, r->begin - a) + std::max(0.0, b - r->end);
        if (off > worst_off) {
          worst_off = off;
          worst = r;
        }
      }
      if (worst)
        warnings.push_back(fmt::format(
            "{}: partly off the road: run {}'s tyres roll over stations {:.3f} to {:.3f} m ({}), "
            "so {:.3f} m of its {:.3f} m are not rolled over in that run",
            where, worst->run, worst->begin, worst->end, route, std::min(worst_off, b - a), b - a));
    }
  }
  if (!errors.empty()) throw InputError(fmt::format("{}", fmt::join(errors, "\n")));
  return warnings;
}

std::vector<std::string> ImplausibleFeatures(const std::vector<ProfileSpec>& profiles) {
  constexpr double kLongestBoard = 1.0;   // [m]: a plank or sheet is 6 to 24 in along travel
  constexpr double kHighestFeature = 0.15;  // [m]: a curb
  std::vector<std::string> out;
  for (const ProfileSpec& spec : profiles)
    for (std::size_t j = 0; j < spec.features.size(); ++j) {
      const ProfileFeature& f = spec.features[j];
      if (f.by_program) continue;  // a candidate's bounds are deliberate, not a unit typo
      auto where = [&](const char* key, double value) {
        return f.origin.empty()
                   ? fmt::format("profile \"{}\" feature[{}] ({}): {} = {:.3f} m", spec.name, j, f.kind, key, value)
                   : fmt::format("{}.{} = {:.3f} m (profile \"{}\")", f.origin, key, value, spec.name);
      };
      if (f.kind == "board" && f.length > kLongestBoard)
        out.push_back(where("length", f.length) +
                      ": a board this long is a raised plateau, not a plank (planks and plywood sheets are "
                      "6 to 24 in along travel; report 108-1F's are 12 to 24 in); if a plateau is "
                      "meant, two steps (up, then down) say so; else check the unit (\"12 in\", "
                      "not \"12 ft\")");
      const bool closed = f.kind == "board" || f.kind == "step" || f.kind == "ramp" ||
                          f.kind == "half_sine" || f.kind == "full_sine";
      if (closed && std::abs(f.height) > kHighestFeature)
        out.push_back(where("height", f.height) +
                      ": higher than a curb (0.15 m); check the unit (\"1 in\", not \"1 ft\")");
    }
  return out;
}

}  // namespace vbi
