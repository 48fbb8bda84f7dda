"""task_plan, plan, validate, view and the Plan they return."""
import json
import signal
import threading
import time

import numpy as np
import pytest

import ltlmp

STRATEGIES = ["auto", "dijkstra", "astar", "wastar", "greedy", "anytime", "bgl-dijkstra", "bgl-astar"]
OPTIMAL = {"auto", "dijkstra", "astar", "anytime", "bgl-dijkstra", "bgl-astar"}


@pytest.fixture(scope="module")
def pr2_2(scenarios):
    return ltlmp.Scenario.load(scenarios / "pr2_2_k4.yaml")


@pytest.fixture(scope="module")
def pr2_1(scenarios):
    return ltlmp.Scenario.load(scenarios / "pr2_1.yaml")


def final_objects(plan):
    return plan.steps[-1].objects


@pytest.mark.parametrize("search", STRATEGIES)
def test_every_strategy_plans_phi3(pr2_2, search):
    p = ltlmp.task_plan(pr2_2, task="phi3", search=search)
    assert p.status == "solved" and p and p.solved
    assert p.search == search
    assert p.optimal == (search in OPTIMAL)
    if search in OPTIMAL:
        assert p.cost == 13
    report = ltlmp.validate(pr2_2, p)
    assert report.valid, report.problems
    assert not report.motions_checked


def test_relevance_leaves_out_unnamed_objects_with_the_same_optimum(scenarios):
    s = ltlmp.Scenario.load(scenarios / "generated" / "scale_n10_m20.yaml")
    on = ltlmp.task_plan(s, task="deliver", search="astar")
    off = ltlmp.task_plan(s, task="deliver", search="astar", relevance="off")
    assert on.optimal and off.optimal and on.cost == off.cost
    assert on.stats["left_out_objects"] > 0 and "left_out_objects" not in off.stats
    assert len(on.steps[0].objects) == len(off.steps[0].objects)
    assert ltlmp.validate(s, on).valid
    with pytest.raises(ValueError, match="relevance='maybe'"):
        ltlmp.task_plan(s, task="deliver", relevance="maybe")


@pytest.mark.parametrize("abstraction", ["manipulation", "naive"])
def test_abstractions_agree_on_cost(scenarios, abstraction):
    s = ltlmp.Scenario.load(scenarios / "baxter.yaml")
    p = ltlmp.task_plan(s, task="phi4", abstraction=abstraction, product_size=True)
    assert p.abstraction == abstraction and p.cost == 15
    assert p.stats["reachable_product_nodes"] == {"manipulation": 19370, "naive": 8941}[abstraction]


def test_plan_json_round_trip_and_cli_agree(pr2_2, tmp_path):
    p = ltlmp.task_plan(pr2_2, formula="F(snack@cus1) & F(snack@cus2)", search="astar")
    j = json.loads(p.to_json())
    assert j["status"] == "solved" and j["cost"] == p.cost and len(j["steps"]) == len(p.steps)
    assert j["stats"]["optimal"] is True and j["search"] == "astar"
    q = ltlmp.Plan.from_json(p.to_json())
    assert [s.objects for s in q.steps] == [s.objects for s in p.steps]
    path = tmp_path / "plan.json"
    p.save(path)
    assert ltlmp.Plan.load(path).to_json() == p.to_json()
    assert sorted(tmp_path.iterdir()) == [path]  # no temporary file left behind
    assert p.to_dot().lstrip().startswith("digraph")
    assert "snack" in " ".join(p.guide)


def test_stats_and_budgets(pr2_2):
    p = ltlmp.task_plan(pr2_2, task="phi2", max_nodes=50, symmetry="off")
    assert p.status == "stopped" and p.cost is None and not p
    assert "--max-nodes" in p.stats["stopped_at"]
    p = ltlmp.task_plan(pr2_2, task="phi3", max_memory="64M", time_limit=30)
    assert p.status == "solved" and p.stats["peak_bytes"] > 0


