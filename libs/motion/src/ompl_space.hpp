#pragma once
// Internal: the joint space OMPL plans in (ompl_backend.cpp): its layout of
// bounded and continuous joints, the samplers with seeds of their own, the
// projection KPIECE-like planners grid on, and JointSpace, which builds
// the state space and converts configurations to and from its states.
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <span>
#include <vector>

#include "ltlmp/motion/robot_model.hpp"

namespace ltlmp::motion::detail {

namespace ob = ompl::base;

// A sampler whose generator can be given a seed of its own (SeededSampler,
// JointSampler): a query's samples do not depend on what ran before it in the
// process, and the roadmap mode reseeds its sampler per query.
class LocalSeed {
 public:
  virtual ~LocalSeed() = default;
  virtual void reseed(std::uint32_t seed) = 0;
};

// A uniform sampler with its own seed, for the plain joint box.
class SeededSampler final : public ob::RealVectorStateSampler, public LocalSeed {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
  void reseed(std::uint32_t seed) override { rng_.setLocalSeed(seed); }
};

// Where each joint's value lives in an OMPL state of the joint space: an
// index into the bounded joints' real vector, or the number of its SO2
// component. Shared by the space, its sampler and its projection.
struct JointLayout {
  std::vector<Joint> joints;
  bool compound = false;      // some joint is continuous
  bool has_vector = false;    // compound: component 0 is the bounded joints' RealVectorStateSpace
  std::vector<unsigned> slot;  // per joint: real vector index, or SO2 component index

  explicit JointLayout(std::vector<Joint> js) : joints(std::move(js)) {
    compound = std::any_of(joints.begin(), joints.end(), [](const Joint& j) { return j.wraps(); });
    unsigned bounded = 0;
    for (const auto& j : joints) bounded += j.wraps() ? 0U : 1U;
    has_vector = bounded > 0;
    unsigned r = 0, c = has_vector ? 1U : 0U;
    for (const auto& j : joints) slot.push_back(!compound || !j.wraps() ? r++ : c++);
  }
  [[nodiscard]] std::size_t size() const { return joints.size(); }
  // The double holding joint i's value in state s.
  [[nodiscard]] double* value(ob::State* s, std::size_t i) const {
    if (!compound) return &s->as<ob::RealVectorStateSpace::StateType>()->values[slot[i]];
    auto* cs = s->as<ob::CompoundState>();
    if (joints[i].wraps()) return &cs->as<ob::SO2StateSpace::StateType>(slot[i])->value;
    return &cs->as<ob::RealVectorStateSpace::StateType>(0)->values[slot[i]];
  }
  [[nodiscard]] double value(const ob::State* s, std::size_t i) const {
    return *value(const_cast<ob::State*>(s), i);  // NOLINT: read only
  }
};

// Uniform in the bounded joints' box and over every angle of the continuous
// joints, with its own seed; near and Gaussian samples the short way round.
class JointSampler final : public ob::StateSampler, public LocalSeed {
 public:
  JointSampler(const ob::StateSpace* space, std::shared_ptr<const JointLayout> layout, std::uint32_t seed)
      : ob::StateSampler(space), layout_(std::move(layout)) {
    rng_.setLocalSeed(seed);
  }
  void reseed(std::uint32_t seed) override { rng_.setLocalSeed(seed); }
  void sampleUniform(ob::State* s) override {
    for (std::size_t i = 0; i < layout_->size(); ++i) {
      const Joint& j = layout_->joints[i];
      *layout_->value(s, i) = j.wraps() ? rng_.uniformReal(-std::numbers::pi, std::numbers::pi)
                                        : rng_.uniformReal(j.lower, j.upper);
    }
    space_->enforceBounds(s);
  }
  void sampleUniformNear(ob::State* s, const ob::State* near, double distance) override {
    for (std::size_t i = 0; i < layout_->size(); ++i) {
      const Joint& j = layout_->joints[i];
      const double c = layout_->value(near, i);
      *layout_->value(s, i) = j.wraps() ? wrap_angle(c + rng_.uniformReal(-distance, distance))
                                        : rng_.uniformReal(std::max(j.lower, c - distance), std::min(j.upper, c + distance));
    }
    space_->enforceBounds(s);
  }
  void sampleGaussian(ob::State* s, const ob::State* mean, double std_dev) override {
    for (std::size_t i = 0; i < layout_->size(); ++i)
      *layout_->value(s, i) = layout_->joints[i].clamp(rng_.gaussian(layout_->value(mean, i), std_dev));
    space_->enforceBounds(s);
  }

