#pragma once
// The joint tree of a URDF, checked before urdfdom reads the file.
#include <filesystem>

namespace ltlmp::motion {

// Throws GeometryError (one line, naming the file and the joint or link)
// when the file is not XML with a <robot> root, or its joints are not a
// tree: a joint without <parent link>/<child link> or naming a link the
// file does not define, a joint whose child is its own parent, a link that
// is the child of two joints, joints that form a cycle, or several links
// without a parent (urdfdom's "could not be parsed" for most of these). urdfdom keeps the last parent of such a link and, when the
// parse then fails, leaks the cyclic links it had built (found by
// fuzz/targets/urdf.cpp); its own messages go to console_bridge, not to the
// user.
void check_urdf_tree(const std::filesystem::path& file);

}  // namespace ltlmp::motion
