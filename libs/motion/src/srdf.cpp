#include "ltlmp/motion/srdf.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>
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
    if (const SrdfGroup* first = out_.group(g.name))
      fail(out_.file, g.line,
           "<group name=" + in_quotes(g.name) + ">: duplicate group (first at line " + std::to_string(first->line) +
               ")");
    const std::string context = "<group name=" + in_quotes(g.name) + ">: ";
    for (const auto* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      const std::string_view tag = c->Name();
      if (tag == "chain") {
        std::string base = required(*c, "base_link", context);
        g.chains.emplace_back(std::move(base), required(*c, "tip_link", context));
      } else if (tag == "joint") {
        g.joints.push_back(required(*c, "name", context));
      } else if (tag == "link") {
        g.links.push_back(required(*c, "name", context));
      } else if (tag == "group") {
        g.subgroups.push_back(required(*c, "name", context));
      }
    }
    out_.groups.push_back(std::move(g));
  }

  void group_state(const tinyxml2::XMLElement& e) {
    SrdfGroupState s;
    s.name = required(e, "name");
    s.group = required(e, "group");
    s.line = e.GetLineNum();
    const std::string context = "<group_state name=" + in_quotes(s.name) + ">: ";
    for (const auto* j = e.FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
      std::string name = required(*j, "name", context);
      const double value = first_value(required(*j, "value", context), j->GetLineNum(),
                                       context + "<joint name=" + in_quotes(name) + ">: ");
      // A joint named twice keeps its last value, as MoveIt's RobotState
      // would when it applies the values in order.
      s.joints[std::move(name)] = value;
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

[[noreturn]] void unknown(const Srdf& srdf, int line, const std::string& element, const char* kind,
                          const std::string& name) {
  fail(srdf.file, line, element + ": unknown " + kind + " " + in_quotes(name));
}

}  // namespace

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
  if (g == nullptr) throw GeometryError(file.string() + ": no group " + in_quotes(name));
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

void check_srdf(const Srdf& srdf, const std::vector<std::string>& urdf_links,
                const std::vector<std::string>& urdf_joints) {
  const std::unordered_set<std::string> links(urdf_links.begin(), urdf_links.end());
  std::unordered_set<std::string> joints(urdf_joints.begin(), urdf_joints.end());
  // MoveIt adds the virtual joints to the robot's joints: groups, group
  // states and passive joints may name them (the PR2's "world_joint").
  for (const auto& vj : srdf.virtual_joints) joints.insert(vj.first);
  const auto is_link = [&](const std::string& n) { return links.count(n) != 0; };
  const auto is_joint = [&](const std::string& n) { return joints.count(n) != 0; };
  const auto is_group = [&](const std::string& n) { return srdf.group(n) != nullptr; };

  for (const auto& g : srdf.groups) {
    const std::string element = "<group name=" + in_quotes(g.name) + ">: ";
    for (const auto& [base, tip] : g.chains) {
      if (!is_link(base)) unknown(srdf, g.line, element + "<chain base_link=" + in_quotes(base) + ">", "link", base);
      if (!is_link(tip)) unknown(srdf, g.line, element + "<chain tip_link=" + in_quotes(tip) + ">", "link", tip);
    }
    for (const auto& j : g.joints)
      if (!is_joint(j)) unknown(srdf, g.line, element + "<joint name=" + in_quotes(j) + ">", "joint", j);
    for (const auto& l : g.links)
      if (!is_link(l)) unknown(srdf, g.line, element + "<link name=" + in_quotes(l) + ">", "link", l);
    for (const auto& s : g.subgroups)
      if (!is_group(s)) unknown(srdf, g.line, element + "<group name=" + in_quotes(s) + ">", "group", s);
  }
  // Every subgroup is known now; expanding each group finds the cycles.
  for (const auto& g : srdf.groups) (void)srdf.expand(g.name);

  for (const auto& s : srdf.group_states) {
    const std::string element = "<group_state name=" + in_quotes(s.name) + " group=" + in_quotes(s.group) + ">";
    if (!is_group(s.group)) unknown(srdf, s.line, element, "group", s.group);
    for (const auto& [j, value] : s.joints)
      if (!is_joint(j)) unknown(srdf, s.line, element + ": <joint name=" + in_quotes(j) + ">", "joint", j);
  }
  for (const auto& ee : srdf.end_effectors) {
    const std::string element = "<end_effector name=" + in_quotes(ee.name);
    if (!is_link(ee.parent_link))
      unknown(srdf, ee.line, element + " parent_link=" + in_quotes(ee.parent_link) + ">", "link", ee.parent_link);
    if (!is_group(ee.group)) unknown(srdf, ee.line, element + " group=" + in_quotes(ee.group) + ">", "group", ee.group);
    if (!ee.parent_group.empty() && !is_group(ee.parent_group))
      unknown(srdf, ee.line, element + " parent_group=" + in_quotes(ee.parent_group) + ">", "group", ee.parent_group);
  }
  for (const auto& j : srdf.passive_joints)
    if (!is_joint(j)) unknown(srdf, 0, "<passive_joint name=" + in_quotes(j) + ">", "joint", j);
  for (const auto& p : srdf.disabled) {
    const std::string element =
        "<disable_collisions link1=" + in_quotes(p.link1) + " link2=" + in_quotes(p.link2) + ">";
    if (!is_link(p.link1)) unknown(srdf, p.line, element, "link", p.link1);
    if (!is_link(p.link2)) unknown(srdf, p.line, element, "link", p.link2);
  }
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
  auto fix = [&](std::string& name, const std::unordered_set<std::string>& known) {
    if (name.rfind(prefix, 0) != 0 || known.count(name) != 0) return;
    std::string bare = name.substr(prefix.size());
    if (known.count(bare) == 0) return;
    name = std::move(bare);
    ++renamed;
  };
  for (auto& g : srdf.groups) {
    for (auto& [base, tip] : g.chains) {
      fix(base, links);
      fix(tip, links);
    }
    for (auto& j : g.joints) fix(j, joints);
    for (auto& l : g.links) fix(l, links);
  }
  for (auto& s : srdf.group_states) {
    std::map<std::string, double> renamed_joints;
    for (const auto& [j, v] : s.joints) {
      std::string name = j;
      fix(name, joints);
      renamed_joints[name] = v;
    }
    s.joints = std::move(renamed_joints);
  }
  for (auto& ee : srdf.end_effectors) fix(ee.parent_link, links);
  for (auto& j : srdf.passive_joints) fix(j, joints);
  for (auto& p : srdf.disabled) {
    fix(p.link1, links);
    fix(p.link2, links);
  }
  return renamed;
}

}  // namespace ltlmp::motion
