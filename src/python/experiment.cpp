// experiment.cpp — vbi.load, vbi.Experiment (set/unset by the keys of `vbi run --set`, run,
// run_many), vbi.Bridge, vbi.Vehicle and vbi.modes. SI throughout.
#include <fnmatch.h>

#include <cmath>
#include <system_error>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "binding.hpp"
#include "vbi/bridge/bridge_spec.hpp"
#include "vbi/core/config.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/parallel.hpp"
#include "vbi/observe/modes_output.hpp"

namespace vbi::python {

namespace fs = std::filesystem;

namespace {

// A file named by the program: exists and is a file (the CLI's messages).
void RequireFile(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(fmt::format("{}: file does not exist", file.string()));
  if (fs::is_directory(file, ec))
    throw InputError(fmt::format("{}: is a folder, not a file (give a .toml file in it)", file.string()));
}

// `file` is an experiment, or an overlay file naming one (as `vbi run OVERLAY.toml`).
std::pair<fs::path, ModelOverlay> ExperimentOf(const fs::path& file, const ModelOverlay& program) {
  RequireFile(file);
  if (ConfigDocument::Load(file).Root().StringOr("kind", "") != "overlay") return {file, program};
  ModelOverlay o = ReadOverlayFile(file);
  if (o.experiment().empty())
    throw InputError(fmt::format("{}: an overlay file to load needs experiment = \"<file>\" "
                                 "(or: vbi.load(EXPERIMENT, overlay=\"{}\"))", file.string(), file.string()));
  o.Merge(program);
  return {o.experiment(), o};
}

// A value given from Python as the text `--set` takes: str as is, bool as true/false, numbers
// in their shortest exact form (so 0.03 is 0.03, not 0.029999...).
std::string ValueText(const py::handle& v) {
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) {
    const double x = v.cast<double>();
    if (!std::isfinite(x)) throw InputError(fmt::format("{}: a value must be finite", py::repr(v).cast<std::string>()));
    return fmt::format("{}", x);
  }
  throw py::type_error(fmt::format("a value must be str, int, float or bool (with its unit in a str: \"3 %\"), "
                                   "not {}", py::repr(py::type::of(v)).cast<std::string>()));
}

std::shared_ptr<const StudyModel> Load(const fs::path& file, const ModelOverlay& overlay) {
  py::gil_scoped_release release;
  return std::make_shared<const StudyModel>(LoadStudy(file, {}, overlay));
}

}  // namespace

Experiment::Experiment(const fs::path& file, const ModelOverlay& overlay) {
  auto [experiment, o] = ExperimentOf(file, overlay);
  file_ = experiment;
  model_ = Load(file_, o);
  overlay_ = std::move(o);
}

Experiment::Experiment(const Experiment& other) {
  std::lock_guard<std::mutex> lock(other.mu_);
  file_ = other.file_;
  overlay_ = other.overlay_;
  model_ = other.model_;
}

std::shared_ptr<const StudyModel> Experiment::model() const {
  std::lock_guard<std::mutex> lock(mu_);
  return model_;
}

ModelOverlay Experiment::overlay() const {
  std::lock_guard<std::mutex> lock(mu_);
  return overlay_;
}

void Experiment::Reload(ModelOverlay next) {
  std::shared_ptr<const StudyModel> m = Load(file_, next);  // throws: nothing changed
  std::lock_guard<std::mutex> lock(mu_);
  overlay_ = std::move(next);
  model_ = std::move(m);
}

void Experiment::Set(const std::vector<std::pair<std::string, std::string>>& assignments) {
  ModelOverlay next = overlay();
  // Origin "--set" and paths from the current folder: the messages of `vbi run --set`.
  for (const auto& [key, value] : assignments) next.Set(key, value, "--set", fs::current_path());
  Reload(std::move(next));
}

