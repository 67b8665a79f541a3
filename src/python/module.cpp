// module.cpp — the compiled part of the Python module `vbi` (docs/python.md): the exceptions
// and the bindings of experiment.cpp, run.cpp and diagnose_binding.cpp.
//
// Errors: the library's three tiers become Python exceptions carrying the library's message
// (the text `vbi` prints after "error: "): InputError (a ValueError: the user's input, located
// by file, line and key or by the --set entry), SolverError (a RuntimeError: a run failed) and
// InternalError (a RuntimeError: a bug in vbi).
#include <pybind11/pybind11.h>

#include "binding.hpp"
#include "vbi/core/error.hpp"

PYBIND11_MODULE(_vbi, m) {
  namespace py = pybind11;
  m.doc() = "vbi: coupled vehicle-bridge interaction (compiled part; import vbi)";
  py::register_exception<vbi::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<vbi::SolverError>(m, "SolverError", PyExc_RuntimeError);
  py::register_exception<vbi::InternalError>(m, "InternalError", PyExc_RuntimeError);
  vbi::python::BindRun(m);
  vbi::python::BindExperiment(m);
  vbi::python::BindDiagnose(m);
}
