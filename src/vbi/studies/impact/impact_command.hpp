// impact_command.hpp — `vbi impact BRIDGE.toml --vehicle VEH.toml --out DIR`: the impact
// Monte Carlo (impact.hpp, docs/bridge_impact.md).
#pragma once

#include <memory>

#include "vbi/studies/study_commands.hpp"

namespace vbi {

/// The `impact` subcommand (studies/study_commands.hpp): its options, and running it when given.
std::unique_ptr<StudyCommands> MakeImpactCommands();

}  // namespace vbi