def test_infeasible_task(pr2_2):
    p = ltlmp.task_plan(pr2_2, formula="F(snack@cus1 & snack@cus2)")
    assert p.status == "infeasible" and p.cost is None and p.steps == []
    p = ltlmp.task_plan(pr2_2, formula="F(tipjar@cus2) & F(snack@cus1 & snack@cus2) & F(drink1@cus3)")
    assert p.explanation["conjuncts"] == ["F(snack@cus1 & snack@cus2)"] and p.explanation["minimal"]
    assert ltlmp.task_plan(pr2_2, task="phi3").explanation is None


def test_infeasible_with_motions_says_why(scenarios):
    s = ltlmp.Scenario.load(scenarios / "blocker_fixed.yaml")
    p = ltlmp.plan(s, task="serve", seed=1)
    assert p.status == "infeasible" and p.stats["iterations"] <= 3
    assert "PLACE of snack at T is impossible while bottle rests at F" in p.explanation["facts"][0]


def test_spheres_plan_a_point_cloud_scene_valid_under_fcl(scenarios):
    # collision="spheres" (docs/spheres.md) on panda_scan.yaml, whose table
    # and clutter are point clouds (docs/point-clouds.md): validate checks
    # with FCL's octree and the exact meshes.
    s = ltlmp.Scenario.load(scenarios / "panda_scan.yaml")
    p = ltlmp.plan(s, task="deliver", collision="spheres", seed=1)
    assert p.status == "solved"
    assert ltlmp.validate(s, p).valid
    with pytest.raises(ValueError, match="collision='balls'.*'spheres'"):
        ltlmp.plan(s, task="deliver", collision="balls")


def test_plan_takes_back_a_left_out_object_in_the_way(scenarios):
    # blocker.yaml: no atom names the bottle or F, so the guide searches
    # leave it out; the motion to T finds it in the way (docs/planner.md).
    s = ltlmp.Scenario.load(scenarios / "blocker.yaml")
    p = ltlmp.plan(s, task="serve", seed=1)
    assert p.status == "solved" and p.stats["readded_objects"] == ["bottle"]
    off = ltlmp.plan(s, task="serve", seed=1, relevance=False)
    assert off.status == "solved" and "readded_objects" not in off.stats and off.cost == p.cost
    with pytest.raises(ValueError, match="relevance='maybe'"):
        ltlmp.plan(s, task="serve", relevance="maybe")


def test_argument_errors(pr2_2):
    with pytest.raises(ValueError, match="search='nope'"):
        ltlmp.task_plan(pr2_2, task="phi3", search="nope")
    with pytest.raises(ValueError, match="abstraction="):
        ltlmp.task_plan(pr2_2, task="phi3", abstraction="other")
    with pytest.raises(TypeError, match="not both"):
        ltlmp.task_plan(pr2_2, task="phi3", formula="F(snack@cus1)")
    with pytest.raises(TypeError, match="give task"):
        ltlmp.task_plan(pr2_2)
    with pytest.raises(ltlmp.ScenarioError, match="task='nope'.*phi3"):
        ltlmp.task_plan(pr2_2, task="nope")
    with pytest.raises(ltlmp.FormulaError) as e:
        ltlmp.task_plan(pr2_2, formula="F(snack@")
    assert e.value.position is not None
    with pytest.raises(ltlmp.FormulaError, match="nowhere"):
        ltlmp.task_plan(pr2_2, formula="F(snack@nowhere)")
    with pytest.raises(ValueError, match="max_memory='lots'"):
        ltlmp.task_plan(pr2_2, task="phi3", max_memory="lots")
    # One convention for sizes: an int is bytes, a text carries its unit.
    with pytest.raises(ValueError, match=r"max_memory='100': a size text needs its unit"):
        ltlmp.task_plan(pr2_2, task="phi3", max_memory="100")
    with pytest.raises(TypeError, match="max_memory: expected bytes .* not list"):
        ltlmp.task_plan(pr2_2, task="phi3", max_memory=[100])
    # Wrong values and types name the argument (not pybind's whole signature).
    with pytest.raises(ValueError, match=r"^max_nodes=-1: must be a positive int$"):
        ltlmp.task_plan(pr2_2, task="phi3", max_nodes=-1)
    with pytest.raises(TypeError, match=r"^max_nodes: expected a positive int, not str$"):
        ltlmp.task_plan(pr2_2, task="phi3", max_nodes="50")
    with pytest.raises(TypeError, match=r"^Scenario.load: path must be a str or os.PathLike, not int$"):
        ltlmp.Scenario.load(42)
    with pytest.raises(ValueError, match="weight="):
        ltlmp.task_plan(pr2_2, task="phi3", search="wastar", weight=0.5)
    with pytest.raises(ValueError, match="heuristic= is used by"):
        ltlmp.task_plan(pr2_2, task="phi3", heuristic=lambda n: 0.0)


