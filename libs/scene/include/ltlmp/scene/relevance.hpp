#pragma once
// Relevance: the objects a task cannot need moved, left out of the search
// together with the spots they stand on (docs/search.md, "Relevance").
//
// A warehouse shelf holds many objects the task never names, on spots no
// proposition names. Moving one of them can only free its spot, and a free
// twin of that spot (same neighbours, no proposition) serves every purpose
// the freed one would, as long as the twins outnumber the objects that could
// ever want them. Such objects stay where they are in every plan the reduced
// scene allows, and the reduced scene's optimum is the whole scene's
// (Theorem R in docs/search.md): a search there is exact, with fewer and
// narrower states.
//
//   auto r = scene::reduce_irrelevant(s, dfa.aps());   // nullopt: nothing to leave out
//   ... search r->scenario, then r->lift_*() the guide's steps back ...

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::scene {

struct Reduction {
  Scenario scenario;                      // the scene the search runs on
  std::vector<std::uint32_t> object_of;   // its object i is the original's object_of[i]
  std::vector<std::uint32_t> node_of;     // its node k is the original's node_of[k]
  std::vector<std::uint32_t> dropped;     // original objects left out (they stay where they start), sorted
  std::vector<std::uint32_t> freed;       // their locations, which the reduced scene does not have

  // An original node's index in the reduced scene (0xffffffff for a freed spot).
  std::uint32_t reduced_node(std::uint32_t original) const noexcept { return reduced_node_[original]; }

  std::vector<std::uint32_t> reduced_node_;   // inverse of node_of
};

// The reduction of `s` for a task over the atoms `aps` ("object@label", as
// Dfa::aps() lists them): the largest set U of objects such that every x in
// U is named by no atom and starts on a location l_x that carries no atom's
// label, and for the class T of l_x (the locations of interest with l_x's
// neighbour set, all carrying no atom's label, never the robot's start),
// |T| - |U ∩ T| >= the number of objects outside U. The spots U's objects
// stand on are removed: each keeps a twin with its neighbours, so no other
// distance changes. nullopt when U is empty or every object.
//
// Exact for the initial weights (every move 1, grasps and places 0; both
// abstractions) and any task: the product reads a letter only when the
// labelling changes (contracts §2), and the steps the proof deletes change
// none.
std::optional<Reduction> reduce_irrelevant(const Scenario& s, std::span<const std::string> aps);

// The same with the objects `also_named` (original indices) counted as named: the
// synergistic layer re-adds the left-out objects it finds in the way of a
// motion (docs/planner.md, "Relevance"). Still exact: naming more objects only
// shrinks U, and the proof holds for any U that meets the condition.
std::optional<Reduction> reduce_irrelevant(const Scenario& s, std::span<const std::string> aps,
                                           std::span<const std::uint32_t> also_named);

}  // namespace ltlmp::scene
