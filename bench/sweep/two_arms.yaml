# Two arms with motions (issue 21, docs/results.md "Two arms with motions"):
# the real Baxter with both arms hands a bottle from the table's left end,
# which only its left arm reaches, to the right end (and back), and moves an
# object on each side with both arms at once (at_once), on the multi
# abstraction, RRTConnect and KPIECE1, seeds 1-20.
name: two_arms
scenario_dir: ../../data/scenarios
scenes:
  - {name: "Baxter two arms", file: two_arms/baxter_handoff.yaml, tasks: [deliver, there_and_back, at_once]}
abstractions: [multi]
planners: [RRTConnect, KPIECE1]
seeds: {from: 1, to: 20}
