#!/usr/bin/env python3
"""SVG plots from google-benchmark JSON output (docs/results.md embeds them).

  python3 bench/plot/plot.py task.json motion.json OUTDIR

task.json: bench_task_planning --benchmark_filter='^(table51|table52|lazy)/'
--benchmark_out=task.json --benchmark_out_format=json; motion.json:
bench_motion --benchmark_filter='Segment' --benchmark_out=... The plots are
drawn by gnuplot (Debian: gnuplot-nox); bench/plot/plots.sh runs it all.
"""
import json
import os
import re
import subprocess
import sys
import tempfile

STRATEGIES = [("dijkstra", "Dijkstra"), ("astar", "A*"), ("wastar2", "weighted A* (w = 2)"),
              ("greedy", "greedy"), ("anytime", "anytime")]


def rows(path):
    with open(path) as f:
        data = json.load(f)
    out = {}
    for b in data.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration":
            continue
        name = re.sub(r"/(min_time|iterations):[^/]*$", "", b["name"])
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
        b["ms"] = b["real_time"] * scale
        out[name] = b
    return out


def gnuplot(script, datafiles):
    with tempfile.TemporaryDirectory() as tmp:
        text = script
        for key, lines in datafiles.items():
            path = os.path.join(tmp, key + ".dat")
            with open(path, "w") as f:
                f.write("\n".join(lines) + "\n")
            text = text.replace("@" + key + "@", path)
        subprocess.run(["gnuplot"], input=text.encode(), check=True)


HEADER = """set terminal svg size 720,440 font 'sans,12' background rgb 'white'
set output '{out}'
set title '{title}'
set grid
set key top left
"""


def per_k_plot(b, out, counter, ylabel, title):
    data, plots = {}, []
    for key, label in STRATEGIES:
        lines = []
        for k in range(2, 9):
            r = b.get(f"table51/pr2_2_k{k}/manipulation/{key}")
            if r:
                lines.append(f"{k} {r['ms'] if counter == 'ms' else r[counter]}")
        if lines:
            data[key] = lines
            plots.append(f"'@{key}@' using 1:2 with linespoints title '{label}'")
    if not plots:
        return False
    gnuplot(HEADER.format(out=out, title=title) +
            f"set xlabel 'customers k'\nset ylabel '{ylabel}'\nset logscale y\nset format y '10^{{%L}}'\n"
            "set xtics 1\nplot " + ", ".join(plots) + "\n", data)
    return True


def histogram(out, title, lines, ylabel, first, second, extra=""):
    """Two clustered bars per row of `lines` ('"label" a b'), log scale."""
    gnuplot(HEADER.format(out=out, title=title) +
            "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
            f"set logscale y\nset ylabel '{ylabel}'\n{extra}"
            f"plot '@h@' using 2:xtic(1) title '{first}', '' using 3 title '{second}'\n", {"h": lines})


def table52_plot(b, out):
    variants = ["o3_l6", "o3_l8", "o3_l10", "o3_l12", "o4_l6", "o5_l6"]
    lines = []
    for v in variants:
        m, n = b.get(f"table52/{v}/manipulation/dijkstra"), b.get(f"table52/{v}/naive/dijkstra")
        if m and n:
            label = v.replace("o", "").replace("_l", " obj / ") + " loc"
            lines.append(f'"{label}" {m["stored"]} {n["stored"]}')
    if not lines:
        return False
    histogram(out, "Table 5.2: product nodes Dijkstra stores, manipulation vs naive abstraction", lines,
              "stored product nodes", "manipulation", "naive", "set format y '10^{%L}'\nset xtics rotate by -20\n")
    return True


def lazy_plot(b, out):
    data, plots = {}, []
    for tier, strat, label in [("explicit", "astar", "A*, explicit DFA (translation included)"),
                               ("lazy", "astar", "A*, DFA on the fly"), ("lazy", "greedy", "greedy, DFA on the fly")]:
        lines = []
        for k in [4, 6, 8, 10, 12, 14, 16, 20, 24]:
            r = b.get(f"lazy/phi3_k{k}/{tier}/{strat}")
            if r:
                lines.append(f"{k} {r['ms']}")
        if lines:
            key = f"{tier}_{strat}"
            data[key] = lines
            plots.append(f"'@{key}@' using 1:2 with linespoints title '{label}'")
    if not plots:
        return False
    gnuplot(HEADER.format(out=out, title="PR2-2 phi3 with k customers: explicit vs on-the-fly DFA") +
            "set xlabel 'customers k'\nset ylabel 'time (ms)'\nset logscale y\nset format y '10^{%L}'\n"
            "plot " + ", ".join(plots) + "\n", data)
    return True


def motion_plot(b, out):
    lines = []
    for name, r in sorted(b.items()):
        m = re.match(r"BM_Segment(Baxter|PR2)/(\w+)", name)
        if m and "median_ms" in r:
            lines.append(f'"{m.group(1)} {m.group(2)}" {r["median_ms"]} {r["max_ms"]}')
    if not lines:
        return False
    histogram(out, "One segment query per OMPL planner (median and worst over seeds and segments)", lines, "ms",
              "median", "worst", "set xtics rotate by -30\nset key top right\n")
    return True


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: plot.py TASK.json MOTION.json OUTDIR")
    task, motion, outdir = sys.argv[1:]
    b = rows(task)
    mo = rows(motion) if os.path.exists(motion) else {}
    os.makedirs(outdir, exist_ok=True)
    made = []
    for fn, args, name in [(per_k_plot, ("ms", "time (ms)", "PR2-2 phi3 (Table 5.1): task planning time"), "table51_time.svg"),
                           (per_k_plot, ("stored", "stored product nodes", "PR2-2 phi3 (Table 5.1): product nodes stored"),
                            "table51_nodes.svg"),
                           (table52_plot, (), "table52_nodes.svg"), (lazy_plot, (), "lazy_phi3.svg")]:
        if fn(b, os.path.join(outdir, name), *args):
            made.append(name)
    if motion_plot(mo, os.path.join(outdir, "motion_planners.svg")):
        made.append("motion_planners.svg")
    if not made:
        sys.exit("plot.py: no rows to plot in " + task)
    print("wrote " + ", ".join(os.path.join(outdir, m) for m in made))


if __name__ == "__main__":
    main()
