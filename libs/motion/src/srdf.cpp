#include "ltlmp/motion/srdf.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "ltlmp/motion/errors.hpp"

namespace ltlmp::motion {
namespace {

// "FILE: line N: " — the line is left out for a struct built in code (line 0).
std::string where(const std::filesystem::path& file, int line) {
  std::string s = file.string() + ": ";
  if (line > 0) s += "line " + std::to_string(line) + ": ";
  return s;
}

[[noreturn]] void fail(const std::filesystem::path& file, int line, const std::string& what) {
  throw GeometryError(where(file, line) + what);
}

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

// A joint value as messages write it: shortest round-trip form ("0.25", "-1.5e-05").
std::string number(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

// "'a', 'b', 'c'"
std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + in_quotes(n);
  return out;
}

// MoveIt trims every name it reads from an SRDF (boost::trim_copy); so do we,
// so that a file MoveIt accepts names the same links here.
std::string trim(std::string_view s) {
  constexpr std::string_view space = " \t\r\n";
  const auto begin = s.find_first_not_of(space);
  if (begin == std::string_view::npos) return {};
  const auto end = s.find_last_not_of(space);
  return std::string(s.substr(begin, end - begin + 1));
}

// Reads the elements of one SRDF file. `context` describes the enclosing
// element ("<group name='arm'>: ") of a nested one, so that a message about a
// <joint> says which of the many <joint>s of the file it is.
class Reader {
 public:
  explicit Reader(Srdf& out) : out_(out) {}

  void robot(const tinyxml2::XMLElement& root) {
    out_.robot_name = required(root, "name");
    for (const auto* e = root.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      const std::string_view tag = e->Name();
      if (tag == "group") {
        group(*e);
      } else if (tag == "group_state") {
        group_state(*e);
      } else if (tag == "end_effector") {
        end_effector(*e);
      } else if (tag == "virtual_joint") {
        virtual_joint(*e);
      } else if (tag == "passive_joint") {
        out_.passive_joints.push_back(required(*e, "name"));
        out_.passive_joint_lines.push_back(e->GetLineNum());
      } else if (tag == "disable_collisions") {
        SrdfPair p{required(*e, "link1"), required(*e, "link2"), optional(*e, "reason"), e->GetLineNum()};
        out_.disabled.push_back(std::move(p));
      } else if (tag == "enable_collisions") {
        // MoveIt applies enable_collisions only against the link-wide
        // <disable_default_collisions>, which we do not honour (every pair
        // is checked unless disabled), and a <disable_collisions> of the same
        // pair still wins; so there is nothing to record, but the element
        // must be well formed.
        (void)required(*e, "link1");
        (void)required(*e, "link2");
      }
      // Anything else is accepted and ignored, as MoveIt does: sphere
      // approximations, <disable_default_collisions>, and the non-MoveIt
      // extensions published SRDFs carry (<gripper>, <disable_collision>).
    }
  }

 private:
  void group(const tinyxml2::XMLElement& e) {
    SrdfGroup g;
    g.name = required(e, "name");
    g.line = e.GetLineNum();
    const std::string context = "<group name=" + in_quotes(g.name) + ">: ";
    std::unordered_map<std::string, int> joint_at, link_at;
    // A name listed twice is one entry (srdfdom keeps both, MoveIt's group
    // has the joint once).
    auto once = [&](std::unordered_map<std::string, int>& at, const std::string& name, int line, const char* tag) {
      const auto [it, fresh] = at.emplace(name, line);
      if (!fresh)
        warn(line, context + "<" + tag + " name=" + in_quotes(name) + ">: listed twice (first at line " +
                       std::to_string(it->second) + "); kept once");
      return fresh;
    };
    for (const auto* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      const std::string_view tag = c->Name();
      const int line = c->GetLineNum();
      if (tag == "chain") {
        std::string base = required(*c, "base_link", context);
        g.chains.emplace_back(std::move(base), required(*c, "tip_link", context));
        g.chain_lines.push_back(line);
      } else if (tag == "joint") {
        std::string name = required(*c, "name", context);
        if (!once(joint_at, name, line, "joint")) continue;
        g.joints.push_back(std::move(name));
        g.joint_lines.push_back(line);
      } else if (tag == "link") {
        std::string name = required(*c, "name", context);
        if (!once(link_at, name, line, "link")) continue;
        g.links.push_back(std::move(name));
        g.link_lines.push_back(line);
      } else if (tag == "group") {
        g.subgroups.push_back(required(*c, "name", context));
        g.subgroup_lines.push_back(line);
      }
    }
    if (const SrdfGroup* first = out_.group(g.name)) {
      warn(g.line, context + "a second group of this name (the first at line " + std::to_string(first->line) +
                       "); this one is skipped");
      return;
    }
    out_.groups.push_back(std::move(g));
  }

