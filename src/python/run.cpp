// run.cpp — vbi.Run: one crossing's SI time history as NumPy arrays that share its memory
// (coupling/time_history.hpp: row-major SI values, so a channel is a strided read-only view),
// its channel units, and its metrics (observe/run_metrics.hpp).
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "binding.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/output_units.hpp"

namespace vbi::python {

namespace {

/// The SI unit of a kind of output quantity (docs/units.md), as the Python results carry it.
const char* SiUnit(OutQty q) {
  switch (q) {
    case OutQty::kStation: return "m";
    case OutQty::kDisplacement: return "m";
    case OutQty::kForce: return "N";
    case OutQty::kLargeForce: return "N";
    case OutQty::kMoment: return "N*m";
    case OutQty::kSpeed: return "m/s";
    case OutQty::kAcceleration: return "m/s^2";
    case OutQty::kStiffness: return "N/m";
    case OutQty::kDamping: return "N*s/m";
    case OutQty::kMass: return "kg";
    case OutQty::kInertia: return "kg*m^2";
    case OutQty::kTime: return "s";
    case OutQty::kNone: return "";
  }
  return "";
}

// A read-only view of `n` doubles from `p` with `stride` bytes, owned by the Python object `owner`.
py::array View(py::object owner, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides, const double* p) {
  py::array a(py::dtype::of<double>(), std::move(shape), std::move(strides), p, owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

const TimeHistory& HistoryOf(const Run& r) {
  if (!r.recorded)
    throw InputError(fmt::format("run \"{}\" was simulated with record=False: it has no time history",
                                 r.outcome.spec.name));
  return r.outcome.history;
}

py::array Column(py::object self, const std::string& stem) {
  const Run& r = self.cast<const Run&>();
  const TimeHistory& h = HistoryOf(r);
  const int c = h.Find(stem);
  if (c < 0) {
    std::vector<std::string> stems;
    for (const auto& ch : h.channels) stems.push_back(ch.stem);
    throw py::key_error(fmt::format("run \"{}\": no channel \"{}\"; its channels are: {}", r.outcome.spec.name, stem,
                                    fmt::join(stems, ", ")));
  }
  const auto stride = static_cast<py::ssize_t>(h.channels.size() * sizeof(double));
  return View(self, {h.nrows()}, {stride}, h.data.data() + c);
}

// Per-tyre / per-gauge metric vectors as {name: value}: tyre names as summary.csv has them
// ("1R"; its channel is W1R_force), gauge names ("G1").
py::dict ByName(const std::vector<std::string>& names, const std::vector<double>& v) {
  py::dict d;
  for (std::size_t i = 0; i < v.size() && i < names.size(); ++i) d[py::str(names[i])] = v[i];
  return d;
}

py::dict Metrics(const Run& r) {
  if (!r.recorded) HistoryOf(r);  // raises
  const RunMetrics& m = r.outcome.metrics;
  const VehicleModel& v = r.model->VehicleOf(r.outcome.spec);
  std::vector<std::string> tyres, gauges;
  for (const auto& t : v.tyres()) tyres.push_back(t.name);
  for (const auto& g : r.model->bridge_spec.gauges) gauges.push_back(g.name);
  py::dict d;
  d["peak_wheel_force_ratio"] = m.peak_wheel_force_ratio;
  d["peak_wheel_force"] = m.peak_wheel_force;
  d["peak_wheel"] = m.peak_wheel;
  d["peak_wheel_station"] = m.peak_wheel_station;
  d["peak_deck_force_ratio"] = m.peak_deck_force_ratio;
  d["peak_deflection"] = m.peak_deflection;
  d["peak_gauge"] = m.peak_gauge;
  d["peak_axle_frame"] = m.peak_axle_frame;
  d["wheel_impact"] = ByName(tyres, m.wheel_impact);
  d["wheel_deck_impact"] = ByName(tyres, m.wheel_deck_impact);
  d["gauge_peak"] = ByName(gauges, m.gauge_peak);
  d["gauge_static"] = ByName(gauges, m.gauge_static);
  d["gauge_daf"] = ByName(gauges, m.gauge_daf);
  return d;
}

}  // namespace

void BindRun(py::module_& m) {
  py::class_<Run>(m, "Run", "One crossing's outcome: SI time history (NumPy views), units, metrics.")
      .def("__getitem__", &Column, py::arg("channel"),
           "The channel's values (\"G1_defl\", \"W1R_force\", \"S1R_suspension\"; SI, see units) as a read-only "
           "NumPy view of the history (no copy).")
      .def("__contains__", [](const Run& r, const std::string& stem) { return r.recorded && r.outcome.history.Find(stem) >= 0; })
      .def_property_readonly("t", [](py::object self) { return Column(self, "t"); }, "time [s]")
      .def_property_readonly("data", [](py::object self) {
        const Run& r = self.cast<const Run&>();
        const TimeHistory& h = HistoryOf(r);
        const auto nc = static_cast<py::ssize_t>(h.channels.size());
        return View(self, {h.nrows(), nc}, {static_cast<py::ssize_t>(nc * sizeof(double)), sizeof(double)}, h.data.data());
      }, "rows x channels, SI, read-only view (columns: channels)")
      .def_property_readonly("channels", [](const Run& r) {
        std::vector<std::string> s;
        for (const auto& c : HistoryOf(r).channels) s.push_back(c.stem);
        return s;
      }, "channel names (stems) in column order")
      .def_property_readonly("units", [](const Run& r) {
        py::dict d;
        for (const auto& c : HistoryOf(r).channels) d[py::str(c.stem)] = SiUnit(c.quantity);
        return d;
      }, "{channel: SI unit} (\"m\", \"N\", \"s\", \"N*m\", \"m/s^2\"; \"\" for ratios and states)")
      .def_property_readonly("metrics", &Metrics, "the run's metrics (SI; docs/python.md lists them)")
      .def_property_readonly("name", [](const Run& r) { return r.outcome.spec.name; })
      .def_property_readonly("profile", [](const Run& r) { return r.outcome.spec.profile; })
      .def_property_readonly("speed", [](const Run& r) { return r.outcome.spec.speed; }, "[m/s]")
      .def_property_readonly("coupling", [](const Run& r) { return ToString(r.outcome.spec.coupling); })
      .def_property_readonly("steps", [](const Run& r) { return r.outcome.summary.steps; }, "integrator steps")
      .def_property_readonly("integrator", [](const Run& r) { return r.outcome.summary.integrator; })
      .def_property_readonly("wall_seconds", [](const Run& r) { return r.outcome.wall_seconds; },
                             "the integration's wall time [s] (without metrics)")
      .def_property_readonly("peak_force_ratio", [](const Run& r) { return r.outcome.summary.peak_force_ratio; },
                             "max P/P_s over tyres and steps [-] (tracked with record=False too)")
      .def("__len__", [](const Run& r) { return r.recorded ? r.outcome.history.nrows() : 0; })
      .def("__repr__", [](const Run& r) {
        return fmt::format("<vbi.Run {}: {} rows x {} channels, {} steps>", r.outcome.spec.name,
                           r.recorded ? r.outcome.history.nrows() : 0, r.recorded ? r.outcome.history.ncols() : 0,
                           r.outcome.summary.steps);
      });
}

}  // namespace vbi::python
