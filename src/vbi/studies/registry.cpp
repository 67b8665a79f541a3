// registry.cpp — the studies vbi knows: one line each (docs/architecture.md, "Adding a study").
// Compiled as an object library into every program that links `vbi` (CMakeLists.txt), so the
// registrar below runs before main.
#include "vbi/studies/study_commands.hpp"
#include "vbi/study/study_plugin.hpp"
#include "vbi/studies/ih35/ih35_commands.hpp"
#include "vbi/studies/ih35/ih35_study.hpp"
#include "vbi/studies/approach_bump/approach_bump.hpp"
#include "vbi/studies/impact/impact_command.hpp"

namespace vbi {
namespace {

struct Registration {
  std::unique_ptr<Study> (*study)();                 ///< null: no experiment keys (a command only)
  std::unique_ptr<StudyCommands> (*commands)();      ///< null: no command line of its own
};

constexpr Registration kStudies[] = {
    {MakeIh35Study, MakeIh35Commands},
    {MakeApproachBumpStudy, nullptr},
    {nullptr, MakeImpactCommands},
};

[[maybe_unused]] const bool kRegistered = [] {
  for (const Registration& r : kStudies)
    if (r.study) RegisterStudy(r.study());
  return true;
}();

}  // namespace

std::vector<std::unique_ptr<StudyCommands>> MakeStudyCommands() {
  std::vector<std::unique_ptr<StudyCommands>> out;
  for (const Registration& r : kStudies)
    if (r.commands) out.push_back(r.commands());
  return out;
}

}  // namespace vbi
