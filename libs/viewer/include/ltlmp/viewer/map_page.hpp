#pragma once
// The reachability map page (docs/viewer.md, "The reachability map";
// `ltlmp reach --html`): the scene at the robot's home configuration — its
// obstacles, locations and objects where they start — and a disc per point
// of a motion::ReachMap on the supporting surfaces, coloured by the grasp
// kinds that reach it (green both, blue top only, orange side only, grey
// neither), with a legend and, on hover or click, what killed each kind.
// One self-contained HTML page, like the plan viewer's (the same template,
// script and three.js): a page in "map" mode, a timeline of one sample.

#include <cstddef>
#include <string>

#include <ltlmp/motion/reach_map.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::viewer {

struct MapPageOptions {
  std::string title;                 // default: "<scenario>: reachability map (<probe>)"
  std::size_t mesh_triangles = 20000;  // as PageOptions::mesh_triangles
};

// The page's data (JSON; docs/viewer.md lists the keys). Throws
// PlanMismatch (page.hpp) when `world` is not the scenario's (other object
// or location names) or `map` not the world's (its probe out of range).
std::string reach_map_json(const scene::Scenario& scenario, const motion::World& world, const motion::ReachMap& map,
                           const MapPageOptions& options = {});

// The whole page: the template with three.js, the viewer's script and
// reach_map_json() inlined.
std::string reach_map_html(const scene::Scenario& scenario, const motion::World& world, const motion::ReachMap& map,
                           const MapPageOptions& options = {});

// The colour of a disc of class motion::map_class() ("both", "top",
// "side", "neither"), as "#rrggbb".
const char* map_colour(const std::string& map_class);

}  // namespace ltlmp::viewer
