// ltlmp.Scenario: a scenario file or a dict of the same schema
// (docs/scenarios.md, docs/geometry.md).
#include <filesystem>
#include <fmt/core.h>

#include <ltlmp/scene/load.hpp>

#include "common.hpp"

namespace ltlmp::python {
namespace {

ScenarioHandle loaded(scene::LoadResult r) {
  if (!r) raise(exceptions().scenario_error, r.error);
  ScenarioHandle h;
  h.scenario = std::make_shared<const scene::Scenario>(std::move(*r.scenario));
  return h;
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<ScenarioHandle>(m, "Scenario",
                             "A scenario: locations, objects, labels, tasks and (optionally) geometry "
                             "(docs/scenarios.md). Make one with Scenario.load(path) or Scenario.from_dict(d).")
      .def_static(
          "load",
          [](const py::object& path) {
            const std::string p = path_arg(path, "Scenario.load");
            scene::LoadResult r;
            {
              py::gil_scoped_release release;
              r = scene::load_scenario_file(p);
            }
            ScenarioHandle h = loaded(std::move(r));
            h.path = p;
            return h;
          },
          py::arg("path"), "Scenario.load(path) -> Scenario\n\nReads a scenario file (YAML). Raises ScenarioError.")
      .def_static(
          "from_dict",
          [](const py::dict& d, const py::object& base_dir) {
            // JSON is YAML: the dict goes through the file loader's own
            // checks, with the same messages.
            const std::string text = py::module_::import("json").attr("dumps")(d).cast<std::string>();
            ScenarioHandle h = loaded(scene::load_scenario_string(text, "<dict>"));
            h.yaml = text;
            h.base_dir = base_dir.is_none() ? std::filesystem::current_path().string() : std::string(py::str(base_dir));
            return h;
          },
          py::arg("d"), py::arg("base_dir") = py::none(),
          "Scenario.from_dict(d, base_dir=None) -> Scenario\n\nA scenario from a dict of the YAML schema (lists, "
          "dicts, str, numbers). Relative file names in its geometry are read from base_dir (default: the current "
          "folder). Raises ScenarioError naming the key.")
      .def_property_readonly("name", [](const ScenarioHandle& h) { return h.scenario->name(); })
      .def_property_readonly("path", [](const ScenarioHandle& h) -> py::object {
        return h.path.empty() ? py::object(py::none()) : py::object(py::str(h.path));
      }, "the file it was loaded from; None for from_dict")
      .def_property_readonly(
          "objects",
          [](const ScenarioHandle& h) {
            std::vector<std::string> out;
            for (const auto& o : h.scenario->objects()) out.push_back(o.name);
            return out;
          },
          "object names, in the scenario's order")
      .def_property_readonly(
          "locations",
          [](const ScenarioHandle& h) {
            std::vector<std::string> out;
            for (const auto& l : h.scenario->locations()) out.push_back(l.name);
            return out;
          },
          "locations of interest, in order")
      .def_property_readonly(
          "intermediates",
          [](const ScenarioHandle& h) {
            return std::vector<std::string>(h.scenario->intermediates().begin(), h.scenario->intermediates().end());
          },
          "intermediate nodes of the location graph (not locations of interest)")
      .def_property_readonly(
          "labels",
          [](const ScenarioHandle& h) {
            py::dict d;
            for (const auto& l : h.scenario->locations()) d[py::str(l.name)] = l.labels;
            return d;
          },
          "{location: [labels]} as written (a location's own name is implied)")
      .def_property_readonly(
          "initial",
          [](const ScenarioHandle& h) {
            py::dict d;
            const auto& s = *h.scenario;
            for (const auto& o : s.objects()) d[py::str(o.name)] = s.node_name(o.at);
            return d;
          },
          "{object: location} at the start")
      .def_property_readonly("robot_start", [](const ScenarioHandle& h) {
        return h.scenario->node_name(h.scenario->robot_start());
      }, "the end effector's node at the start (the first arm's)")
      .def_property_readonly(
          "arms",
          [](const ScenarioHandle& h) {
            const auto& s = *h.scenario;
            py::list l;
            for (const auto& a : s.arms()) {
              py::dict d;
              d["name"] = a.name;
              d["at"] = s.node_name(a.start);
              py::list reach;
              for (std::uint32_t n = 0; n < s.num_nodes(); ++n)
                if (a.reach[n]) reach.append(s.node_name(n));
              d["reach"] = reach;
              l.append(d);
            }
            return l;
          },
          "every arm's {name, at, reach} (docs/scenarios.md, \"Arms\"); one arm 'arm' reaching everything without robot.arms")
      .def_property_readonly(
          "handoff",
          [](const ScenarioHandle& h) {
            py::list l;
            for (std::uint32_t n = 0; n < h.scenario->num_nodes(); ++n)
              if (h.scenario->is_handoff(n)) l.append(h.scenario->node_name(n));
            return l;
          },
          "the nodes where one arm may hand its object to another")
      .def_property_readonly(
          "tasks",
          [](const ScenarioHandle& h) {
            py::dict d;
            for (const auto& [n, f] : h.scenario->tasks()) d[py::str(n)] = f;
            return d;
          },
          "{task name: formula} of the scenario's tasks: map")
      .def_property_readonly("has_geometry", [](const ScenarioHandle& h) { return h.scenario->has_geometry(); },
                             "whether it has a geometry: key (ltlmp.plan needs one)")
      .def(
          "edges",
          [](const ScenarioHandle& h) {
            std::vector<std::pair<std::string, std::string>> out;
            const auto& s = *h.scenario;
            for (std::uint32_t a = 0; a < s.adjacency().size(); ++a)
              for (auto b : s.adjacency()[a])
                if (a < b) out.emplace_back(s.node_name(a), s.node_name(b));
            return out;
          },
          "edges() -> list of (node, node): the location graph")
      .def("reach", &scenario_reach, py::kw_only(), py::arg("location") = py::none(), py::arg("object") = py::none(),
           py::arg("package_path") = std::vector<std::string>{},
           "reach(*, location=None, object=None, package_path=()) -> list of dict\n\n"
           "Reachability that says why (`ltlmp reach --format json`, the same keys): for every location x object x "
           "grasp of the geometry (only `location`, only `object` when given), whether it has a GRASP pre-image, "
           "and otherwise the first cause that kills it. Each dict: location, object, grasp, kind, reachable, cause "
           "(None when reachable: too_wide, ik, joint_limits, self_collision, collision, approach_line, lift_line), "
           "images, candidates, yaw, approach, text; per cause width/opening, position_error/orientation_error, "
           "limits [{joint, value, lower, upper}], contact [a, b], fraction/how; arm with several arms. Raises "
           "GeometryError without geometry, ScenarioError for an unknown location or object. The GIL is released.")
      .def("__repr__", [](const ScenarioHandle& h) {
        return fmt::format("<ltlmp.Scenario '{}': {} objects, {} locations, {} tasks{}>", h.scenario->name(),
                           h.scenario->num_objects(), h.scenario->num_locations(), h.scenario->tasks().size(),
                           h.scenario->has_geometry() ? ", geometry" : "");
      });
}

}  // namespace ltlmp::python
