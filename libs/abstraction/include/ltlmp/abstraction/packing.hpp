#pragma once
// Bit layout of an abstraction node (as Fast Downward's int packer): one
// field per object's position, then the end effector, the held object
// (0 = none, i+1 = object i) and the action, packed into as few 64-bit words
// as they need. A field never straddles two words: the layout fills word 0,
// moves to word 1 when the next field does not fit, and so on. Whatever a
// layout leaves free at its end is where the product puts the DFA state
// (extra()). One word (std::uint64_t) when everything fits, the common case,
// is the same layout as a plain bit string.

#include <bit>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <ltlmp/search/packed_state.hpp>

namespace ltlmp::abstraction {

// Node types the library is built for: one to four words exactly, then 8
// and 16 (a scene that needs 5 to 8 words gets 8, 9 to 16 gets 16): 1024
// bits, 64 objects in 128 locations without any reduction. Every width is
// a full instantiation of the searches, so the list stays short.
inline constexpr unsigned kMaxWords = 16;
inline constexpr unsigned kNodeWidths[] = {1, 2, 3, 4, 8, 16};
// The width a layout of `words` words runs on (0 when none is built).
constexpr unsigned node_width(unsigned words) noexcept {
  for (unsigned w : kNodeWidths)
    if (words <= w) return w;
  return 0;
}
template <unsigned N>
using NodeWords = std::conditional_t<N == 1, std::uint64_t, search::Words<N>>;

struct Field {
  unsigned word = 0, shift = 0, bits = 0;
  std::uint64_t low_mask() const noexcept { return bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1; }
  template <class Node>
  std::uint32_t get(const Node& n) const noexcept {
    return static_cast<std::uint32_t>((search::word(n, word) >> shift) & low_mask());
  }
  template <class Node>
  Node set(Node n, std::uint64_t v) const noexcept {
    const std::uint64_t w = search::word(n, word);
    search::set_word(n, word, (w & ~(low_mask() << shift)) | (v << shift));
    return n;
  }
};

// Bits needed for `values` distinct values (at least 1).
constexpr unsigned bits_for(std::uint64_t values) noexcept {
  return values <= 1 ? 1 : static_cast<unsigned>(std::bit_width(values - 1));
}

// Layout for `objects` objects whose positions take `positions` values,
// `ee_values` end-effector values and `action_bits` bits of action, in at
// most `max_words` words. Throws std::length_error when it does not fit.
// With `arms` > 1 (the multi-arm abstraction) each arm gets its own end
// effector, held object and action fields: ee/held/action are arm 0's, and
// arm_ee/arm_held/arm_action list every arm's (arm 0's first).
struct Packing {
  std::uint32_t num_objects = 0;
  unsigned pos_bits = 0;
  unsigned per_word = 0;        // object fields per word
  Field ee, held, action;
  unsigned words = 1;           // words the layout uses
  unsigned total_bits = 0;      // bits in fields (gaps at word ends not counted)
  unsigned next_word = 0, next_shift = 0;   // where the layout ends

  Packing() = default;
  Packing(std::uint32_t objects, std::uint32_t positions, std::uint32_t ee_values, unsigned action_bits,
          unsigned max_words = 1, unsigned arms = 1);

  // Words a layout with `extra_bits` more bits after it would need (any
  // number: the caller compares with what it supports).
  static unsigned words_needed(std::uint32_t objects, std::uint32_t positions, std::uint32_t ee_values,
                               unsigned action_bits, unsigned extra_bits, unsigned arms = 1);

  // A field of `bits` bits after the layout, within `max_words` words.
  std::optional<Field> extra(unsigned bits, unsigned max_words) const noexcept;

  // Object i's position field. One word: i * pos_bits.
  template <class Node>
  std::uint32_t pos(const Node& n, std::uint32_t i) const noexcept {
    if constexpr (std::is_same_v<Node, std::uint64_t>) {
      return static_cast<std::uint32_t>((n >> (i * pos_bits)) & ((std::uint64_t{1} << pos_bits) - 1));
    } else {
      return pos_field(i).get(n);
    }
  }
  template <class Node>
  Node set_pos(Node n, std::uint32_t i, std::uint64_t v) const noexcept {
    if constexpr (std::is_same_v<Node, std::uint64_t>) {
      const std::uint64_t m = ((std::uint64_t{1} << pos_bits) - 1) << (i * pos_bits);
      return (n & ~m) | (v << (i * pos_bits));
    } else {
      return pos_field(i).set(n, v);
    }
  }
  const Field& pos_field(std::uint32_t i) const noexcept { return pos_fields[i]; }

  std::vector<Field> pos_fields;   // by object
  std::vector<Field> arm_ee, arm_held, arm_action;   // by arm
};

}  // namespace ltlmp::abstraction
