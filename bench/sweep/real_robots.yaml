# The case studies on the published robot descriptions beside the shipped
# primitive models, and the vendor robots' scenes (docs/results.md, "Real
# robot descriptions"): manipulation, RRTConnect and KPIECE1, seeds 1-20.
name: real_robots
scenario_dir: ../../data/scenarios
scenes:
  - {name: Baxter, file: baxter.yaml, tasks: [phi4]}
  - {name: PR2-1, file: pr2_1.yaml, tasks: [phi1, phi2]}
  - {name: "Baxter (real)", file: baxter_real.yaml, tasks: [phi4]}
  - {name: "PR2-1 (real)", file: pr2_1_real.yaml, tasks: [phi1, phi2]}
  - {name: Panda, file: panda_table.yaml, tasks: [deliver]}
  - {name: UR5, file: ur5_table.yaml, tasks: [ordered]}
abstractions: [manipulation]
planners: [RRTConnect, KPIECE1]
seeds: {from: 1, to: 20}
