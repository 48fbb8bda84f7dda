// OMPL benchmark logs from sweep records (ompl_logs, ompl_log.hpp); the
// SQLite importer is ompl_log_sqlite.cpp.
#include <ltlmp/sweep/ompl_log.hpp>

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

namespace ltlmp::sweep {
namespace {

// Run properties, in the sorted order ompl::tools::Benchmark prints them.
struct Property {
  const char* name;  // "NAME TYPE", as in the log
  const char* key;   // the record's field
};
const std::vector<Property> kProperties = [] {
  std::vector<Property> p = {
      {"correct solution BOOLEAN", "valid"},     {"cost REAL", "cost"},
      {"iterations INTEGER", "iterations"},      {"memory REAL", "peak_rss_mib"},
      {"motion time REAL", "t_motion"},
      {"plan status ENUM", "status"},            {"product nodes INTEGER", "product_nodes"},
      {"queries INTEGER", "queries"},            {"seed INTEGER", "seed"},
      {"solution length REAL", "joint_length"},  {"solved BOOLEAN", "solved"},
      {"steps INTEGER", "steps"},                {"task time REAL", "t_task"},
      {"time REAL", "wall"},                     {"tool distance REAL", "tool_distance"},
  };
  std::sort(p.begin(), p.end(), [](const Property& a, const Property& b) { return std::string(a.name) < b.name; });
  return p;
}();
// The plan's statuses, then what ended an isolated run without one.
const std::vector<std::string> kStatuses = {"solved", "infeasible", "timeout",      "stopped",
                                            "crashed", "out_of_memory", "killed"};

std::string word(std::string s) {
  for (char& c : s)
    if (c == ' ' || c == '\t' || c == '/') c = '_';
  return s;
}

std::string value(const nlohmann::json& rec, const std::string& key) {
  if (key == "solved") return rec.value("status", "") == "solved" ? "1" : "0";
  if (key == "status") {
    const auto it = std::find(kStatuses.begin(), kStatuses.end(), rec.value("status", ""));
    return it == kStatuses.end() ? "" : std::to_string(it - kStatuses.begin());
  }
  const auto it = rec.find(key);
  if (it == rec.end() || it->is_null()) return "";
  if (it->is_boolean()) return it->get<bool>() ? "1" : "0";
  if (it->is_number_float()) {
    const double v = it->get<double>();
    return std::isfinite(v) ? fmt::format("{}", v) : "";
  }
  if (it->is_number()) return it->dump();
  return "";
}

std::string planner_name(const nlohmann::json& rec) {
  const std::string p = rec.value("planner", "?");
  return fmt::format("{}/{}/{}", rec.value("abstraction", "?"), rec.value("search", "?"),
                     rec.value("reuse", "fresh") == "roadmap" ? "roadmap+" + p : p);
}

std::string date_of(const std::string& iso) {  // 2026-12-17T05:39:05Z -> 2026-12-17 05:39:05
  std::string d = iso;
  std::replace(d.begin(), d.end(), 'T', ' ');
  if (!d.empty() && d.back() == 'Z') d.pop_back();
  return d.empty() ? "unknown" : d;
}

std::string machine_line(const nlohmann::json& m) {
  return fmt::format("{}: {}, {} cores, {} MiB, {}", m.value("host", "unknown"), m.value("cpu", "unknown"),
                     m.value("cores", 0), m.value("memory_mib", 0), m.value("kernel", "unknown"));
}

}  // namespace

std::vector<OmplLog> ompl_logs(const Sweep& sweep, const std::vector<nlohmann::json>& records) {
  struct Experiment {
    std::string scene, scenario, task;
    double query_time = 0, time_limit = 0;
    std::vector<std::string> planners;                      // in first-seen order
    std::map<std::string, std::vector<const nlohmann::json*>> runs;  // by planner
    std::map<std::string, nlohmann::json> common;           // by planner
  };
  std::vector<std::string> order;
  std::map<std::string, Experiment> exps;
  for (const auto& rec : records) {
    const std::string key = fmt::format("{}|{}|{}|{}", rec.value("scene", ""), rec.value("task", ""),
                                        rec.value("query_time", 0.0), rec.value("time_limit", 0.0));
    auto [it, fresh] = exps.try_emplace(key);
    Experiment& e = it->second;
    if (fresh) {
      order.push_back(key);
      e.scene = rec.value("scene", "");
      e.scenario = rec.value("scenario", "");
      e.task = rec.value("task", "");
      e.query_time = rec.value("query_time", 0.0);
      e.time_limit = rec.value("time_limit", 0.0);
    }
    const std::string p = planner_name(rec);
    if (!e.runs.contains(p)) {
      e.planners.push_back(p);
      e.common[p] = {{"abstraction", rec.value("abstraction", "")},
                     {"motion_planner", rec.value("planner", "")},
                     {"reuse", rec.value("reuse", "")},
                     {"search", rec.value("search", "")}};
    }
    e.runs[p].push_back(&rec);
  }

  std::vector<OmplLog> out;
  std::set<std::string> names;  // scene names that differ only in spaces and '_' get distinct logs
  for (const auto& key : order) {
    const Experiment& e = exps.at(key);
    OmplLog log;
    log.experiment = word(fmt::format("{}:{}:{}:q={:g}:t={:g}", sweep.name, e.scene, e.task, e.query_time,
                                      e.time_limit));
    log.file_name = word(fmt::format("{}.{}.{}.q{:g}.t{:g}.log", sweep.name, e.scene, e.task, e.query_time,
                                     e.time_limit));
    const std::string base = log.file_name.substr(0, log.file_name.size() - 4), experiment = log.experiment;
    for (int k = 2; !names.insert(log.file_name).second; ++k) {
      log.file_name = fmt::format("{}.{}.log", base, k);
      log.experiment = fmt::format("{}:{}", experiment, k);
    }
    std::set<std::string> hosts;
    std::vector<std::string> machines;
    std::string first_start;
    double total = 0;
    std::size_t max_runs = 0;
    long long first_seed = -1;
    double memory_limit = 0;  // MiB, of isolated runs (`sweep run --isolate --memory-limit`)
    std::string formula;
    for (const auto& p : e.planners) {
      max_runs = std::max(max_runs, e.runs.at(p).size());
      for (const auto* r : e.runs.at(p)) {
        total += r->value("wall", 0.0);
        const std::string st = r->value("started", "");
        if (!st.empty() && (first_start.empty() || st < first_start)) first_start = st;
        if (first_seed < 0) first_seed = r->value("seed", 0LL);
        if (auto m = r->find("machine"); m != r->end() && m->is_object()) {
          if (hosts.insert(m->value("host", "unknown")).second) machines.push_back(machine_line(*m));
        }
        if (formula.empty()) formula = r->value("formula", "");
        if (auto iso = r->find("isolated"); iso != r->end() && iso->is_object())
          memory_limit = std::max(memory_limit, iso->value("memory_mib", 0.0));
      }
    }
    std::string host_list;
    for (const auto& h : hosts) host_list += (host_list.empty() ? "" : ",") + word(h);
    std::ostringstream o;
    o << "ltlmp version " << LTLMP_VERSION << "\n";
    o << "Experiment " << log.experiment << "\n";
    // Numbers only, as OMPL's log grammar has them (exp_property ::= name
    // property_type "=" num): the scene, task and formula are in the name
    // and the setup block.
    o << "2 experiment properties\n";
    o << "query_time REAL = " << fmt::format("{}", e.query_time) << "\n";
    o << "time_limit REAL = " << fmt::format("{}", e.time_limit) << "\n";
    o << "Running on " << (host_list.empty() ? "UNKNOWN" : host_list) << "\n";
    o << "Starting at " << date_of(first_start) << "\n";
    o << "<<<|\n"
      << fmt::format("ltlmp sweep '{}' ({}): scene '{}' ({}), task '{}': {}\n", sweep.name, sweep.file.string(),
                     e.scene, e.scenario, e.task, formula)
      << fmt::format("budget: {:g} s per motion query, {:g} s per run; one run per seed; time = the whole run\n",
                     e.query_time, e.time_limit)
      << "|>>>\n";
    o << "<<<|\n";
    for (const auto& m : machines) o << m << "\n";
    o << "|>>>\n";
    o << (first_seed < 0 ? 0 : first_seed) << " is the random seed\n";
    o << fmt::format("{}", e.time_limit) << " seconds per run\n";
    o << fmt::format("{}", memory_limit) << " MB per run\n";
    o << max_runs << " runs per planner\n";
    o << fmt::format("{}", total) << " seconds spent to collect the data\n";
    o << "1 enum type\n";
    o << "plan_status";
    for (const auto& s : kStatuses) o << '|' << s;
    o << "\n";
    o << e.planners.size() << " planners\n";
    for (const auto& p : e.planners) {
      o << p << "\n";
      const auto& common = e.common.at(p);
      o << common.size() << " common properties\n";
      for (const auto& [k, v] : common.items()) o << k << " = " << v.get<std::string>() << "\n";
      o << kProperties.size() << " properties for each run\n";
      for (const auto& prop : kProperties) o << prop.name << "\n";
      o << e.runs.at(p).size() << " runs\n";
      for (const auto* r : e.runs.at(p)) {
        for (const auto& prop : kProperties) o << value(*r, prop.key) << "; ";
        o << "\n";
      }
      o << ".\n";
    }
    log.text = o.str();
    out.push_back(std::move(log));
  }
  return out;
}

}  // namespace ltlmp::sweep
