#pragma once
// Where the files a robot description names are: `package://NAME/rest` URIs
// (ROS), `file://` URIs and plain paths relative to the file that names them.
// A package NAME is looked up, in this order, in the scenario's
// `geometry.packages: {NAME: DIR}`, then in each search folder (the CLI's
// --package-path DIRs, then the entries of ROS_PACKAGE_PATH): a folder
// D/NAME, D itself when D/package.xml names NAME, or a sub-folder of D whose
// package.xml names NAME.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ltlmp::motion {

struct PackagePaths {
  std::map<std::string, std::filesystem::path> packages;  // NAME -> its folder
  std::vector<std::filesystem::path> search;              // folders that hold packages
  // Appends the entries of ROS_PACKAGE_PATH (':'-separated), if set.
  void add_ros_package_path();
};

// The file `uri` names, written in `referrer` (a URDF, a scenario). Throws
// GeometryError "'URI': ..." listing every place looked in when the package
// is unknown or the file does not exist there; a missing plain path names it.
[[nodiscard]] std::filesystem::path resolve_resource(const std::string& uri,
                                                     const std::filesystem::path& referrer,
                                                     const PackagePaths& paths);

}  // namespace ltlmp::motion
