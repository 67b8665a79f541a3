// ih35_commands.hpp — the IH-35 study's command line (studies/study_commands.hpp):
//   vbi diagnose EXPERIMENT --measured-scales observations.csv [--fit R-1] [--validate]
//                [--classes I,II] [--speeds 10,30] [--objective means|cells]
#pragma once

#include <memory>

#include "vbi/studies/study_commands.hpp"

namespace vbi {

std::unique_ptr<StudyCommands> MakeIh35Commands();

}  // namespace vbi