void Experiment::Unset(const std::vector<std::string>& keys) {
  ModelOverlay next = overlay();
  for (const auto& k : keys) next.Unset(k, "--unset");
  Reload(std::move(next));
}

const RunSpec& Experiment::FindRun(const StudyModel& m, const std::string& name) {
  for (const auto& r : m.experiment.runs)
    if (r.name == name) return r;
  std::vector<std::string> names;
  for (const auto& r : m.experiment.runs) names.push_back(r.name);
  throw InputError(fmt::format("{}: run \"{}\": no such run; the runs are: {}", m.experiment.file.string(), name,
                               fmt::join(names, ", ")));
}

namespace {

std::vector<std::pair<std::string, std::string>> Assignments(const py::object& key_or_dict, const py::object& value) {
  std::vector<std::pair<std::string, std::string>> out;
  if (py::isinstance<py::dict>(key_or_dict)) {
    if (!value.is_none()) throw py::type_error("set(dict) takes no second argument");
    for (const auto& [k, v] : key_or_dict.cast<py::dict>()) out.emplace_back(py::str(k).cast<std::string>(), ValueText(v));
  } else {
    if (value.is_none()) throw py::type_error("set(key, value): the value is missing (e.g. exp.set(\"bridge.damping.ratio\", \"3 %\"))");
    out.emplace_back(key_or_dict.cast<std::string>(), ValueText(value));
  }
  return out;
}

py::list OverlayList(const ModelOverlay& o) {
  py::list l;
  for (const auto& e : o.entries())
    l.append(py::make_tuple(e.FullKey(), e.unset ? py::object(py::none()) : py::object(py::str(e.value))));
  return l;
}

// The run's outcome on `model`, GIL released.
Run RunOn(std::shared_ptr<const StudyModel> model, const std::string& name, bool record) {
  const RunSpec& spec = Experiment::FindRun(*model, name);
  Run r{std::move(model), {}, record};
  py::gil_scoped_release release;
  r.outcome = RunOne(*r.model, spec, record);
  return r;
}

// The names of `pattern` (a name, a glob, or a list of either; None: every run).
std::vector<std::string> RunNames(const StudyModel& m, const py::object& runs) {
  std::vector<std::string> patterns;
  if (runs.is_none()) {
    for (const auto& r : m.experiment.runs) patterns.push_back(r.name);
    return patterns;
  }
  if (py::isinstance<py::str>(runs)) patterns.push_back(runs.cast<std::string>());
  else patterns = runs.cast<std::vector<std::string>>();
  std::vector<std::string> names;
  for (const auto& p : patterns) {
    if (p.find_first_of("*?[") == std::string::npos) {
      names.push_back(Experiment::FindRun(m, p).name);
      continue;
    }
    bool any = false;
    for (const auto& r : m.experiment.runs)
      if (fnmatch(p.c_str(), r.name.c_str(), 0) == 0) names.push_back(r.name), any = true;
    if (!any) {
      std::vector<std::string> all;
      for (const auto& r : m.experiment.runs) all.push_back(r.name);
      throw InputError(fmt::format("{}: run \"{}\": matches no run; the runs are: {}", m.experiment.file.string(), p,
                                   fmt::join(all, ", ")));
    }
  }
  return names;
}

}  // namespace

