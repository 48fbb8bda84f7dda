#pragma once
// MotionBackend on OMPL's geometric planners, in joint space (continuous
// joints as SO2 components: unbounded, the short way round the +-pi seam;
// returned paths have their angles in [-pi, pi]), validity from a
// CollisionScene per query.
//
// Reproducibility: OMPL's process-wide seed (ompl::RNG::setSeed) can only be
// set before the first OMPL random generator exists, so the first OmplBackend
// constructed in a process sets it to options.seed and later seeds are
// ignored for that part. On top of it every query's state sampler is seeded
// locally from (options.seed, resume_key or a per-backend query counter), so a
// planner whose randomness is its sampler repeats a query exactly; in general
// the same process running the same queries in the same order gets the same
// paths. Path simplification is deterministic (greedy shortcutting).
//
// Reuse across queries (OmplOptions::reuse, docs/motion.md): `fresh` builds
// a new SpaceInformation, CollisionScene and planner for every query;
// `roadmap` keeps one LazyPRM roadmap per held object (or none held) on one
// long-lived SpaceInformation and CollisionScene, re-targets the scene with
// the query's WorldState, and resets every validity mark of a roadmap whose
// marks were made in another WorldState, so nothing validated in another
// state is trusted. A roadmap query searches the roadmap first (a few new
// vertices), then runs `planner` for the rest of its time and adds that
// planner's path, checked in the query's state, to the roadmap. Roadmaps are
// capped (roadmap_vertices each, at most max_roadmaps of them, least recently
// used dropped): a roadmap that reaches its cap is cleared and rebuilt.
//
// One backend is not thread-safe: use one per thread (they may share the
// World). The first backend also lowers OMPL's console log level to warnings.
#include <cstdint>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ltlmp/motion/backend.hpp"

namespace ltlmp::motion {

enum class MotionReuse {
  fresh,    // a new planner, collision scene and SpaceInformation per query
  roadmap,  // LazyPRM roadmaps kept across queries, re-validated lazily per world state
};
[[nodiscard]] const char* to_string(MotionReuse r);
// "fresh" or "roadmap"; throws std::invalid_argument naming the bad value.
[[nodiscard]] MotionReuse parse_motion_reuse(std::string_view name);

struct OmplOptions {
  std::string planner = "RRTConnect";  // any of OmplBackend::planner_names()
  std::uint32_t seed = 42;
  bool simplify = true;
  // Motion check step, a fraction of the space's extent: the CLI's, Python's
  // and the sweep's default too (0.005 would be about 6 cm at a 1 m reach
  // on a seven-joint arm; docs/motion.md).
  double resolution = 0.0005;
  double range = 0.0;         // planner range; 0: OMPL's default
  std::size_t max_kept = 64;  // failed queries kept for resumption
  // How queries share work. With roadmap, a query first searches the kept
  // LazyPRM roadmap (at most roadmap_samples new vertices, a quarter of the
  // time), then runs `planner` for the rest; that planner's path goes into
  // the roadmap.
  MotionReuse reuse = MotionReuse::fresh;
  std::size_t roadmap_samples = 100;     // roadmap mode: new roadmap vertices per query (0: planner only)
  std::size_t roadmap_vertices = 10000;  // roadmap mode: a roadmap reaching this is rebuilt (~1 kB a vertex)
  std::size_t max_roadmaps = 8;          // roadmap mode: kept roadmaps (one per held object), LRU
};

class OmplBackend final : public MotionBackend {
 public:
  // Throws std::invalid_argument on an unknown planner name (listing the known ones).
  // A World with several arms plans each query for MotionQuery::arm (an
  // arm's own backend: its roadmaps and kept queries are its own).
  explicit OmplBackend(std::shared_ptr<const World> world, OmplOptions options = {});
  ~OmplBackend() override;
  OmplBackend(const OmplBackend&) = delete;
  OmplBackend& operator=(const OmplBackend&) = delete;

  MotionResult plan(const MotionQuery& query, const StopCondition& stop) override;
  void forget(std::uint64_t resume_key) override;
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] std::size_t kept() const;  // failed queries currently kept
  // Roadmap mode: vertices of the roadmap used when holding `held` (none: the
  // empty gripper), 0 when there is none; and how many roadmaps are kept.
  [[nodiscard]] std::size_t roadmap_size(std::optional<std::size_t> held) const;
  [[nodiscard]] std::size_t roadmaps() const;

  [[nodiscard]] static std::vector<std::string> planner_names();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  // Several arms (World::arms): one backend per arm, MotionQuery::arm picks.
  std::vector<std::unique_ptr<OmplBackend>> arms_;
  MotionResult plan_together(const MotionQuery& query, const StopCondition& stop,
                             std::chrono::steady_clock::time_point t0);
};

}  // namespace ltlmp::motion
