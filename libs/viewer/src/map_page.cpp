// reach_map_json() / reach_map_html(): the reachability map page
// (map_page.hpp): the replay data of a plan without steps — the scene and
// one sample at the robot's home — with a `map` key the page draws.
#include <ltlmp/viewer/map_page.hpp>

#include <cmath>
#include <fmt/core.h>

#include <ltlmp/viewer/page.hpp>

#include "parts.hpp"

namespace ltlmp::viewer {

const char* map_colour(const std::string& c) {
  if (c == "both") return "#2ca02c";
  if (c == "top") return "#1f77b4";
  if (c == "side") return "#ff7f0e";
  return "#9e9e9e";
}

namespace {

double r6(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;
}
nlohmann::json vec(const Eigen::Vector3d& v) { return {r6(v.x()), r6(v.y()), r6(v.z())}; }

nlohmann::json kind_json(const motion::KindReach& k) {
  nlohmann::json j{{"offered", k.offered},
                   {"allowed", k.allowed},
                   {"reachable", k.reachable},
                   {"cause", k.offered && !k.reachable ? nlohmann::json(motion::to_string(k.cause)) : nlohmann::json(nullptr)}};
  if (!k.offered) return j;
  j["grasp"] = k.grasp;
  j["images"] = k.record.images;
  j["candidates"] = k.record.candidates;
  j["text"] = k.text;
  return j;
}

}  // namespace

std::string reach_map_json(const scene::Scenario& s, const motion::World& world, const motion::ReachMap& map,
                           const MapPageOptions& opt) {
  bool same = world.objects.size() == s.num_objects() && world.locations.size() == s.num_locations();
  for (std::size_t o = 0; same && o < s.num_objects(); ++o) same = world.objects[o].name == s.objects()[o].name;
  for (std::size_t l = 0; same && l < s.num_locations(); ++l) same = world.locations[l].name == s.locations()[l].name;
  if (!same) throw PlanMismatch(fmt::format("reach map: the world given is not scenario '{}''s", s.name()));
  if (map.object >= world.objects.size())
    throw PlanMismatch(fmt::format("reach map: its probe (object {}) is not an object of scenario '{}'", map.object,
                                   s.name()));
  const std::string probe = world.objects[map.object].name;

  // The scene and the robot at home: a plan of no steps.
  planner::PlanFile none;
  none.status = "map";
  PageOptions po;
  po.mesh_triangles = opt.mesh_triangles;
  detail::Timeline tl = detail::motion_timeline(world, none, po);

  nlohmann::json j;
  j["version"] = 1;
  j["title"] = opt.title.empty() ? fmt::format("{}: reachability map ({})", s.name(), probe) : opt.title;
  j["scenario"] = s.name();
  j["formula"] = "";
  j["semantics"] = none.semantics;
  j["abstraction"] = none.abstraction;
  j["status"] = "map";
  j["cost"] = nullptr;
  j["stats"] = nlohmann::json::object();
  j["mode"] = "3d";
  auto& nodes = j["nodes"] = nlohmann::json::array();
  for (std::uint32_t n = 0; n < s.num_nodes(); ++n) nodes.push_back(s.node_name(n));
  auto& locs = j["locations"] = nlohmann::json::array();
  for (const auto& l : s.locations()) locs.push_back({{"name", l.name}, {"labels", l.labels}});
  auto& objs = j["objects"] = nlohmann::json::array();
  for (const auto& o : s.objects()) objs.push_back(o.name);
  j["initial"] = nlohmann::json::array();
  for (const auto& o : s.objects()) j["initial"].push_back(o.at);
  j["robot_start"] = s.robot_start();
  j["layout"] = detail::schematic_layout(s);
  j["conjuncts"] = nlohmann::json::array();
  j["duration"] = 0;
  j["steps"] = nlohmann::json::array();
  j["scene"] = std::move(tl.scene);

  // The map.
  auto& m = j["map"];
  m["object"] = probe;
  m["probe"] = {{"kind", motion::to_string(world.objects[map.object].shape.kind)},
                {"size", vec(world.objects[map.object].shape.size)},
                {"approach", motion::to_string(world.objects[map.object].spec.approach)}};
  m["arms"] = map.arms;
  m["margin"] = r6(map.margin);
  m["seconds"] = std::round(map.seconds * 1e3) / 1e3;
  auto surface = [](const motion::SupportSurface& sf) {
    return nlohmann::json{{"name", sf.name},
                          {"obstacle", sf.obstacle},
                          {"centre", vec(sf.centre)},
                          {"u", vec(sf.u)},
                          {"v", vec(sf.v)},
                          {"length_u", r6(sf.length_u)},
                          {"length_v", r6(sf.length_v)},
                          {"spacing", r6(sf.spacing)},
                          {"points", sf.points},
                          {"stands_on", sf.stands_on},
                          {"probed", sf.probed}};
  };
  auto& surfaces = m["surfaces"] = nlohmann::json::array();
  for (const auto& sf : map.surfaces) surfaces.push_back(surface(sf));
  auto& skipped = m["skipped"] = nlohmann::json::array();
  for (const auto& sf : map.skipped) skipped.push_back(surface(sf));
  nlohmann::json counts{{"both", 0}, {"top", 0}, {"side", 0}, {"neither", 0}};
  auto& points = m["points"] = nlohmann::json::array();
  for (const auto& p : map.points) {
    const std::string c = motion::map_class(p);
    counts[c] = counts[c].get<int>() + 1;
    nlohmann::json jp{{"name", p.name}, {"xyz", vec(p.xyz)}, {"surface", p.surface}, {"class", c}};
    auto& arms = jp["arms"] = nlohmann::json::array();
    for (const auto& a : p.arms)
      arms.push_back({{"arm", a.arm},
                      {"yaw", r6(a.yaw)},
                      {"side", kind_json(a.side)},
                      {"top", kind_json(a.top)}});
    points.push_back(std::move(jp));
  }
  m["counts"] = counts;
  m["colours"] = {{"both", map_colour("both")},
                  {"top", map_colour("top")},
                  {"side", map_colour("side")},
                  {"neither", map_colour("neither")}};

  j["samples"] = "@samples@";
  std::string out = j.dump();
  const auto at = out.find("\"@samples@\"");
  out.replace(at, 11, tl.samples);
  return out;
}

std::string reach_map_html(const scene::Scenario& s, const motion::World& world, const motion::ReachMap& map,
                           const MapPageOptions& opt) {
  const std::string data = reach_map_json(s, world, map, opt);
  const std::string probe = map.object < world.objects.size() ? world.objects[map.object].name : "?";
  return detail::fill_page(opt.title.empty() ? fmt::format("{}: reachability map ({})", s.name(), probe) : opt.title,
                           data);
}

}  // namespace ltlmp::viewer
