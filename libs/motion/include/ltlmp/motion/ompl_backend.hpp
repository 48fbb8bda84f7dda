#pragma once
// MotionBackend on OMPL's geometric planners, in joint space (continuous
// joints bounded to [-pi, pi]), validity from a CollisionScene per query.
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
// One backend is not thread-safe: use one per thread (they may share the
// World). The first backend also lowers OMPL's console log level to warnings.
#include <memory>
#include <string>
#include <vector>

#include "ltlmp/motion/backend.hpp"

namespace ltlmp::motion {

struct OmplOptions {
  std::string planner = "RRTConnect";  // any of OmplBackend::planner_names()
  std::uint32_t seed = 42;
  bool simplify = true;
  double resolution = 0.005;  // motion check step, fraction of the space's extent
  double range = 0.0;         // planner range; 0: OMPL's default
  std::size_t max_kept = 64;  // failed queries kept for resumption
};

class OmplBackend final : public MotionBackend {
 public:
  // Throws std::invalid_argument on an unknown planner name (listing the known ones).
  explicit OmplBackend(std::shared_ptr<const World> world, OmplOptions options = {});
  ~OmplBackend() override;
  OmplBackend(const OmplBackend&) = delete;
  OmplBackend& operator=(const OmplBackend&) = delete;

  MotionResult plan(const MotionQuery& query, const StopCondition& stop) override;
  void forget(std::uint64_t resume_key) override;
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] std::size_t kept() const;  // failed queries currently kept

  [[nodiscard]] static std::vector<std::string> planner_names();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ltlmp::motion
