// Scenario loader: every check of contracts §4, with errors that name the key,
// the value and what would be valid. Builds into a local ScenarioBuilder, so a
// refused file changes nothing.
#include <ltlmp/scene/load.hpp>

#include <ltlmp/detail/read_file.hpp>

#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include <ltlmp/detail/yaml_keys.hpp>
#include <ltlmp/ltl/parse.hpp>

#include "builder.hpp"

namespace ltlmp::scene {
namespace {

struct Refused {
  std::string message;
};

[[noreturn]] void refuse(const std::string& key, const std::string& msg) {
  throw Refused{key + ": " + msg};
}

std::string join(const std::vector<std::string>& xs) {
  std::string out;
  for (const auto& x : xs) out += (out.empty() ? "" : ", ") + x;
  return out;
}

bool is_identifier(const std::string& s) {
  if (s.empty()) return false;
  auto head = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (!head(s[0])) return false;
  for (char c : s)
    if (!head(c) && !(c >= '0' && c <= '9') && c != '.') return false;
  return true;
}

std::string scalar(const YAML::Node& n, const std::string& key) {
  if (!n.IsDefined() || n.IsNull()) refuse(key, "missing value (expected a string)");
  if (!n.IsScalar()) refuse(key, "expected a string");
  return n.as<std::string>();
}

std::string name_of(const YAML::Node& n, const std::string& key) {
  std::string s = scalar(n, key);
  if (!is_identifier(s))
    refuse(key, "'" + s + "' is not a valid name (letters, digits, '_' and '.', not starting with a digit)");
  return s;
}

void only_keys(const YAML::Node& map, const std::string& key, std::initializer_list<const char*> allowed) {
  if (!map.IsMap()) refuse(key, "expected a map");
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    bool ok = false;
    std::vector<std::string> valid;
    for (const char* a : allowed) {
      valid.emplace_back(a);
      ok = ok || k == a;
    }
    if (!ok) refuse(key.empty() ? k : key + "." + k, "unknown key (valid keys: " + join(valid) + ")");
  }
}

Scenario build(const YAML::Node& root, const std::filesystem::path& file) {
  ScenarioBuilder b;
  b.path() = file;
  if (!root.IsMap()) refuse("(top level)", "expected a map with keys name, locations, objects, ...");
  only_keys(root, "", {"name", "locations", "objects", "robot", "location_graph", "tasks", "geometry"});

  b.name() = root["name"] ? scalar(root["name"], "name") : file.stem().string();

  // Locations of interest.
  const YAML::Node locs = root["locations"];
  if (!locs || !locs.IsSequence() || locs.size() == 0)
    refuse("locations", "expected a non-empty list of {name, labels}");
  std::set<std::string> node_names;
  for (std::size_t i = 0; i < locs.size(); ++i) {
    const std::string key = "locations[" + std::to_string(i) + "]";
    only_keys(locs[i], key, {"name", "labels"});
    Location l;
    l.name = name_of(locs[i]["name"], key + ".name");
    if (!node_names.insert(l.name).second)
      refuse(key + ".name", "duplicate location '" + l.name + "' (location names must be unique)");
    if (const YAML::Node labels = locs[i]["labels"]) {
      if (!labels.IsSequence()) refuse(key + ".labels", "expected a list of labels");
      for (std::size_t j = 0; j < labels.size(); ++j)
        l.labels.push_back(name_of(labels[j], key + ".labels[" + std::to_string(j) + "]"));
    }
    b.locations().push_back(std::move(l));
  }
  for (std::size_t i = 0; i < b.locations().size(); ++i)
    for (std::size_t j = 0; j < b.locations()[i].labels.size(); ++j) {
      const std::string& lab = b.locations()[i].labels[j];
      for (const Location& other : b.locations())
        if (other.name == lab && other.name != b.locations()[i].name)
          refuse("locations[" + std::to_string(i) + "].labels[" + std::to_string(j) + "]",
                 "label '" + lab + "' is the name of another location (labels must differ from other locations' names)");
    }
  auto location_names = [&] {
    std::vector<std::string> v;
    for (const auto& l : b.locations()) v.push_back(l.name);
    return v;
  };

  // Location graph.
  const auto L = static_cast<std::uint32_t>(b.locations().size());
  std::vector<std::pair<std::string, std::string>> edges;
  if (const YAML::Node g = root["location_graph"]) {
    only_keys(g, "location_graph", {"intermediate", "edges"});
    if (const YAML::Node inter = g["intermediate"]) {
      if (!inter.IsSequence()) refuse("location_graph.intermediate", "expected a list of names");
      for (std::size_t i = 0; i < inter.size(); ++i) {
        const std::string key = "location_graph.intermediate[" + std::to_string(i) + "]";
        std::string n = name_of(inter[i], key);
        if (!node_names.insert(n).second)
          refuse(key, "duplicate node '" + n + "' (intermediate areas and locations need distinct names)");
        b.intermediates().push_back(n);
      }
    }
    if (const YAML::Node es = g["edges"]) {
      if (!es.IsSequence()) refuse("location_graph.edges", "expected a list of [NODE, NODE] pairs");
      for (std::size_t i = 0; i < es.size(); ++i) {
        const std::string key = "location_graph.edges[" + std::to_string(i) + "]";
        if (!es[i].IsSequence() || es[i].size() != 2) refuse(key, "expected a pair [NODE, NODE]");
        edges.emplace_back(scalar(es[i][0], key + "[0]"), scalar(es[i][1], key + "[1]"));
      }
    } else {
      for (const auto& l : b.locations())
        for (const auto& m : b.intermediates()) edges.emplace_back(l.name, m);
    }
  } else {
    if (node_names.count("I"))
      refuse("locations", "a location is named 'I', the default intermediate area; give a location_graph");
    b.intermediates().push_back("I");
    for (const auto& l : b.locations()) edges.emplace_back(l.name, "I");
  }
  b.adjacency().assign(b.locations().size() + b.intermediates().size(), {});
  auto node_of = [&](const std::string& n) -> std::optional<std::uint32_t> {
    for (std::uint32_t i = 0; i < L; ++i)
      if (b.locations()[i].name == n) return i;
    for (std::uint32_t i = 0; i < b.intermediates().size(); ++i)
      if (b.intermediates()[i] == n) return L + i;
    return std::nullopt;
  };
  auto all_nodes = [&] {
    auto v = location_names();
    v.insert(v.end(), b.intermediates().begin(), b.intermediates().end());
    return v;
  };
  for (std::size_t i = 0; i < edges.size(); ++i) {
    auto u = node_of(edges[i].first), v = node_of(edges[i].second);
    const std::string key = "location_graph.edges[" + std::to_string(i) + "]";
    if (!u) refuse(key + "[0]", "unknown node '" + edges[i].first + "' (valid nodes: " + join(all_nodes()) + ")");
    if (!v) refuse(key + "[1]", "unknown node '" + edges[i].second + "' (valid nodes: " + join(all_nodes()) + ")");
    if (*u == *v) refuse(key, "self-loop on '" + edges[i].first + "'");
    b.adjacency()[*u].push_back(*v);
    b.adjacency()[*v].push_back(*u);
  }

  // Objects.
  if (const YAML::Node objs = root["objects"]) {
    if (!objs.IsSequence()) refuse("objects", "expected a list of {name, at}");
    std::set<std::string> obj_names;
    std::vector<int> occupied(L, -1);
    for (std::size_t i = 0; i < objs.size(); ++i) {
      const std::string key = "objects[" + std::to_string(i) + "]";
      only_keys(objs[i], key, {"name", "at"});
      Object o;
      o.name = name_of(objs[i]["name"], key + ".name");
      if (!obj_names.insert(o.name).second)
        refuse(key + ".name", "duplicate object '" + o.name + "' (object names must be unique)");
      const std::string at = scalar(objs[i]["at"], key + ".at");
      auto n = node_of(at);
      if (!n || *n >= L)
        refuse(key + ".at", "'" + at + "' is not a location of interest (valid: " + join(location_names()) + ")");
      if (occupied[*n] >= 0)
        refuse(key + ".at", "location '" + at + "' already holds object '" +
                                b.objects()[static_cast<std::size_t>(occupied[*n])].name +
                                "' (at most one object per location)");
      occupied[*n] = static_cast<int>(i);
      o.at = *n;
      b.objects().push_back(std::move(o));
    }
  }

  // Robot: one arm (robot.at) or several (robot.arms, docs/scenarios.md "Arms").
  auto default_start = [&]() -> std::uint32_t {
    if (b.intermediates().empty())
      refuse("robot", "missing: there is no intermediate area to start from, so robot.at is required");
    return L;
  };
  auto node_list = [&](const YAML::Node& list, const std::string& key) {
    if (!list.IsSequence()) refuse(key, "expected a list of nodes");
    std::vector<bool> in(b.adjacency().size(), false);
    for (std::size_t j = 0; j < list.size(); ++j) {
      const std::string k = key + "[" + std::to_string(j) + "]";
      const std::string name = scalar(list[j], k);
      auto n = node_of(name);
      if (!n) refuse(k, "unknown node '" + name + "' (valid nodes: " + join(all_nodes()) + ")");
      in[*n] = true;
    }
    return in;
  };
  if (const YAML::Node r = root["robot"]) {
    only_keys(r, "robot", {"at", "arms", "handoff"});
    if (r["arms"] && r["at"]) refuse("robot.at", "give either robot.at (one arm) or robot.arms, not both");
    if (r["handoff"] && !r["arms"]) refuse("robot.handoff", "a handoff needs two arms (robot.arms)");
    if (const YAML::Node arms = r["arms"]) {
      if (!arms.IsSequence() || arms.size() == 0) refuse("robot.arms", "expected a non-empty list of {name, at, reach}");
      if (arms.size() > kMaxArms)
        refuse("robot.arms", std::to_string(arms.size()) + " arms: at most " + std::to_string(kMaxArms) + " are supported");
      std::set<std::string> names;
      for (std::size_t i = 0; i < arms.size(); ++i) {
        const std::string key = "robot.arms[" + std::to_string(i) + "]";
        only_keys(arms[i], key, {"name", "at", "reach"});
        Arm a;
        a.name = name_of(arms[i]["name"], key + ".name");
        if (!names.insert(a.name).second) refuse(key + ".name", "duplicate arm '" + a.name + "' (arm names must be unique)");
        if (arms[i]["at"]) {
          const std::string at = scalar(arms[i]["at"], key + ".at");
          auto n = node_of(at);
          if (!n) refuse(key + ".at", "unknown node '" + at + "' (valid nodes: " + join(all_nodes()) + ")");
          a.start = *n;
        } else {
          a.start = default_start();
        }
        a.reach = arms[i]["reach"] ? node_list(arms[i]["reach"], key + ".reach")
                                   : std::vector<bool>(b.adjacency().size(), true);
        if (!a.reach[a.start])
          refuse(key + ".reach", "does not list '" + (a.start < L ? b.locations()[a.start].name : b.intermediates()[a.start - L]) +
                                     "', where the arm starts");
        b.arms().push_back(std::move(a));
      }
      b.declares_arms() = true;
      // Default handoff nodes: every node two arms reach.
      std::vector<bool> handoff(b.adjacency().size(), false);
      if (const YAML::Node h = r["handoff"]) {
        handoff = node_list(h, "robot.handoff");
        for (std::uint32_t k = 0; k < handoff.size(); ++k) {
          std::size_t reach = 0;
          for (const Arm& a : b.arms()) reach += a.reach[k] ? 1 : 0;
          if (handoff[k] && reach < 2)
            refuse("robot.handoff", "'" + (k < L ? b.locations()[k].name : b.intermediates()[k - L]) +
                                        "' is reached by fewer than two arms (a handoff needs both there)");
        }
      } else {
        for (std::uint32_t k = 0; k < handoff.size(); ++k) {
          std::size_t reach = 0;
          for (const Arm& a : b.arms()) reach += a.reach[k] ? 1 : 0;
          handoff[k] = reach >= 2;
        }
      }
      b.handoff() = std::move(handoff);
      b.robot_start() = b.arms()[0].start;
    } else {
      if (!r["at"]) refuse("robot", "expected robot.at (one arm) or robot.arms");
      const std::string at = scalar(r["at"], "robot.at");
      auto n = node_of(at);
      if (!n) refuse("robot.at", "unknown node '" + at + "' (valid nodes: " + join(all_nodes()) + ")");
      b.robot_start() = *n;
    }
  } else {
    b.robot_start() = default_start();
  }

  if (const YAML::Node g = root["geometry"]) {
    if (!g.IsMap()) refuse("geometry", "expected a map (defined by the motion layer, docs/scenarios.md)");
    YAML::Emitter e;
    e << g;
    b.geometry() = e.c_str();
    if (b.geometry().empty()) b.geometry() = "{}";
  }

  // Tasks are checked against the finished scenario (labels, objects).
  std::vector<std::pair<std::string, std::string>> tasks;
  if (const YAML::Node t = root["tasks"]) {
    if (!t.IsMap()) refuse("tasks", "expected a map NAME: FORMULA");
    for (const auto& kv : t) {
      const std::string name = kv.first.as<std::string>();
      for (const auto& [n, f] : tasks)
        if (n == name) refuse("tasks." + name, "duplicate task name");
      tasks.emplace_back(name, scalar(kv.second, "tasks." + name));
    }
  }
  b.tasks() = tasks;
  Scenario s = b.finish();
  for (const auto& [n, f] : tasks) {
    auto pr = ltl::parse(f);
    if (!pr) refuse("tasks." + n, ltl::excerpt(f) + ": " + pr.error_line());
    std::string err = s.check_formula(*pr.formula);
    if (!err.empty()) refuse("tasks." + n, err);
  }
  return s;
}

}  // namespace

LoadResult load_scenario_string(std::string_view yaml, std::string_view source) {
  try {
    const YAML::Node root = YAML::Load(std::string(yaml));
    if (const auto d = ::ltlmp::detail::find_duplicate_key(root)) return {std::nullopt, std::string(source) + ": " + d->message()};
    const std::filesystem::path p = source == "<string>" ? std::filesystem::path{} : std::filesystem::path(source);
    return {build(root, p), {}};
  } catch (const Refused& r) {
    return {std::nullopt, std::string(source) + ": " + r.message};
  } catch (const YAML::Exception& e) {
    return {std::nullopt, std::string(source) + ": YAML error at line " + std::to_string(e.mark.line + 1) +
                              ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg};
  }
}

LoadResult load_scenario_file(const std::filesystem::path& file) {
  const auto text = ltlmp::detail::read_file(file);
  if (!text) return {std::nullopt, file.string() + ": cannot open file"};
  return load_scenario_string(*text, file.string());
}

}  // namespace ltlmp::scene
