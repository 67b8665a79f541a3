// influence_command.cpp — options and output folder of `vbi influence`.
#include "influence_command.hpp"

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/commandline/option_checks.hpp"
#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/overlay.hpp"
#include "vbi/core/output.hpp"
#include "vbi/core/output_units.hpp"
#include "vbi/observe/influence_output.hpp"

namespace vbi {
namespace {
struct Args {
  std::string bridge, out, units;
  std::vector<std::string> sets;
  int per_element = 8;
  bool force = false;
};
Args& A() {
  static Args a;
  return a;
}
}  // namespace

CLI::App* AddInfluenceCommand(CLI::App& app) {
  Args& a = A();
  CLI::App* c = app.add_subcommand(
      "influence", "influence lines of deflection, moment, shear and reactions at every section of a bridge");
  c->add_option("bridge", a.bridge, "bridge file (bridges/*.toml)")->required()->check(cli::ExistingFile());
  c->add_option("--out", a.out, "output folder (default out/influence_<bridge>, replaced each time)")
      ->check(cli::NonEmpty("--out out/x"));
  c->add_option("--per-element", a.per_element, "load stations per FE element (default 8; 1 = the nodes)")
      ->check(cli::Integer(1, 1000, "load stations per element"));
  c->add_option("--units", a.units, "unit system of the CSV, the table and the plot: si or us (default: the bridge file's)")
      ->check(CLI::IsMember({"si", "us"}));
  c->add_option("--set", a.sets, "change a value of the bridge in memory, e.g. --set \"bridge.sections.every=2 m\" (repeatable)");
  c->add_flag("--force", a.force, "overwrite an existing output folder");
  return c;
}

// A query like `vbi modes`: without --out it replaces its own previous answer.
int CmdInfluence() {
  Args a = A();
  // --set: bridge. entries only (there is no experiment or vehicle here), checked as file values.
  ModelOverlay overlay;
  for (const std::string& s : a.sets) SetFromCommandLine(overlay, s);
  for (const OverlayEntry& e : overlay.entries())
    if (e.target != "bridge")
      throw InputError(fmt::format("{}: vbi influence reads a bridge only: its keys start with bridge.", e.Describe()));
  ConfigDocument doc = ConfigDocument::Load(a.bridge, overlay.EntriesFor("bridge"));
  const BridgeSpec spec = ReadBridge(doc.Root());
  doc.Finish();
  const UnitSystem system =
      ParseUnitSystem(a.units).value_or(DetectUnitSystem(ConfigDocument::Load(a.bridge)));
  if (a.out.empty()) {
    a.out = (std::filesystem::path("out") / ("influence_" + std::filesystem::path(a.bridge).stem().string())).string();
    a.force = true;
  }
  OutputDir out(a.out, a.force);
  WriteInfluenceLines(spec, a.per_element, out, std::cout, system);
  out.Commit();
  fmt::print("wrote {}\n", a.out);
  return 0;
}

}  // namespace vbi
