# Reuse across queries (docs/results.md): fresh RRTConnect per query against
# the LazyPRM roadmap mode, alternating seed by seed, seeds 1-50: 400 runs.
#   python3 bench/plot/reuse.py results/reuse/merged.jsonl
name: reuse
scenario_dir: ../../data/scenarios
scenes:
  - {name: "PR2-2 k=4", file: pr2_2_k4.yaml, tasks: [phi3]}
  - {name: blocker, file: blocker.yaml, tasks: [serve]}
  - {name: shelf, file: shelf.yaml, tasks: [stock]}
  - {name: cabinet, file: cabinet.yaml, tasks: [stow]}
abstractions: [manipulation]
planners: [RRTConnect]
reuse: [fresh, roadmap]
seeds: {from: 1, to: 50}
