#pragma once
// Choosing the state width at run time: the smallest node type (one to
// four 64-bit words, then 8 and 16: abstraction::kNodeWidths; 1, 2, 4 and
// 16 for the naive and multi-arm abstractions) that holds a product state
// of the scene with the task's DFA, so that small scenes keep the one-word
// state and its speed while large ones still fit.
//
//   with_abstraction("manipulation", scene, dfa, [&]<class A>() { A abs(scene); ... });

#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/abstraction/multi_arm.hpp>
#include <ltlmp/abstraction/naive.hpp>
#include <ltlmp/abstraction/packing.hpp>
#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/product/product.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::product {

// Words a product state of abstraction `action_bits` (2: manipulation, 0:
// naive) needs for this scene and DFA.
// `extra_bits` more after the DFA state (the makespan's round).
inline unsigned state_words(const scene::Scenario& s, const automaton::Dfa& dfa, unsigned action_bits,
                            unsigned extra_bits = 0) {
  return abstraction::Packing::words_needed(static_cast<std::uint32_t>(s.num_objects()),
                                            static_cast<std::uint32_t>(s.num_locations() + 1),
                                            static_cast<std::uint32_t>(s.num_nodes()), action_bits,
                                            dfa_state_bits(dfa) + extra_bits);
}

// The message for a product state that does not fit in kMaxWords words.
std::string too_wide_message(const scene::Scenario& s, const automaton::Dfa& dfa, unsigned action_bits,
                             unsigned arms = 1);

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
// The multi-arm and naive abstractions are built at fewer widths (each is
// a full instantiation of the searches and of the synergistic loop): 3
// words run on 4, 5 to 16 on 16. The naive abstraction is the comparison
// the thesis makes (its search is exhaustive: a scene that needs more than
// four words is far beyond what it finishes), the multi-arm one rarely
// needs more than four.
template <template <class> class Abs, class F>
decltype(auto) with_few_widths(unsigned words, F&& f) {
  using abstraction::NodeWords;
  switch (words) {
    case 1: return f.template operator()<Abs<NodeWords<1>>>();
    case 2: return f.template operator()<Abs<NodeWords<2>>>();
    case 3: case 4: return f.template operator()<Abs<NodeWords<4>>>();
    default: return f.template operator()<Abs<NodeWords<16>>>();
  }
}
}  // namespace detail

// The abstraction a scene gets when none is named: "multi" when it declares
// arms (robot.arms), else "manipulation".
inline std::string_view default_abstraction(const scene::Scenario& s) noexcept {
  return s.declares_arms() ? "multi" : "manipulation";
}

// Calls f.template operator()<A>() with A the abstraction `name`
// ("manipulation", "naive" or "multi"; empty: default_abstraction()) on the
// narrowest node type that fits. Throws std::invalid_argument for another
// name, or a one-arm abstraction on a scene it cannot represent
// (Scenario::one_arm_error), and std::length_error (with
// too_wide_message) when no supported width fits. With OneArmOnly, "multi"
// is refused too (for a caller's code written for one arm only).
// `extra_bits`: room to keep after the DFA state (Product's reserve_bits).
template <bool OneArmOnly = false, class F>
decltype(auto) with_abstraction(std::string_view name, const scene::Scenario& s, const automaton::Dfa& dfa, F&& f,
                                unsigned extra_bits = 0) {
  static_assert(abstraction::kMaxWords == 16 && std::size(abstraction::kNodeWidths) == 6,
                "with_width lists the widths");
  if (name.empty()) name = default_abstraction(s);
  const bool manip = name == "manipulation", multi = name == "multi";
  if (!manip && !multi && name != "naive")
    throw std::invalid_argument("unknown abstraction '" + std::string(name) + "' (manipulation, naive or multi)");
  if (multi) {
    if constexpr (OneArmOnly) {
      throw std::invalid_argument("the multi abstraction (several arms) is not planned by this code, which is written for one arm");
    } else {
      const unsigned words = abstraction::MultiArm::words_needed(s, dfa_state_bits(dfa) + extra_bits);
      const unsigned width = abstraction::node_width(words);
      if (width == 0)
        throw std::length_error(too_wide_message(s, dfa, abstraction::MultiArm::kActionBits,
                                                 static_cast<unsigned>(s.num_arms())));
      return detail::with_few_widths<abstraction::BasicMultiArm>(width, f);
    }
  }
  if (const std::string why = s.one_arm_error(); !why.empty())
    throw std::invalid_argument("the " + std::string(name) + " abstraction cannot plan here: " + why);
  const unsigned bits = manip ? abstraction::Manipulation::kActionBits : abstraction::Naive::kActionBits;
  const unsigned words = state_words(s, dfa, bits, extra_bits);
  const unsigned width = abstraction::node_width(words);
  if (width == 0) throw std::length_error(too_wide_message(s, dfa, bits));
  if (manip) return detail::with_width<abstraction::BasicManipulation>(width, f);
  return detail::with_few_widths<abstraction::BasicNaive>(width, f);
}

}  // namespace ltlmp::product
