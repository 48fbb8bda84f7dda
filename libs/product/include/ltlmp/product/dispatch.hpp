#pragma once
// Choosing the state width at run time: the smallest node type (one to
// four 64-bit words, then 8 and 16: abstraction::kNodeWidths) that holds a
// product state of the scene with the task's DFA, so that small scenes keep
// the one-word state and its speed while large ones still fit.
//
//   with_abstraction("manipulation", scene, dfa, [&]<class A>() { A abs(scene); ... });

#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/abstraction/naive.hpp>
#include <ltlmp/abstraction/packing.hpp>
#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/product/product.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::product {

// Words a product state of abstraction `action_bits` (2: manipulation, 0:
// naive) needs for this scene and DFA.
inline unsigned state_words(const scene::Scenario& s, const automaton::Dfa& dfa, unsigned action_bits) {
  return abstraction::Packing::words_needed(static_cast<std::uint32_t>(s.num_objects()),
                                            static_cast<std::uint32_t>(s.num_locations() + 1),
                                            static_cast<std::uint32_t>(s.num_nodes()), action_bits,
                                            dfa_state_bits(dfa));
}

// The message for a product state that does not fit in kMaxWords words.
std::string too_wide_message(const scene::Scenario& s, const automaton::Dfa& dfa, unsigned action_bits);

namespace detail {
template <template <class> class Abs, class F>
decltype(auto) with_width(unsigned words, F&& f) {
  using abstraction::NodeWords;
  switch (words) {
    case 1: return f.template operator()<Abs<NodeWords<1>>>();
    case 2: return f.template operator()<Abs<NodeWords<2>>>();
    case 3: return f.template operator()<Abs<NodeWords<3>>>();
    case 4: return f.template operator()<Abs<NodeWords<4>>>();
    case 8: return f.template operator()<Abs<NodeWords<8>>>();
    default: return f.template operator()<Abs<NodeWords<16>>>();
  }
}
}  // namespace detail

// Calls f.template operator()<A>() with A the abstraction `name`
// ("manipulation" or "naive") on the narrowest node type that fits. Throws
// std::invalid_argument for another name and std::length_error (with
// too_wide_message) when no supported width fits.
template <class F>
decltype(auto) with_abstraction(std::string_view name, const scene::Scenario& s, const automaton::Dfa& dfa, F&& f) {
  static_assert(abstraction::kMaxWords == 16 && std::size(abstraction::kNodeWidths) == 6,
                "with_width lists the widths");
  const bool manip = name == "manipulation";
  if (!manip && name != "naive")
    throw std::invalid_argument("unknown abstraction '" + std::string(name) + "' (manipulation or naive)");
  const unsigned bits = manip ? abstraction::Manipulation::kActionBits : abstraction::Naive::kActionBits;
  const unsigned words = state_words(s, dfa, bits);
  const unsigned width = abstraction::node_width(words);
  if (width == 0) throw std::length_error(too_wide_message(s, dfa, bits));
  if (manip) return detail::with_width<abstraction::BasicManipulation>(width, f);
  return detail::with_width<abstraction::BasicNaive>(width, f);
}

}  // namespace ltlmp::product
