"""Overhead of the Python module over the C++ call it wraps.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python/overhead.py [BUILD_DIR]

For each instance, the time of one ltlmp.task_plan call (the median of
repeated calls, after warm-up) against google-benchmark's time of the same
planner::task_plan call in C++ (bench/planner/bench_task_plan_call), and of
reaching numpy: plan.motions[i].path for a plan with motions, a view of the
plan's own buffer (no copy per waypoint, no Python object per waypoint).
"""
import json
import os
import pathlib
import statistics
import subprocess
import sys
import time

import ltlmp

ROOT = pathlib.Path(__file__).resolve().parents[2]
INSTANCES = [  # (benchmark name, scenario, task, search)
    ("pr2_2_k4_phi3_astar", "pr2_2_k4.yaml", "phi3", "astar"),
    ("pr2_2_k8_phi3_astar", "pr2_2_k8.yaml", "phi3", "astar"),
    ("baxter_phi4_dijkstra", "baxter.yaml", "phi4", "dijkstra"),
]


def python_time(scenario, task, search, seconds=2.0):
    for _ in range(20):
        ltlmp.task_plan(scenario, task=task, search=search)
    times = []
    end = time.perf_counter() + seconds
    while time.perf_counter() < end or len(times) < 50:
        t = time.perf_counter()
        ltlmp.task_plan(scenario, task=task, search=search)
        times.append(time.perf_counter() - t)
    return statistics.median(times), len(times)


def cpp_times(build):
    exe = pathlib.Path(build) / "bench" / "planner" / "bench_task_plan_call"
    out = subprocess.run([str(exe), "--benchmark_format=json", "--benchmark_repetitions=5",
                          "--benchmark_report_aggregates_only=true"], check=True, capture_output=True, text=True)
    rows = json.loads(out.stdout)["benchmarks"]
    return {r["run_name"].split("/")[1]: r["real_time"] * 1e-6 for r in rows if r["aggregate_name"] == "median"}


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "build" / "release")
    cpp = cpp_times(build)
    print("| instance | C++ task_plan | ltlmp.task_plan | overhead |")
    print("|---|---|---|---|")
    for name, file, task, search in INSTANCES:
        s = ltlmp.Scenario.load(ROOT / "data" / "scenarios" / file)
        py, n = python_time(s, task, search)
        c = cpp[name]
        print(f"| {name} | {c * 1e6:.1f} us | {py * 1e6:.1f} us (median of {n}) | {100 * (py - c) / c:+.1f} % "
              f"({(py - c) * 1e6:+.1f} us) |")
    s = ltlmp.Scenario.load(ROOT / "data" / "scenarios" / "pr2_1.yaml")
    p = ltlmp.plan(s, task="phi1", seed=1)
    waypoints = sum(m.path.shape[0] for m in p.motions)
    t = time.perf_counter()
    for _ in range(1000):
        for m in p.motions:
            m.path
    per = (time.perf_counter() - t) / 1000
    base = all(m.path.base is not None and not m.path.flags.owndata for m in p.motions)
    print(f"plan.motions[i].path for all {len(p.motions)} motions ({waypoints} waypoints): {per * 1e6:.1f} us, "
          f"{'views (no copy)' if base else 'copies'}")


if __name__ == "__main__":
    main()