void BindExperiment(py::module_& m) {
  // --- Bridge: the bridge file as read (SI).
  py::class_<GaugeSpec>(m, "Gauge", "A deflection gauge of the bridge file.")
      .def_readonly("name", &GaugeSpec::name)
      .def_readonly("station", &GaugeSpec::station, "station from the bridge start [m]")
      .def("__repr__", [](const GaugeSpec& g) { return fmt::format("<vbi.Gauge {} at {:.4g} m>", g.name, g.station); });
  py::class_<SpanSpec>(m, "Span", "A span of the girder.")
      .def_readonly("length", &SpanSpec::length, "[m]")
      .def_readonly("EI", &SpanSpec::EI, "bending stiffness [N m^2]")
      .def_readonly("mass_per_length", &SpanSpec::mass_per_length, "[kg/m]")
      .def_readonly("elements", &SpanSpec::elements, "FE elements [-]")
      .def("__repr__", [](const SpanSpec& s) { return fmt::format("<vbi.Span {:.4g} m, EI {:.4g} N m^2>", s.length, s.EI); });
  py::class_<BridgeSpec>(m, "Bridge", "A bridge as its file (and the overlay) define it, SI.")
      .def_readonly("name", &BridgeSpec::name)
      .def_property_readonly("length", &BridgeSpec::length, "deck length [m]")
      .def_readonly("spans", &BridgeSpec::spans)
      .def_readonly("gauges", &BridgeSpec::gauges)
      .def_property_readonly("support_stations", &BridgeSpec::support_stations, "[m]")
      .def_readonly("damping_kind", &BridgeSpec::damping_kind)
      .def_readonly("damping_ratio", &BridgeSpec::damping_ratio, "[-]")
      .def_readonly("form", &BridgeSpec::form, "\"fe\" or \"modal\"")
      .def_readonly("n_modes", &BridgeSpec::n_modes)
      .def_readonly("cutoff_hz", &BridgeSpec::cutoff_hz, "[Hz]; 0 = not given")
      .def_readonly("girder_load_fraction", &BridgeSpec::girder_load_fraction, "[-]")
      .def("__repr__", [](const BridgeSpec& b) {
        return fmt::format("<vbi.Bridge {}: {} spans, {:.4g} m>", b.name, b.spans.size(), b.length());
      });
  m.def("load_bridge", [](const fs::path& file) { RequireFile(file); return LoadBridgeFile(file); },
        py::arg("file"), "Reads a bridge file (bridges/*.toml).");

  // --- Modes (observe/modes_output.hpp: what `vbi modes` writes).
  py::class_<ModeTable>(m, "Modes", "Natural frequencies and mode shapes of a bridge's FE girder.")
      .def_readonly("frequencies_hz", &ModeTable::frequencies_hz, "[Hz], ascending")
      .def_property_readonly("periods_s", [](const ModeTable& t) { return Eigen::VectorXd(t.frequencies_hz.cwiseInverse()); }, "[s]")
      .def_readonly("damping_ratios", &ModeTable::damping_ratios, "[-]")
      .def_readonly("effective_mass_fraction", &ModeTable::effective_mass_fraction,
                    "share of the girder mass in uniform vertical motion [-]")
      .def_property_readonly("stations", [](const ModeTable& t) {
        return Eigen::Map<const Eigen::VectorXd>(t.stations.data(), static_cast<Eigen::Index>(t.stations.size()));
      }, py::return_value_policy::reference_internal, "sample stations [m]")
      .def_readonly("shapes", &ModeTable::shapes, "stations x modes, deflection positive down, max |w| = 1 per mode [-]")
      .def_readonly("model", &ModeTable::model)
      .def_readonly("solver", &ModeTable::solver)
      .def("__len__", [](const ModeTable& t) { return t.frequencies_hz.size(); })
      .def("__repr__", [](const ModeTable& t) {
        return fmt::format("<vbi.Modes {} modes, {:.4g}-{:.4g} Hz>", t.frequencies_hz.size(),
                           t.frequencies_hz.size() ? t.frequencies_hz(0) : 0.0,
                           t.frequencies_hz.size() ? t.frequencies_hz(t.frequencies_hz.size() - 1) : 0.0);
      });
  const char* modes_doc = "The bridge's modes: the lowest n (n > 0), else the file's choice (n_modes or cutoff).";
  m.def("modes", [](const BridgeSpec& b, int n) { py::gil_scoped_release r; return ComputeModes(b, n); },
        py::arg("bridge"), py::arg("n") = 0, modes_doc);
  m.def("modes", [](const fs::path& file, int n) {
          RequireFile(file);
          BridgeSpec b = LoadBridgeFile(file);
          py::gil_scoped_release r;
          return ComputeModes(b, n);
        }, py::arg("bridge"), py::arg("n") = 0, modes_doc);

  // --- Vehicle: the assembled default vehicle (vehicle/vehicle_model.hpp).
  py::class_<VehicleModel, std::shared_ptr<VehicleModel>>(m, "Vehicle", "An assembled vehicle, SI.")
      .def_property_readonly("name", &VehicleModel::name)
      .def_property_readonly("ndof", &VehicleModel::ndof)
      .def_property_readonly("tyres", [](const VehicleModel& v) {
        std::vector<std::string> n;
        for (const auto& t : v.tyres()) n.push_back(t.name);
        return n;
      }, "tyre names (\"1R\"; the channel of tyre 1R is W1R_force)")
      .def_property_readonly("static_loads", &VehicleModel::StaticTyreLoads,
                             "static tyre forces on a flat road [N], in the order of tyres")
      .def_property_readonly("dof_names", &VehicleModel::dof_names, "coordinates (\"body.bounce\", \"1R.bounce\")")
      .def_property_readonly("M", &VehicleModel::M, "mass matrix [kg, kg m^2], ndof x ndof (read-only view)")
      .def_property_readonly("C", &VehicleModel::C, "damping matrix of the links [N s/m, ...]")
      .def_property_readonly("K", &VehicleModel::K, "stiffness matrix of the links [N/m, ...] (tyres are external forces)")
      .def_property_readonly("B", &VehicleModel::B, "tyre rows: tyre i's point motion = B[i] @ u")
      .def_property_readonly("natural_frequencies_hz", &VehicleModel::NaturalFrequenciesHz, "on rigid ground [Hz]")
      .def("__repr__", [](const VehicleModel& v) {
        return fmt::format("<vbi.Vehicle {}: {} dof, {} tyres>", v.name(), v.ndof(), v.ntyres());
      });

  // --- Experiment.
  py::class_<Experiment, std::shared_ptr<Experiment>>(m, "Experiment",
      "An experiment file with the changes a program set on it (an overlay, as `vbi run --set`).")
      .def("set", [](Experiment& e, const py::object& key, const py::object& value) { e.Set(Assignments(key, value)); },
           py::arg("key"), py::arg("value") = py::none(),
           "set(key, value) or set({key: value, ...}): the keys and value texts of `vbi run --set` "
           "(\"bridge.damping.ratio\", \"3 %\"); reloads the model; an error changes nothing.")
      .def("unset", [](Experiment& e, const py::object& keys) {
             e.Unset(py::isinstance<py::str>(keys) ? std::vector<std::string>{keys.cast<std::string>()}
                                                   : keys.cast<std::vector<std::string>>());
           }, py::arg("keys"), "Removes keys if present (as `vbi run --unset`); reloads.")
      .def("copy", [](const Experiment& e) { return std::make_shared<Experiment>(e); },
           "An independent experiment with the same overlay (sharing the loaded model until changed).")
      .def("run", [](const Experiment& e, const std::string& name, bool record) { return RunOn(e.model(), name, record); },
           py::arg("name"), py::arg("record") = true,
           "Simulates one run in memory (GIL released) and returns its vbi.Run; record=False keeps no "
           "history (timing).")
      .def("run_many", [](const Experiment& e, const py::object& runs, int threads) {
             const std::shared_ptr<const StudyModel> model = e.model();
             const std::vector<std::string> names = RunNames(*model, runs);
             std::vector<Run> out(names.size());
             {
               py::gil_scoped_release release;
               ParallelFor(static_cast<int>(names.size()), threads, [&](int i) {
                 const std::size_t k = static_cast<std::size_t>(i);
                 out[k] = Run{model, RunOne(*model, Experiment::FindRun(*model, names[k])), true};
               });
             }
             return out;
           }, py::arg("runs") = py::none(), py::arg("threads") = 0,
           "Simulates runs (names or globs; None: all) side by side on `threads` workers (0: all cores).")
      .def_property_readonly("file", &Experiment::file, "the experiment file")
      .def_property_readonly("name", [](const Experiment& e) { return e.model()->experiment.name; })
      .def_property_readonly("description", [](const Experiment& e) { return e.model()->experiment.description; })
      .def_property_readonly("runs", [](const Experiment& e) {
        std::vector<std::string> n;
        for (const auto& r : e.model()->experiment.runs) n.push_back(r.name);
        return n;
      }, "run names")
      .def_property_readonly("overlay", [](const Experiment& e) { return OverlayList(e.overlay()); },
                             "[(key, value)] set so far (value None: unset)")
      .def_property_readonly("bridge", [](const Experiment& e) -> py::object {
        const auto m = e.model();
        if (!m->experiment.has_bridge()) return py::none();
        return py::cast(m->bridge_spec);
      }, "the bridge as set (vbi.Bridge), None without one")
      .def_property_readonly("vehicle", [](const Experiment& e) {
        const auto m = e.model();
        // (aliasing: the vehicle keeps the model alive; nothing bound changes it)
        return std::shared_ptr<VehicleModel>(std::const_pointer_cast<StudyModel>(m), m->vehicle.get());
      }, "the default vehicle, assembled (vbi.Vehicle)")
      .def_property_readonly("bridge_matrices", [](const Experiment& e) -> py::object {
        const auto m = e.model();
        if (!m->experiment.has_bridge()) return py::none();
        return py::make_tuple(m->bridge->M(), m->bridge->C(), m->bridge->K());
      }, "(M, C, K) of the bridge as modelled (its form: FE or modal), scipy.sparse, SI; None without a bridge")
      .def_property_readonly("bridge_model", [](const Experiment& e) -> py::object {
        const auto m = e.model();
        if (!m->experiment.has_bridge()) return py::none();
        return py::str(m->bridge->Describe());
      }, "the bridge as modelled, in words (\"modal, 10 modes (...) of FE, ...\")")
      .def_property_readonly("bridge_frequencies_hz", [](const Experiment& e) { return e.model()->bridge_frequencies_hz; },
                             "lowest natural frequencies of the bridge as modelled [Hz]")
      .def_property_readonly("output_units", [](const Experiment& e) {
        return std::string(ToString(e.model()->experiment.output_units));
      }, "the unit system `vbi run` writes in (\"us\" | \"si\"); Python results are SI")
      .def("__repr__", [](const Experiment& e) {
        const auto m = e.model();
        return fmt::format("<vbi.Experiment {} ({}): {} runs, {} overlay entries>", m->experiment.name,
                           e.file().string(), m->experiment.runs.size(), e.overlay().entries().size());
      });

  m.def("load", [](const fs::path& file, const py::object& overlay, const py::object& set) {
          ModelOverlay o;
          if (!overlay.is_none()) {
            std::vector<fs::path> files;
            if (py::isinstance<py::str>(overlay) || py::hasattr(overlay, "__fspath__")) files.push_back(overlay.cast<fs::path>());
            else files = overlay.cast<std::vector<fs::path>>();
            for (const auto& f : files) {
              RequireFile(f);
              o.Merge(ReadOverlayFile(f));
            }
          }
          if (!set.is_none())
            for (const auto& [k, v] : Assignments(set, py::none())) o.Set(k, v, "--set", fs::current_path());
          return std::make_shared<Experiment>(file, o);
        }, py::arg("file"), py::arg("overlay") = py::none(), py::arg("set") = py::none(),
        "Loads an experiment (or an overlay file naming one), optionally with overlay files and "
        "{key: value} settings applied; every problem is a located vbi.InputError.");
}

}  // namespace vbi::python