def test_python_heuristic_in_astar(pr2_2):
    calls = []

    def zero(node):
        calls.append(node.dfa_state)
        assert set(node.objects) == set(pr2_2.objects)
        return 0.0

    p = ltlmp.task_plan(pr2_2, task="phi3", search="astar", heuristic=zero, admissible=True)
    assert p.cost == 13 and p.optimal and calls
    p = ltlmp.task_plan(pr2_2, task="phi3", search="astar", heuristic=zero)
    assert p.cost == 13 and not p.optimal  # not vouched for
    p = ltlmp.task_plan(pr2_2, task="phi3", search="greedy", heuristic=lambda n: 0.0 if n.holding else 1.0)
    assert p.status == "solved"


def test_python_heuristic_errors_propagate(pr2_2):
    def boom(node):
        raise RuntimeError("heuristic bug")

    with pytest.raises(RuntimeError, match="heuristic bug"):
        ltlmp.task_plan(pr2_2, task="phi3", search="astar", heuristic=boom)
    with pytest.raises(ValueError, match="heuristic returned -1"):
        ltlmp.task_plan(pr2_2, task="phi3", search="astar", heuristic=lambda n: -1.0)
    assert ltlmp.task_plan(pr2_2, task="phi3", search="astar").cost == 13  # nothing left broken


def big_scene(scenarios):
    return ltlmp.Scenario.load(scenarios / "generated" / "aisle_n24_m48.yaml")


def test_interrupt_from_a_timer_thread(scenarios):
    s = big_scene(scenarios)
    main = threading.main_thread().ident
    timer = threading.Timer(0.3, lambda: signal.pthread_kill(main, signal.SIGINT))
    timer.start()
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt) as e:
        ltlmp.task_plan(s, task="deliver", search="dijkstra", time_limit=60)
    elapsed = time.monotonic() - t0
    timer.join()
    assert elapsed < 0.3 + 0.2, elapsed
    assert e.value.plan.status == "stopped"
    # the module still works afterwards
    assert ltlmp.task_plan(s, task="deliver", search="greedy").status == "solved"


def test_gil_released_during_search(scenarios):
    s = big_scene(scenarios)
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.005)

    t = threading.Thread(target=tick)
    t.start()
    try:
        ltlmp.task_plan(s, task="deliver", search="dijkstra", time_limit=0.5)
    finally:
        stop.set()
        t.join()
    assert len(ticks) >= 20  # the other thread ran throughout the 0.5 s search


@pytest.fixture(scope="module")
def motion_plan(pr2_1):
    p = ltlmp.plan(pr2_1, task="phi1", seed=3, time_limit=60)
    assert p.status == "solved", p.stats
    return p


def test_plan_with_motions_numpy_paths(motion_plan, pr2_1):
    p = motion_plan
    assert p.motions and p.joints and p.padding is not None
    j = json.loads(p.to_json())
    assert len(j["motions"]) == len(p.motions)
    for m, jm in zip(p.motions, j["motions"]):
        a = m.path
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.ndim == 2
        assert a.shape == (len(jm["path"]), len(p.joints))
        assert np.array_equal(a, np.array(jm["path"]))
        assert not a.flags.writeable
        assert m.path.base is not None  # a view of the plan's buffer, not a copy
        assert (m.first_step, m.last_step) == (jm["first_step"], jm["last_step"])
    assert p.stats["queries"] >= len(p.motions)
    report = ltlmp.validate(pr2_1, p)
    assert report.valid and report.motions_checked, report.problems


def test_validate_finds_problems(motion_plan, pr2_1):
    j = json.loads(motion_plan.to_json())
    j["motions"][0]["path"][-1] = [v + 0.3 for v in j["motions"][0]["path"][-1]]
    report = ltlmp.validate(pr2_1, ltlmp.Plan.from_json(json.dumps(j)))
    assert not report and any("motion 0" in line for line in report.problems)
    with pytest.raises(ltlmp.PlanError, match="steps"):
        ltlmp.Plan.from_json('{"status": "solved", "formula": "F a", "semantics": "cosafe", '
                             '"abstraction": "manipulation", "cost": 0, "steps": 3}')


