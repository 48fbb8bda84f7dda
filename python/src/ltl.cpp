// ltlmp.parse, ltlmp.translate, Formula and Dfa (docs/ltl.md, docs/automata.md).
#include <fmt/core.h>

#include <stdexcept>

#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/automaton/io.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/formula.hpp>
#include <ltlmp/ltl/parse.hpp>

#include "common.hpp"

namespace ltlmp::python {
namespace {

struct PyFormula {
  ltl::Formula formula;
  std::string text;  // as given
};

PyFormula parse_or_raise(const std::string& text) {
  auto r = ltl::parse(text);
  if (!r) {
    py::dict attrs;
    attrs["position"] = r.diagnostics.empty() ? py::object(py::none()) : py::object(py::int_(r.diagnostics[0].column));
    attrs["report"] = r.error_report();
    attrs["formula"] = text;
    raise(exceptions().formula_error, fmt::format("formula '{}': {}", text, r.error_line()), attrs);
  }
  return {*r.formula, text};
}

// A formula argument: text (parsed) or a Formula; TypeError naming `where` otherwise.
PyFormula formula_arg(const py::object& formula, const char* where) {
  if (py::isinstance<PyFormula>(formula)) return formula.cast<PyFormula>();
  if (py::isinstance<py::str>(formula)) return parse_or_raise(formula.cast<std::string>());
  throw py::type_error(fmt::format("{}: formula must be a str or an ltlmp.Formula, not {}", where, type_name(formula)));
}

// Letters as the names of the propositions that hold.
automaton::Letter letter_of(const automaton::Dfa& dfa, const py::iterable& letters) {
  automaton::Letter l = 0;
  for (auto item : letters) {
    const auto name = py::cast<std::string>(item);
    const auto i = dfa.ap_index(name);
    if (!i) {
      std::string aps;
      for (const auto& a : dfa.aps()) aps += (aps.empty() ? "" : ", ") + a;
      throw py::value_error(fmt::format("'{}' is not a proposition of this DFA (it reads: {})", name,
                                        aps.empty() ? "none" : aps));
    }
    l |= automaton::Letter{1} << *i;
  }
  return l;
}

void check_state(const automaton::Dfa& dfa, automaton::State q) {
  if (q >= dfa.num_states())
    throw py::index_error(fmt::format("DFA state {} out of range (the DFA has {} states)", q, dfa.num_states()));
}

// A guide's propositions as a dict {name: True/False} of the cube's cared bits.
py::dict cube_dict(const automaton::Dfa& dfa, const automaton::Cube& c) {
  py::dict d;
  for (std::size_t i = 0; i < dfa.aps().size(); ++i)
    if ((c.care >> i) & 1U) d[py::str(dfa.aps()[i])] = bool((c.value >> i) & 1U);
  return d;
}

// DOT text drawn as SVG by graphviz's `dot` (Python's subprocess: the
// PATH the interpreter sees); RuntimeError naming the problem otherwise.
std::string dot_to_svg(const std::string& dot, const char* who) {
  using namespace pybind11::literals;
  const py::object exe = py::module_::import("shutil").attr("which")("dot");
  if (exe.is_none())
    throw std::runtime_error(fmt::format(
        "{}: graphviz's `dot` is not on PATH (Debian: apt-get install graphviz; scripts/setup-debian.sh)", who));
  const py::module_ subprocess = py::module_::import("subprocess");
  py::object r;
  try {
    r = subprocess.attr("run")(py::make_tuple(exe, "-Tsvg"), "input"_a = dot, "capture_output"_a = true,
                               "encoding"_a = "utf-8", "timeout"_a = 60);
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_OSError) && !e.matches(subprocess.attr("TimeoutExpired"))) throw;
    throw std::runtime_error(fmt::format("{}: `{} -Tsvg` did not run: {}", who, std::string(py::str(exe)),
                                         std::string(py::str(e.value()))));
  }
  const int rc = r.attr("returncode").cast<int>();
  if (rc != 0)
    throw std::runtime_error(fmt::format("{}: `{} -Tsvg` failed (exit status {}): {}", who, std::string(py::str(exe)),
                                         rc, std::string(py::str(r.attr("stderr").attr("strip")()))));
  return r.attr("stdout").cast<std::string>();
}

}  // namespace

