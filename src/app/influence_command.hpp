// influence_command.hpp — `vbi influence BRIDGE.toml [--out DIR]`: influence lines of
// deflection, moment, shear and reactions at every section (observe/influence_output.hpp).
#pragma once

namespace CLI {
class App;
}

namespace vbi {

/// Adds the `influence` subcommand to `app`; returns it (parsed() tells whether it ran).
CLI::App* AddInfluenceCommand(CLI::App& app);
/// Runs it (after parsing). Returns the exit code; throws InputError for bad input.
int CmdInfluence();

}  // namespace vbi
