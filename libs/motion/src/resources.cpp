#include "ltlmp/motion/resources.hpp"

#include <ltlmp/detail/read_file.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ltlmp/motion/errors.hpp"

namespace ltlmp::motion {
namespace {

namespace fs = std::filesystem;

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// The <name> of a package.xml, or "" (a crude read: the first <name>...</name>).
std::string package_name(const fs::path& manifest) {
  const auto read = ltlmp::detail::read_file(manifest);
  if (!read) return {};
  const std::string& text = *read;
  const auto a = text.find("<name>");
  if (a == std::string::npos) return {};
  const auto b = text.find("</name>", a);
  if (b == std::string::npos) return {};
  std::string name = text.substr(a + 6, b - a - 6);
  const auto first = name.find_first_not_of(" \t\r\n"), last = name.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string{} : name.substr(first, last - first + 1);
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

void PackagePaths::add_ros_package_path() {
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  if (!env) return;
  std::string all(env);
  std::size_t start = 0;
  while (start <= all.size()) {
    const auto end = all.find(':', start);
    const std::string entry = all.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!entry.empty()) search.emplace_back(entry);
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

fs::path resolve_resource(const std::string& uri, const fs::path& referrer, const PackagePaths& paths) {
  static constexpr std::string_view package_scheme = "package://", file_scheme = "file://";
  if (uri.rfind(package_scheme, 0) == 0) {
    // "package:///NAME/..." (a slash too many, in some published URDFs:
    // example-robot-data's talos_full_v2.urdf) is read as package://NAME/...,
    // as Pinocchio reads it; RobotModel::inspect warns of it.
    std::string rest = uri.substr(package_scheme.size());
    const auto start = rest.find_first_not_of('/');
    rest = start == std::string::npos ? std::string{} : rest.substr(start);
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? std::string{} : rest.substr(slash + 1);
    if (name.empty()) throw GeometryError("'" + uri + "': no package name");
    std::vector<std::string> looked;
    std::vector<fs::path> roots;  // folders that are package NAME
    if (auto it = paths.packages.find(name); it != paths.packages.end()) {
      const fs::path dir = it->second.is_absolute() ? it->second : referrer.parent_path() / it->second;
      if (is_dir(dir)) roots.push_back(dir);
      looked.push_back("packages." + name + " = " + dir.string() + (is_dir(dir) ? "" : " (no such folder)"));
    }
    for (const fs::path& d : paths.search) {
      if (is_dir(d / name)) roots.push_back(d / name);
      if (package_name(d / "package.xml") == name) roots.push_back(d);
      std::error_code ec;
      if (is_dir(d))
        for (const auto& e : fs::directory_iterator(d, ec))
          if (e.is_directory(ec) && e.path().filename() != name && package_name(e.path() / "package.xml") == name)
            roots.push_back(e.path());
      looked.push_back(d.string());
    }
    for (const fs::path& r : roots) {
      const fs::path f = r / inside;
      if (is_file(f)) return f;
    }
    if (roots.empty()) {
      if (looked.empty())
        throw GeometryError("'" + uri + "': unknown package '" + name +
                            "' (no geometry.packages entry, --package-path or ROS_PACKAGE_PATH to look in)");
      throw GeometryError("'" + uri + "': unknown package '" + name + "'; looked in: " + join(looked));
    }
    std::vector<std::string> tried;
    for (const fs::path& r : roots) tried.push_back((r / inside).string());
    throw GeometryError("'" + uri + "': file not found; looked in: " + join(tried));
  }
  fs::path p = uri.rfind(file_scheme, 0) == 0 ? fs::path(uri.substr(file_scheme.size())) : fs::path(uri);
  if (p.is_relative()) p = referrer.parent_path() / p;
  if (!is_file(p)) throw GeometryError("'" + uri + "': file not found; looked in: " + p.string());
  return p;
}

}  // namespace ltlmp::motion