  void group_state(const tinyxml2::XMLElement& e) {
    SrdfGroupState s;
    s.name = required(e, "name");
    s.group = optional(e, "group");
    s.line = e.GetLineNum();
    const std::string context = "<group_state name=" + in_quotes(s.name) + ">: ";
    // srdfdom skips such a state; Pinocchio reads its joints by name.
    if (s.group.empty())
      warn(s.line, context + "no group attribute; its joints are read by name (a state of no group)");
    for (const auto* j = e.FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
      std::string name = required(*j, "name", context);
      const std::string joint = context + "<joint name=" + in_quotes(name) + ">: ";
      const double value = first_value(required(*j, "value", context), j->GetLineNum(), joint);
      // A joint named twice keeps its last value, as MoveIt's RobotState
      // would when it applies the values in order.
      if (const auto it = s.joint_lines.find(name); it != s.joint_lines.end())
        warn(j->GetLineNum(), joint + "listed twice (first at line " + std::to_string(it->second) + "); the last value, " +
                                  number(value) + ", is used");
      s.joints[name] = value;
      s.joint_lines[std::move(name)] = j->GetLineNum();
    }
    out_.group_states.push_back(std::move(s));
  }

  void end_effector(const tinyxml2::XMLElement& e) {
    SrdfEndEffector ee;
    ee.name = required(e, "name");
    ee.parent_link = required(e, "parent_link");
    ee.group = required(e, "group");
    ee.parent_group = optional(e, "parent_group");
    ee.line = e.GetLineNum();
    out_.end_effectors.push_back(std::move(ee));
  }

  void virtual_joint(const tinyxml2::XMLElement& e) {
    std::string name = required(e, "name");
    std::string type = required(e, "type");
    // Both are required by MoveIt although the planner never uses them.
    (void)required(e, "parent_frame");
    (void)required(e, "child_link");
    // MoveIt lower-cases the type and rejects any it cannot build.
    std::transform(type.begin(), type.end(), type.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (type != "fixed" && type != "floating" && type != "planar")
      fail(out_.file, e.GetLineNum(),
           "<virtual_joint name=" + in_quotes(name) + ">: type " + in_quotes(type) +
               " is not 'fixed', 'floating' or 'planar'");
    out_.virtual_joints.emplace_back(std::move(name), std::move(type));
  }

  // A multi-dof joint's value holds one number per variable ("x y theta" for
  // a planar joint); every one must be a finite number, the first is kept.
  double first_value(const std::string& text, int line, const std::string& context) const {
    const auto bad = [&] { fail(out_.file, line, context + "value " + in_quotes(text) + " is not a finite number"); };
    double first = 0.0;
    bool any = false;
    const char* p = text.data();
    const char* const end = p + text.size();
    while (p != end) {
      if (std::isspace(static_cast<unsigned char>(*p))) {
        ++p;
        continue;
      }
      // from_chars is locale-independent but, unlike strtod, takes no '+'.
      if (*p == '+' && p + 1 != end && p[1] != '-') ++p;
      double v = 0.0;
      const auto [next, ec] = std::from_chars(p, end, v);
      if (ec != std::errc() || !std::isfinite(v) || (next != end && !std::isspace(static_cast<unsigned char>(*next))))
        bad();
      if (!any) first = v;
      any = true;
      p = next;
    }
    if (!any) bad();
    return first;
  }

  std::string required(const tinyxml2::XMLElement& e, const char* attribute, const std::string& context = {}) const {
    const char* value = e.Attribute(attribute);
    if (value == nullptr)
      fail(out_.file, e.GetLineNum(), context + "<" + e.Name() + ">: missing attribute " + in_quotes(attribute));
    std::string s = trim(value);
    if (s.empty())
      fail(out_.file, e.GetLineNum(), context + "<" + e.Name() + ">: attribute " + in_quotes(attribute) + " is empty");
    return s;
  }

  static std::string optional(const tinyxml2::XMLElement& e, const char* attribute) {
    const char* value = e.Attribute(attribute);
    return value == nullptr ? std::string() : trim(value);
  }

  void warn(int line, const std::string& what) { out_.warnings.push_back(where(out_.file, line) + what); }

  Srdf& out_;
};

// Depth-first expansion of a group's subgroups; `path` holds the groups being
// expanded, so that meeting one of them again is a cycle, and `done` those
// fully expanded, so that a group reached twice (a diamond) is expanded once.
class Expander {
 public:
  explicit Expander(const Srdf& srdf) : srdf_(srdf) {}

