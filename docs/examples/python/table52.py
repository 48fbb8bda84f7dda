#!/usr/bin/python3
"""Thesis Table 5.2 with the ltlmp Python module: manipulation vs naive abstraction.

For each scene data/scenarios/generated/table52_o<objects>_l<locations>.yaml
(Baxter task phi4) this plans the task once per abstraction with Dijkstra and
reports the guide's cost, the product nodes the search stored, its time, and
the whole reachable product |P| (docs/results.md, "Table 5.2"). It prints a
Markdown table, draws stored nodes and |P| per row into a plot, and exits
with status 1 if the two abstractions' costs differ on some row or a |P|
differs from the thesis'.

Run from anywhere (needs the built module and Debian's python3-matplotlib):

    PYTHONPATH=build/release/python /usr/bin/python3 docs/examples/python/table52.py \
        [--out table52.svg] [--data data/scenarios/generated]
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import ltlmp  # noqa: E402

ABSTRACTIONS = ("manipulation", "naive")
# (objects, locations) -> thesis |P| (manipulation, naive), thesis Table 5.2.
THESIS_P = {
    (3, 6): (19_370, 8_941),
    (3, 8): (66_164, 31_137),
    (3, 10): (168_966, 80_461),
    (3, 12): (360_800, 173_185),
    (4, 6): (77_246, 35_653),
    (5, 6): (228_540, 105_481),
}
DEFAULT_DATA = pathlib.Path(__file__).resolve().parents[3] / "data" / "scenarios" / "generated"


def run_row(path):
    """Plans the scene's task with both abstractions; returns {abstraction: plan}."""
    scenario = ltlmp.Scenario.load(path)
    tasks = scenario.tasks
    task = "phi4" if "phi4" in tasks else next(iter(tasks))
    return {a: ltlmp.task_plan(scenario, task=task, abstraction=a, search="dijkstra",
                               product_size=True)
            for a in ABSTRACTIONS}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", type=pathlib.Path, default=DEFAULT_DATA,
                        help="folder with the table52_o*_l*.yaml scenes (default: %(default)s)")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("table52.svg"),
                        help="plot file, SVG or PNG by its extension (default: %(default)s)")
    args = parser.parse_args()

    print("| \\|obj\\| | \\|L\\| | cost manip / naive | stored manip / naive "
          "| time manip / naive (ms) | \\|P\\| manip / naive | thesis \\|P\\| |")
    print("|---|---|---|---|---|---|---|")
    failures, labels, stored, reachable = [], [], [], []
    for (objects, locations), thesis in THESIS_P.items():
        row = f"o{objects}_l{locations}"
        plans = run_row(args.data / f"table52_{row}.yaml")
        m, n = (plans[a] for a in ABSTRACTIONS)
        st = [p.stats for p in (m, n)]
        ours = tuple(s["reachable_product_nodes"] for s in st)
        print(f"| {objects} | {locations} | {m.cost:g} / {n.cost:g} "
              f"| {st[0]['product_nodes']:,} / {st[1]['product_nodes']:,} "
              f"| {1e3 * st[0]['task_time_s']:.2f} / {1e3 * st[1]['task_time_s']:.2f} "
              f"| {ours[0]:,} / {ours[1]:,} | {thesis[0]:,} / {thesis[1]:,} |")
        if not (m.solved and n.solved) or m.cost != n.cost:
            failures.append(f"{row}: {m.status} cost {m.cost} (manipulation) vs "
                            f"{n.status} cost {n.cost} (naive)")
        if ours != thesis:
            failures.append(f"{row}: |P| {ours} differs from the thesis' {thesis}")
        labels.append(f"{objects}/{locations}")
        stored.append([s["product_nodes"] for s in st])
        reachable.append(ours)

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
    x = range(len(labels))
    for ax, values, title in ((axes[0], stored, "product nodes stored by Dijkstra"),
                              (axes[1], reachable, "whole reachable product |P|")):
        for i, abstraction in enumerate(ABSTRACTIONS):
            ax.bar([k + (i - 0.5) * 0.4 for k in x], [v[i] for v in values], 0.4,
                   label=abstraction)
        ax.set_title(title)
        ax.set_xticks(list(x), labels)
        ax.set_xlabel("objects / locations")
        ax.set_yscale("log")
        ax.legend()
    fig.suptitle("Table 5.2: Baxter phi4, manipulation vs naive abstraction")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"\nplot: {args.out}")

    for failure in failures:
        print("MISMATCH", failure, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