 private:
  std::shared_ptr<const JointLayout> layout_;
};

// KPIECE1 and the other projection planners need a default projection: a
// random linear one of the joint values, as OMPL's RealVectorStateSpace
// registers (its dimension, its scale by the joints' ranges).
class JointProjection final : public ob::ProjectionEvaluator {
 public:
  JointProjection(const ob::StateSpace* space, std::shared_ptr<const JointLayout> layout)
      : ob::ProjectionEvaluator(space), layout_(std::move(layout)) {
    const auto n = static_cast<unsigned>(layout_->size());
    dim_ = n > 2 ? std::max(2U, static_cast<unsigned>(std::ceil(std::log(static_cast<double>(n))))) : n;
    // As ob::ProjectionMatrix::ComputeRandom does (Gaussian rows made
    // orthonormal, columns divided by the joints' ranges), but built here:
    // that one returns an Eigen matrix allocated inside libompl, which this
    // class would free with its own build's Eigen allocator (a mismatch
    // AddressSanitizer reports).
    ompl::RNG rng;
    matrix_.resize(dim_, n);
    for (Eigen::Index r = 0; r < matrix_.rows(); ++r)
      for (Eigen::Index c = 0; c < matrix_.cols(); ++c) matrix_(r, c) = rng.gaussian01();
    for (Eigen::Index r = 0; r < matrix_.rows(); ++r) {
      for (Eigen::Index k = 0; k < r; ++k) matrix_.row(r) -= matrix_.row(r).dot(matrix_.row(k)) * matrix_.row(k);
      matrix_.row(r).normalize();
    }
    for (std::size_t c = 0; c < layout_->size(); ++c) {
      const Joint& j = layout_->joints[c];
      const double range = j.wraps() ? 2.0 * std::numbers::pi : j.upper - j.lower;
      if (range > 1e-12) matrix_.col(static_cast<Eigen::Index>(c)) /= range;
    }
  }
  [[nodiscard]] unsigned int getDimension() const override { return dim_; }
  void project(const ob::State* s, Eigen::Ref<Eigen::VectorXd> out) const override {
    Eigen::VectorXd q(static_cast<Eigen::Index>(layout_->size()));
    for (std::size_t i = 0; i < layout_->size(); ++i) q(static_cast<Eigen::Index>(i)) = layout_->value(s, i);
    out = matrix_ * q;
  }

 private:
  std::shared_ptr<const JointLayout> layout_;
  unsigned dim_ = 0;
  Eigen::MatrixXd matrix_;
};

class CompoundJointSpace final : public ob::CompoundStateSpace {
 public:
  explicit CompoundJointSpace(std::shared_ptr<const JointLayout> layout) : layout_(std::move(layout)) {
    setName("Joints" + getName());
  }
  void registerProjections() override {
    registerDefaultProjection(std::make_shared<JointProjection>(this, layout_));
  }

