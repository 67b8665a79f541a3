// impact_command.cpp — options, progress with ETA, output folder of `vbi impact`.
#include "vbi/studies/impact/impact_command.hpp"

#include <chrono>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/output.hpp"
#include "vbi/core/output_units.hpp"
#include "vbi/core/units.hpp"
#include "vbi/studies/impact/impact.hpp"
#include "vbi/commandline/option_checks.hpp"

namespace vbi {
namespace {
namespace fs = std::filesystem;

struct Args {
  std::string bridge, vehicle, out, classes = "A,B,C", speeds = "30 mph,50 mph,70 mph";
  std::string scatter = "10 %", approach = "60 m", envelope = "8 in", dt = "0.5 ms", units;
  int samples = 100, threads = 0;
  unsigned long long seed = 1;
  bool force = false, quiet = false;
};
Args& A() {
  static Args a;
  return a;
}

using cli::SplitList;

double Q(const std::string& opt, const std::string& text, const Dim& d) {
  Quantity q;
  try {
    q = ParseQuantity(text);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{} \"{}\": {}", opt, text, e.what()));
  }
  if (!(q.dim == d)) throw InputError(fmt::format("{} \"{}\": wrong dimension", opt, text));
  return q.si;
}

// An error located in the experiment vbi impact generates from its options (a staging file the
// user never wrote, removed on failure) is shown against the option the key comes from:
// "<staging>/model/impact_experiment.toml:16: solver.time_step = ..." becomes
// "--dt (solver.time_step of the generated experiment): solver.time_step = ...".
std::string AgainstTheOptions(std::string message, const std::string& generated) {
  static const std::pair<const char*, const char*> kOrigin[] = {
      {"solver.time_step", "--dt"},          {"solver.output_every", "--dt"},
      {"tyre_envelope", "--tyre-envelope"},  {"route.approach_length", "--approach"},
      {"sweep", "--speeds"},                 {"profile", "--classes"}};
  for (std::size_t at; (at = message.find(generated + ":")) != std::string::npos;) {
    std::size_t end = message.find(": ", at + generated.size() + 1);
    if (end == std::string::npos) end = message.size();
    const std::string key = message.substr(end + 2, message.find_first_of(" =:", end + 2) - end - 2);
    std::string origin = "the experiment vbi impact generates from its options";
    for (const auto& [k, o] : kOrigin)
      if (key.starts_with(k)) origin = fmt::format("{} ({} of the generated experiment)", o, key);
    message.replace(at, end - at, origin);
  }
  return message;
}

}  // namespace

