#pragma once
// Internal: reading geometry: keys (docs/geometry.md) -- the reader with its
// error messages, the robot, its arms, fingers, grasp specs and handoff
// sites -- for load_world (world.cpp), which assembles the World from them.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <ltlmp/detail/yaml_keys.hpp>

#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/mesh.hpp"
#include "ltlmp/motion/point_cloud.hpp"
#include "ltlmp/motion/world.hpp"

namespace ltlmp::motion::detail {

inline std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// Slack on joint limits for the values a scenario or SRDF gives (home,
// group_state): rounding, not a way round the limits.
inline constexpr double kLimitTolerance = 1e-9;

struct Reader {
  std::string file;  // for messages
  // For mesh: keys: the file they are written in and where packages are.
  std::filesystem::path referrer;
  const PackagePaths* packages = nullptr;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw GeometryError(file + ": " + key + ": " + what);
  }

  void only_keys(const YAML::Node& n, const std::string& key, std::initializer_list<const char*> allowed) const {
    if (!n.IsMap()) fail(key, "expected a mapping");
    for (const auto& kv : n) {
      const auto k = kv.first.as<std::string>();
      bool ok = false;
      std::string list;
      for (const char* a : allowed) {
        ok = ok || k == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!ok) fail(key, "unknown key '" + k + "' (expected one of: " + list + ")");
    }
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n || !n.IsScalar()) fail(key, "expected a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(key, "expected a finite number");
    return v;
  }

  double positive(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v > 0.0)) fail(key, "expected a positive number, got " + n.Scalar());
    return v;
  }

  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n || !n.IsScalar() || n.Scalar().empty()) fail(key, "expected a non-empty string");
    return n.Scalar();
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& key, std::size_t size) const {
    if (!n || !n.IsSequence()) fail(key, "expected a list of " + std::to_string(size) + " numbers");
    if (size != 0 && n.size() != size)
      fail(key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(n.size()));
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i) out.push_back(number(n[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }

  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& key) const {
    auto v = numbers(n, key, 3);
    return {v[0], v[1], v[2]};
  }

  // A point-cloud obstacle: points: FILE (a path or package:// URI; PLY,
  // PCD or XYZ), resolution: m (default 0.01, the voxel side it is
  // down-sampled to).
  Shape cloud(const YAML::Node& n, const std::string& key) const {
    double res = 0.01;
    if (const auto rn = n["resolution"]) res = positive(rn, key + ".resolution");
    const auto uri = string(n["points"], key + ".points");
    try {
      return Shape::from_cloud(load_point_cloud(resolve_resource(uri, referrer, packages ? *packages : PackagePaths{}), res));
    } catch (const GeometryError& e) {
      fail(key + ".points", e.what());
    }
  }

  // A shape from one of the keys box: [x,y,z], cylinder: [r, length], sphere:
  // r, mesh: FILE (a path or package:// URI, with scale: s or [x, y, z]).
  Shape shape(const YAML::Node& n, const std::string& key) const {
    int kinds = 0;
    Shape s;
    if (n["mesh"]) {
      ++kinds;
      Eigen::Vector3d scale = Eigen::Vector3d::Ones();
      if (const auto sc = n["scale"]) {
        if (sc.IsScalar()) scale.setConstant(positive(sc, key + ".scale"));
        else {
          scale = vec3(sc, key + ".scale");
          for (std::size_t i = 0; i < 3; ++i) positive(sc[i], key + ".scale");
        }
      }
      const auto uri = string(n["mesh"], key + ".mesh");
      try {
        s = Shape::from_mesh(load_mesh(resolve_resource(uri, referrer, packages ? *packages : PackagePaths{}), scale));
      } catch (const GeometryError& e) {
        fail(key + ".mesh", e.what());
      }
    } else if (n["scale"]) {
      fail(key + ".scale", "only a mesh has a scale");
    }
    if (n["box"]) {
      ++kinds;
      auto v = numbers(n["box"], key + ".box", 3);
      for (std::size_t i = 0; i < 3; ++i) positive(n["box"][i], key + ".box");
      s = Shape::box(v[0], v[1], v[2]);
    }
    if (n["cylinder"]) {
      ++kinds;
      numbers(n["cylinder"], key + ".cylinder", 2);
      s = Shape::cylinder(positive(n["cylinder"][0], key + ".cylinder radius"),
                          positive(n["cylinder"][1], key + ".cylinder length"));
    }
    if (n["sphere"]) {
      ++kinds;
      s = Shape::sphere(positive(n["sphere"], key + ".sphere"));
    }
    if (kinds != 1)
      fail(key, "expected exactly one of box: [x, y, z], cylinder: [radius, length], sphere: radius, mesh: FILE");
    return s;
  }

  int axis(const YAML::Node& n, const std::string& key) const {
    const auto v = string(n, key);
    if (v == "x") return 0;
    if (v == "y") return 1;
    if (v == "z") return 2;
    fail(key, "expected x, y or z, got '" + v + "'");
  }
};

YAML::Node load_yaml(const std::filesystem::path& path, const std::string& what);
std::filesystem::path relative_to(const std::filesystem::path& file, const std::string& p);
void read_skip_list(const Reader& r, const YAML::Node& list, const std::string& key, const RobotModel& robot,
                    std::vector<std::pair<std::size_t, std::size_t>>& out);
void read_grasp_spec(const Reader& r, const YAML::Node& n, const std::string& key, GraspSpec& spec);
void read_fingers(const Reader& r, const YAML::Node& fn, const std::string& key, World& w,
                  const std::filesystem::path& urdf, const RobotLoadOptions& ro);

// geometry.robot, or one arm of it (the arm's keys over the robot's): the
// chain, its bodies' checks and its home into w.
struct RobotRead {
  RobotLoadOptions ro;
  std::filesystem::path urdf;
};
// `inherited`: the keys an arm takes from geometry.robot (read_arm_specs),
// named there in errors; the others under `key`.
// One arm of geometry.robot.arms: its name, the robot's keys with the
// arm's over them (fixed_joints merged), and what only an arm has.
struct ArmSpec {
  std::string name, key;
  YAML::Node merged;
  std::set<std::string> inherited;  // merged's keys that only geometry.robot gives
  std::optional<Eigen::Vector2d> approach_from;
  double grasp_shift = 0.0;
};

// `inherited`: the keys an arm takes from geometry.robot (read_arm_specs),
// named there in errors; the others under `key`.
RobotRead read_robot(const Reader& r, const YAML::Node& rb, const std::string& key, const std::filesystem::path& gfile,
                     const PackagePaths& packages, World& w, const std::set<std::string>& inherited = {});
std::vector<ArmSpec> read_arm_specs(const Reader& r, const YAML::Node& rb, const YAML::Node& root);
void link_arms(const Reader& r, const std::vector<std::shared_ptr<World>>& arms);
void read_handoff_sites(const Reader& r, const YAML::Node& hs, const YAML::Node& root, std::vector<Location>& out);

}  // namespace ltlmp::motion::detail
