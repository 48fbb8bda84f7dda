# A sweep small enough for the tests (docs/benchmarking.md): two task-level
# scenes with two searches, one cheap motion scene; 30 runs, a few seconds.
name: tiny
scenario_dir: ../../../data/scenarios
scenes:
  - {name: Baxter, file: baxter.yaml, tasks: [phi4], planners: [none], searches: [dijkstra, astar]}
  - {name: PR2-1, file: pr2_1.yaml, tasks: [phi1], planners: [none], searches: [dijkstra, astar]}
  - {name: blocker, file: blocker.yaml, tasks: [serve]}
abstractions: [manipulation, naive]
searches: [dijkstra]
planners: [RRTConnect]
budgets: [{query_time: 1, time_limit: 60}]
seeds: {from: 1, to: 3}
