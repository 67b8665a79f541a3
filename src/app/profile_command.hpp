// profile_command.hpp — `vbi profile FILE [--profile NAME] [--out DIR]`: a road profile (of an
// experiment, or a measured-profile CSV) written, plotted, with its PSD against the ISO 8608
// classes and its IRI per wheel path (docs/profiles.md).
#pragma once

#include <string>

namespace vbi {

/// Writes DIR/profile.csv, psd.csv, psd_bands.csv, profile.svg, psd.svg (and the .gp scripts)
/// and prints per wheel path the IRI [m/km, in/mi], Gd(n0) and the ISO 8608 class. A query:
/// the default DIR (out/profile_<experiment>_<profile>, or out/profile_<csv stem>) is replaced
/// every time; an explicit DIR follows the output-folder rule (an existing one only with
/// `force`). Returns the exit code (0); throws InputError for bad input.
int CmdProfile(const std::string& file, const std::string& profile, std::string out_dir, bool force);

}  // namespace vbi