def test_view_and_repr_html(motion_plan, pr2_1, pr2_2):
    page = ltlmp.view(pr2_1, motion_plan)
    assert page.startswith("<!DOCTYPE html>") or page.lstrip().lower().startswith("<!doctype html")
    assert "three" in page.lower()
    html = motion_plan._repr_html_()
    assert html.startswith("<iframe") and "srcdoc=" in html
    schematic = ltlmp.view(pr2_2, ltlmp.task_plan(pr2_2, task="phi3"), title="phi3")
    assert "phi3" in schematic
    with pytest.raises(ltlmp.PlanError):
        ltlmp.view(pr2_2, motion_plan)  # another scenario's plan


def test_plan_errors(pr2_1, pr2_2):
    with pytest.raises(ltlmp.GeometryError, match="no `geometry:` key"):
        ltlmp.plan(ltlmp.Scenario.from_dict({"name": "x", "locations": [{"name": "A"}], "objects": []}),
                   formula="true")
    with pytest.raises(ValueError, match="planner='NoSuchPlanner'"):
        ltlmp.plan(pr2_1, task="phi1", planner="NoSuchPlanner")
    with pytest.raises(ValueError, match="time_limit="):
        ltlmp.plan(pr2_1, task="phi1", time_limit=0)
    with pytest.raises(TypeError, match="MotionBackend"):
        ltlmp.plan(pr2_1, task="phi1", backend=object())


class StraightLines(ltlmp.MotionBackend):
    """Straight lines to a goal, or through one random via point."""

    def __init__(self):
        super().__init__()
        self.rng = np.random.default_rng(7)
        self.calls = 0

    def plan(self, query, time_limit):
        self.calls += 1
        deadline = time.monotonic() + time_limit
        for g in query.goals:
            if query.motion_valid(query.start, g):
                return np.vstack([query.start, g])
        while time.monotonic() < deadline and not query.cancelled:
            via = self.rng.uniform(query.lower, query.upper)
            if query.is_valid(via) and query.motion_valid(query.start, via):
                for g in query.goals:
                    if query.motion_valid(via, g):
                        return [query.start, via, g]
        return None


def test_python_backend_in_the_loop(pr2_1):
    backend = StraightLines()
    p = ltlmp.plan(pr2_1, task="phi1", backend=backend, time_limit=60, query_time=2.0)
    assert p.status == "solved" and backend.calls >= len(p.motions) > 0
    report = ltlmp.validate(pr2_1, p)
    assert report.valid, report.problems


def test_python_backend_errors(pr2_1):
    class Raises(ltlmp.MotionBackend):
        def plan(self, query, time_limit):
            raise ZeroDivisionError("backend bug")

    class Garbage(ltlmp.MotionBackend):
        def plan(self, query, time_limit):
            return np.zeros((2, 3))

    class WrongEnd(ltlmp.MotionBackend):
        def plan(self, query, time_limit):
            return np.vstack([query.start, query.start + 0.5])

    class Nothing(ltlmp.MotionBackend):
        def plan(self, query, time_limit):
            return None

    with pytest.raises(ZeroDivisionError, match="backend bug"):
        ltlmp.plan(pr2_1, task="phi1", backend=Raises())
    with pytest.raises(ValueError, match="expected a path"):
        ltlmp.plan(pr2_1, task="phi1", backend=Garbage())
    with pytest.raises(ValueError, match="ends at none of query.goals"):
        ltlmp.plan(pr2_1, task="phi1", backend=WrongEnd())
    p = ltlmp.plan(pr2_1, task="phi1", backend=Nothing(), time_limit=1.0, query_time=0.05)
    assert p.status == "timeout" and not p.motions


