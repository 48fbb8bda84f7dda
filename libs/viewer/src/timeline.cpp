// The 3D replay: the world's static parts once, then the animation as
// samples of the robot's configuration, each written as the world pose of
// every chain frame (and the tool) from ltlmp::motion's forward kinematics.
//
// Timing: a path edge takes max|dq| / joint_speed seconds and is cut into
// pieces of at most max_sample_step rad; the page interpolates poses between
// neighbouring samples (exact at every sample). A motion's time is shared
// evenly by the guide steps it covers. GRASP and PLACE are drawn as the
// controller would run them (thesis Sec. 4.2.1): from the pre-image to the
// contact pose (IK from the pre-image: the tool pregrasp_distance forward for
// GRASP, lift down for PLACE), the object attached or released there, then
// on to the post-image. These two short pieces are only drawn, not planned
// or checked; if the IK does not converge the contact is the joint-space
// midpoint.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <map>
#include <optional>

#include <ltlmp/motion/ik.hpp>
#include <ltlmp/motion/mesh.hpp>

#include "parts.hpp"
#include "scene_json.hpp"

namespace ltlmp::viewer::detail {

void append_number(std::string& out, double x) {
  double r = std::round(x * 1e6) / 1e6;
  if (r == 0) r = 0;  // no "-0"
  auto s = fmt::format("{:.6f}", r);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  out += s;
}

namespace {

using Configuration = motion::Configuration;

// The largest joint change (max norm), the short way round for a continuous
// joint: the replay moves the arm as the planner and validate do.
double joint_distance(const motion::RobotModel& robot, const Configuration& a, const Configuration& b) {
  return robot.max_difference(a, b);
}

struct Sampler {
  const motion::World& w;
  const PageOptions& opt;
  std::vector<double> t;
  std::vector<int> step, held, grasp;
  std::vector<Configuration> q;
  int grasp_now = 0;  // how the held object is held (its grasp)

  void emit(const Configuration& c, double dt, int st, int h) {
    t.push_back(t.empty() ? 0.0 : t.back() + dt);
    q.push_back(c);
    step.push_back(st);
    held.push_back(h);
    grasp.push_back(h >= 0 ? grasp_now : 0);
  }
  // From the last sample to `to`, in pieces of at most max_sample_step.
  void go(const Configuration& to, int st, int h) {
    if (q.empty()) {
      emit(to, 0, st, h);
      return;
    }
    const Configuration from = q.back();
    const double d = joint_distance(w.robot, from, to);
    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(d / opt.max_sample_step)));
    const double dt = d / opt.joint_speed / static_cast<double>(pieces);
    for (std::size_t k = 1; k <= pieces; ++k) {
      Configuration c(from.size());
      const double a = static_cast<double>(k) / static_cast<double>(pieces);
      w.robot.interpolate(from, to, a, c);
      if (k == pieces) c = to;  // exact endpoint
      emit(c, dt, st, h);
    }
  }
  void pause(double seconds, int st, int h) { emit(q.back(), seconds, st, h); }
};

}  // namespace