 private:
  std::shared_ptr<const JointLayout> layout_;
};

// The joint space OMPL plans in, and the one place where its states and
// configurations are converted. Without continuous joints it is a
// RealVectorStateSpace with the joint limits as bounds (as it always was);
// with some, a compound space of the bounded joints' RealVectorStateSpace
// and one SO2StateSpace per continuous joint, so that distances, motions
// and interpolation go the short way round the ±pi seam.
class JointSpace {
 public:
  explicit JointSpace(std::vector<Joint> joints) : layout_(std::make_shared<JointLayout>(std::move(joints))) {
    const JointLayout& l = *layout_;
    if (!l.compound) {
      auto rv = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(l.size()));
      ob::RealVectorBounds bounds(static_cast<unsigned>(l.size()));
      for (std::size_t i = 0; i < l.size(); ++i) {
        bounds.setLow(static_cast<unsigned>(i), l.joints[i].lower);
        bounds.setHigh(static_cast<unsigned>(i), l.joints[i].upper);
      }
      rv->setBounds(bounds);
      space_ = rv;
      return;
    }
    auto cs = std::make_shared<CompoundJointSpace>(layout_);
    if (l.has_vector) {
      std::vector<const Joint*> bounded;
      for (const auto& j : l.joints)
        if (!j.wraps()) bounded.push_back(&j);
      auto rv = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(bounded.size()));
      ob::RealVectorBounds bounds(static_cast<unsigned>(bounded.size()));
      for (std::size_t i = 0; i < bounded.size(); ++i) {
        bounds.setLow(static_cast<unsigned>(i), bounded[i]->lower);
        bounds.setHigh(static_cast<unsigned>(i), bounded[i]->upper);
      }
      rv->setBounds(bounds);
      cs->addSubspace(rv, 1.0);
    }
    for (const auto& j : l.joints)
      if (j.wraps()) cs->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    cs->lock();
    space_ = cs;
  }

  [[nodiscard]] const ob::StateSpacePtr& space() const { return space_; }
  [[nodiscard]] std::size_t dof() const { return layout_->size(); }
  // The sampler every planner on this space draws from: seeded with `seed`,
  // and told to `made` when it is allocated (the roadmap mode reseeds it).
  void seed_samplers(std::function<std::uint32_t()> seed, std::function<void(LocalSeed*)> made = {}) {
    auto layout = layout_;
    const bool compound = layout_->compound;
    space_->setStateSamplerAllocator([layout, compound, seed, made](const ob::StateSpace* s) -> ob::StateSamplerPtr {
      std::shared_ptr<ob::StateSampler> p;
      LocalSeed* local = nullptr;
      if (compound) {
        auto js = std::make_shared<JointSampler>(s, layout, seed());
        local = js.get();
        p = js;
      } else {
        auto ss = std::make_shared<SeededSampler>(s, seed());
        local = ss.get();
        p = ss;
      }
      if (made) made(local);
      return p;
    });
  }
  void seed_samplers(std::uint32_t seed) {
    seed_samplers([seed] { return seed; });
  }

  void to_state(std::span<const double> q, ob::State* s) const {
    for (std::size_t i = 0; i < layout_->size(); ++i)
      *layout_->value(s, i) = layout_->joints[i].wraps() ? wrap_angle(q[i]) : q[i];
    if (layout_->compound) space_->enforceBounds(s);  // SO2's own interval, (-pi, pi]
  }
  [[nodiscard]] ob::ScopedState<> state(std::span<const double> q) const {
    ob::ScopedState<> s(space_);
    to_state(q, s.get());
    return s;
  }
  [[nodiscard]] Configuration config(const ob::State* s) const {
    Configuration q(layout_->size());
    for (std::size_t i = 0; i < q.size(); ++i) q[i] = layout_->value(s, i);
    return q;
  }
  // Calls f(span of joint values) for state s: the state's own array for
  // the plain joint box (no copy, as the validity checker always did), a
  // buffer otherwise (one per JointSpace: validity checks run on one thread
  // per planner).
  template <class F>
  decltype(auto) with_values(const ob::State* s, F&& f) const {
    if (!layout_->compound)
      return f(std::span<const double>(s->as<ob::RealVectorStateSpace::StateType>()->values, layout_->size()));
    buffer_->resize(layout_->size());
    for (std::size_t i = 0; i < layout_->size(); ++i) (*buffer_)[i] = layout_->value(s, i);
    return f(std::span<const double>(*buffer_));
  }
  // b - a joint by joint (the short way round for a continuous joint).
  [[nodiscard]] double squared_distance(std::span<const double> a, std::span<const double> b) const {
    double d2 = 0.0;
    for (std::size_t i = 0; i < layout_->size(); ++i) {
      const double d = layout_->joints[i].difference(a[i], b[i]);
      d2 += d * d;
    }
    return d2;
  }
  // Continuous joints' angles into [-pi, pi) (RobotModel::wrap for these joints).
  void wrap(Configuration& q) const {
    for (std::size_t i = 0; i < q.size() && i < layout_->size(); ++i)
      if (layout_->joints[i].wraps()) q[i] = wrap_angle(q[i]);
  }

 private:
  std::shared_ptr<JointLayout> layout_;
  ob::StateSpacePtr space_;
  std::shared_ptr<std::vector<double>> buffer_ = std::make_shared<std::vector<double>>();
};

}  // namespace ltlmp::motion::detail
