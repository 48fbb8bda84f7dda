"""The type stubs and docstrings cover the whole compiled module."""
import ast
import pathlib

import ltlmp
from ltlmp import _ltlmp

STUBS = pathlib.Path(__file__).resolve().parents[1] / "ltlmp" / "__init__.pyi"


def stub_names():
    tree = ast.parse(STUBS.read_text())
    names = {}
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            members = set()
            if isinstance(node, ast.ClassDef):
                members = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
                members |= {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
            names[node.name] = members
    return names


def public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_every_public_name_has_a_stub_and_is_exported():
    stubs = stub_names()
    for name in public(_ltlmp):
        assert name in stubs, f"ltlmp.{name} has no stub in {STUBS.name}"
        assert name in ltlmp.__all__ and getattr(ltlmp, name) is getattr(_ltlmp, name)
        obj = getattr(_ltlmp, name)
        if isinstance(obj, type) and not issubclass(obj, BaseException):
            for member in public(obj):
                assert member in stubs[name], f"ltlmp.{name}.{member} has no stub"


def test_docstrings_and_signatures():
    for name in ["parse", "translate", "task_plan", "plan", "validate", "view"]:
        doc = getattr(ltlmp, name).__doc__
        assert doc and name + "(" in doc, name
    assert "time_limit" in ltlmp.task_plan.__doc__ and "search" in ltlmp.task_plan.__doc__
    for cls in [ltlmp.Scenario, ltlmp.Plan, ltlmp.Dfa, ltlmp.MotionBackend, ltlmp.MotionQuery, ltlmp.Robot]:
        assert cls.__doc__, cls
    for name in ["fk", "ik", "in_collision", "contacts"]:
        assert name + "(" in getattr(ltlmp.Robot, name).__doc__, name
    assert "reach(" in ltlmp.Scenario.reach.__doc__ and "dot" in ltlmp.Dfa._repr_svg_.__doc__
