"""parse, translate and Dfa, checked against a direct evaluation of the formulas."""
import itertools

import pytest

import ltlmp


def test_parse_gives_text_and_propositions():
    f = ltlmp.parse("F(can@trash & X(snack@cus1))")
    assert f.propositions == ["can@trash", "snack@cus1"]
    assert ltlmp.parse(str(f)) == f
    assert f.is_cosafe
    assert not ltlmp.parse("G a").is_cosafe


@pytest.mark.parametrize("text,column", [("F(a &", 6), ("F a)", 4), ("a U", 4), ("F(a @@ b)", None)])
def test_bad_formula_raises_formula_error_with_position(text, column):
    with pytest.raises(ltlmp.FormulaError) as e:
        ltlmp.parse(text)
    assert isinstance(e.value, ValueError) and isinstance(e.value, ltlmp.Error)
    assert e.value.position is not None
    if column is not None:
        assert e.value.position == column
    assert "^" in e.value.report  # the caret line
    assert f"column {e.value.position}" in str(e.value)


def test_translate_refuses_non_cosafe_formula():
    with pytest.raises(ltlmp.FormulaError, match="co-safe"):
        ltlmp.translate("G a")
    assert ltlmp.translate("G a", semantics="ltlf").num_states >= 1


def holds_sequence(word):
    """F(a & F b) on a finite word: an a, then (at or after it) a b."""
    for i, letter in enumerate(word):
        if "a" in letter:
            return any("b" in later for later in word[i:])
    return False


@pytest.mark.parametrize("automaton", ["explicit", "lazy", "auto"])
def test_dfa_agrees_with_direct_evaluation(automaton):
    dfa = ltlmp.translate("F(a & F b)", automaton=automaton)
    letters = [set(), {"a"}, {"b"}, {"a", "b"}]
    for n in range(0, 5):
        for word in itertools.product(letters, repeat=n):
            q = dfa.initial
            for letter in word:
                q = dfa.step(q, letter)
            assert dfa.accepting(q) == holds_sequence(word), word


def test_dfa_edges_hoa_and_dot():
    dfa = ltlmp.translate("F a & F b")
    assert dfa.num_states == 4 and dfa.propositions == ["a", "b"]
    edges = dfa.edges()
    assert len(edges) == dfa.num_edges
    for q, guard, q2 in edges:
        assert 0 <= q < dfa.num_states and 0 <= q2 < dfa.num_states
        assert set(guard) <= {"a", "b"}
        letter = {p for p, v in guard.items() if v}
        assert dfa.step(q, letter) == q2
    hoa = dfa.to_hoa()
    assert hoa.startswith("HOA: v1") and "States: 4" in hoa
    assert dfa.to_dot().lstrip().startswith("digraph")


def test_dfa_step_rejects_unknown_proposition_and_state():
    dfa = ltlmp.translate("F a")
    with pytest.raises(ValueError, match="'zzz' is not a proposition"):
        dfa.step(dfa.initial, {"zzz"})
    with pytest.raises(IndexError):
        dfa.accepting(dfa.num_states)


def test_unknown_option_values_are_errors():
    with pytest.raises(ValueError, match="semantics='nope'"):
        ltlmp.translate("F a", semantics="nope")
    with pytest.raises(ValueError, match="automaton='nope'"):
        ltlmp.translate("F a", automaton="nope")


def test_dfa_repr_svg_draws_it_with_graphviz():
    d = ltlmp.translate("F(a & F b)")
    svg = d._repr_svg_()
    assert isinstance(svg, str) and "<svg" in svg and svg.rstrip().endswith("</svg>")
    # Every state is drawn (dot's node titles are the DOT node names).
    assert all(f"<title>{q}</title>" in svg for q in range(d.num_states))


def test_dfa_repr_svg_without_dot_says_so(monkeypatch, tmp_path):
    monkeypatch.setenv("PATH", str(tmp_path))  # nothing there: no dot
    with pytest.raises(RuntimeError, match="graphviz's `dot` is not on PATH"):
        ltlmp.translate("F a")._repr_svg_()
    # A `dot` that fails: its exit status and message.
    fake = tmp_path / "dot"
    fake.write_text("#!/bin/sh\necho 'dot: broken here' >&2\nexit 3\n")
    fake.chmod(0o755)
    with pytest.raises(RuntimeError, match=r"-Tsvg` failed \(exit status 3\): dot: broken here"):
        ltlmp.translate("F a")._repr_svg_()


def test_translate_budget_raises_budget_error_naming_it():
    many = " & ".join(f"F(p{i})" for i in range(40))
    with pytest.raises(ltlmp.BudgetError, match="memory budget of 64 MiB") as e:
        ltlmp.translate(many, max_memory="64M")
    assert e.value.budget == "memory"
    assert isinstance(e.value, ltlmp.Error) and isinstance(e.value, RuntimeError)
    # 5 states before minimisation (the formula, then one per subset seen), 4 after.
    with pytest.raises(ltlmp.BudgetError, match="budget of 4 states") as e:
        ltlmp.translate("F a & F b", max_states=4)
    assert e.value.budget == "states"
    assert ltlmp.translate("F a & F b", max_states=5).num_states == 4
    assert ltlmp.translate(many, automaton="auto", max_memory=64 << 20).lazy


def test_translate_wrong_types_are_type_errors_naming_the_argument():
    with pytest.raises(TypeError, match=r"^translate: formula must be a str or an ltlmp.Formula, not int$"):
        ltlmp.translate(42)
    with pytest.raises(ValueError, match=r"^max_states=0: must be a positive int$"):
        ltlmp.translate("F a", max_states=0)
    with pytest.raises(TypeError, match=r"^max_states: expected a positive int, not float$"):
        ltlmp.translate("F a", max_states=2.5)
