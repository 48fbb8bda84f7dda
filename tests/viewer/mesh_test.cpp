// Mesh collision geometry on the page: the base64 encoder, and the scene's
// mesh table (each Mesh once, exact triangles or the convex hull by size)
// for the MeshPanda, whose links are STL meshes.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include <ltlmp/motion/mesh.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/viewer/page.hpp>

#include "base64.hpp"
#include "viewer_support.hpp"

using namespace ltlmp;
using test::make_plan;
using test::scenario_path;

namespace {

// An independent decoder (RFC 4648, padding required), to read the page.
std::vector<std::uint8_t> decode_base64(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  REQUIRE(text.size() % 4 == 0);
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < text.size(); i += 4) {
    int v[4];
    int pad = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = text[i + static_cast<std::size_t>(k)];
      if (c == '=') {
        REQUIRE(i + 4 == text.size());
        REQUIRE(k >= 2);
        v[k] = 0;
        ++pad;
      } else {
        REQUIRE(pad == 0);
        v[k] = value(c);
        REQUIRE(v[k] >= 0);
      }
    }
    const std::uint32_t n = (static_cast<std::uint32_t>(v[0]) << 18) | (static_cast<std::uint32_t>(v[1]) << 12) |
                            (static_cast<std::uint32_t>(v[2]) << 6) | static_cast<std::uint32_t>(v[3]);
    out.push_back(static_cast<std::uint8_t>(n >> 16));
    if (pad < 2) out.push_back(static_cast<std::uint8_t>((n >> 8) & 0xff));
    if (pad < 1) out.push_back(static_cast<std::uint8_t>(n & 0xff));
  }
  return out;
}

std::string b64(const std::string& s) {
  return viewer::detail::base64({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
}

// Little-endian float32 xyz and uint16/uint32 indices, as the page reads them.
std::vector<Eigen::Vector3f> decode_vertices(const nlohmann::json& entry) {
  const auto bytes = decode_base64(entry["vertices"].get<std::string>());
  REQUIRE(bytes.size() % 12 == 0);
  std::vector<Eigen::Vector3f> out(bytes.size() / 12);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      std::uint32_t u = 0;
      for (std::size_t b = 0; b < 4; ++b) u |= std::uint32_t{bytes[i * 12 + k * 4 + b]} << (8 * b);
      float f = 0;
      std::memcpy(&f, &u, 4);
      out[i][static_cast<Eigen::Index>(k)] = f;
    }
  return out;
}

std::vector<std::uint32_t> decode_indices(const nlohmann::json& entry) {
  const auto bytes = decode_base64(entry["indices"].get<std::string>());
  const std::size_t width = entry["index"] == "uint32" ? 4 : 2;
  REQUIRE((entry["index"] == "uint16" || entry["index"] == "uint32"));
  REQUIRE(bytes.size() % width == 0);
  std::vector<std::uint32_t> out(bytes.size() / width);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t b = 0; b < width; ++b) out[i] |= std::uint32_t{bytes[i * width + b]} << (8 * b);
  return out;
}

// The entry holds exactly these vertices (to float precision) and triangles.
void check_entry(const nlohmann::json& entry, const std::vector<Eigen::Vector3d>& vertices,
                 const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  const auto v = decode_vertices(entry);
  const auto t = decode_indices(entry);
  REQUIRE(v.size() == vertices.size());
  REQUIRE(entry["vertex_count"] == vertices.size());
  REQUIRE(t.size() == 3 * triangles.size());
  REQUIRE(entry["triangle_count"] == triangles.size());
  CHECK(entry["index"] == (vertices.size() > 65536 ? "uint32" : "uint16"));
  double worst = 0;
  for (std::size_t i = 0; i < v.size(); ++i) worst = std::max(worst, (v[i].cast<double>() - vertices[i]).norm());
  CHECK(worst < 1e-6);
  std::size_t mismatched = 0;
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) mismatched += t[3 * i + k] != triangles[i][k];
  CHECK(mismatched == 0);
}

struct MeshPanda {
  std::unique_ptr<scene::Scenario> scenario;
  planner::PlanFile plan;
  std::shared_ptr<const motion::World> world;
};

MeshPanda panda(const std::string& plan_name) {
  MeshPanda p;
  const auto file = make_plan(plan_name, "plan " + scenario_path("panda_table.yaml") + " --task deliver");
  auto s = scene::load_scenario_file(scenario_path("panda_table.yaml"));
  REQUIRE(s);
  p.scenario = std::make_unique<scene::Scenario>(*s.scenario);
  auto pf = planner::read_plan_file(file);
  REQUIRE(pf);
  p.plan = *pf.plan;
  p.world = motion::load_world(scenario_path("panda_table.yaml"));  // with images: GRASP/PLACE are drawn by them
  return p;
}

}  // namespace

