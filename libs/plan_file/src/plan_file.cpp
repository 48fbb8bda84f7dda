// Plan files (contracts §5): writing, and reading with errors that name the
// key.
#include <ltlmp/planner/plan_file.hpp>

#include <ltlmp/detail/read_file.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace ltlmp::planner {
namespace {

using nlohmann::json;

json step_json(const PlanStep& s) {
  json objects = json::object();
  for (const auto& [name, where] : s.objects) objects[name] = where;
  json j = {{"action", s.action},
            {"ee", s.ee},
            {"holding", s.holding ? json(*s.holding) : json(nullptr)},
            {"objects", objects},
            {"dfa_state", s.dfa_state}};
  if (!s.arms.empty()) {
    j["arm"] = s.arm;
    json arms = json::array();
    for (const auto& a : s.arms)
      arms.push_back({{"name", a.name}, {"action", a.action}, {"ee", a.ee},
                      {"holding", a.holding ? json(*a.holding) : json(nullptr)}});
    j["arms"] = arms;
  }
  if (s.start) j["start"] = *s.start;
  if (s.end) j["end"] = *s.end;
  return j;
}

struct Bad : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Reader {
 public:
  const json& at(const json& j, const char* key, const std::string& where) {
    if (!j.is_object()) throw Bad(where + ": expected an object");
    auto it = j.find(key);
    if (it == j.end()) throw Bad(where + (where.empty() ? "" : ".") + key + ": missing");
    return *it;
  }
  std::string str(const json& j, const char* key, const std::string& where) {
    const json& v = at(j, key, where);
    if (!v.is_string()) throw Bad(path(where, key) + ": expected a string");
    return v.get<std::string>();
  }
  std::optional<std::string> opt_str(const json& j, const char* key, const std::string& where) {
    const json& v = at(j, key, where);
    if (v.is_null()) return std::nullopt;
    if (!v.is_string()) throw Bad(path(where, key) + ": expected a string or null");
    return v.get<std::string>();
  }
  std::size_t count(const json& j, const char* key, const std::string& where) {
    const json& v = at(j, key, where);
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
      throw Bad(path(where, key) + ": expected a non-negative integer");
    return v.get<std::size_t>();
  }
  double number(const json& j, const char* key, const std::string& where) {
    const json& v = at(j, key, where);
    if (!v.is_number()) throw Bad(path(where, key) + ": expected a number");
    return v.get<double>();
  }
  static std::string path(const std::string& where, const char* key) {
    return where.empty() ? key : where + "." + key;
  }
};

// A number of stats into a field of type T: an integral field takes a
// non-negative integer that fits (converting a float such as 3.7e99, or a
// value out of range, would be undefined behaviour: fuzzing finding 10), a
// floating-point field any number.
template <class T>
T stat_number(const json& v, const std::string& key) {
  if (!v.is_number()) throw Bad(key + ": expected a number");
  if constexpr (std::is_integral_v<T>) {
    const bool whole = v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0);
    if (!whole || v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<T>::max()))
      throw Bad(key + ": expected an integer from 0 to " + std::to_string(std::numeric_limits<T>::max()));
    return static_cast<T>(v.get<std::uint64_t>());
  } else {
    return v.get<T>();
  }
}

