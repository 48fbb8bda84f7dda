#pragma once
// Benchmark sweeps (docs/benchmarking.md): a sweep file names scenes, tasks,
// abstractions, guide searches, motion planners, reuse modes, budgets and
// seeds; load_sweep_file() expands it into runs, in a fixed order, each with
// an id that names all of its parameters. Each run also has a slot: its
// place when the runs are ordered by a hash of their ids (64-bit FNV-1a, the
// same on every machine); a shard I/N is the runs whose slot s has
// s mod N == I - 1. So shards differ in size by at most one run, and no
// axis of the sweep lines up with the shards (plain round robin over the
// expansion order would give shard 1 of 4 only the first of two planners).
// A shard runs its runs in expansion order, in which the configurations of
// one (scene, task, abstraction) alternate seed by seed, as Table 5.1's
// driver did, so that a load change on a machine falls on all of them alike.
//
//   name: table51                      # names the records and the OMPL logs
//   scenario_dir: ../../data/scenarios # optional, relative to this file
//   scenes:
//     - {name: Baxter, file: baxter.yaml, tasks: [phi4]}
//     - {file: pr2_1.yaml, tasks: [phi1, phi2], planners: [KPIECE1]}  # overrides
//   abstractions: [manipulation, naive]    # default [manipulation]
//   searches: [dijkstra]                   # default [dijkstra]
//   planners: [RRTConnect, KPIECE1]        # default [RRTConnect]; none: task planning only
//   reuse: [fresh]                         # default [fresh]
//   budgets: [{query_time: 1, time_limit: 60}]   # default one, these values
//   seeds: {from: 1, to: 50}               # or a list; default [1]
//
// The six lists may also be given per scene, replacing the sweep's.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace ltlmp::sweep {

// Bad sweep files and arguments: one line that names the file, the key and
// the value, and what would be valid.
struct SweepError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Budget {
  double query_time_s = 1.0;   // motion planning per segment query
  double time_limit_s = 60.0;  // the whole run
  bool operator==(const Budget&) const = default;
};

// One planning problem with one configuration and one seed.
struct Run {
  std::size_t index = 0;  // position in the sweep's expansion order
  std::size_t slot = 0;   // position in the order of the ids' hashes (which shard runs it)
  std::string id;         // "SCENE|TASK|ABSTRACTION|SEARCH|PLANNER|REUSE|q=Q|t=T|seed=S"
  std::string scene;      // the scene's name in the sweep
  std::filesystem::path scenario;  // the scenario file
  std::string task, abstraction, search, planner, reuse;
  Budget budget;
  std::uint32_t seed = 1;
  // planner "none": task planning only (planner::task_plan, no geometry needed).
  [[nodiscard]] bool motions() const { return planner != "none"; }
};

struct Sweep {
  std::string name;
  std::filesystem::path file;
  std::vector<Run> runs;
};

// Reads and expands a sweep file, loading every scenario it names to check
// tasks and geometry. Throws SweepError on any problem (unknown key, wrong
// type, unknown scene file, task, abstraction, search, planner or reuse
// mode, a motion planner for a scene without geometry, a budget that is not
// positive, duplicate runs, no runs at all).
Sweep load_sweep_file(const std::filesystem::path& file);

struct Shard {
  std::size_t index = 1;  // 1..count
  std::size_t count = 1;
  [[nodiscard]] bool contains(const Run& r) const { return r.slot % count == index - 1; }
  [[nodiscard]] std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// "I/N" with 1 <= I <= N; throws SweepError otherwise.
Shard parse_shard(const std::string& text);

// The runs of one shard, in sweep order.
std::vector<const Run*> shard_runs(const Sweep& sweep, const Shard& shard);

// The guide searches and abstractions a sweep may name.
const std::vector<std::string>& search_names();
const std::vector<std::string>& abstraction_names();

}  // namespace ltlmp::sweep