TEST_CASE("viewer: base64 is RFC 4648's", "[viewer]") {
  // RFC 4648 section 10.
  CHECK(b64("").empty());
  CHECK(b64("f") == "Zg==");
  CHECK(b64("fo") == "Zm8=");
  CHECK(b64("foo") == "Zm9v");
  CHECK(b64("foob") == "Zm9vYg==");
  CHECK(b64("fooba") == "Zm9vYmE=");
  CHECK(b64("foobar") == "Zm9vYmFy");
  // Every byte value, at every offset modulo 3, round trips; both ends of
  // the alphabet appear.
  std::vector<std::uint8_t> all;
  for (int k = 0; k < 3; ++k)
    for (int b = 0; b < 256; ++b) all.push_back(static_cast<std::uint8_t>((b * 7 + k) & 0xff));
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{3}, all.size() - 1, all.size()}) {
    const std::vector<std::uint8_t> part(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n));
    const auto text = viewer::detail::base64(part);
    CHECK(text.size() == (n + 2) / 3 * 4);
    CHECK(decode_base64(text) == part);
  }
  CHECK(viewer::detail::base64(std::vector<std::uint8_t>{0xfb, 0xff, 0xbf}) == "+/+/");
  std::string appended = "x";
  viewer::detail::append_base64(appended, std::vector<std::uint8_t>{0, 0, 0});
  CHECK(appended == "xAAAA");
  // Little-endian packing, whatever the host.
  std::vector<std::uint8_t> le;
  viewer::detail::append_le(le, 1.0f);
  viewer::detail::append_le(le, std::uint16_t{0x1234});
  viewer::detail::append_le(le, std::uint32_t{0x89abcdef});
  CHECK(le == std::vector<std::uint8_t>{0x00, 0x00, 0x80, 0x3f, 0x34, 0x12, 0xef, 0xcd, 0xab, 0x89});
}

TEST_CASE("viewer: the MeshPanda's page carries each link mesh once and exactly in a table its shapes index", "[viewer]") {
  const auto p = panda("panda_deliver_mesh.json");
  REQUIRE(p.plan.status == "solved");
  const auto& w = *p.world;
  const auto j = nlohmann::json::parse(viewer::replay_json(*p.scenario, p.plan, &w));
  REQUIRE(j["mode"] == "3d");
  const auto& sc = j["scene"];
  const auto& meshes = sc["meshes"];

  // The distinct meshes of the robot: link0..link7 and the hand.
  std::map<const motion::Mesh*, std::string> distinct;
  for (const auto& b : w.robot.bodies())
    for (const auto& sh : b.shapes)
      if (sh.kind == motion::Shape::Kind::mesh)
        distinct[sh.mesh.get()] = std::filesystem::path(sh.mesh->source).filename().string();
  REQUIRE(distinct.size() == 9);
  REQUIRE(meshes.size() == distinct.size());  // the obstacles and objects are primitives
  std::set<std::string> names;
  for (const auto& e : meshes) names.insert(e["name"].get<std::string>());
  CHECK(names == std::set<std::string>{"link0.stl", "link1.stl", "link2.stl", "link3.stl", "link4.stl", "link5.stl",
                                       "link6.stl", "link7.stl", "hand.stl"});

  // Every mesh shape of every body references a valid entry holding that
  // body's mesh (small meshes: the exact triangles), at the shape's pose.
  const auto& bodies = sc["robot"]["bodies"];
  REQUIRE(bodies.size() == w.robot.bodies().size());
  std::set<std::size_t> used;
  std::size_t mesh_shapes = 0;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const auto& body = w.robot.bodies()[b];
    REQUIRE(bodies[b]["shapes"].size() == body.shapes.size());
    for (std::size_t s = 0; s < body.shapes.size(); ++s) {
      const auto& js = bodies[b]["shapes"][s];
      const auto& sh = body.shapes[s];
      INFO(body.link << " shape " << s);
      if (sh.kind != motion::Shape::Kind::mesh) {
        CHECK_FALSE(js.contains("mesh"));
        continue;
      }
      ++mesh_shapes;
      REQUIRE(js["kind"] == "mesh");
      REQUIRE(js["mesh"].is_number_unsigned());
      const auto k = js["mesh"].get<std::size_t>();
      REQUIRE(k < meshes.size());
      used.insert(k);
      const auto& e = meshes[k];
      CHECK(e["name"] == distinct[sh.mesh.get()]);
      CHECK(e["hull"] == false);
      CHECK(sh.mesh->triangles.size() <= 20000);
      check_entry(e, sh.mesh->vertices, sh.mesh->triangles);
      CHECK(test::page_pose(js["pose"]).isApprox(sh.pose, 1e-5));
    }
  }
  CHECK(mesh_shapes == 9);
  CHECK(used.size() == meshes.size());  // no entry nobody uses

  // Compact: the page's data is not pretty-printed and the arrays are text
  // of base64, not numbers.
  const std::string page = viewer::page_html(*p.scenario, p.plan, &w);
  CHECK(page.find("\"meshes\":[{") != std::string::npos);
  CHECK(page.find("\n  \"") == std::string::npos);
}

