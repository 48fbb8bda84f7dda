#include <ltlmp/abstraction/packing.hpp>

#include <algorithm>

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
                                        "MOVE->MOVE", "MOVE->GRASP", "move", "carry", "grasp", "place",
                                        "handoff"};
  return names[static_cast<std::size_t>(r)];
}

namespace {
// Hands out fields word by word; a field that does not fit in what is left
// of the current word starts the next one.
struct Bump {
  unsigned word = 0, shift = 0, bits = 0;
  Field take(unsigned b) {
    if (shift + b > 64) { ++word; shift = 0; }
    Field f{word, shift, b};
    shift += b;
    bits += b;
    return f;
  }
};
}  // namespace

Packing::Packing(std::uint32_t objects, std::uint32_t positions, std::uint32_t ee_values, unsigned action_bits,
                 unsigned max_words, unsigned arms)
    : num_objects(objects), pos_bits(bits_for(positions)) {
  per_word = 64 / pos_bits;
  Bump b;
  for (std::uint32_t i = 0; i < objects; ++i) pos_fields.push_back(b.take(pos_bits));
  for (unsigned k = 0; k < std::max(arms, 1u); ++k) {
    arm_ee.push_back(b.take(bits_for(ee_values)));
    arm_held.push_back(b.take(bits_for(objects + 1)));
    arm_action.push_back(b.take(action_bits == 0 ? 1 : action_bits));
  }
  ee = arm_ee[0];
  held = arm_held[0];
  action = arm_action[0];
  words = b.word + 1;
  total_bits = b.bits;
  next_word = b.word;
  next_shift = b.shift;
  if (words > max_words)
    throw std::length_error("the abstraction node needs " + std::to_string(total_bits) + " bits (" +
                            std::to_string(words) + " words of 64 bits, more than " + std::to_string(max_words) +
                            "): too many objects or locations");
}

unsigned Packing::words_needed(std::uint32_t objects, std::uint32_t positions, std::uint32_t ee_values,
                               unsigned action_bits, unsigned extra_bits, unsigned arms) {
  Bump b;
  const unsigned pb = bits_for(positions);
  for (std::uint32_t i = 0; i < objects; ++i) b.take(pb);
  for (unsigned k = 0; k < std::max(arms, 1u); ++k) {
    b.take(bits_for(ee_values));
    b.take(bits_for(objects + 1));
    b.take(action_bits == 0 ? 1 : action_bits);
  }
  if (extra_bits > 0) b.take(extra_bits);
  return b.word + 1;
}

std::optional<Field> Packing::extra(unsigned bits, unsigned max_words) const noexcept {
  Bump b{next_word, next_shift, 0};
  const Field f = b.take(bits);
  if (f.word >= max_words) return std::nullopt;
  return f;
}

}  // namespace ltlmp::abstraction
