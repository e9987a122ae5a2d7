// The compiled half of the `bboe` Python package (python/bboe/__init__.py adds the rest): load
// a scenario, plan with any registered planner and its parameters, get the solution as numpy
// arrays, validate it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <map>
#include <optional>
#include <string>

#include "bboe/bboe.h"
#include "framework/core/input_error.h"
#include "strategies/plugins.h"

namespace py = pybind11;

namespace bboe {
namespace {

template <class Vector>
py::array_t<double> vectorArray(const Vector& v) {
  py::array_t<double> out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out.mutable_at(i) = v[i];
  return out;
}

// One row per segment, one column per component of its member `part` (control or end).
template <class Vector>
py::array_t<double> segmentRows(const Solution& s, Eigen::Index columns, Vector Segment::*part) {
  py::array_t<double> out({static_cast<py::ssize_t>(s.segments.size()), static_cast<py::ssize_t>(columns)});
  for (std::size_t r = 0; r < s.segments.size(); ++r) {
    const Vector& v = s.segments[r].*part;
    for (Eigen::Index c = 0; c < columns; ++c) out.mutable_at(r, c) = v[c];
  }
  return out;
}

// Python values as `--param` text: True -> "true", 0.9 -> "0.9".
std::map<std::string, std::string> paramTexts(const py::dict& params) {
  std::map<std::string, std::string> texts;
  for (const auto& [key, value] : params) {
    texts[py::str(key)] = py::isinstance<py::bool_>(value) ? (value.cast<bool>() ? "true" : "false") : std::string(py::str(value));
  }
  return texts;
}

py::object fromJson(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

}  // namespace
}  // namespace bboe

PYBIND11_MODULE(_bboe, m) {
  using namespace bboe;
  m.doc() = "BBoE: kinodynamic motion planning with bundles of edges";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  py::class_<Scenario>(m, "Scenario")
      .def_readonly("name", &Scenario::name)
      .def_readonly("path", &Scenario::path)
      .def_property_readonly("system", [](const Scenario& s) { return s.system->name(); })
      .def_property_readonly("start", [](const Scenario& s) { return vectorArray(s.start); })
      .def("__repr__", [](const Scenario& s) { return "<bboe.Scenario " + s.name + " (" + s.system->name() + ")>"; });

  py::class_<Solution>(m, "Solution")
      .def_readonly("solved", &Solution::solved)
      .def_readonly("cost", &Solution::cost)
      .def_readonly("time_s", &Solution::time_s)
      .def_readonly("setup_time_s", &Solution::setup_time_s)
      .def_readonly("dt", &Solution::dt)
      .def_readonly("system", &Solution::system)
      .def_readonly("planner", &Solution::planner_name)
      .def_readonly("seed", &Solution::seed)
      .def_property_readonly("start", [](const Solution& s) { return vectorArray(s.start); })
      .def_property_readonly("controls", [](const Solution& s) {
        return segmentRows(s, s.segments.empty() ? 0 : s.segments.front().control.size(), &Segment::control);
      }, "one row per segment: the control applied")
      .def_property_readonly("durations", [](const Solution& s) {
        py::array_t<double> out(static_cast<py::ssize_t>(s.segments.size()));
        for (std::size_t i = 0; i < s.segments.size(); ++i) out.mutable_at(i) = s.segments[i].duration;
        return out;
      }, "one entry per segment, in seconds")
      .def_property_readonly("ends", [](const Solution& s) {
        return segmentRows(s, s.start.size(), &Segment::end);
      }, "one row per segment: the state it ends in")
      .def_property_readonly("statistics", [](const Solution& s) { return fromJson(s.statistics); })
      .def_property_readonly("params", [](const Solution& s) { return fromJson(s.planner_params); })
      .def("save", &saveSolution, py::arg("path"), "writes the bboe-solution/1 JSON file atomically")
      .def("__repr__", [](const Solution& s) {
        return "<bboe.Solution " + s.planner_name + (s.solved ? " solved, cost " + std::to_string(s.cost) : " unsolved") + ">";
      });

  py::class_<ValidationReport>(m, "ValidationReport")
      .def_readonly("valid", &ValidationReport::valid)
      .def_readonly("verdict", &ValidationReport::verdict)
      .def_readonly("recomputed_cost", &ValidationReport::recomputed_cost)
      .def("__bool__", [](const ValidationReport& r) { return r.valid; })
      .def("__repr__", [](const ValidationReport& r) { return "<bboe.ValidationReport " + r.verdict + ">"; });

  m.def("load_scenario", py::overload_cast<const std::string&>(&loadScenario), py::arg("path"),
        "reads a scenario YAML with the registered systems; raises bboe.InputError on bad input");
  m.def("load_solution", &loadSolution, py::arg("path"));
  m.def("planners", &plannerNames, "the registered planners' names");
  m.def("planner_params", [](const std::string& name) {
    py::list out;
    const std::unique_ptr<Planner> planner = makePlanner(name);  // owns the specs read below
    for (const ParamSpec& spec : planner->params().specs()) {
      out.append(py::dict(py::arg("name") = spec.name, py::arg("type") = spec.typeName(), py::arg("default") = spec.valueText(),
                          py::arg("range") = spec.rangeText(), py::arg("doc") = spec.doc));
    }
    return out;
  }, py::arg("planner"), "the planner's declared parameters, as `bboe list` prints them");
  m.def("plan", [](const Scenario& scenario, const std::string& planner, const py::dict& params, std::uint64_t seed,
                   double time_limit, std::optional<std::uint64_t> max_iterations) {
    PlanRequest request{.planner = planner, .params = paramTexts(params), .seed = seed, .time_limit_s = time_limit,
                        .max_iterations = max_iterations.value_or(std::numeric_limits<std::uint64_t>::max())};
    py::gil_scoped_release unlocked;  // planning touches no Python object
    return plan(scenario, request).result.solution;
  }, py::arg("scenario"), py::arg("planner") = "bboe", py::arg("params") = py::dict(), py::arg("seed") = 1,
     py::arg("time_limit") = 10.0, py::arg("max_iterations") = py::none(),
     "plans and returns the solution; one found is validated, its verdict in statistics['validated']");
  m.def("validate", &validateSolution, py::arg("scenario"), py::arg("solution"),
        "re-integrates the solution from its controls and collision-checks it, sharing no code with the planners");
  m.def("load_plugin", &loadPlugin, py::arg("path"), "registers a plug-in library's planners, strategies and systems");
}
