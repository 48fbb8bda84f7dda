# Two arms with motions (issue 21, docs/results.md "Two arms with motions"):
# the real Baxter with both arms hands a bottle from the table's left end,
# which only its left arm reaches, to the right end (and back), and moves an
# object on each side with both arms at once (at_once); the real PR2 at the
# bar with both arms (PR2-2 k = 4: deliveries, phi3); on the multi
# abstraction, RRTConnect and KPIECE1, seeds 1-20.
name: two_arms
scenario_dir: ../../data/scenarios
scenes:
  - {name: "Baxter two arms", file: two_arms/baxter_handoff.yaml, tasks: [deliver, there_and_back, at_once]}
  - {name: "PR2-2 k=4 two arms", file: two_arms/pr2_2_k4.yaml, tasks: [deliveries, phi3]}
abstractions: [multi]
planners: [RRTConnect, KPIECE1]
seeds: {from: 1, to: 20}
