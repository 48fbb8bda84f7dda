#!/usr/bin/env python3
"""Draws a sweep's merged records (`ltlmp sweep merge`, docs/benchmarking.md)
as one SVG: a panel per experiment (scene and task), a box per configuration
(abstraction / search / motion planner) of the runs' times, the solved and
valid counts under each box.

    python3 bench/plot/sweep.py MERGED.jsonl OUT.svg [--field wall|t_motion|t_task|iterations|queries]

Debian's /usr/bin/python3 with python3-matplotlib (scripts/setup-debian.sh).
"""
import argparse
import json
import math

import matplotlib

matplotlib.use("svg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {"wall": "wall time of the run (s)", "t_motion": "T_motion (s)", "t_task": "T_task (s)",
          "iterations": "iterations", "queries": "motion queries"}


def config(r):
    planner = r["planner"] if r.get("reuse") != "roadmap" else "roadmap+" + r["planner"]
    return f'{r["abstraction"]}/{r["search"]}/{planner}'


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("records")
    ap.add_argument("out")
    ap.add_argument("--field", default="wall", choices=sorted(LABELS))
    a = ap.parse_args()
    exps, order = {}, []
    with open(a.records) as f:
        for line in f:
            r = json.loads(line)
            key = (r["scene"], r["task"], r["query_time"], r["time_limit"])
            if key not in exps:
                exps[key] = {}
                order.append(key)
            exps[key].setdefault(config(r), []).append(r)
    if not order:
        raise SystemExit(f"sweep.py: {a.records}: no records")
    cols = min(3, len(order))
    rows = math.ceil(len(order) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 3.6 * rows), squeeze=False)
    for ax, key in zip([x for row in axes for x in row], order):
        configs = exps[key]
        names = list(configs)
        data = [[r[a.field] for r in configs[n] if r["status"] == "solved"] or [float("nan")] for n in names]
        ax.boxplot(data, vert=True, showfliers=True, widths=0.6)
        ax.set_xticks(range(1, len(names) + 1))
        ax.set_xticklabels([n.replace("/", "\n") for n in names], fontsize=7)
        positive = [v for d in data for v in d if v == v and v > 0]
        if positive and max(positive) / min(positive) > 50:
            ax.set_yscale("log")
        for i, n in enumerate(names, start=1):
            runs = configs[n]
            ok = sum(r["status"] == "solved" for r in runs)
            valid = sum(bool(r["valid"]) for r in runs)
            ax.annotate(f"{ok}/{valid}/{len(runs)}", (i, 0), xycoords=("data", "axes fraction"),
                        xytext=(0, 2), textcoords="offset points", ha="center", fontsize=6, color="gray")
        scene, task, q, t = key
        ax.set_title(f"{scene} {task} (q={q:g} s, t={t:g} s)", fontsize=9)
        ax.set_ylabel(LABELS[a.field], fontsize=8)
        ax.grid(axis="y", color="#dddddd")
    for ax in [x for row in axes for x in row][len(order):]:
        ax.axis("off")
    fig.suptitle(f"{order and next(iter(next(iter(exps.values())).values()))[0]['sweep']}: "
                 f"{LABELS[a.field]} over the solved runs (solved / valid / runs under each box)", fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out)


if __name__ == "__main__":
    main()
