#include <ltlmp/sweep/sweep_file.hpp>

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <map>
#include <optional>
#include <set>
#include <yaml-cpp/yaml.h>

#include <ltlmp/detail/yaml_keys.hpp>
#include <ltlmp/product/strategy.hpp>
#include <ltlmp/motion/ompl_backend.hpp>
#include <ltlmp/scene/load.hpp>

namespace ltlmp::sweep {
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// The lists a sweep and each of its scenes may give.
struct Axes {
  std::vector<std::string> abstractions{"manipulation"}, searches{"dijkstra"}, planners{"RRTConnect"},
      reuse{"fresh"};
  std::vector<Budget> budgets{Budget{}};
  std::vector<std::uint32_t> seeds{1};
};

const std::vector<std::string> kAxisKeys = {"abstractions", "searches", "planners", "reuse", "budgets", "seeds"};

class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw SweepError(fmt::format("{}: {}: {}", file_.string(), where, what));
  }

  std::string scalar(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) fail(where, "expected a string");
    return n.Scalar();
  }

  double number(const YAML::Node& n, const std::string& where) const {
    if (n.IsScalar()) {
      try {
        return n.as<double>();
      } catch (const YAML::Exception&) {
      }
    }
    fail(where, fmt::format("expected a number, got '{}'", n.IsScalar() ? n.Scalar() : "a " + kind(n)));
  }

  std::uint32_t seed(const YAML::Node& n, const std::string& where) const {
    const double v = number(n, where);
    if (!(v >= 0 && v <= 4294967295.0) || std::floor(v) != v)
      fail(where, fmt::format("'{}': a seed is a whole number from 0 to 4294967295", n.Scalar()));
    return static_cast<std::uint32_t>(v);
  }

  std::vector<std::string> strings(const YAML::Node& n, const std::string& where,
                                   const std::vector<std::string>& valid) const {
    if (!n.IsSequence() || n.size() == 0) fail(where, "expected a non-empty list, e.g. [" + valid.front() + "]");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      std::string s = scalar(n[i], fmt::format("{}[{}]", where, i));
      if (!valid.empty() && std::find(valid.begin(), valid.end(), s) == valid.end())
        fail(where, fmt::format("unknown value '{}' (valid: {})", s, join(valid)));
      if (std::find(out.begin(), out.end(), s) != out.end()) fail(where, fmt::format("'{}' listed twice", s));
      out.push_back(std::move(s));
    }
    return out;
  }

  static std::string kind(const YAML::Node& n) {
    if (n.IsMap()) return "map";
    if (n.IsSequence()) return "list";
    if (n.IsNull()) return "null";
    return "scalar";
  }

  void read_axes(const YAML::Node& map, const std::string& where, Axes& axes) const {
    const std::string prefix = where.empty() ? "" : where + ".";
    if (auto n = map["abstractions"]) axes.abstractions = strings(n, prefix + "abstractions", abstraction_names());
    if (auto n = map["searches"]) axes.searches = strings(n, prefix + "searches", search_names());
    if (auto n = map["planners"]) {
      auto valid = motion::OmplBackend::planner_names();
      valid.insert(valid.begin(), "none");
      axes.planners = strings(n, prefix + "planners", valid);
    }
    if (auto n = map["reuse"]) axes.reuse = strings(n, prefix + "reuse", {"fresh", "roadmap"});
    if (auto n = map["budgets"]) {
      const std::string w = prefix + "budgets";
      if (!n.IsSequence() || n.size() == 0) fail(w, "expected a non-empty list, e.g. [{query_time: 1, time_limit: 60}]");
      axes.budgets.clear();
      for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string wi = fmt::format("{}[{}]", w, i);
        if (!n[i].IsMap()) fail(wi, "expected a map {query_time: SECONDS, time_limit: SECONDS}");
        Budget b;
        for (const auto& kv : n[i]) {
          const std::string key = scalar(kv.first, wi);
          if (key == "query_time")
            b.query_time_s = number(kv.second, wi + ".query_time");
          else if (key == "time_limit")
            b.time_limit_s = number(kv.second, wi + ".time_limit");
          else
            fail(wi, fmt::format("unknown key '{}' (valid: query_time, time_limit)", key));
        }
        if (!(b.query_time_s > 0) || !std::isfinite(b.query_time_s))
          fail(wi + ".query_time", fmt::format("{}: must be a positive number of seconds", b.query_time_s));
        if (!(b.time_limit_s > 0) || !std::isfinite(b.time_limit_s))
          fail(wi + ".time_limit", fmt::format("{}: must be a positive number of seconds", b.time_limit_s));
        if (std::find(axes.budgets.begin(), axes.budgets.end(), b) != axes.budgets.end())
          fail(wi, "the same budget listed twice");
        axes.budgets.push_back(b);
      }
    }
    if (auto n = map["seeds"]) {
      const std::string w = prefix + "seeds";
      axes.seeds.clear();
      if (n.IsMap()) {
        std::optional<std::uint32_t> from, to;
        for (const auto& kv : n) {
          const std::string key = scalar(kv.first, w);
          if (key == "from")
            from = seed(kv.second, w + ".from");
          else if (key == "to")
            to = seed(kv.second, w + ".to");
          else
            fail(w, fmt::format("unknown key '{}' (valid: from, to)", key));
        }
        if (!from || !to) fail(w, "a range needs both from and to, e.g. {from: 1, to: 50}");
        if (*from > *to) fail(w, fmt::format("from {} is after to {}", *from, *to));
        if (*to - *from >= 1'000'000) fail(w, "more than a million seeds");
        for (std::uint64_t s = *from; s <= *to; ++s) axes.seeds.push_back(static_cast<std::uint32_t>(s));
      } else if (n.IsSequence() && n.size() > 0) {
        for (std::size_t i = 0; i < n.size(); ++i) {
          const auto s = seed(n[i], fmt::format("{}[{}]", w, i));
          if (std::find(axes.seeds.begin(), axes.seeds.end(), s) != axes.seeds.end())
            fail(w, fmt::format("seed {} listed twice", s));
          axes.seeds.push_back(s);
        }
      } else {
        fail(w, "expected a non-empty list of seeds or a range {from: 1, to: 50}");
      }
    }
  }

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

