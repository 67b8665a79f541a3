// profile_spec.hpp — the road/deck profile as read from a data file: a list of features
// (boards, steps, bumps, ramps, measured files), each on the left, right or both wheel paths.
//
// Coordinates: station s [m] along the route (approach and bridge in one coordinate, as the
// experiment defines it); elevation z [m], UPWARD positive. Features add: the profile of a
// wheel path is the sum of the features on that path. A plain struct, read once and never
// changed; RoadProfile (road_profile.hpp) evaluates it.
//
// TOML, inside an experiment file:
//   [[profile]]
//   name = "N"
//   description = "three 3/4-in boards 50 in apart on span 1"
//   [[profile.feature]]
//   kind = "board"              # board | step | half_sine | full_sine | ramp | measured
//   path = "both"               # left | right | both (required)
//   position = "110 ft"         # leading edge s0
//   length = "12 in"            # board, half_sine, full_sine, ramp (> 0)
//   height = "0.75 in"          # board, step, half_sine, full_sine, ramp (may be < 0)
//   [[profile.feature]]
//   kind = "measured"
//   path = "left"
//   file = "profiles/natural_left.csv"   # relative to the TOML file's folder
//   offset = "20 ft"                     # optional: added to the file's stations
//   scale = "120 %"                      # optional: the file's elevations times this factor
//   [[profile.feature]]
//   kind = "iso8608"            # a random road (iso8608.hpp, docs/profiles.md)
//   class = "B"                 # "A".."H" (Gd(n0) = the class's geometric mean), or
//   # gd_n0 = "64e-6 m^3"       # Gd at n0 = 0.1 cycles/m
//   waviness = 2                # optional, w (default 2)
//   length = "300 m"            # generated length from `position` (> 0)
//   seed = 1                    # integer >= 0: the same seed gives the same road, bit for bit
//   paths = "coherent"          # identical | independent | coherent (isotropic model)
//   track = "1.8 m"             # wheel-path distance, coherent only
//   n_min = "0.011 cycles/m"    # optional band (defaults: ISO 8608's 0.011 .. 2.83 cycles/m)
//   n_max = "2.83 cycles/m"
//   spacing = "4 cm"            # optional sample interval (default 0.25 m / ceil(2 n_max·1 m))
//   # path is optional for iso8608 (default "both": its left track on the left path, right on
//   # the right); "left"/"right" put only that track on that path.
//
// Measured-profile CSV: '#' comment lines and blank lines are skipped; the first other line is
// the header "station_<unit>,elevation_<unit>" with unit m, mm, ft or in (e.g.
// "station_ft,elevation_in"); then one "station,elevation" pair per line, stations strictly
// increasing, at least two rows. Between rows the profile is linear; OUTSIDE the data range the
// elevation is the nearest end value (constant extension, zero slope), so a file that starts
// and ends at 0 blends into a smooth road. A generated iso8608 profile is sampled on its grid
// and then behaves as a measured one (piecewise linear, enveloped, constant outside).
// A measured or generated profile must cover the route (CheckProfilesCoverRoute): a file
// shorter than the route is an error, not a silently held last value.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vbi/road/iso8608.hpp"