namespace {
CLI::App* AddImpactCommand(CLI::App& app) {
  Args& a = A();
  CLI::App* c = app.add_subcommand(
      "impact", "Monte Carlo of deck impact factors and girder DAFs over ISO 8608 roads, beside code values");
  c->add_option("bridge", a.bridge, "bridge file")->required()->check(cli::ExistingFile());
  c->add_option("--vehicle", a.vehicle, "vehicle file")->required()->check(cli::ExistingFile());
  c->add_option("--out", a.out, "output folder (default out/impact_<bridge>_<vehicle>)")->check(cli::NonEmpty("--out out/x"));
  c->add_option("--classes", a.classes, "ISO 8608 roughness classes, comma-separated (default A,B,C)")
      ->check(cli::List(CLI::IsMember({"A", "B", "C", "D", "E", "F", "G", "H"}), "A,B,C"));
  c->add_option("--speeds", a.speeds, "speeds with units, comma-separated (default \"30 mph,50 mph,70 mph\")")
      ->check(cli::List(cli::QuantityOf(dim::kVelocity, true, "30 mph"), "30 mph,50 mph"));
  c->add_option("--samples", a.samples, "samples per class and speed (default 100: the p95 is not the largest sample, its 95 % interval is bounded)")
      ->check(cli::Integer(1, kMaxImpactSamples, "samples per class and speed"));
  c->add_option("--seed", a.seed, "base seed (default 1)")->check(cli::Unsigned64("base seed"));
  c->add_option("--scatter", a.scatter, "coefficient of variation of the vehicle parameters (default \"10 %\")")
      ->check(cli::QuantityOf(dim::kNone, false, "10 %"));
  c->add_option("--approach", a.approach, "rough approach before the deck (default \"60 m\")")
      ->check(cli::QuantityOf(dim::kLength, false, "60 m"));
  c->add_option("--tyre-envelope", a.envelope, "tyre contact length for profile averaging (default \"8 in\")")
      ->check(cli::QuantityOf(dim::kLength, false, "8 in"));
  c->add_option("--dt", a.dt, "Newmark time step (default \"0.5 ms\")")->check(cli::QuantityOf(dim::kTime, true, "0.5 ms"));
  c->add_option("--threads", a.threads, "worker threads (default all cores)")
      ->check(cli::Integer(0, 4096, "worker threads; 0 = all cores"));
  c->add_option("--units", a.units, "unit system of impact.md and the plot: si or us (default: "
                                   "the system the --speeds are typed in, else the bridge file's)")
      ->check(CLI::IsMember({"si", "us"}));
  c->add_flag("--force", a.force, "replace an existing output");
  c->add_flag("--quiet", a.quiet, "no progress");
  return c;
}

int CmdImpact() {
  const Args& a = A();
  ImpactOptions o;
  o.bridge = a.bridge;
  o.vehicle = a.vehicle;
  o.classes = SplitList(a.classes);
  for (const auto& s : SplitList(a.speeds)) {
    o.speeds.push_back(Q("--speeds", s, dim::kVelocity));
    o.speed_texts.push_back(s);
    if (!(o.speeds.back() > 0)) throw InputError(fmt::format("--speeds \"{}\": must be > 0", s));
  }
  o.samples = a.samples;
  o.seed = a.seed;
  o.threads = a.threads;
  o.cov = Q("--scatter", a.scatter, dim::kNone);
  o.approach = Q("--approach", a.approach, dim::kLength);
  o.tyre_envelope = Q("--tyre-envelope", a.envelope, dim::kLength);
  o.time_step = Q("--dt", a.dt, dim::kTime);
  // Output units: --units, else the speeds as typed (most of them), else the bridge file's.
  if (const auto u = ParseUnitSystem(a.units)) {
    o.units = *u;
  } else {
    int us = 0, si = 0;
    for (const auto& t : o.speed_texts)
      if (const auto s = UnitSystemOf(t)) (*s == UnitSystem::kUS ? us : si)++;
    o.units = us != si ? (us > si ? UnitSystem::kUS : UnitSystem::kSI)
                       : DetectUnitSystem(ConfigDocument::Load(a.bridge));
  }
  std::string out = a.out;
  if (out.empty())
    out = "out/impact_" + std::filesystem::path(a.bridge).stem().string() + "_" +
          std::filesystem::path(a.vehicle).stem().string();
  OutputDir dir(out, a.force);
  const auto t0 = std::chrono::steady_clock::now();
  const int total = o.samples;
  auto progress = [&](int done, int n) {
    if (a.quiet) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = done > 0 ? el * (n - done) / done : 0;
    fmt::print(stderr, "\rvbi impact: sample {}/{} ({} runs each), {:.0f} s elapsed, ETA {:.0f} s   ",
               done, n, o.classes.size() * o.speeds.size(), el, eta);
    if (done == n) fmt::print(stderr, "\n");
  };
  if (!a.quiet)
    fmt::print(stderr, "vbi impact: {} samples x {} classes x {} speeds = {} crossings\n", total,
               o.classes.size(), o.speeds.size(), total * o.classes.size() * o.speeds.size());
  const fs::path generated = dir.File("model/impact_experiment.toml");
  ImpactResult r;
  try {
    r = RunImpact(o, generated, progress);
  } catch (const InputError& e) {
    throw InputError(AgainstTheOptions(e.what(), generated.string()));
  }
  WriteImpact(r, o, dir.staging());
  dir.Commit();
  int exceed = 0;
  for (const auto& x : r.rows) exceed += x.exceeds;
  fmt::print("wrote {}/impact.csv and impact.md: {} rows, {} where the 95th percentile exceeds the code value\n",
             out, r.rows.size(), exceed);
  return 0;
}


class ImpactCommands final : public StudyCommands {
 public:
  void Add(CLI::App& app, CLI::App&) override { command_ = AddImpactCommand(app); }
  std::optional<int> Run() override {
    if (!command_ || !command_->parsed()) return std::nullopt;
    return CmdImpact();
  }

 private:
  CLI::App* command_ = nullptr;
};
}  // namespace

std::unique_ptr<StudyCommands> MakeImpactCommands() { return std::make_unique<ImpactCommands>(); }

}  // namespace vbi
