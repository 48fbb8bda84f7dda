#pragma once
// What a search state is: a small value packed into machine words (Fast
// Downward's int packer), compared bitwise and hashed by state_hash(). One
// 64-bit word (std::uint64_t) for small problems; Words<N> when a state needs
// more bits, N chosen at run time by whoever builds the graph. Nothing here
// knows what the bits mean.

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace ltlmp::search {

inline std::uint64_t mix_hash(std::uint64_t x) noexcept {   // splitmix64 finaliser
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// N 64-bit words; word 0 holds the lowest bits.
template <std::size_t N>
struct Words {
  static_assert(N >= 1);
  std::array<std::uint64_t, N> w{};
  friend bool operator==(const Words&, const Words&) = default;
};

template <class S> struct word_count;
template <> struct word_count<std::uint64_t> : std::integral_constant<std::size_t, 1> {};
template <std::size_t N> struct word_count<Words<N>> : std::integral_constant<std::size_t, N> {};
template <class S> inline constexpr std::size_t word_count_v = word_count<S>::value;

// Word i of a state (i = 0 for a single word).
constexpr std::uint64_t word(std::uint64_t s, unsigned) noexcept { return s; }
template <std::size_t N>
constexpr std::uint64_t word(const Words<N>& s, unsigned i) noexcept { return s.w[i]; }
constexpr void set_word(std::uint64_t& s, unsigned, std::uint64_t v) noexcept { s = v; }
template <std::size_t N>
constexpr void set_word(Words<N>& s, unsigned i, std::uint64_t v) noexcept { s.w[i] = v; }

template <std::unsigned_integral S>
inline std::uint64_t state_hash(S s) noexcept { return mix_hash(static_cast<std::uint64_t>(s)); }
template <std::size_t N>
inline std::uint64_t state_hash(const Words<N>& s) noexcept {
  std::uint64_t h = mix_hash(s.w[0]);
  for (std::size_t i = 1; i < N; ++i) h = mix_hash(h ^ (s.w[i] + 0x9e3779b97f4a7c15ull * i));
  return h;
}

template <class S>
concept PackedState = std::is_trivially_copyable_v<S> && std::equality_comparable<S> &&
                      std::default_initializable<S> && requires(const S& s) {
                        { state_hash(s) } -> std::convertible_to<std::uint64_t>;
                      };

static_assert(PackedState<std::uint64_t> && PackedState<Words<3>>);

}  // namespace ltlmp::search
