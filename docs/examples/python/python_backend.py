"""A motion planner written in Python, in ltlmp's synergistic loop.

    PYTHONPATH=build/release/python /usr/bin/python3 docs/examples/python/python_backend.py

ViaPointPlanner tries the straight joint-space line from the segment's start
to each goal, then lines through random collision-free via points, until the
query's time is up. It knows nothing but what MotionQuery offers (limits,
is_valid, motion_valid): any planner (a learned one, a wrapper of another
library) plugs in the same way. ltlmp.validate then checks the plan with
exact meshes, independently of the backend.
"""
import os
import sys
import time

import numpy as np

import ltlmp


class ViaPointPlanner(ltlmp.MotionBackend):
    name = "via-point"

    def __init__(self, seed=0):
        super().__init__()  # required: the C++ part of the backend
        self.rng = np.random.default_rng(seed)
        self.queries = 0

    def plan(self, query, time_limit):
        self.queries += 1
        deadline = time.monotonic() + time_limit
        start, goals = query.start, query.goals
        for g in goals:
            if query.motion_valid(start, g):
                return np.vstack([start, g])
        while time.monotonic() < deadline and not query.cancelled:
            via = self.rng.uniform(query.lower, query.upper)
            if not query.is_valid(via) or not query.motion_valid(start, via):
                continue
            for g in goals:
                if query.motion_valid(via, g):
                    return np.vstack([start, via, g])
        return None  # no path in time: the loop raises this segment's weight


def main():
    root = os.environ.get("LTLMP_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..", ".."))
    scenario = ltlmp.Scenario.load(os.path.join(root, "data", "scenarios", "pr2_1.yaml"))
    backend = ViaPointPlanner(seed=1)
    plan = ltlmp.plan(scenario, task="phi1", backend=backend, time_limit=60, query_time=2.0)
    print(f"{plan.status}: cost {plan.cost}, {len(plan.motions)} motions, {backend.queries} queries to {backend.name}")
    if not plan:
        return 1
    for m in plan.motions:
        print(f"  steps {m.first_step}..{m.last_step}: {m.path.shape[0]} waypoints x {m.path.shape[1]} joints")
    report = ltlmp.validate(scenario, plan)
    print("valid" if report else "invalid: " + "; ".join(report.problems))
    return 0 if report else 1


if __name__ == "__main__":
    sys.exit(main())