def test_interrupt_during_plan_with_python_backend(pr2_1):
    class Slow(ltlmp.MotionBackend):
        def plan(self, query, time_limit):
            deadline = time.monotonic() + time_limit
            while time.monotonic() < deadline and not query.cancelled:
                time.sleep(0.001)
            return None

    main = threading.main_thread().ident
    timer = threading.Timer(0.3, lambda: signal.pthread_kill(main, signal.SIGINT))
    timer.start()
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        ltlmp.plan(pr2_1, task="phi1", backend=Slow(), time_limit=30, query_time=5)
    timer.join()
    assert time.monotonic() - t0 < 0.3 + 0.2 + 1.5  # + loading the world before the first query


def test_two_arms_hand_the_cup_over(scenarios):
    s = ltlmp.Scenario.load(scenarios / "two_arms" / "handoff.yaml")
    p = ltlmp.task_plan(s, task="deliver")
    assert p.abstraction == "multi" and p.cost == 7
    handoff = [st for st in p.steps if st.arm == "right" and st.action == "HOLD" and st.ee == "H"
               and st.arms[0]["action"] == "MOVE"]
    assert handoff and handoff[0].arms[1]["holding"] == "cup"
    assert [a["name"] for a in p.steps[0].arms] == ["left", "right"]
    assert s.arms[0] == {"name": "left", "at": "IL", "reach": ["A", "IL", "H"]}
    assert s.handoff == ["H"]
    assert ltlmp.validate(s, p).valid
    with pytest.raises(ValueError, match="the scene has 2 arms"):
        ltlmp.task_plan(s, task="deliver", abstraction="manipulation")


def test_two_arms_makespan(scenarios):
    s = ltlmp.Scenario.load(scenarios / "two_arms" / "pr2_2_k4.yaml")
    by_sum = ltlmp.task_plan(s, task="deliveries", search="astar")
    fast = ltlmp.task_plan(s, task="deliveries", search="astar", cost="makespan")
    assert fast.optimal and fast.stats["minimised"] == "makespan"
    assert fast.stats["makespan"] == 3 and fast.stats["makespan"] <= by_sum.stats["makespan"]
    assert ltlmp.validate(s, fast).valid
    with pytest.raises(ValueError, match="cost='time'"):
        ltlmp.task_plan(s, task="deliveries", cost="time")


def test_two_arms_plan_motions_with_a_handoff(scenarios):
    s = ltlmp.Scenario.load(scenarios / "two_arms" / "baxter_handoff.yaml")
    p = ltlmp.plan(s, task="deliver", seed=3)
    assert p.status == "solved" and p.abstraction == "multi"
    assert list(p.arm_joints) == ["left", "right"]
    assert [m.arm for m in p.motions] == ["left", "left", "right", "right"]
    for m in p.motions:
        assert m.path.shape[1] == len(p.arm_joints[m.arm]) == 7
    # The receiver's motion ends at the handoff step, as the giver's does.
    assert p.motions[1].last_step == p.motions[2].last_step
    report = ltlmp.validate(s, p)
    assert report.valid, report.problems
    with pytest.raises(ValueError, match="abstraction='manipulation'"):
        ltlmp.plan(s, task="deliver", abstraction="manipulation")


def _untimed(text):
    j = json.loads(text)
    for k in ("task_time_s", "motion_time_s"):
        j["stats"].pop(k, None)
    return j


@pytest.mark.parametrize("file,task", [("baxter.yaml", "phi4"), ("two_arms/baxter_handoff.yaml", "there_and_back")])
def test_plan_gives_the_cli_plan_file(scenarios, tmp_path, file, task):
    """plan() and `ltlmp plan` go through one front door (planner::PlanRequest):
    with the same seed and their defaults, the same plan file."""
    import os
    import pathlib
    import subprocess
    from conftest import ROOT
    exe = os.environ.get("LTLMP_CLI") or str(ROOT / "build" / "release" / "apps" / "ltlmp")
    if not pathlib.Path(exe).exists():
        pytest.skip(f"no ltlmp CLI at {exe} (CTest sets LTLMP_CLI)")
    out = tmp_path / "cli.json"
    run = subprocess.run([exe, "plan", str(scenarios / file), "--task", task, "--seed", "3", "-q", "--json", str(out)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    p = ltlmp.plan(ltlmp.Scenario.load(scenarios / file), task=task, seed=3)
    assert p.status == "solved"
    assert _untimed(p.to_json()) == _untimed(out.read_text())
