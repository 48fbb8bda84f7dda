#pragma once
// Bit layout of an abstraction node in one 64-bit word (as Fast Downward's
// int packer): one field per object's position, then the end effector, the
// held object (0 = none, i+1 = object i) and the action.

#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace ltlmp::abstraction {

struct Field {
  unsigned shift = 0, bits = 0;
  std::uint64_t mask() const noexcept { return ((std::uint64_t{1} << bits) - 1) << shift; }
  std::uint32_t get(std::uint64_t w) const noexcept {
    return static_cast<std::uint32_t>((w >> shift) & ((std::uint64_t{1} << bits) - 1));
  }
  std::uint64_t set(std::uint64_t w, std::uint64_t v) const noexcept {
    return (w & ~mask()) | (v << shift);
  }
};

// Layout for `objects` objects whose positions take `positions` values,
// `ee_values` end-effector values and `action_bits` bits of action. Throws
// std::length_error when it does not fit in 64 bits.
struct Packing {
  std::uint32_t num_objects = 0;
  unsigned pos_bits = 0;
  Field ee, held, action;
  unsigned total_bits = 0;

  Packing() = default;
  Packing(std::uint32_t objects, std::uint32_t positions, std::uint32_t ee_values, unsigned action_bits);
  std::uint32_t pos(std::uint64_t w, std::uint32_t i) const noexcept {
    return static_cast<std::uint32_t>((w >> (i * pos_bits)) & ((std::uint64_t{1} << pos_bits) - 1));
  }
  std::uint64_t set_pos(std::uint64_t w, std::uint32_t i, std::uint64_t v) const noexcept {
    const std::uint64_t m = ((std::uint64_t{1} << pos_bits) - 1) << (i * pos_bits);
    return (w & ~m) | (v << (i * pos_bits));
  }
};

}  // namespace ltlmp::abstraction
