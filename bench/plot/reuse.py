#!/usr/bin/env python3
"""Summarises the merged records of a sweep with reuse: [fresh, roadmap]
(bench/sweep/reuse.yaml, `ltlmp sweep merge`) as the markdown table of
docs/results.md ("Reuse across queries"):

    python3 bench/plot/reuse.py docs/data/reuse.jsonl

Per (scene, task, abstraction, planner, reuse): solved runs, plans that pass
validate, and the median [first quartile, third quartile] over the solved
runs of T_motion, wall time, motion queries and joint-space path length;
then, per scene, the ratio of the median T_motion (and wall time) of the
roadmap runs to the fresh ones.
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from table51_e2e import fmt, quartiles  # noqa: E402  (the same medians and quartiles)


def main(path):
    rows, order = {}, []
    with open(path) as f:
        for line in f:
            d = json.loads(line)
            key = (d["scene"], d["task"], d["abstraction"], d["planner"], d.get("reuse", "fresh"))
            if key not in rows:
                rows[key] = []
                order.append(key)
            rows[key].append(d)
    print("| scene | task | planner | reuse | solved / valid / runs | T_motion (s) | wall (s) "
          "| queries | joint path (rad) |")
    print("|---|---|---|---|---|---|---|---|---|")
    medians = {}
    for key in order:
        runs = rows[key]
        ok = [r for r in runs if r["status"] == "solved"]
        valid = sum(1 for r in ok if r["valid"])
        col = lambda k: quartiles([r[k] for r in ok])
        medians[key] = (col("t_motion"), col("wall"))
        print(f"| {key[0]} | {key[1].replace('phi', 'φ')} | {key[3]} | {key[4]} | {len(ok)} / {valid} / {len(runs)} "
              f"| {fmt(col('t_motion'), 4)} | {fmt(col('wall'), 4)} | {fmt(col('queries'), 0)} "
              f"| {fmt(col('joint_length'), 1)} |")
    print()
    print("| scene | T_motion roadmap / fresh (medians) | wall roadmap / fresh (medians) |")
    print("|---|---|---|")
    for key in order:
        if key[4] != "fresh":
            continue
        other = key[:4] + ("roadmap",)
        if other not in medians or medians[key][0] is None or medians[other][0] is None:
            continue
        tm = medians[other][0][0] / medians[key][0][0]
        wl = medians[other][1][0] / medians[key][1][0]
        print(f"| {key[0]} | {tm:.2f} | {wl:.2f} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: reuse.py FILE.jsonl")
    main(sys.argv[1])
