#include "urdf_tree.hpp"

#include <tinyxml2.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "ltlmp/motion/errors.hpp"

namespace ltlmp::motion {

void check_urdf_tree(const std::filesystem::path& file) {
  const std::string name = "robot URDF '" + file.string() + "'";
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.string().c_str()) != tinyxml2::XML_SUCCESS)
    throw GeometryError(name + " is not XML: line " + std::to_string(doc.ErrorLineNum()) + ": " +
                        doc.ErrorStr());
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Name()) != "robot")
    throw GeometryError(name + " has no <robot> root element");
  // child link -> (joint, parent link); only the <joint> elements directly
  // under <robot>, the ones urdfdom reads (<transmission> and <gazebo> have
  // their own).
  std::map<std::string, std::pair<std::string, std::string>> parent_of;
  std::set<std::string> links;
  for (const auto* l = robot->FirstChildElement("link"); l != nullptr; l = l->NextSiblingElement("link"))
    if (const char* n = l->Attribute("name")) links.insert(n);
  // urdfdom only says "could not be parsed" (an empty xacro wrapper, as
  // example-robot-data's ur3.urdf is, holds no robot).
  if (links.empty()) throw GeometryError(name + " defines no <link>: there is no robot in it");
  for (const auto* j = robot->FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
    const char* jn = j->Attribute("name");
    const std::string joint = jn ? jn : "";
    const std::string where = name + ": joint '" + joint + "' (line " + std::to_string(j->GetLineNum()) + ")";
    const auto* p = j->FirstChildElement("parent");
    const auto* c = j->FirstChildElement("child");
    const char* pl = p ? p->Attribute("link") : nullptr;
    const char* cl = c ? c->Attribute("link") : nullptr;
    if (!pl) throw GeometryError(where + " has no <parent link=\"...\"/>");
    if (!cl) throw GeometryError(where + " has no <child link=\"...\"/>");
    if (std::string(pl) == cl) throw GeometryError(where + " makes link '" + cl + "' its own child");
    for (const char* l : {pl, cl})
      if (!links.count(l)) throw GeometryError(where + " names link '" + l + "', which the URDF does not define");
    auto [it, fresh] = parent_of.try_emplace(cl, joint, pl);
    if (!fresh)
      throw GeometryError(name + ": link '" + cl + "' is the child of two joints, '" + it->second.first +
                          "' and '" + joint + "'");
  }
  // Each link has at most one parent now: following parents from any link
  // either ends or comes back, in at most |joints| steps.
  std::set<std::string> done;  // links whose chain of parents is known to end
  for (const auto& [start, up] : parent_of) {
    std::set<std::string> seen;
    std::string link = start;
    while (!done.count(link)) {
      if (!seen.insert(link).second)
        throw GeometryError(name + ": the joints form a cycle through link '" + link + "' (joint '" +
                            parent_of.at(link).first + "')");
      auto it = parent_of.find(link);
      if (it == parent_of.end()) break;
      link = it->second.second;
    }
    done.insert(seen.begin(), seen.end());
  }
  // A tree has one root: more than one link without a parent joint is a
  // robot in pieces.
  std::vector<std::string> roots;
  for (const auto& l : links)
    if (!parent_of.count(l)) roots.push_back(l);
  if (roots.size() > 1) {
    std::string list;
    for (std::size_t i = 0; i < roots.size() && i < 4; ++i) list += (i ? ", '" : "'") + roots[i] + "'";
    if (roots.size() > 4) list += ", ...";
    throw GeometryError(name + ": " + std::to_string(roots.size()) + " links have no parent joint (" + list +
                        "): the links must form one tree");
  }
}

}  // namespace ltlmp::motion
