// names.hpp — the one rule for names that become parts of file names or column headers: an
// experiment's, run's and profile's name (out/<experiment>, runs/<run>.csv), a gauge's and a
// section's (<gauge>_defl_in, <section>_moment_kipft), a vehicle's body, axle, tandem and
// hitch names (W<axle>R_force_lbf, S<axle>R_...). Letters, digits and _ - . + only, not
// starting with a dot, without "..": a name can never leave the output folder, hide a file,
// break a CSV row (a comma, a newline) or a plot script (a quote).
#pragma once

#include <string>
#include <string_view>

namespace vbi {

class ConfigTable;

/// Empty when `name` is safe, else the rule it breaks.
std::string NameProblem(std::string_view name);

/// Records a located error (ConfigTable::Error) if the string at `key` is not a safe name.
void CheckName(const ConfigTable& t, std::string_view key, std::string_view name);

}  // namespace vbi