std::string number_text(double v) { return fmt::format("{:g}", v); }

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

const std::vector<std::string>& search_names() {
  static const std::vector<std::string> names(product::strategy_names().begin(), product::strategy_names().end());
  return names;
}

const std::vector<std::string>& abstraction_names() {
  static const std::vector<std::string> names = {"manipulation", "naive", "multi"};
  return names;
}

Sweep load_sweep_file(const std::filesystem::path& file) {
  Reader rd(file);
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw SweepError(fmt::format("{}: cannot read the sweep file", file.string()));
  } catch (const YAML::Exception& e) {
    throw SweepError(fmt::format("{}:{}:{}: not valid YAML: {}", file.string(), e.mark.line + 1, e.mark.column + 1,
                                 e.msg));
  }
  if (const auto d = ::ltlmp::detail::find_duplicate_key(root))
    throw SweepError(fmt::format("{}: {}", file.string(), d->message()));
  if (!root.IsMap()) rd.fail("top level", "expected a map with keys name, scenes, ... (docs/benchmarking.md)");
  static const std::set<std::string> top = {"name",   "scenario_dir", "scenes", "abstractions", "searches",
                                            "planners", "reuse",      "budgets", "seeds"};
  for (const auto& kv : root) {
    const std::string key = rd.scalar(kv.first, "top level");
    if (!top.contains(key))
      rd.fail("top level", fmt::format("unknown key '{}' (valid: name, scenario_dir, scenes, abstractions, "
                                       "searches, planners, reuse, budgets, seeds)",
                                       key));
  }
  Sweep sweep;
  sweep.file = file;
  if (!root["name"]) rd.fail("name", "missing (the sweep's name, e.g. name: table51)");
  sweep.name = rd.scalar(root["name"], "name");
  if (sweep.name.empty() || sweep.name.find_first_of(" \t|/") != std::string::npos)
    rd.fail("name", fmt::format("'{}': a name is one word without '|' or '/'", sweep.name));
  std::filesystem::path dir = file.parent_path();
  if (auto n = root["scenario_dir"]) dir /= rd.scalar(n, "scenario_dir");
  Axes global;
  rd.read_axes(root, "", global);
  const YAML::Node scenes = root["scenes"];
  if (!scenes || !scenes.IsSequence() || scenes.size() == 0)
    rd.fail("scenes", "expected a non-empty list of {file: SCENARIO.yaml, tasks: [NAME, ...]}");

  std::set<std::string> ids;
  std::map<std::string, std::filesystem::path> scene_files;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string w = fmt::format("scenes[{}]", i);
    const YAML::Node sc = scenes[i];
    if (!sc.IsMap()) rd.fail(w, "expected a map {file: SCENARIO.yaml, tasks: [NAME, ...]}");
    for (const auto& kv : sc) {
      const std::string key = rd.scalar(kv.first, w);
      if (key != "name" && key != "file" && key != "tasks" &&
          std::find(kAxisKeys.begin(), kAxisKeys.end(), key) == kAxisKeys.end())
        rd.fail(w, fmt::format("unknown key '{}' (valid: name, file, tasks, abstractions, searches, planners, "
                               "reuse, budgets, seeds)",
                               key));
    }
    if (!sc["file"]) rd.fail(w, "missing key 'file' (a scenario file, docs/scenarios.md)");
    const std::filesystem::path scenario = dir / rd.scalar(sc["file"], w + ".file");
    const std::string name =
        sc["name"] ? rd.scalar(sc["name"], w + ".name") : scenario.stem().string();
    if (name.empty() || name.find('|') != std::string::npos)
      rd.fail(w + ".name", fmt::format("'{}': a scene name is not empty and has no '|'", name));
    if (auto it = scene_files.find(name); it != scene_files.end() && it->second != scenario)
      rd.fail(w + ".name", fmt::format("'{}' already names {}", name, it->second.string()));
    scene_files[name] = scenario;
    auto loaded = scene::load_scenario_file(scenario);
    if (!loaded) rd.fail(w + ".file", loaded.error);
    const scene::Scenario& s = *loaded.scenario;
    if (!sc["tasks"]) rd.fail(w, "missing key 'tasks' (names in the scenario's tasks: map)");
    std::vector<std::string> task_names;
    for (const auto& [t, f] : s.tasks()) task_names.push_back(t);
    if (task_names.empty()) rd.fail(w + ".tasks", fmt::format("{} has no tasks: map", scenario.string()));
    const auto tasks = rd.strings(sc["tasks"], w + ".tasks", task_names);
    Axes axes = global;
    rd.read_axes(sc, w, axes);
    if (!s.has_geometry())
      for (const auto& p : axes.planners)
        if (p != "none")
          rd.fail(w + ".planners",
                  fmt::format("'{}': {} has no geometry: key, so its runs are task planning only (planners: [none])",
                              p, scenario.string()));
    for (const auto& task : tasks)
      for (const auto& abstraction : axes.abstractions)
        for (const auto& budget : axes.budgets)
          for (const auto seed : axes.seeds)
            for (const auto& search : axes.searches)
              for (const auto& reuse : axes.reuse)
                for (const auto& planner : axes.planners) {
                  // Reuse is a motion layer option: a task-level run has one.
                  if (planner == "none" && reuse != axes.reuse.front()) continue;
                  Run r;
                  r.index = sweep.runs.size();
                  r.scene = name;
                  r.scenario = scenario;
                  r.task = task;
                  r.abstraction = abstraction;
                  r.search = search;
                  r.planner = planner;
                  r.reuse = planner == "none" ? "none" : reuse;
                  r.budget = budget;
                  r.seed = seed;
                  r.id = fmt::format("{}|{}|{}|{}|{}|{}|q={}|t={}|seed={}", name, task, abstraction, search,
                                     planner, r.reuse, number_text(budget.query_time_s),
                                     number_text(budget.time_limit_s), seed);
                  if (!ids.insert(r.id).second) rd.fail(w, fmt::format("run '{}' comes twice", r.id));
                  sweep.runs.push_back(std::move(r));
                }
  }
  // Slots: the runs ordered by the hash of their ids (ties, which would need
  // two ids with one 64-bit hash, by index).
  std::vector<std::pair<std::uint64_t, std::size_t>> order;
  order.reserve(sweep.runs.size());
  for (const auto& r : sweep.runs) order.emplace_back(fnv1a(r.id), r.index);
  std::sort(order.begin(), order.end());
  for (std::size_t s = 0; s < order.size(); ++s) sweep.runs[order[s].second].slot = s;
  return sweep;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto whole = [](const std::string& s) -> std::optional<std::size_t> {
    if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return std::nullopt;
    return static_cast<std::size_t>(std::stoul(s));
  };
  if (slash != std::string::npos) {
    const auto i = whole(text.substr(0, slash));
    const auto n = whole(text.substr(slash + 1));
    if (i && n && *n >= 1 && *i >= 1 && *i <= *n) return Shard{*i, *n};
  }
  throw SweepError(fmt::format("--shard '{}': expected I/N with 1 <= I <= N, e.g. 1/4", text));
}

std::vector<const Run*> shard_runs(const Sweep& sweep, const Shard& shard) {
  std::vector<const Run*> out;
  for (const auto& r : sweep.runs)
    if (shard.contains(r)) out.push_back(&r);
  return out;
}

}  // namespace ltlmp::sweep