PlanFile read(const json& j) {
  Reader r;
  PlanFile p;
  if (!j.is_object()) throw Bad("expected a JSON object at the top level");
  p.status = r.str(j, "status", "");
  if (p.status != "solved" && p.status != "infeasible" && p.status != "timeout" && p.status != "stopped")
    throw Bad("status: '" + p.status + "' is not one of solved, infeasible, timeout, stopped");
  p.formula = r.str(j, "formula", "");
  p.semantics = r.str(j, "semantics", "");
  p.abstraction = r.str(j, "abstraction", "");
  if (auto it = j.find("search"); it != j.end()) {
    if (!it->is_string()) throw Bad("search: expected a string");
    p.search = it->get<std::string>();
  }
  const json& cost = r.at(j, "cost", "");
  if (!cost.is_null()) {
    if (!cost.is_number()) throw Bad("cost: expected a number or null");
    p.cost = cost.get<double>();
  }
  if (auto it = j.find("padding"); it != j.end()) {
    if (!it->is_number() || !(it->get<double>() >= 0.0)) throw Bad("padding: expected a distance >= 0 (m)");
    p.padding = it->get<double>();
  }
  if (auto it = j.find("collision"); it != j.end()) {
    if (!it->is_string() || (*it != "convex" && *it != "exact" && *it != "spheres"))
      throw Bad("collision: expected \"convex\", \"exact\" or \"spheres\"");
    p.collision = it->get<std::string>();
  }
  const json& steps = r.at(j, "steps", "");
  if (!steps.is_array()) throw Bad("steps: expected an array");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string w = "steps[" + std::to_string(i) + "]";
    PlanStep s;
    s.action = r.str(steps[i], "action", w);
    if (s.action != "MOVE" && s.action != "GRASP" && s.action != "HOLD" && s.action != "PLACE")
      throw Bad(w + ".action: '" + s.action + "' is not one of MOVE, GRASP, HOLD, PLACE");
    s.ee = r.str(steps[i], "ee", w);
    s.holding = r.opt_str(steps[i], "holding", w);
    const json& objs = r.at(steps[i], "objects", w);
    if (!objs.is_object()) throw Bad(w + ".objects: expected an object");
    for (auto it = objs.begin(); it != objs.end(); ++it) {
      if (!it->is_string()) throw Bad(w + ".objects." + it.key() + ": expected a location name");
      s.objects.emplace_back(it.key(), it->get<std::string>());
    }
    s.dfa_state = static_cast<std::uint32_t>(r.count(steps[i], "dfa_state", w));
    if (steps[i].contains("arms")) {
      s.arm = r.str(steps[i], "arm", w);
      const json& arms = steps[i]["arms"];
      if (!arms.is_array() || arms.empty()) throw Bad(w + ".arms: expected a non-empty array");
      for (std::size_t k = 0; k < arms.size(); ++k) {
        const std::string wa = w + ".arms[" + std::to_string(k) + "]";
        PlanArm a;
        a.name = r.str(arms[k], "name", wa);
        a.action = r.str(arms[k], "action", wa);
        if (a.action != "MOVE" && a.action != "GRASP" && a.action != "HOLD" && a.action != "PLACE")
          throw Bad(wa + ".action: '" + a.action + "' is not one of MOVE, GRASP, HOLD, PLACE");
        a.ee = r.str(arms[k], "ee", wa);
        a.holding = r.opt_str(arms[k], "holding", wa);
        s.arms.push_back(std::move(a));
      }
    }
    // The schedule's times (several arms): finite, 0 <= start <= end.
    for (const char* k : {"start", "end"})
      if (steps[i].contains(k)) {
        const json& t = steps[i][k];
        if (!t.is_number() || !std::isfinite(t.get<double>()) || t.get<double>() < 0)
          throw Bad(w + "." + k + ": expected a time >= 0");
        (std::string(k) == "start" ? s.start : s.end) = t.get<double>();
      }
    if (s.start.has_value() != s.end.has_value()) throw Bad(w + ": start and end come together");
    if (s.start && *s.end < *s.start) throw Bad(w + ".end: before start");
    p.steps.push_back(std::move(s));
  }
  if (auto it = j.find("stats"); it != j.end()) {
    const json& st = *it;
    auto get = [&](const char* k, auto& field) {
      if (st.contains(k)) field = stat_number<std::remove_reference_t<decltype(field)>>(st[k], std::string("stats.") + k);
    };
    get("dfa_states", p.stats.dfa_states);
    if (st.contains("automaton")) {
      if (!st["automaton"].is_string() || (st["automaton"] != "explicit" && st["automaton"] != "lazy"))
        throw Bad("stats.automaton: expected \"explicit\" or \"lazy\"");
      p.stats.automaton = st["automaton"].get<std::string>();
    }
    get("product_nodes", p.stats.product_nodes);
    get("expanded", p.stats.expanded);
    get("task_time_s", p.stats.task_time_s);
    get("motion_time_s", p.stats.motion_time_s);
    get("iterations", p.stats.iterations);
    auto opt_num = [&](const char* k, auto& field) {
      if (st.contains(k))
        field = stat_number<typename std::remove_reference_t<decltype(field)>::value_type>(st[k], std::string("stats.") + k);
    };
    auto opt_bool = [&](const char* k, std::optional<bool>& field) {
      if (st.contains(k)) {
        if (!st[k].is_boolean()) throw Bad(std::string("stats.") + k + ": expected true or false");
        field = st[k].get<bool>();
      }
    };
    opt_bool("optimal", p.stats.optimal);
    opt_bool("symmetry", p.stats.symmetry);
    opt_num("generated", p.stats.generated);
    opt_num("bytes_per_node", p.stats.bytes_per_node);
    opt_num("peak_bytes", p.stats.peak_bytes);
    opt_num("reachable_product_nodes", p.stats.reachable_product_nodes);
    opt_num("makespan", p.stats.makespan);
    opt_num("left_out_objects", p.stats.left_out_objects);
    if (st.contains("minimised")) {
      const auto& m = st["minimised"];
      if (!m.is_string() || (m.get<std::string>() != "sum" && m.get<std::string>() != "makespan"))
        throw Bad("stats.minimised: expected \"sum\" or \"makespan\"");
      p.stats.minimised = m.get<std::string>();
    }
    if (st.contains("stopped_at")) {
      if (!st["stopped_at"].is_string()) throw Bad("stats.stopped_at: expected a string");
      p.stats.stopped_at = st["stopped_at"].get<std::string>();
    }
    if (auto u = st.find("readded_objects"); u != st.end()) {
      if (!u->is_array()) throw Bad("stats.readded_objects: expected an array of object names");
      for (std::size_t i = 0; i < u->size(); ++i) {
        if (!(*u)[i].is_string()) throw Bad("stats.readded_objects[" + std::to_string(i) + "]: expected a string");
        p.stats.readded_objects.push_back((*u)[i].get<std::string>());
      }
    }
    if (auto u = st.find("unreachable"); u != st.end()) {
      if (!u->is_array()) throw Bad("stats.unreachable: expected an array of {\"location\", \"object\"}");
      for (std::size_t i = 0; i < u->size(); ++i) {
        const std::string w = "stats.unreachable[" + std::to_string(i) + "]";
        p.stats.unreachable.emplace_back(r.str((*u)[i], "location", w), r.str((*u)[i], "object", w));
      }
    }
  }
  if (auto it = j.find("explanation"); it != j.end() && !it->is_null()) {
    if (!it->is_object()) throw Bad("explanation: expected an object");
    PlanExplanation e;
    e.text = r.str(*it, "text", "explanation");
    for (const char* key : {"conjuncts", "facts", "causes"}) {
      if (auto l = it->find(key); l != it->end()) {
        if (!l->is_array()) throw Bad(std::string("explanation.") + key + ": expected an array of strings");
        for (const auto& x : *l) {
          if (!x.is_string()) throw Bad(std::string("explanation.") + key + ": expected strings");
          (std::string(key) == "conjuncts" ? e.conjuncts
           : std::string(key) == "facts" ? e.facts
                                         : e.causes)
              .push_back(x.get<std::string>());
        }
      }
    }
    if (auto m = it->find("minimal"); m != it->end()) {
      if (!m->is_boolean()) throw Bad("explanation.minimal: expected true or false");
      e.minimal = m->get<bool>();
    }
    p.explanation = std::move(e);
  }
  if (auto it = j.find("joints"); it != j.end()) {
    if (!it->is_array()) throw Bad("joints: expected an array of names");
    for (std::size_t i = 0; i < it->size(); ++i) {
      if (!(*it)[i].is_string()) throw Bad("joints[" + std::to_string(i) + "]: expected a name");
      p.joints.push_back((*it)[i].get<std::string>());
    }
  }
  if (auto it = j.find("arm_joints"); it != j.end()) {
    if (!it->is_array()) throw Bad("arm_joints: expected an array of {arm, joints}");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string w = "arm_joints[" + std::to_string(i) + "]";
      const json& a = (*it)[i];
      if (!a.is_object()) throw Bad(w + ": expected {arm, joints}");
      const auto name = std::optional<std::string>(r.str(a, "arm", w));
      if (name->empty()) throw Bad(w + ".arm: expected an arm's name");
      const json& js = r.at(a, "joints", w);
      if (!js.is_array()) throw Bad(w + ".joints: expected an array of names");
      std::vector<std::string> names;
      for (std::size_t k = 0; k < js.size(); ++k) {
        if (!js[k].is_string()) throw Bad(w + ".joints[" + std::to_string(k) + "]: expected a name");
        names.push_back(js[k].get<std::string>());
      }
      for (const auto& [n, _] : p.arm_joints)
        if (n == *name) throw Bad(w + ".arm: '" + n + "' appears twice");
      p.arm_joints.emplace_back(*name, std::move(names));
    }
  }
  if (auto it = j.find("motions"); it != j.end()) {
    if (!it->is_array()) throw Bad("motions: expected an array");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string w = "motions[" + std::to_string(i) + "]";
      const json& m = (*it)[i];
      PlanMotion mo;
      mo.first_step = r.count(m, "first_step", w);
      mo.last_step = r.count(m, "last_step", w);
      mo.holding = r.opt_str(m, "holding", w);
      if (m.contains("arm")) {
        mo.arm = r.str(m, "arm", w);
        if (mo.arm.empty()) throw Bad(w + ".arm: expected an arm's name");
      }
      if (m.contains("with_previous")) {
        if (!m["with_previous"].is_boolean()) throw Bad(w + ".with_previous: expected true or false");
        mo.with_previous = m["with_previous"].get<bool>();
        if (mo.with_previous && (i == 0 || mo.arm.empty()))
          throw Bad(w + ".with_previous: only an arm's motion after another one can run with the previous");
      }
      if (m.contains("grasp")) {
        const std::string wg = w + ".grasp";
        const json& gj = m["grasp"];
        if (!gj.is_object()) throw Bad(wg + ": expected {name, kind, yaw, approach}");
        PlanGrasp pg;
        pg.name = r.str(gj, "name", wg);
        pg.kind = r.str(gj, "kind", wg);
        if (pg.kind != "side" && pg.kind != "top") throw Bad(wg + ".kind: expected side or top, got '" + pg.kind + "'");
        const json& yaw = r.at(gj, "yaw", wg);
        if (!yaw.is_number() || !std::isfinite(yaw.get<double>())) throw Bad(wg + ".yaw: expected a finite number");
        pg.yaw = yaw.get<double>();
        const json& ap = r.at(gj, "approach", wg);
        if (!ap.is_array() || ap.size() != 3) throw Bad(wg + ".approach: expected three numbers");
        for (std::size_t k = 0; k < 3; ++k) {
          if (!ap[k].is_number() || !std::isfinite(ap[k].get<double>()))
            throw Bad(wg + ".approach: expected three finite numbers");
          pg.approach[k] = ap[k].get<double>();
        }
        mo.grasp = std::move(pg);
      }
      const json& path = r.at(m, "path", w);
      if (!path.is_array()) throw Bad(w + ".path: expected an array of configurations");
      for (std::size_t k = 0; k < path.size(); ++k) {
        const std::string wk = w + ".path[" + std::to_string(k) + "]";
        if (!path[k].is_array()) throw Bad(wk + ": expected an array of joint values");
        std::vector<double> q;
        for (const json& x : path[k]) {
          if (!x.is_number()) throw Bad(wk + ": expected numbers");
          q.push_back(x.get<double>());
        }
        mo.path.push_back(std::move(q));
      }
      p.motions.push_back(std::move(mo));
    }
  }
  return p;
}

}  // namespace