TEST_CASE("viewer: a mesh above the triangle limit is drawn as its convex hull", "[viewer]") {
  const auto p = panda("panda_deliver_hull.json");
  viewer::PageOptions o;
  o.mesh_triangles = 250;  // link0, link6, link7 and the hand have 200, link1..link5 300
  const auto j = nlohmann::json::parse(viewer::replay_json(*p.scenario, p.plan, p.world.get(), o));
  const auto& meshes = j["scene"]["meshes"];
  REQUIRE(meshes.size() == 9);
  std::size_t hulls = 0;
  const auto& bodies = p.world->robot.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b)
    for (std::size_t s = 0; s < bodies[b].shapes.size(); ++s) {
      const auto& sh = bodies[b].shapes[s];
      if (sh.kind != motion::Shape::Kind::mesh) continue;
      INFO(bodies[b].link);
      const auto& e = meshes[j["scene"]["robot"]["bodies"][b]["shapes"][s]["mesh"].get<std::size_t>()];
      const bool hull = sh.mesh->triangles.size() > 250;
      CHECK(e["hull"] == hull);
      if (hull) {
        ++hulls;
        REQUIRE_FALSE(sh.mesh->hull_triangles.empty());
        check_entry(e, sh.mesh->hull_vertices, sh.mesh->hull_triangles);
      } else {
        check_entry(e, sh.mesh->vertices, sh.mesh->triangles);
      }
    }
  CHECK(hulls == 5);
  // The hulls are smaller than the meshes.
  const auto exact = nlohmann::json::parse(viewer::replay_json(*p.scenario, p.plan, p.world.get()));
  CHECK(meshes.dump().size() < exact["scene"]["meshes"].dump().size());
}

TEST_CASE("viewer: mesh obstacles and objects share the table, an object's shape pose recentres its mesh",
          "[viewer]") {
  const auto p = panda("panda_deliver_objects.json");
  motion::World w = *p.world;
  // The block becomes link7's mesh (recentred as load_world does for a mesh
  // object), and a second obstacle the hand's: both already in the table.
  std::shared_ptr<const motion::Mesh> link7, hand;
  for (const auto& b : w.robot.bodies())
    for (const auto& sh : b.shapes)
      if (sh.kind == motion::Shape::Kind::mesh) {
        const auto name = std::filesystem::path(sh.mesh->source).filename().string();
        if (name == "link7.stl") link7 = sh.mesh;
        if (name == "hand.stl") hand = sh.mesh;
      }
  REQUIRE(link7);
  REQUIRE(hand);
  const auto block = *w.object_index("block");
  w.objects[block].shape = motion::Shape::from_mesh(link7);
  w.objects[block].shape.pose.translation() = -link7->bounds.center();
  motion::Obstacle ob = w.obstacles.front();
  ob.name = "hand_on_the_table";
  ob.shape = motion::Shape::from_mesh(hand);
  ob.shape.pose = Eigen::Translation3d(0.3, 0.6, 0.1) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  w.obstacles.push_back(ob);

  const auto j = nlohmann::json::parse(viewer::replay_json(*p.scenario, p.plan, &w));
  const auto& sc = j["scene"];
  REQUIRE(sc["meshes"].size() == 9);  // still each mesh once
  auto entry_named = [&](const std::string& name) {
    for (std::size_t k = 0; k < sc["meshes"].size(); ++k)
      if (sc["meshes"][k]["name"] == name) return k;
    FAIL("no mesh entry " << name);
    return std::size_t{0};
  };
  const auto& jo = sc["objects"][block];
  CHECK(jo["name"] == "block");
  CHECK(jo["kind"] == "mesh");
  CHECK(jo["mesh"] == entry_named("link7.stl"));
  CHECK(test::page_pose(jo["pose"]).isApprox(w.objects[block].shape.pose, 1e-6));
  CHECK((test::page_pose(jo["pose"]).translation() + link7->bounds.center()).norm() < 1e-6);
  const auto& jb = sc["obstacles"].back();
  CHECK(jb["name"] == "hand_on_the_table");
  CHECK(jb["kind"] == "mesh");
  CHECK(jb["mesh"] == entry_named("hand.stl"));
  CHECK(test::page_pose(jb["pose"]).isApprox(ob.shape.pose, 1e-6));
  // Primitive objects keep their (identity) pose and have no mesh.
  const auto& cup = sc["objects"][*w.object_index("cup")];
  CHECK(cup["kind"] == "cylinder");
  CHECK_FALSE(cup.contains("mesh"));
  CHECK(test::page_pose(cup["pose"]).isApprox(Eigen::Isometry3d::Identity(), 1e-9));
}