void bind_ltl(py::module_& m) {
  py::class_<PyFormula>(m, "Formula", "A parsed LTL formula (docs/ltl.md). str() gives Spot-style text that parses back.")
      .def_property_readonly("text", [](const PyFormula& f) { return f.text; }, "the text it was parsed from")
      .def_property_readonly(
          "propositions",
          [](const PyFormula& f) {
            std::vector<std::string> out;
            for (const auto& a : f.formula.aps()) out.push_back(a.ap_name());
            return out;
          },
          "atomic propositions, in order of first appearance")
      .def_property_readonly("is_cosafe", [](const PyFormula& f) { return f.formula.is_syntactic_cosafe(); },
                             "syntactically co-safe (translate(semantics='cosafe') accepts it)")
      .def_property_readonly("size", [](const PyFormula& f) { return f.formula.size(); }, "number of distinct sub-formulas")
      .def("__str__", [](const PyFormula& f) { return f.formula.to_string(); })
      .def("__repr__", [](const PyFormula& f) { return fmt::format("ltlmp.Formula('{}')", f.formula.to_string()); })
      .def("__eq__", [](const PyFormula& a, const PyFormula& b) { return a.formula == b.formula; })
      .def("__hash__", [](const PyFormula& f) { return f.formula.id(); });

  m.def("parse", &parse_or_raise, py::arg("text"),
        "parse(text) -> Formula\n\nParses an LTL formula (Spot's syntax, docs/ltl.md). Raises FormulaError with "
        ".position (1-based column) and .report (the caret message) when it does not parse.");

  py::class_<automaton::Dfa, std::shared_ptr<automaton::Dfa>>(
      m, "Dfa", "A deterministic finite automaton of a task (docs/automata.md); states are ints.")
      .def_property_readonly("num_states", &automaton::Dfa::num_states,
                             "states (for a lazy DFA: those built so far)")
      .def_property_readonly("initial", &automaton::Dfa::initial)
      .def_property_readonly("propositions", &automaton::Dfa::aps, "the propositions letters are made of")
      .def_property_readonly("lazy", &automaton::Dfa::on_the_fly, "built on the fly (automaton='lazy')")
      .def_property_readonly("num_edges", &automaton::Dfa::num_edges)
      .def(
          "accepting",
          [](const automaton::Dfa& d, automaton::State q) {
            check_state(d, q);
            return d.accepting(q);
          },
          py::arg("q"))
      .def(
          "is_sink",
          [](const automaton::Dfa& d, automaton::State q) {
            check_state(d, q);
            return d.is_sink(q);
          },
          py::arg("q"), "a rejecting state no letter leaves")
      .def(
          "step",
          [](const automaton::Dfa& d, automaton::State q, const py::iterable& letters) {
            check_state(d, q);
            return d.step(q, letter_of(d, letters));
          },
          py::arg("q"), py::arg("letters"),
          "step(q, letters) -> int\n\nThe successor of state q on the letter in which exactly the propositions "
          "named in `letters` (a set or any iterable of names) hold.")
      .def(
          "edges",
          [](const automaton::Dfa& d) {
            py::list out;
            for (automaton::State q = 0; q < d.num_states(); ++q)
              for (const auto& e : d.edges(q)) out.append(py::make_tuple(q, cube_dict(d, e.cube), e.target));
            return out;
          },
          "edges() -> list of (q, guard, q2)\n\nEvery edge; guard is a dict {proposition: value} of the "
          "propositions the edge cares about ({} is true).")
      .def(
          "to_hoa", [](const automaton::Dfa& d, const std::string& name) { return automaton::to_hoa(d, name); },
          py::arg("name") = "", "HOA v1 text (contracts §3), as `ltlmp translate --format hoa` prints it")
      .def(
          "to_dot", [](const automaton::Dfa& d, const std::string& name) { return automaton::to_dot(d, name); },
          py::arg("name") = "", "Graphviz DOT text")
      .def(
          "_repr_svg_", [](const automaton::Dfa& d) { return dot_to_svg(automaton::to_dot(d, ""), "Dfa._repr_svg_"); },
          "the DFA drawn as SVG by graphviz (`dot -Tsvg` of to_dot()): how a notebook shows it. RuntimeError when "
          "`dot` is not on PATH or fails")
      .def("__repr__", [](const automaton::Dfa& d) {
        return fmt::format("<ltlmp.Dfa {} states, {} accepting, {} propositions{}>", d.num_states(),
                           d.num_accepting(), d.aps().size(), d.on_the_fly() ? ", lazy" : "");
      });

  m.def(
      "translate",
      [](const py::object& formula, const std::string& semantics, const std::string& automaton,
         const py::object& max_states, const py::object& max_memory) {
        const PyFormula f = formula_arg(formula, "translate");
        const auto sem = semantics_arg(semantics);
        const auto tier = tier_arg(automaton);
        automaton::TranslateBudget budget;
        budget.max_states = static_cast<std::size_t>(count_arg(max_states, "max_states", budget.max_states));
        if (!max_memory.is_none()) budget.max_memory = static_cast<std::size_t>(memory_arg(max_memory));
        automaton::TranslateResult t;
        {
          py::gil_scoped_release release;
          t = automaton::translate(f.formula, sem, tier, budget);
        }
        if (!t && !t.budget.empty()) {
          py::dict attrs;
          attrs["budget"] = t.budget;
          raise(exceptions().budget_error,
                fmt::format("formula '{}': {} (max_states={}, max_memory={})", f.text, t.error, budget.max_states,
                            budget.max_memory),
                attrs);
        }
        if (!t) {
          py::dict attrs;
          attrs["position"] = py::none();
          attrs["report"] = t.error;
          attrs["formula"] = f.text;
          raise(exceptions().formula_error, fmt::format("formula '{}': {}", f.text, t.error), attrs);
        }
        return std::make_shared<automaton::Dfa>(std::move(*t.dfa));
      },
      py::arg("formula"), py::arg("semantics") = "cosafe", py::arg("automaton") = "explicit",
      py::arg("max_states") = py::none(), py::arg("max_memory") = py::none(),
      "translate(formula, semantics='cosafe', automaton='explicit', max_states=None, max_memory=None) -> Dfa\n\n"
      "The formula (text or Formula) as a DFA: the minimal one ('explicit'), built on the fly ('lazy'), or chosen "
      "by size ('auto'). semantics 'cosafe' (good prefixes) or 'ltlf' (finite traces). The explicit automaton's "
      "budget: max_states states before minimisation (default 1048576) and max_memory (bytes as an int, or a "
      "size such as '512M'; default 1 GiB). Raises FormulaError, BudgetError past the budget (automaton='auto' "
      "builds a large automaton on the fly).");
}

}  // namespace ltlmp::python
