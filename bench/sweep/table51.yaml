# Thesis Table 5.1 end to end with motions (docs/results.md): every case
# study and clutter scene x {manipulation, naive} x {RRTConnect, KPIECE1} x
# seeds 1-50, `ltlmp plan`'s defaults otherwise (Dijkstra, 1 s per query,
# 60 s per run), every plan validated: 1,800 runs.
#
#   bench/sweep/parallel.sh bench/sweep/table51.yaml results/table51     # docs/benchmarking.md
#   python3 bench/plot/table51_e2e.py results/table51/merged.jsonl
name: table51
scenario_dir: ../../data/scenarios
scenes:
  - {name: Baxter, file: baxter.yaml, tasks: [phi4]}
  - {name: PR2-1, file: pr2_1.yaml, tasks: [phi1, phi2]}
  - {name: "PR2-2 k=2", file: pr2_2_k2.yaml, tasks: [phi3]}
  - {name: "PR2-2 k=3", file: pr2_2_k3.yaml, tasks: [phi3]}
  - {name: "PR2-2 k=4", file: pr2_2_k4.yaml, tasks: [phi3]}
  - {name: blocker, file: blocker.yaml, tasks: [serve]}
  - {name: shelf, file: shelf.yaml, tasks: [stock]}
  - {name: cabinet, file: cabinet.yaml, tasks: [stow]}
abstractions: [manipulation, naive]
searches: [dijkstra]
planners: [RRTConnect, KPIECE1]
reuse: [fresh]
budgets: [{query_time: 1, time_limit: 60}]
seeds: {from: 1, to: 50}
