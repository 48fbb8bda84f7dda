# PR2-2 with motions (docs/results.md, "PR2-2 with motions"): the bar of
# k = 2 ... 8 customers, phi3, the manipulation abstraction, RRTConnect and
# KPIECE1, seeds 1-20; Dijkstra (the thesis' search) to k = 4, A* beyond,
# where Dijkstra's product grows past a second. 280 runs, about 2 minutes.
name: pr2_2
scenario_dir: ../../data/scenarios
scenes:
  - {name: "PR2-2 k=2", file: pr2_2_k2.yaml, tasks: [phi3]}
  - {name: "PR2-2 k=3", file: pr2_2_k3.yaml, tasks: [phi3]}
  - {name: "PR2-2 k=4", file: pr2_2_k4.yaml, tasks: [phi3]}
  - {name: "PR2-2 k=5", file: pr2_2_k5.yaml, tasks: [phi3], searches: [astar]}
  - {name: "PR2-2 k=6", file: pr2_2_k6.yaml, tasks: [phi3], searches: [astar]}
  - {name: "PR2-2 k=7", file: pr2_2_k7.yaml, tasks: [phi3], searches: [astar]}
  - {name: "PR2-2 k=8", file: pr2_2_k8.yaml, tasks: [phi3], searches: [astar]}
abstractions: [manipulation]
searches: [dijkstra]
planners: [RRTConnect, KPIECE1]
seeds: {from: 1, to: 20}