std::string to_json(const PlanFile& p) {
  json j;
  j["status"] = p.status;
  j["formula"] = p.formula;
  j["semantics"] = p.semantics;
  j["abstraction"] = p.abstraction;
  if (p.search) j["search"] = *p.search;
  j["cost"] = p.cost ? json(*p.cost) : json(nullptr);
  json steps = json::array();
  for (const PlanStep& s : p.steps) steps.push_back(step_json(s));
  j["steps"] = std::move(steps);
  j["stats"] = {{"dfa_states", p.stats.dfa_states},     {"product_nodes", p.stats.product_nodes},
                {"expanded", p.stats.expanded},         {"task_time_s", p.stats.task_time_s},
                {"motion_time_s", p.stats.motion_time_s}, {"iterations", p.stats.iterations}};
  json& st = j["stats"];
  st["automaton"] = p.stats.automaton;
  if (p.stats.optimal) st["optimal"] = *p.stats.optimal;
  if (p.stats.generated) st["generated"] = *p.stats.generated;
  if (p.stats.bytes_per_node) st["bytes_per_node"] = *p.stats.bytes_per_node;
  if (p.stats.peak_bytes) st["peak_bytes"] = *p.stats.peak_bytes;
  if (p.stats.symmetry) st["symmetry"] = *p.stats.symmetry;
  if (p.stats.left_out_objects) st["left_out_objects"] = *p.stats.left_out_objects;
  if (!p.stats.readded_objects.empty()) st["readded_objects"] = p.stats.readded_objects;
  if (p.stats.stopped_at) st["stopped_at"] = *p.stats.stopped_at;
  if (p.stats.reachable_product_nodes) st["reachable_product_nodes"] = *p.stats.reachable_product_nodes;
  if (p.stats.makespan) st["makespan"] = *p.stats.makespan;
  if (p.stats.minimised) st["minimised"] = *p.stats.minimised;
  if (!p.stats.unreachable.empty()) {
    json u = json::array();
    for (const auto& [location, object] : p.stats.unreachable) u.push_back({{"location", location}, {"object", object}});
    j["stats"]["unreachable"] = std::move(u);
  }
  if (p.explanation)
    j["explanation"] = {{"text", p.explanation->text},
                        {"conjuncts", p.explanation->conjuncts},
                        {"facts", p.explanation->facts},
                        {"minimal", p.explanation->minimal}};
  // Only where there are some: plan files of before keep their bytes.
  if (p.explanation && !p.explanation->causes.empty()) j["explanation"]["causes"] = p.explanation->causes;
  if (p.padding) j["padding"] = *p.padding;
  if (p.collision) j["collision"] = *p.collision;
  if (!p.joints.empty() || !p.motions.empty()) {
    j["joints"] = p.joints;
    if (!p.arm_joints.empty()) {
      json arms = json::array();
      for (const auto& [name, joints] : p.arm_joints) arms.push_back({{"arm", name}, {"joints", joints}});
      j["arm_joints"] = std::move(arms);
    }
    json motions = json::array();
    for (const PlanMotion& m : p.motions) {
      json mo = {{"first_step", m.first_step},
                 {"last_step", m.last_step},
                 {"holding", m.holding ? json(*m.holding) : json(nullptr)},
                 {"path", m.path}};
      if (!m.arm.empty()) mo["arm"] = m.arm;
      if (m.with_previous) mo["with_previous"] = true;
      if (m.grasp)
        mo["grasp"] = {{"name", m.grasp->name},
                       {"kind", m.grasp->kind},
                       {"yaw", m.grasp->yaw},
                       {"approach", m.grasp->approach}};
      motions.push_back(std::move(mo));
    }
    j["motions"] = std::move(motions);
  }
  return j.dump(2) + "\n";
}

PlanFileResult parse_plan(std::string_view text, std::string_view source) {
  PlanFileResult r;
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    // e.what() says "[json.exception.parse_error.101] parse error at line L,
    // column C: ..."; a number too large for a double is an out_of_range
    // ("[json.exception.out_of_range.406] number overflow parsing '1e999'"),
    // found by fuzz/targets/plan.cpp.
    std::string what = e.what();
    auto at = what.find("parse error");
    if (at == std::string::npos && (at = what.find("] ")) != std::string::npos) at += 2;
    r.error = std::string(source) + ": not valid JSON: " + (at == std::string::npos ? what : what.substr(at));
    return r;
  }
  try {
    r.plan = read(j);
  } catch (const Bad& e) {
    r.error = std::string(source) + ": " + e.what();
  }
  return r;
}

PlanFileResult read_plan_file(const std::filesystem::path& path) {
  return ltlmp::detail::parse_file<PlanFileResult>(
      path, "plan file", [](const std::string& text, const std::string& source) { return parse_plan(text, source); });
}

}  // namespace ltlmp::planner
