// diagnose_binding.cpp — vbi._diagnose: the diagnosis entry point (diagnose/diagnose.hpp,
// `Diagnose`) and its result, bound alone and thin on purpose: the diagnosis engine is being
// reworked, and when its entry point changes only this file follows. vbi.diagnose
// (vbi/__init__.py) turns tables into CSV records before it calls this.
#include <fmt/format.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "binding.hpp"
#include "vbi/diagnose/diagnose.hpp"

namespace vbi::python {

namespace {

py::dict Candidate(const CandidateOutcome& c) {
  py::dict d, p;
  for (std::size_t i = 0; i < c.effect.parameters.size(); ++i) {
    const CandidateParameter& q = c.effect.parameters[i];
    py::dict v;
    v["value"] = i < c.fit.x.size() ? c.fit.x[i] * q.display : NAN;
    v["uncertainty"] = i < c.fit.sigma.size() ? c.fit.sigma[i] * q.display : NAN;
    v["unit"] = q.unit;
    p[py::str(q.name)] = v;
  }
  d["effect"] = c.effect.name;
  d["description"] = c.effect.description;
  d["parameters"] = p;
  d["nrmse"] = c.nrmse;
  d["bic"] = c.bic;
  d["crossings"] = c.fit.evaluations;
  d["seconds"] = c.seconds;
  d["at_bound"] = c.fit.at_bound;
  d["error"] = c.error;
  return d;
}

const CandidateOutcome* Named(const Diagnosis& d) {
  const int i = d.decision.named;
  return i >= 0 && static_cast<std::size_t>(i) < d.candidates.size() ? &d.candidates[static_cast<std::size_t>(i)] : nullptr;
}

}  // namespace

void BindDiagnose(py::module_& m) {
  py::class_<Diagnosis>(m, "Diagnosis", "The outcome of vbi.diagnose (docs/diagnose.md).")
      .def_readonly("effect", &Diagnosis::effect, "the named effect (\"none\" when none is named)")
      .def_property_readonly("effects", [](const Diagnosis& d) {
        return d.effect == "none" ? std::vector<std::string>{} : std::vector<std::string>{d.effect};
      }, "the named effects ([] when none)")
      .def_property_readonly("parameters", [](const Diagnosis& d) {
        const CandidateOutcome* c = Named(d);
        return c ? Candidate(*c)["parameters"] : py::dict();
      }, "the named effect's fitted parameters {name: {value, uncertainty, unit}}")
      .def_readonly("evidence", &Diagnosis::evidence)
      .def_readonly("baseline_nrmse", &Diagnosis::baseline_nrmse, "NRMSE of the model as it was [-]")
      .def_readonly("final_nrmse", &Diagnosis::final_nrmse, "NRMSE with the named effect [-]")
      .def_property_readonly("margin", [](const Diagnosis& d) { return d.decision.margin; }, "ΔBIC of the runner-up [-]")
      .def_property_readonly("reason", [](const Diagnosis& d) { return d.decision.reason; })
      .def_property_readonly("suggested", [](const Diagnosis& d) -> py::object {
        if (d.decision.suggested < 0) return py::none();
        return Candidate(d.candidates[static_cast<std::size_t>(d.decision.suggested)]);
      }, "the candidate suggested, not named (beats none by the BIC margin, not by the model-form floor); None")
      .def_property_readonly("candidates", [](const Diagnosis& d) {
        py::list l;
        for (const auto& c : d.candidates) l.append(Candidate(c));
        return l;
      }, "every candidate tried: effect, parameters, nrmse, bic, crossings, seconds, at_bound, error")
      .def_property_readonly("channels", [](const Diagnosis& d) {
        py::list l;
        for (const auto& c : d.channels) l.append(py::dict(py::arg("run") = c.run, py::arg("channel") = c.id,
                                                           py::arg("before") = c.before, py::arg("after") = c.after));
        return l;
      }, "NRMSE per run and channel before and after [-]")
      .def_property_readonly("updated_overlay", [](const Diagnosis& d) {
        py::list l;
        for (const auto& e : d.updated_overlay.entries())
          l.append(py::make_tuple(e.FullKey(), e.unset ? py::object(py::none()) : py::object(py::str(e.value))));
        return l;
      }, "[(key, value)]: the model's overlay with the named effect's entries")
      .def_property_readonly("updated_model", [](const Diagnosis& d) {
        return std::make_shared<Experiment>(d.experiment, d.updated_overlay);
      }, "the experiment with the named effect set (vbi.Experiment)")
      .def_readonly("crossings", &Diagnosis::crossings)
      .def_readonly("seconds", &Diagnosis::seconds, "[s]")
      .def("json", [](const Diagnosis& d) { return DiagnosisJson(d, std::filesystem::current_path()); },
           "diagnosis.json's text (as `vbi diagnose` writes it)")
      .def("__repr__", [](const Diagnosis& d) {
        return fmt::format("<vbi.Diagnosis effect {}: NRMSE {:.4f} -> {:.4f}, {} crossings>", d.effect,
                           d.baseline_nrmse, d.final_nrmse, d.crossings);
      });

  m.def("_diagnose",
        [](const Experiment& e, const std::vector<std::pair<std::string, std::filesystem::path>>& measured,
           const std::vector<std::string>& candidates, int max_iterations) {
          std::vector<MeasuredRun> mr;
          for (const auto& [run, file] : measured) mr.push_back({run, file});
          DiagnoseOptions o;
          o.only = candidates;
          if (max_iterations > 0) o.max_iterations = max_iterations;
          const ModelOverlay overlay = e.overlay();
          py::gil_scoped_release release;
          return Diagnose(e.file(), overlay, mr, o);
        },
        py::arg("experiment"), py::arg("measured"), py::arg("candidates"), py::arg("max_iterations") = 0,
        "Diagnose(experiment, its overlay, [(run, CSV file)], options): see vbi.diagnose.");
}

}  // namespace vbi::python
