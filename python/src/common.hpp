#pragma once
// What every part of the Python module shares: the exception types, option
// parsing with the CLI's messages, and run_released(), which runs planner
// work off the interpreter so that the GIL is free and Ctrl-C is heard.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace py = pybind11;

namespace ltlmp::motion {
class World;
struct LoadOptions;
}  // namespace ltlmp::motion

namespace ltlmp::python {

// ltlmp.Error and its subclasses (created in module.cpp).
struct Exceptions {
  py::object error, formula_error, scenario_error, geometry_error, plan_error, budget_error;
};
Exceptions& exceptions();

// Raises `type(message)` with extra attributes (a Python exception is thrown
// as py::error_already_set).
[[noreturn]] void raise(const py::object& type, const std::string& message, const py::dict& attributes = {});

automaton::Semantics semantics_arg(const std::string& name);
automaton::Tier tier_arg(const std::string& name);
product::Strategy strategy_arg(const std::string& name);
// An int (bytes) or a size text with its unit ("512M", "2G": a text without
// one is refused, so that 100 and "100" never mean different sizes); none:
// the default budget. Wrong types are TypeErrors naming max_memory.
std::uint64_t memory_arg(const py::object& value);
// A positive int (max_states=, max_nodes=); none: `fallback`. TypeError for
// another type, ValueError for zero or less, both naming the keyword.
std::uint64_t count_arg(const py::object& value, const char* keyword, std::uint64_t fallback);
// A str or os.PathLike; TypeError naming `where` (e.g. "Scenario.load") otherwise.
std::string path_arg(const py::object& value, const char* where);
// "int", "list", ...: the Python type's name, for messages.
std::string type_name(const py::handle& value);
// True/False or "on"/"off" (symmetry=, relevance=); errors name the keyword.
bool symmetry_arg(const py::object& value, const char* keyword = "symmetry");

// A scenario as the module holds it: the task-level Scenario plus where its
// geometry comes from (a file, or the YAML text of a dict and the folder its
// relative names are read from).
struct ScenarioHandle {
  std::shared_ptr<const scene::Scenario> scenario;
  std::string path;      // the file, or empty for from_dict
  std::string yaml;      // from_dict: the document as YAML (JSON) text
  std::string base_dir;  // from_dict: folder for relative file names
  std::string source() const { return path.empty() ? "<dict>" : path; }
};

// The scenario's World (its file, or a dict's YAML against base_dir);
// GeometryError for a scenario without geometry or geometry that does not
// load (plan.cpp).
std::shared_ptr<const motion::World> load_world_for(const ScenarioHandle& h, const motion::LoadOptions& lo);

// Runs `work` on this thread with the GIL released. A SIGINT meanwhile
// (Ctrl-C, Jupyter's interrupt) sets `cancel`, which the searches and motion
// queries poll, and once the work has returned raises KeyboardInterrupt with
// `on_interrupt(result)` attached as its `.plan`. Exceptions of the work are
// re-raised.
template <class R>
R run_released(const std::function<R()>& work, std::atomic<bool>& cancel,
               const std::function<py::object(R&)>& on_interrupt = {});

void bind_ltl(py::module_& m);
void bind_scenario(py::module_& m);
void bind_plan(py::module_& m);
void bind_backend(py::module_& m);
void bind_robot(py::module_& m);
// Scenario.reach (reach.cpp), bound in scenario.cpp.
py::list scenario_reach(const ScenarioHandle& h, const std::optional<std::string>& location,
                        const std::optional<std::string>& object, const std::vector<std::string>& package_path);

}  // namespace ltlmp::python

#include "run_released.hpp"
