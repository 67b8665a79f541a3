// study_commands.hpp — what a study adds to the command line: its own subcommands (`vbi impact`)
// and options of the generic `vbi diagnose` that switch to the study's diagnosis
// (`--measured-scales`). src/app/main.cpp builds the CLI, asks every registered study's
// commands to add theirs (registry.cpp), and after parsing lets them run; it names no study.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "vbi/core/overlay.hpp"
#include "vbi/study/study.hpp"

namespace vbi {

/// The generic options of `vbi diagnose`, as parsed, for a study's own diagnosis.
struct DiagnoseCommand {
  std::filesystem::path experiment;  ///< the experiment (an overlay file's, resolved)
  ModelOverlay overlay;              ///< --overlay, --set, --unset (and the overlay file's)
  std::string out_dir;               ///< --out ("" = the default)
  bool force = false;                ///< --force
  StudyOverrides overrides;          ///< --integrator, --dt
  std::vector<std::string> candidates;  ///< --candidates
};

class StudyCommands {
 public:
  virtual ~StudyCommands() = default;
  /// Adds the study's subcommands to `app` and its options to the `diagnose` subcommand.
  virtual void Add(CLI::App& app, CLI::App& diagnose) = 0;
  /// After parsing: runs the study's subcommand when it was given (the exit code), else nullopt.
  virtual std::optional<int> Run() { return std::nullopt; }
  /// For `vbi diagnose`: runs the study's diagnosis when its options were given, else nullopt.
  virtual std::optional<int> Diagnose(const DiagnoseCommand&) { return std::nullopt; }
};

/// The commands of every registered study (registry.cpp), in registration order.
std::vector<std::unique_ptr<StudyCommands>> MakeStudyCommands();

}  // namespace vbi
