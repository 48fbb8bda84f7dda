# Four runs of a few tenths of a second each, to kill a shard in the middle
# of one (tests/sweep/parallel_test.sh): the cabinet's HOLD segment has no
# path, so every run spends one whole query time before its second guide.
name: kill
scenario_dir: ../../../data/scenarios
scenes:
  - {name: cabinet, file: cabinet.yaml, tasks: [stow]}
budgets: [{query_time: 0.3, time_limit: 60}]
seeds: [1, 2, 3, 4]
