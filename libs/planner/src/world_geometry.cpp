// WorldGeometry: the planner's Geometry (synergistic.hpp) over a loaded
// motion::World — pre- and post-images, controller checks against the exact
// meshes, the objects a motion touches, and each arm's view of them.
#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <ltlmp/motion/controller.hpp>
#include <ltlmp/planner/synergistic.hpp>

namespace ltlmp::planner {

WorldGeometry::WorldGeometry(std::shared_ptr<const motion::World> world) : world_(std::move(world)) {
  if (!world_) throw std::invalid_argument("WorldGeometry: no world");
}
motion::Configuration WorldGeometry::start() const { return world_->home; }
const std::vector<motion::Configuration>& WorldGeometry::pre_images(motion::Action a, std::size_t location,
                                                                    std::size_t object) const {
  return world_->pre_images(a, location, object);
}
const std::vector<motion::Configuration>& WorldGeometry::post_images(motion::Action a, std::size_t location,
                                                                     std::size_t object) const {
  return world_->post_images(a, location, object);
}
bool WorldGeometry::controller_free(std::size_t location, std::size_t object, std::size_t image,
                                    const motion::WorldState& state) const {
  if (world_->images.at(location).at(object).approach.size() <= image) return true;  // no lines recorded
  // Exact meshes, as load_world checked the lines (a concave gripper's hull fills its jaws).
  if (!exact_) exact_ = std::make_shared<motion::CollisionScene>(*world_, 0.0, motion::MeshCheck::exact);
  return !motion::controller_contact(*exact_, location, object, image, state);
}
std::vector<std::size_t> WorldGeometry::objects_touched(const std::vector<motion::Configuration>& path,
                                                       const motion::WorldState& state,
                                                       const std::vector<std::size_t>& candidates) const {
  std::vector<std::size_t> found;
  if (path.empty() || candidates.empty()) return found;
  if (!planner_) planner_ = std::make_shared<motion::CollisionScene>(*world_, world_->padding, world_->collision);
  auto candidate = [&](const std::string& who) -> std::optional<std::size_t> {
    if (who.rfind("object:", 0) != 0) return std::nullopt;
    const auto o = world_->object_index(who.substr(7));
    if (!o || std::find(candidates.begin(), candidates.end(), *o) == candidates.end()) return std::nullopt;
    return o;
  };
  // Every configuration along the path, no joint moving more than 0.01 rad
  // between two; a colliding one names its first contact. When that is not
  // a candidate (a touch the planner's own check tolerated), the candidates
  // are tried one by one on it below.
  constexpr double kStep = 0.01;
  constexpr std::size_t kAmbiguous = 64;
  std::vector<motion::Configuration> ambiguous;
  planner_->set_state(state);
  auto look = [&](const motion::Configuration& q) {
    if (!planner_->in_collision(q)) return;
    const auto c = planner_->first_contact(q);
    if (!c) return;
    if (auto o = candidate(c->second)) found.push_back(*o);
    else if (ambiguous.size() < kAmbiguous) ambiguous.push_back(q);
  };
  motion::Configuration q;
  for (std::size_t w = 0; w < path.size(); ++w) {
    look(path[w]);
    if (w + 1 == path.size()) break;
    const auto& a = path[w];
    const auto& b = path[w + 1];
    // The short way round for a continuous joint, as the planner moved it.
    const double d = world_->robot.max_difference(a, b);
    const auto n = static_cast<std::size_t>(std::ceil(d / kStep));
    q.resize(a.size());
    for (std::size_t t = 1; t < n; ++t) {
      const double f = static_cast<double>(t) / static_cast<double>(n);
      world_->robot.interpolate(a, b, f, q);
      look(q);
    }
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  if (!ambiguous.empty()) {
    // Those free with every candidate taken away collide with candidates
    // only; each candidate alone then says whether it is one of them.
    motion::WorldState none = state;
    for (auto e : candidates)
      if (e < none.placement.size()) none.placement[e] = motion::WorldState::nowhere;
    planner_->set_state(none);
    std::erase_if(ambiguous, [&](const motion::Configuration& a) { return planner_->in_collision(a); });
    for (auto d : candidates) {
      if (ambiguous.empty()) break;
      if (std::binary_search(found.begin(), found.end(), d) || d >= state.placement.size()) continue;
      motion::WorldState only = none;
      only.placement[d] = state.placement[d];
      planner_->set_state(only);
      if (std::any_of(ambiguous.begin(), ambiguous.end(), [&](const auto& a) { return planner_->in_collision(a); }))
        found.push_back(d);
    }
    std::sort(found.begin(), found.end());
  }
  return found;
}

std::vector<std::string> WorldGeometry::joint_names() const {
  std::vector<std::string> out;
  for (const auto& j : world_->robot.joints()) out.push_back(j.name);
  return out;
}

std::size_t WorldGeometry::num_arms() const { return world_->arms.empty() ? 1 : world_->arms.size(); }
const motion::World& WorldGeometry::arm(std::size_t k) const {
  if (world_->arms.empty()) {
    if (k != 0) throw std::out_of_range("WorldGeometry: the robot has one arm");
    return *world_;
  }
  return *world_->arms.at(k);
}
motion::CollisionScene& WorldGeometry::exact_scene(std::size_t k) const {
  if (arm_exact_.size() <= k) arm_exact_.resize(k + 1);
  if (!arm_exact_[k]) arm_exact_[k] = std::make_shared<motion::CollisionScene>(arm(k), 0.0, motion::MeshCheck::exact);
  return *arm_exact_[k];
}
std::string WorldGeometry::arm_name(std::size_t k) const { return arm(k).arm_name; }
motion::Configuration WorldGeometry::arm_start(std::size_t k) const { return arm(k).home; }
const std::vector<motion::Configuration>& WorldGeometry::arm_pre_images(std::size_t k, motion::Action a,
                                                                        std::size_t location, std::size_t object) const {
  return arm(k).pre_images(a, location, object);
}
const std::vector<motion::Configuration>& WorldGeometry::arm_post_images(std::size_t k, motion::Action a,
                                                                         std::size_t location, std::size_t object) const {
  return arm(k).post_images(a, location, object);
}
std::vector<std::string> WorldGeometry::arm_joint_names(std::size_t k) const {
  std::vector<std::string> out;
  for (const auto& j : arm(k).robot.joints()) out.push_back(j.name);
  return out;
}
bool WorldGeometry::arm_controller_free(std::size_t k, std::size_t location, std::size_t object, std::size_t image,
                                        const motion::WorldState& state) const {
  if (arm(k).images.at(location).at(object).approach.size() <= image) return true;  // no lines recorded
  return !motion::controller_contact(exact_scene(k), location, object, image, state);
}
const motion::HandoffImages* WorldGeometry::handoff(const std::string& node, std::size_t object, std::size_t giver,
                                                    std::size_t receiver) const {
  const auto site = world_->handoff_site(node);
  return site ? world_->handoff(*site, object, giver, receiver) : nullptr;
}
bool WorldGeometry::handoff_free(const std::string& node, std::size_t object, std::size_t giver, std::size_t receiver,
                                 std::size_t image, const motion::WorldState& state) const {
  const motion::HandoffImages* h = handoff(node, object, giver, receiver);
  if (!h || image >= h->giver.size()) return false;
  return !motion::handoff_contact(exact_scene(receiver), exact_scene(giver), *h, object, giver, receiver, image, state);
}

std::size_t WorldGeometry::arm_image_grasp(std::size_t k, std::size_t location, std::size_t object,
                                           std::size_t image) const {
  return arm(k).image_grasp(location, object, image);
}
std::optional<PlanGrasp> WorldGeometry::arm_grasp_record(std::size_t k, std::size_t location, std::size_t object,
                                                         std::size_t image) const {
  const auto& im = arm(k).images.at(location).at(object);
  if (image >= im.grasp.size()) return std::nullopt;
  const motion::ImageGrasp& ig = im.grasp[image];
  const motion::Grasp& g = arm(k).objects.at(object).grasps.at(ig.grasp);
  return PlanGrasp{g.name, motion::to_string(g.kind), ig.yaw, {ig.approach.x(), ig.approach.y(), ig.approach.z()}};
}
std::size_t WorldGeometry::handoff_grasp(std::size_t object) const { return arm(0).side_grasp(object).value_or(0); }
std::optional<PlanGrasp> WorldGeometry::handoff_grasp_record(std::size_t object) const {
  const auto g = arm(0).side_grasp(object);
  if (!g) return std::nullopt;
  const motion::Grasp& gr = arm(0).objects.at(object).grasps.at(*g);
  return PlanGrasp{gr.name, motion::to_string(gr.kind), 0.0, {0.0, 0.0, 0.0}};
}

std::vector<std::pair<std::size_t, std::size_t>> unreachable_pairs(const Geometry& geometry, std::size_t locations,
                                                                   std::size_t objects) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t l = 0; l < locations; ++l)
    for (std::size_t o = 0; o < objects; ++o) {
      bool none = true;  // several arms: no arm has one
      for (std::size_t k = 0; k < geometry.num_arms() && none; ++k)
        none = geometry.arm_pre_images(k, motion::Action::grasp, l, o).empty();
      if (none) out.emplace_back(l, o);
    }
  return out;
}

}  // namespace ltlmp::planner