  void visit(const SrdfGroup& g) {
    if (done_.count(g.name) != 0) return;
    path_.push_back(&g);
    for (const auto& c : g.chains)
      if (seen_chains_.insert(c.first + '\n' + c.second).second) out.chains.push_back(c);
    for (const auto& j : g.joints)
      if (seen_joints_.insert(j).second) out.joints.push_back(j);
    for (const auto& l : g.links)
      if (seen_links_.insert(l).second) out.links.push_back(l);
    for (const auto& name : g.subgroups) {
      const SrdfGroup* sub = srdf_.group(name);
      if (sub == nullptr)
        fail(srdf_.file, g.line, "<group name=" + in_quotes(g.name) + ">: unknown subgroup " + in_quotes(name));
      const auto open = std::find(path_.begin(), path_.end(), sub);
      if (open != path_.end()) {
        std::string cycle;
        for (auto it = open; it != path_.end(); ++it) cycle += in_quotes((*it)->name) + " -> ";
        fail(srdf_.file, g.line, "<group name=" + in_quotes(g.name) + ">: subgroup cycle " + cycle + in_quotes(name));
      }
      visit(*sub);
    }
    path_.pop_back();
    done_.insert(g.name);
  }

  Srdf::Expanded out;

 private:
  const Srdf& srdf_;
  std::vector<const SrdfGroup*> path_;
  std::unordered_set<std::string> done_, seen_chains_, seen_joints_, seen_links_;
};

int line_at(const std::vector<int>& lines, std::size_t i, int fallback) {
  return i < lines.size() ? lines[i] : fallback;
}

// Keeps the items (and their lines, filled in from `fallback` where short)
// for which keep(item, line) is true.
template <class T, class Keep>
void keep_if(std::vector<T>& items, std::vector<int>& lines, int fallback, Keep&& keep) {
  std::vector<T> kept;
  std::vector<int> kept_lines;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const int line = line_at(lines, i, fallback);
    if (!keep(items[i], line)) continue;
    kept.push_back(std::move(items[i]));
    kept_lines.push_back(line);
  }
  items = std::move(kept);
  lines = std::move(kept_lines);
}

}  // namespace

const SrdfSkipped* Srdf::skipped_element(SrdfSkipped::Kind kind, const std::string& name) const {
  const auto it = std::find_if(skipped.begin(), skipped.end(),
                               [&](const SrdfSkipped& s) { return s.kind == kind && s.name == name; });
  return it == skipped.end() ? nullptr : &*it;
}

const SrdfGroup* Srdf::group(const std::string& name) const {
  const auto it = std::find_if(groups.begin(), groups.end(), [&](const SrdfGroup& g) { return g.name == name; });
  return it == groups.end() ? nullptr : &*it;
}

// Group state names are unique per group only (MoveIt lets "home" name a state
// of the arm and one of the hand): this is the first of that name.
const SrdfGroupState* Srdf::group_state(const std::string& name) const {
  const auto it =
      std::find_if(group_states.begin(), group_states.end(), [&](const SrdfGroupState& s) { return s.name == name; });
  return it == group_states.end() ? nullptr : &*it;
}

Srdf::Expanded Srdf::expand(const std::string& name) const {
  const SrdfGroup* g = group(name);
  if (g == nullptr) {
    if (const SrdfSkipped* sk = skipped_element(SrdfSkipped::Kind::group, name))
      throw GeometryError("group " + in_quotes(name) + " was skipped: " + sk->reason);
    throw GeometryError(file.string() + ": no group " + in_quotes(name));
  }
  Expander e(*this);
  e.visit(*g);
  return std::move(e.out);
}

Srdf read_srdf(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw GeometryError("SRDF '" + file.string() + "' not found");
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS)
    fail(file, doc.ErrorLineNum(), std::string("not XML: ") + doc.ErrorStr());
  const tinyxml2::XMLElement* root = doc.RootElement();
  // An empty document is already a tinyxml2 error; this only guards the API.
  if (root == nullptr) fail(file, 0, "no root element");
  if (std::string_view(root->Name()) != "robot")
    fail(file, root->GetLineNum(), std::string("root element is <") + root->Name() + ">, not <robot>");
  Srdf srdf;
  srdf.file = file;
  Reader(srdf).robot(*root);
  return srdf;
}

