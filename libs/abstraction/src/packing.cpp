#include <ltlmp/abstraction/packing.hpp>

#include <ltlmp/abstraction/abstraction.hpp>

namespace ltlmp::abstraction {

std::string_view to_string(Action a) noexcept {
  switch (a) {
    case Action::Move: return "MOVE";
    case Action::Grasp: return "GRASP";
    case Action::Hold: return "HOLD";
    case Action::Place: return "PLACE";
  }
  return "?";
}

std::string_view to_string(Rule r) noexcept {
  constexpr std::string_view names[] = {"GRASP->HOLD", "HOLD->HOLD", "HOLD->PLACE", "PLACE->MOVE",
                                        "MOVE->MOVE", "MOVE->GRASP", "move", "carry", "grasp", "place"};
  return names[static_cast<std::size_t>(r)];
}

namespace {
unsigned width(std::uint32_t values) { return values <= 1 ? 1 : static_cast<unsigned>(std::bit_width(values - 1)); }
}  // namespace

Packing::Packing(std::uint32_t objects, std::uint32_t positions, std::uint32_t ee_values, unsigned action_bits)
    : num_objects(objects), pos_bits(width(positions)) {
  unsigned at = objects * pos_bits;
  ee = Field{at, width(ee_values)};
  at += ee.bits;
  held = Field{at, width(objects + 1)};
  at += held.bits;
  action = Field{at, action_bits == 0 ? 1 : action_bits};
  at += action.bits;
  total_bits = at;
  if (total_bits > 64)
    throw std::length_error("the abstraction node needs " + std::to_string(total_bits) +
                            " bits (more than one 64-bit word): too many objects or locations");
}

}  // namespace ltlmp::abstraction