namespace vbi {

class ConfigTable;

/// One profile feature; all values SI, z upward. u = s - s0 is the local station.
///   board:     z = h                          for 0 <= u < L   (a plank, a "step bump")
///   step:      z = h                          for u >= 0       (h < 0: a step down)
///   half_sine: z = h sin(π u/L)               for 0 <= u <= L
///   full_sine: z = (h/2)(1 - cos(2π u/L))     for 0 <= u <= L  (1-cosine bump of height h)
///   ramp:      z = h u/L on [0, L], then h                     (a linear rise that holds)
///   measured:  z = piecewise linear through (s[i] + s0, z[i]); nearest end value outside
///   iso8608:   as measured, through (s[i] + s0, z[i]) on the left, (s[i] + s0, z_right[i]) on
///              the right (s[i] = i·dx from 0 to >= length)
/// and z = 0 elsewhere.
struct ProfileFeature {
  std::string kind;           ///< "board", "step", "half_sine", "full_sine", "ramp", "measured",
                              ///< "iso8608"
  std::string path = "both";  ///< wheel path: "left", "right" or "both"
  double s0 = 0.0;            ///< leading edge [m]; for measured, the station offset [m]
  double length = 0.0;        ///< L [m]: board, half_sine, full_sine, ramp; unused otherwise
  double height = 0.0;        ///< h [m], upward: all kinds but measured
  std::vector<double> s;      ///< measured: stations as in the file, in m (before s0 is added)
  std::vector<double> z;      ///< measured: elevations [m], upward
  std::filesystem::path file; ///< measured: the CSV it came from (for reports)
  std::vector<double> z_right;  ///< iso8608: right-track elevations [m] (z holds the left track)
  Iso8608Params iso;            ///< iso8608: what was asked for
  std::string origin;         ///< "file:line: profile[i].feature[j]" (for later errors), or ""
  double scale = 1.0;         ///< measured: the factor the file's elevations are multiplied by (z holds them scaled) [-]
  bool by_program = false;    ///< set by a program's overlay (a diagnosis candidate), not typed
};

/// A named profile: what the vehicle rolls over.
struct ProfileSpec {
  std::string name;
  std::string description;
  std::vector<ProfileFeature> features;
};

/// The feature kinds ReadProfile accepts, in documentation order.
const std::vector<std::string>& ProfileFeatureKinds();

/// Reads one [[profile]] table: name, description and its [[profile.feature]] entries (kind,
/// path, position, length, height; for measured: file, offset). Reports every problem through
/// the table (unknown kind or key, missing unit, wrong dimension, length <= 0, malformed CSV);
/// the document's Finish() throws them. Returned values are meaningless until Finish() passed.
ProfileSpec ReadProfile(const ConfigTable& t);

/// Reads every [[profile]] of `parent` (the experiment's root table); also reports two
/// profiles with the same name.
std::vector<ProfileSpec> ReadProfiles(const ConfigTable& parent);

/// Checks that every measured and generated (iso8608) feature covers the route
/// [route_begin, route_end] [m] (its first sample at or before the start, its last at or after
/// the end; 1 mm of rounding allowed). Throws InputError naming, for each feature that does
/// not, its file and line, the profile, the file, its span and the route's; `route` says what
/// the route is ("route.length = 73.2 m", "approach 30.5 m + deck 48.8 m").
void CheckProfilesCoverRoute(const std::vector<ProfileSpec>& profiles, double route_begin,
                             double route_end, const std::string& route);

/// What the tyres of one run roll over: from the last tyre's station at the start to the
/// first tyre's at the end of the run (free vibration included), in route stations [m].
struct RolledStretch {
  std::string profile;  ///< the profile the run rolls on
  std::string run;      ///< the run's name (for messages)
  double begin = 0.0;   ///< [m]
  double end = 0.0;     ///< [m]
};

/// Checks that every closed-form feature (board, step, ramp, half_sine, full_sine) of a profile
/// lies where the tyres of the runs on that profile roll (`rolled`, one entry per run; profiles
/// no run uses are not checked). Where a feature changes the road, [position, position +
/// length] (a step: its edge), is compared with the union of the runs' stretches: a feature
/// wholly before or beyond it no tyre ever reaches (a station typed from the wrong origin, a
/// bump after the route) and is an InputError naming, for each such feature, its file, line
/// and key, its extent and what the tyres roll over (`route` says what the route is). A
/// feature partly outside the stretch of some run is returned as a warning naming the run and
/// how much of it is not rolled over.
std::vector<std::string> CheckFeaturesOnRoad(const std::vector<ProfileSpec>& profiles,
                                             const std::vector<RolledStretch>& rolled,
                                             const std::string& route);

/// Plausibility warnings (nothing is refused): a board longer than 1 m (a plank is 6 to
/// 12 in; longer is a plateau, or a unit typed wrong) and a closed-form feature higher than
/// 0.15 m (a curb), each naming the feature (file, line, key when known) and the value.
std::vector<std::string> ImplausibleFeatures(const std::vector<ProfileSpec>& profiles);

/// Stations and elevations of a measured profile, in m.
struct ProfileSamples {
  std::vector<double> s;  ///< station [m], strictly increasing
  std::vector<double> z;  ///< elevation [m], upward
};

/// Bounds of a measured profile's values [m] (no road breaks them; a wrong unit does).
inline constexpr double kMaxProfileElevation = 1e4;
inline constexpr double kMaxProfileStation = 1e7;

/// Reads a measured-profile CSV (format above). Throws InputError naming the file, each bad
/// line and what was expected (wrong column count, not a finite number, station not
/// increasing, a value beyond the bounds above, unknown unit or column in the header, fewer
/// than two rows).
ProfileSamples ReadProfileCsv(const std::filesystem::path& file);

}  // namespace vbi