std::vector<std::string> check_srdf(Srdf& srdf, const UrdfInfo& urdf) {
  const std::size_t first_warning = srdf.warnings.size();
  (void)strip_robot_prefix(srdf, urdf.link_names(), urdf.joint_names());
  const std::vector<std::string> urdf_links = urdf.link_names(), urdf_joints = urdf.joint_names();
  const std::unordered_set<std::string> links(urdf_links.begin(), urdf_links.end());
  std::unordered_set<std::string> joints(urdf_joints.begin(), urdf_joints.end());
  // MoveIt adds the virtual joints to the robot's joints: groups, group
  // states and passive joints may name them (the PR2's "world_joint").
  for (const auto& vj : srdf.virtual_joints) joints.insert(vj.first);
  const auto is_link = [&](const std::string& n) { return links.count(n) != 0; };
  const auto is_joint = [&](const std::string& n) { return joints.count(n) != 0; };
  const auto movable = [&](const std::string& n) {
    const UrdfJointInfo* j = urdf.joint(n);
    return j != nullptr && (j->type == "revolute" || j->type == "continuous" || j->type == "prismatic");
  };
  const auto warn = [&](int line, const std::string& what) { srdf.warnings.push_back(where(srdf.file, line) + what); };
  // Records the element as skipped, the warning just given as the reason.
  const auto skipped = [&](SrdfSkipped::Kind kind, const std::string& name) {
    srdf.skipped.push_back({kind, name, srdf.warnings.back()});
  };

  // Groups: every entry on its own first; then the subgroups and what is
  // left of each group, until nothing changes (a group left out empties the
  // groups that had only it).
  std::vector<bool> gone(srdf.groups.size(), false);
  std::vector<bool> empty_as_written(srdf.groups.size(), false);
  for (std::size_t gi = 0; gi < srdf.groups.size(); ++gi) {
    SrdfGroup& g = srdf.groups[gi];
    empty_as_written[gi] = g.chains.empty() && g.joints.empty() && g.links.empty() && g.subgroups.empty();
    const std::string element = "<group name=" + in_quotes(g.name) + ">: ";
    keep_if(g.joints, g.joint_lines, g.line, [&](const std::string& j, int line) {
      if (is_joint(j)) return true;
      warn(line, element + "<joint name=" + in_quotes(j) + ">: unknown joint " + in_quotes(j) + "; skipped");
      return false;
    });
    keep_if(g.links, g.link_lines, g.line, [&](const std::string& l, int line) {
      if (is_link(l)) return true;
      warn(line, element + "<link name=" + in_quotes(l) + ">: unknown link " + in_quotes(l) + "; skipped");
      return false;
    });
    // The group's own movable joints: what a chain read from the URDF's root
    // must move when its base is unknown (an SRDF written for the whole
    // robot, read with the URDF of one arm).
    std::vector<std::string> own;
    for (const auto& j : g.joints)
      if (movable(j)) own.push_back(j);
    std::sort(own.begin(), own.end());
    keep_if(g.chains, g.chain_lines, g.line, [&](std::pair<std::string, std::string>& c, int line) {
      if (gone[gi]) return false;
      auto& [base, tip] = c;
      const std::string chain = element + "<chain base_link=" + in_quotes(base) + " tip_link=" + in_quotes(tip) + ">: ";
      const bool base_known = is_link(base), tip_known = is_link(tip);
      if (!base_known && !tip_known) {
        warn(line, chain + "unknown links " + in_quotes(base) + " and " + in_quotes(tip) + "; chain skipped");
        return false;
      }
      if (!tip_known) {
        warn(line, chain + "unknown link " + in_quotes(tip) + "; chain skipped");
        return false;
      }
      if (!base_known) {
        std::vector<std::string> moved;
        for (const auto& j : urdf.path(urdf.root, tip).value_or(std::vector<std::string>{}))
          if (movable(j)) moved.push_back(j);
        std::vector<std::string> sorted = moved;
        std::sort(sorted.begin(), sorted.end());
        const std::string from_root =
            "the chain from the URDF's root " + in_quotes(urdf.root) + " to " + in_quotes(tip) + " moves ";
        if (!moved.empty() && (own.empty() || sorted == own)) {
          warn(line, chain + "unknown link " + in_quotes(base) + "; read from the URDF's root " + in_quotes(urdf.root) +
                         " (" + from_root + quoted_list(moved) +
                         (own.empty() ? std::string(")") : std::string(", the group's other joints)")));
          base = urdf.root;
          return true;
        }
        warn(line, chain + "unknown link " + in_quotes(base) + "; " + from_root +
                       (moved.empty() ? std::string("no joint")
                                      : quoted_list(moved) + ", not the group's joints " + quoted_list(own)) +
                       ": group skipped");
        skipped(SrdfSkipped::Kind::group, g.name);
        gone[gi] = true;
        return false;
      }
      if (!urdf.path(base, tip)) {
        warn(line, chain + in_quotes(tip) + " is not below " + in_quotes(base) + " in the URDF; chain skipped");
        return false;
      }
      return true;
    });
  }
  const auto group_index = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < srdf.groups.size(); ++i)
      if (srdf.groups[i].name == name) return i;
    return std::nullopt;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t gi = 0; gi < srdf.groups.size(); ++gi) {
      if (gone[gi]) continue;
      SrdfGroup& g = srdf.groups[gi];
      const std::string element = "<group name=" + in_quotes(g.name) + ">: ";
      keep_if(g.subgroups, g.subgroup_lines, g.line, [&](const std::string& sub, int line) {
        const auto si = group_index(sub);
        if (si && !gone[*si]) return true;
        warn(line, element + "<group name=" + in_quotes(sub) + ">: " +
                       (si ? "group " + in_quotes(sub) + " was skipped; left out"
                           : "unknown group " + in_quotes(sub) + "; skipped"));
        return false;
      });
      if (!g.chains.empty() || !g.joints.empty() || !g.links.empty() || !g.subgroups.empty()) continue;
      warn(g.line, element + (empty_as_written[gi] ? std::string("no joint, link, chain or subgroup")
                                                   : std::string("nothing of it is left (see the warnings above)")) +
                       "; group skipped");
      skipped(SrdfSkipped::Kind::group, g.name);
      gone[gi] = true;
      changed = true;
    }
  }
  {
    std::vector<SrdfGroup> kept;
    for (std::size_t gi = 0; gi < srdf.groups.size(); ++gi)
      if (!gone[gi]) kept.push_back(std::move(srdf.groups[gi]));
    srdf.groups = std::move(kept);
  }
  // Subgroup cycles: such a group cannot be expanded; it is an error where
  // it is used (planning_chain), as srdfdom leaves it out.
  for (const auto& g : srdf.groups) {
    try {
      (void)srdf.expand(g.name);
    } catch (const GeometryError& e) {
      srdf.warnings.push_back(std::string(e.what()) + "; group " + in_quotes(g.name) + " cannot be used");
    }
  }

  const auto missing_group = [&](const std::string& name) -> std::string {
    if (srdf.group(name) != nullptr) return {};
    return srdf.skipped_element(SrdfSkipped::Kind::group, name) ? "group " + in_quotes(name) + " was skipped"
                                                                : "unknown group " + in_quotes(name);
  };
  std::vector<SrdfGroupState> states;
  for (auto& s : srdf.group_states) {
    const std::string element =
        "<group_state name=" + in_quotes(s.name) + (s.group.empty() ? "" : " group=" + in_quotes(s.group)) + ">";
    if (!s.group.empty()) {
      if (const std::string why = missing_group(s.group); !why.empty()) {
        warn(s.line, element + ": " + why + "; its joints are read by name (a state of no group)");
        s.group.clear();
      }
    }
    const bool had_joints = !s.joints.empty();
    // The unknown ones in the file's order (the map is by name).
    std::vector<std::pair<int, std::string>> unknown_joints;
    for (const auto& [j, v] : s.joints)
      if (!is_joint(j)) {
        const auto at = s.joint_lines.find(j);
        unknown_joints.emplace_back(at != s.joint_lines.end() ? at->second : s.line, j);
      }
    std::stable_sort(unknown_joints.begin(), unknown_joints.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [line, j] : unknown_joints) {
      warn(line, element + ": <joint name=" + in_quotes(j) + ">: unknown joint " + in_quotes(j) + "; skipped");
      s.joints.erase(j);
      s.joint_lines.erase(j);
    }
    if (had_joints && s.joints.empty()) {
      warn(s.line, element + ": none of its joints is in the URDF; state skipped");
      skipped(SrdfSkipped::Kind::group_state, s.name);
      continue;
    }
    states.push_back(std::move(s));
  }
  srdf.group_states = std::move(states);

  std::vector<SrdfEndEffector> effectors;
  for (auto& ee : srdf.end_effectors) {
    const std::string element = "<end_effector name=" + in_quotes(ee.name);
    std::string why;
    if (!is_link(ee.parent_link)) {
      why = element + " parent_link=" + in_quotes(ee.parent_link) + ">: unknown link " + in_quotes(ee.parent_link);
    } else if (const std::string g = missing_group(ee.group); !g.empty()) {
      why = element + " group=" + in_quotes(ee.group) + ">: " + g;
    } else if (!ee.parent_group.empty()) {
      if (const std::string pg = missing_group(ee.parent_group); !pg.empty())
        why = element + " parent_group=" + in_quotes(ee.parent_group) + ">: " + pg;
    }
    if (why.empty()) {
      effectors.push_back(std::move(ee));
      continue;
    }
    warn(ee.line, why + "; end effector skipped");
    skipped(SrdfSkipped::Kind::end_effector, ee.name);
  }
  srdf.end_effectors = std::move(effectors);

  keep_if(srdf.passive_joints, srdf.passive_joint_lines, 0, [&](const std::string& j, int line) {
    if (is_joint(j)) return true;
    warn(line, "<passive_joint name=" + in_quotes(j) + ">: unknown joint " + in_quotes(j) + "; skipped");
    return false;
  });

  std::vector<SrdfPair> pairs;
  for (auto& p : srdf.disabled) {
    const bool k1 = is_link(p.link1), k2 = is_link(p.link2);
    if (k1 && k2) {
      pairs.push_back(std::move(p));
      continue;
    }
    const std::string element =
        "<disable_collisions link1=" + in_quotes(p.link1) + " link2=" + in_quotes(p.link2) + ">: ";
    warn(p.line, element +
                     (!k1 && !k2 ? "unknown links " + in_quotes(p.link1) + " and " + in_quotes(p.link2)
                                 : "unknown link " + in_quotes(k1 ? p.link2 : p.link1)) +
                     "; pair skipped");
  }
  srdf.disabled = std::move(pairs);

  return {srdf.warnings.begin() + static_cast<std::ptrdiff_t>(first_warning), srdf.warnings.end()};
}

}  // namespace ltlmp::motion

