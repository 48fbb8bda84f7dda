"""ltlmp: robot manipulation planning for co-safe LTL tasks.

    import ltlmp
    s = ltlmp.Scenario.load("data/scenarios/pr2_1.yaml")
    p = ltlmp.task_plan(s, task="phi1", search="astar")
    print(p.status, p.cost, p.optimal, p.guide)

The compiled core is ltlmp._ltlmp; everything is re-exported here.
docs/python.md has the whole API.
"""
from ._ltlmp import (  # noqa: F401
    BudgetError,
    Dfa,
    Error,
    Formula,
    FormulaError,
    GeometryError,
    Motion,
    MotionBackend,
    MotionQuery,
    Node,
    Plan,
    PlanError,
    Robot,
    Scenario,
    ScenarioError,
    Step,
    ValidationReport,
    parse,
    plan,
    task_plan,
    translate,
    validate,
    view,
)

__version__ = "0.1.0"

__all__ = [
    "BudgetError", "Dfa", "Error", "Formula", "FormulaError", "GeometryError", "Motion", "MotionBackend", "MotionQuery",
    "Node", "Plan", "PlanError", "Robot", "Scenario", "ScenarioError", "Step", "ValidationReport",
    "parse", "plan", "task_plan", "translate", "validate", "view",
]