Timeline motion_timeline(const motion::World& w, const planner::PlanFile& plan, const PageOptions& opt) {
  if (!w.arms.empty()) return motion_timeline_arms(w, plan, opt);
  Timeline out;
  const std::size_t n = plan.steps.size();
  out.step_t0.assign(n, 0);
  out.step_t1.assign(n, 0);

  // Static scene.
  auto& sc = out.scene;
  MeshTable meshes{opt.mesh_triangles, nlohmann::json::array(), {}};
  auto& robot = sc["robot"];
  robot["name"] = w.robot.name();
  // Chain frames 0..dof, one frame per finger (the tool's chain frame slid
  // along the closing axis by the finger's share of the opening), the tool.
  const std::size_t nf = w.fingers ? w.fingers->bodies.size() : 0;
  robot["frames"] = w.robot.dof() + 2 + nf;
  auto& bodies = robot["bodies"] = nlohmann::json::array();
  for (std::size_t b = 0; b < w.robot.bodies().size(); ++b) {
    const auto& body = w.robot.bodies()[b];
    std::size_t frame = body.frame;
    for (std::size_t f = 0; f < nf; ++f)
      if (w.fingers->bodies[f] == b) frame = w.robot.dof() + 1 + f;
    nlohmann::json jb{{"link", body.link}, {"frame", frame},
                      {"gripper", b < w.gripper_body.size() && w.gripper_body[b]}};
    auto& shapes = jb["shapes"] = nlohmann::json::array();
    for (const auto& sh : body.shapes) {
      auto js = shape_json(sh, meshes);
      if (w.capsules && sh.kind == motion::Shape::Kind::cylinder) js["kind"] = "capsule";
      shapes.push_back(std::move(js));
    }
    bodies.push_back(std::move(jb));
  }
  add_world_parts(sc, w, meshes);
  sc["meshes"] = std::move(meshes.entries);

  // Motions by first step.
  std::vector<const planner::PlanMotion*> motion_at(n, nullptr);
  for (const auto& m : plan.motions) motion_at[m.first_step] = &m;
  auto object_of = [&](const std::string& name) { return static_cast<int>(*w.object_index(name)); };
  auto location_of = [&](const std::string& name) { return *w.location_index(name); };

  Sampler s{w, opt, {}, {}, {}, {}, {}};
  s.emit(w.home, 0, 0, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& st = plan.steps[i];
    const int holding = st.holding ? object_of(*st.holding) : -1;
    out.step_t0[i] = s.t.back();
    if (st.action == "MOVE" || st.action == "HOLD") {
      if (const auto* m = motion_at[i]) {
        const std::size_t first_sample = s.t.size();
        const double t0 = s.t.back();
        for (const auto& c : m->path) s.go(c, static_cast<int>(i), holding);
        if (s.t.back() - t0 < 0.2) s.pause(0.2 - (s.t.back() - t0), static_cast<int>(i), holding);
        const double t1 = s.t.back();
        const std::size_t count = m->last_step - m->first_step + 1;
        for (std::size_t k = 0; k < count; ++k) {
          out.step_t0[i + k] = t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(count);
          out.step_t1[i + k] = t0 + (t1 - t0) * static_cast<double>(k + 1) / static_cast<double>(count);
        }
        for (std::size_t k = first_sample; k < s.t.size(); ++k) {
          const double a = (s.t[k] - t0) / std::max(t1 - t0, 1e-9);
          s.step[k] = static_cast<int>(i + std::min(count - 1, static_cast<std::size_t>(a * static_cast<double>(count))));
        }
        i = m->last_step;
        continue;
      }
      s.pause(0.3, static_cast<int>(i), holding);  // a step no motion covers
    } else {
      const bool grasp = st.action == "GRASP";
      const std::size_t loc = location_of(st.ee);
      int obj = holding;
      if (grasp) {  // the object resting where the gripper is
        for (const auto& [name, at] : st.objects)
          if (at == st.ee) obj = object_of(name);
      }
      const Configuration pre = s.q.back();
      Configuration post = pre;
      // The image the motion ended at (the nearest pre-image): its post-image,
      // and for a GRASP the grasp the object is then held with.
      std::optional<std::size_t> best;
      if (obj >= 0) {
        const auto a = grasp ? motion::Action::grasp : motion::Action::place;
        const auto& pres = w.pre_images(a, loc, static_cast<std::size_t>(obj));
        for (std::size_t k = 0; k < pres.size(); ++k)
          if (!best || joint_distance(w.robot, pres[k], pre) < joint_distance(w.robot, pres[*best], pre)) best = k;
        const auto& posts = w.post_images(a, loc, static_cast<std::size_t>(obj));
        if (best && *best < posts.size()) post = posts[*best];
        if (grasp && best) s.grasp_now = static_cast<int>(w.image_grasp(loc, static_cast<std::size_t>(obj), *best));
      }
      if (i + 1 < n && motion_at[i + 1] && !motion_at[i + 1]->path.empty()) post = motion_at[i + 1]->path.front();
      const Configuration mid = contact(w, grasp, pre, post);
      s.go(mid, static_cast<int>(i), grasp ? -1 : obj);
      s.pause(0.15, static_cast<int>(i), grasp ? obj : -1);
      s.go(post, static_cast<int>(i), grasp ? obj : -1);
    }
    out.step_t1[i] = s.t.back();
  }
  out.duration = s.t.back();

  // Samples, written by hand: fixed 6 decimals keep the page small.
  const std::size_t dof = w.robot.dof();
  std::vector<Eigen::Isometry3d> frames(dof + 1);
  std::string& js = out.samples;
  js.reserve(s.t.size() * (dof + 2) * 7 * 10);
  auto list = [&](const char* key, const auto& v, bool number) {
    js += fmt::format("\"{}\":[", key);
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (k) js += ',';
      if (number)
        append_number(js, static_cast<double>(v[k]));
      else
        js += std::to_string(v[k]);
    }
    js += "],";
  };
  js += '{';
  list("t", s.t, true);
  list("step", s.step, false);
  list("held", s.held, false);
  list("grasp", s.grasp, false);
  js += "\"poses\":[";
  auto put = [&](const Eigen::Isometry3d& p, bool& first) {
    const Eigen::Quaterniond q(p.rotation());
    for (double v : {p.translation().x(), p.translation().y(), p.translation().z(), q.x(), q.y(), q.z(), q.w()}) {
      if (!first) js += ',';
      first = false;
      append_number(js, v);
    }
  };
  // The finger gap as CollisionScene has it: the held object's width, the
  // approach opening while a GRASP/PLACE step's object is not held, the
  // URDF's gap while travelling empty.
  const Eigen::Vector3d closing = w.robot.tool_offset().linear() * Eigen::Vector3d::Unit(w.grasp.closing_axis);
  auto step_object = [&](const planner::PlanStep& st) -> std::optional<std::size_t> {
    if (st.action == "PLACE" && st.holding) return w.object_index(*st.holding);
    if (st.action == "GRASP")
      for (const auto& [o, l] : st.objects)
        if (l == st.ee) return w.object_index(o);
    return std::nullopt;
  };
  auto opening = [&](std::size_t k) {
    if (s.held[k] >= 0)
      return w.holding_opening(static_cast<std::size_t>(s.held[k]), static_cast<std::size_t>(s.grasp[k]));
    if (s.step[k] >= 0 && static_cast<std::size_t>(s.step[k]) < plan.steps.size())
      if (const auto o = step_object(plan.steps[static_cast<std::size_t>(s.step[k])])) return w.approach_opening(*o);
    return w.fingers->rest_opening;
  };
  bool first = true;
  for (std::size_t k = 0; k < s.q.size(); ++k) {
    w.robot.forward(s.q[k], frames);
    for (const auto& f : frames) put(w.base_pose * f, first);
    if (nf > 0) {
      const double shift = 0.5 * (opening(k) - w.fingers->rest_opening);
      for (std::size_t f = 0; f < nf; ++f)
        put(w.base_pose * frames[dof] * Eigen::Translation3d(w.fingers->side[f] * shift * closing), first);
    }
    put(w.base_pose * frames[dof] * w.robot.tool_offset(), first);
  }
  js += "]}";
  return out;
}

}  // namespace ltlmp::viewer::detail
