// The compiled part of `import ltlmp` (docs/python.md): ltlmp._ltlmp, which
// ltlmp/__init__.py re-exports.
#include "common.hpp"

#include <cctype>
#include <fmt/core.h>
#include <fmt/format.h>
#include <limits>

#include <ltlmp/search/memory.hpp>

namespace ltlmp::python {

Exceptions& exceptions() {
  static Exceptions e;
  return e;
}

void raise(const py::object& type, const std::string& message, const py::dict& attributes) {
  py::object e = type(message);
  for (auto item : attributes) py::setattr(e, item.first, item.second);
  PyErr_SetObject(type.ptr(), e.ptr());
  throw py::error_already_set();
}

automaton::Semantics semantics_arg(const std::string& name) {
  if (name == "cosafe") return automaton::Semantics::CoSafe;
  if (name == "ltlf") return automaton::Semantics::Ltlf;
  throw py::value_error(fmt::format("semantics='{}': expected 'cosafe' or 'ltlf'", name));
}

automaton::Tier tier_arg(const std::string& name) {
  if (auto t = automaton::parse_tier(name)) return *t;
  throw py::value_error(fmt::format("automaton='{}': expected 'explicit', 'lazy' or 'auto'", name));
}

product::Strategy strategy_arg(const std::string& name) {
  if (auto s = product::parse_strategy(name)) return *s;
  throw py::value_error(
      fmt::format("search='{}': expected one of {}", name, fmt::join(product::strategy_names(), ", ")));
}

std::uint64_t memory_arg(const py::object& value) {
  if (value.is_none()) return search::default_memory_budget();
  if (py::isinstance<py::bool_>(value)) throw py::type_error("max_memory: expected bytes (int) or a size such as '2G'");
  if (py::isinstance<py::int_>(value)) {
    const long long b = value.cast<long long>();
    if (b <= 0) throw py::value_error(fmt::format("max_memory={}: must be a positive number of bytes", b));
    return static_cast<std::uint64_t>(b);
  }
  if (py::isinstance<py::str>(value)) {
    const auto text = value.cast<std::string>();
    if (!text.empty() && (std::isdigit(static_cast<unsigned char>(text.back())) || text.back() == '.'))
      throw py::value_error(fmt::format("max_memory='{}': a size text needs its unit ('{}M' is MiB, '{}G' GiB); "
                                        "an int is bytes",
                                        text, text, text));
    if (auto b = search::parse_memory_size(text)) return *b;
    throw py::value_error(fmt::format(
        "max_memory='{}': expected a positive size such as '512M', '4G' or '1.5G' (a plain number is MiB)", text));
  }
  throw py::type_error(
      fmt::format("max_memory: expected bytes (int) or a size such as '2G', not {}", type_name(value)));
}

std::string type_name(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

std::uint64_t count_arg(const py::object& value, const char* keyword, std::uint64_t fallback) {
  if (value.is_none()) return fallback;
  if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value))
    throw py::type_error(fmt::format("{}: expected a positive int, not {}", keyword, type_name(value)));
  // Python ints are unbounded: compare as Python does before converting.
  if (value.attr("__le__")(0).cast<bool>())
    throw py::value_error(fmt::format("{}={}: must be a positive int", keyword, py::str(value).cast<std::string>()));
  if (value.attr("__gt__")(py::int_(std::numeric_limits<std::uint64_t>::max())).cast<bool>())
    throw py::value_error(fmt::format("{}={}: too large", keyword, py::str(value).cast<std::string>()));
  return value.cast<std::uint64_t>();
}

std::string path_arg(const py::object& value, const char* where) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  const py::module_ os = py::module_::import("os");
  if (py::isinstance(value, os.attr("PathLike"))) {
    const py::object p = os.attr("fspath")(value);
    if (py::isinstance<py::str>(p)) return p.cast<std::string>();
  }
  throw py::type_error(fmt::format("{}: path must be a str or os.PathLike, not {}", where, type_name(value)));
}

bool symmetry_arg(const py::object& value, const char* keyword) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::str>(value)) {
    const auto s = value.cast<std::string>();
    if (s == "on") return true;
    if (s == "off") return false;
    throw py::value_error(fmt::format("{}='{}': expected True/False or 'on'/'off'", keyword, s));
  }
  throw py::type_error(fmt::format("{}: expected True/False or 'on'/'off'", keyword));
}

}  // namespace ltlmp::python

PYBIND11_MODULE(_ltlmp, m) {
  using namespace ltlmp::python;
  m.doc() =
      "ltlmp: robot manipulation planning for co-safe LTL tasks (thesis Ch. 2-5).\n\n"
      "parse and translate formulas, load scenarios, plan guides (task_plan) and\n"
      "plans with motions (plan), validate and view them. docs/python.md.";
  Exceptions& e = exceptions();
  e.error = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("ltlmp.Error",
                                "Base class of ltlmp's errors: bad input, with the CLI's message, and budgets passed.",
                                PyExc_Exception, nullptr));
  auto sub = [&](const char* name, const char* doc) {
    py::tuple bases = py::make_tuple(e.error, py::handle(PyExc_ValueError));
    return py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(name, doc, bases.ptr(), nullptr));
  };
  e.formula_error = sub("ltlmp.FormulaError",
                        "A formula that does not parse, names no proposition of the scenario, or cannot be "
                        "translated. .position: 1-based column of the problem (None when not a syntax error); "
                        ".report: the caret report.");
  e.scenario_error = sub("ltlmp.ScenarioError", "A scenario (file or dict) that cannot be loaded; the message names the key.");
  e.geometry_error = sub("ltlmp.GeometryError",
                         "Geometry that cannot be loaded: robot description, meshes, packages, unreachable poses.");
  e.plan_error = sub("ltlmp.PlanError", "A plan file that cannot be read, or that does not belong to the scenario.");
  {
    py::tuple bases = py::make_tuple(e.error, py::handle(PyExc_RuntimeError));
    e.budget_error = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
        "ltlmp.BudgetError",
        "A computation stopped at its budget (the input is fine): the message names the budget and what to do. "
        ".budget: which ('states', 'memory').",
        bases.ptr(), nullptr));
  }
  m.attr("Error") = e.error;
  m.attr("BudgetError") = e.budget_error;
  m.attr("FormulaError") = e.formula_error;
  m.attr("ScenarioError") = e.scenario_error;
  m.attr("GeometryError") = e.geometry_error;
  m.attr("PlanError") = e.plan_error;
  detail::set_main_thread(py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>());
  bind_ltl(m);
  bind_scenario(m);
  bind_backend(m);
  bind_plan(m);
  bind_robot(m);
}
