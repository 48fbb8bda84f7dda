#!/usr/bin/env python3
"""Summarises a sweep's merged records (`ltlmp sweep merge`, docs/benchmarking.md;
bench/sweep/table51.yaml) as the markdown table of docs/results.md ("Table 5.1
end to end"):

    python3 bench/plot/table51_e2e.py docs/data/table51_e2e.jsonl

Per row (scene, task, abstraction, planner): solved and valid runs, and the
median [first quartile, third quartile] of T_task, T_motion, iterations,
motion queries, joint-space path length and end-effector distance over the
solved runs; the thesis' Table 5.1 times where it has them (KPIECE through
MoveIt, averages over 50 runs).
"""
import json
import statistics
import sys

THESIS = {  # (scene, task): (T_task s, T_motion s)
    ("Baxter", "phi4"): ("0.94", "0.7"),
    ("PR2-1", "phi1"): ("2.76", "12.32"),
    ("PR2-1", "phi2"): ("33.12", "31.15"),
    ("PR2-2 k=2", "phi3"): ("1.56", "–"),
    ("PR2-2 k=3", "phi3"): ("17.06", "–"),
    ("PR2-2 k=4", "phi3"): ("119", "–"),
}


def quartiles(values):
    v = sorted(x for x in values if x is not None)  # task-level runs have no path lengths
    if not v:
        return None
    n = len(v)
    return statistics.median(v), v[n // 4], v[(3 * n) // 4]


def fmt(q, digits):
    if q is None:
        return "–"
    m, a, b = q
    if digits == 0:
        return f"{m:g} [{a:g}, {b:g}]"
    return f"{m:.{digits}f} [{a:.{digits}f}, {b:.{digits}f}]"


def main(path):
    rows, order = {}, []
    with open(path) as f:
        for line in f:
            d = json.loads(line)
            planner = d["planner"]
            if d.get("reuse", "fresh") == "roadmap":
                planner = "roadmap+" + planner
            if d.get("search", "dijkstra") != "dijkstra":  # the thesis' search goes unsaid
                planner = d["search"] + " / " + planner
            key = (d["scene"], d["task"], d["abstraction"], planner)
            if key not in rows:
                rows[key] = []
                order.append(key)
            rows[key].append(d)
    print("| scene | task | abstraction | planner | solved / valid / runs | T_task (s) | T_motion (s) "
          "| iterations | queries | joint path (rad) | tool path (m) | thesis T_task / T_motion (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for key in order:
        runs = rows[key]
        ok = [r for r in runs if r["status"] == "solved"]
        valid = sum(1 for r in ok if r["valid"])
        col = lambda k: quartiles([r[k] for r in ok])
        thesis = THESIS.get(key[:2])
        print(f"| {key[0]} | {key[1].replace('phi', 'φ')} | {key[2]} | {key[3]} | {len(ok)} / {valid} / {len(runs)} "
              f"| {fmt(col('t_task'), 4)} | {fmt(col('t_motion'), 3)} | {fmt(col('iterations'), 0)} "
              f"| {fmt(col('queries'), 0)} | {fmt(col('joint_length'), 1)} | {fmt(col('tool_distance'), 2)} "
              f"| {' / '.join(thesis) if thesis and key[3] == 'KPIECE1' and key[2] == 'manipulation' else ''} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: table51_e2e.py FILE.jsonl")
    main(sys.argv[1])