namespace ltlmp::motion {

std::size_t strip_robot_prefix(Srdf& srdf, const std::vector<std::string>& urdf_links,
                               const std::vector<std::string>& urdf_joints) {
  if (srdf.robot_name.empty()) return 0;
  const std::string prefix = srdf.robot_name + "/";
  const std::unordered_set<std::string> links(urdf_links.begin(), urdf_links.end());
  const std::unordered_set<std::string> joints(urdf_joints.begin(), urdf_joints.end());
  std::size_t renamed = 0;
  std::vector<std::string> in_element;  // the bare names renamed in the element at hand
  auto fix = [&](std::string& name, const std::unordered_set<std::string>& known) {
    if (name.rfind(prefix, 0) != 0 || known.count(name) != 0) return;
    std::string bare = name.substr(prefix.size());
    if (known.count(bare) == 0) return;
    name = std::move(bare);
    in_element.push_back(name);
    ++renamed;
  };
  // One warning per element that had such names.
  auto report = [&](int line, const std::string& element) {
    if (in_element.empty()) return;
    srdf.warnings.push_back(where(srdf.file, line) + element + ": " + std::to_string(in_element.size()) +
                            (in_element.size() == 1 ? " name" : " names") + " written " + in_quotes(prefix + "NAME") +
                            " read as the URDF's " + quoted_list(in_element));
    in_element.clear();
  };
  for (auto& g : srdf.groups) {
    for (auto& [base, tip] : g.chains) {
      fix(base, links);
      fix(tip, links);
    }
    for (auto& j : g.joints) fix(j, joints);
    for (auto& l : g.links) fix(l, links);
    report(g.line, "<group name=" + in_quotes(g.name) + ">");
  }
  for (auto& s : srdf.group_states) {
    std::map<std::string, double> renamed_joints;
    std::map<std::string, int> renamed_lines;
    for (const auto& [j, v] : s.joints) {
      std::string name = j;
      fix(name, joints);
      if (const auto at = s.joint_lines.find(j); at != s.joint_lines.end()) renamed_lines[name] = at->second;
      renamed_joints[name] = v;
    }
    s.joints = std::move(renamed_joints);
    s.joint_lines = std::move(renamed_lines);
    report(s.line, "<group_state name=" + in_quotes(s.name) + (s.group.empty() ? "" : " group=" + in_quotes(s.group)) + ">");
  }
  for (auto& ee : srdf.end_effectors) {
    fix(ee.parent_link, links);
    report(ee.line, "<end_effector name=" + in_quotes(ee.name) + ">");
  }
  for (std::size_t i = 0; i < srdf.passive_joints.size(); ++i) {
    const std::string written = srdf.passive_joints[i];
    fix(srdf.passive_joints[i], joints);
    report(line_at(srdf.passive_joint_lines, i, 0), "<passive_joint name=" + in_quotes(written) + ">");
  }
  for (auto& p : srdf.disabled) {
    const std::string element = "<disable_collisions link1=" + in_quotes(p.link1) + " link2=" + in_quotes(p.link2) + ">";
    fix(p.link1, links);
    fix(p.link2, links);
    report(p.line, element);
  }
  return renamed;
}

}  // namespace ltlmp::motion
