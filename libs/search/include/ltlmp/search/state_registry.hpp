#pragma once
// Packed states stored once, named by dense 32-bit ids (Fast Downward's state
// registry): the states live in a chunked array indexed by id, and an
// open-addressing hash set holds only ids (4 bytes a bucket). Chunks keep the
// memory per state flat instead of doubling like a vector.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ltlmp::search {

using StateId = std::uint32_t;
inline constexpr StateId kNoState = 0xffffffffu;

// Append-only array in fixed-size chunks: stable addresses, no 2x slack.
template <class T>
class ChunkedArray {
 public:
  static constexpr unsigned kShift = 12;
  static constexpr std::size_t kChunk = std::size_t{1} << kShift;

  std::size_t size() const noexcept { return size_; }
  T& operator[](std::size_t i) noexcept { return chunks_[i >> kShift][i & (kChunk - 1)]; }
  const T& operator[](std::size_t i) const noexcept { return chunks_[i >> kShift][i & (kChunk - 1)]; }
  void push_back(const T& v) {
    if ((size_ & (kChunk - 1)) == 0 && (size_ >> kShift) == chunks_.size())
      chunks_.emplace_back(new T[kChunk]);
    (*this)[size_++] = v;
  }
  std::size_t bytes() const noexcept { return chunks_.size() * kChunk * sizeof(T); }
  void clear() noexcept { chunks_.clear(); size_ = 0; }

 private:
  std::vector<std::unique_ptr<T[]>> chunks_;
  std::size_t size_ = 0;
};

inline std::uint64_t mix_hash(std::uint64_t x) noexcept {   // splitmix64 finaliser
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

template <class S>
class StateRegistry {
 public:
  // A bucket holds a state id in its low 27 bits and 5 bits of the state's
  // hash above them, so that most probes that miss are told apart without
  // touching the state array (the registry's cache misses dominate a
  // Dijkstra search). Hence at most 2^27 - 1 states (134 M, ~3.7 GB).
  static constexpr unsigned kIdBits = 27;
  static constexpr std::uint32_t kIdMask = (std::uint32_t{1} << kIdBits) - 1;
  static constexpr std::size_t kMaxStates = kIdMask;

  StateRegistry() { table_.assign(1024, kEmpty); }

  std::size_t size() const noexcept { return states_.size(); }
  S operator[](StateId id) const noexcept { return states_[id]; }

  // The id of `s`, and whether it was new. Throws std::length_error past
  // kMaxStates states.
  std::pair<StateId, bool> insert(S s) {
    if ((states_.size() + 1) * 4 > table_.size() * 3) grow();
    const std::uint64_t h = mix_hash(static_cast<std::uint64_t>(s));
    const auto tag = static_cast<std::uint32_t>(h >> (64 - (32 - kIdBits))) << kIdBits;
    const std::size_t mask = table_.size() - 1;
    for (std::size_t i = h & mask;; i = (i + 1) & mask) {
      const std::uint32_t e = table_[i];
      if (e == kEmpty) {
        if (states_.size() >= kMaxStates) throw std::length_error("state registry full (2^27 states)");
        const auto fresh = static_cast<StateId>(states_.size());
        table_[i] = tag | fresh;
        states_.push_back(s);
        return {fresh, true};
      }
      if ((e & ~kIdMask) == tag && states_[e & kIdMask] == s) return {e & kIdMask, false};
    }
  }
  std::size_t bytes() const noexcept { return states_.bytes() + table_.capacity() * sizeof(std::uint32_t); }

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffffu;   // tag 31 with id kIdMask: never a real entry

  void grow() {
    std::vector<std::uint32_t> t(table_.size() * 2, kEmpty);
    const std::size_t mask = t.size() - 1;
    for (std::uint32_t e : table_) {
      if (e == kEmpty) continue;
      std::size_t i = mix_hash(static_cast<std::uint64_t>(states_[e & kIdMask])) & mask;
      while (t[i] != kEmpty) i = (i + 1) & mask;
      t[i] = e;
    }
    table_.swap(t);
  }

  ChunkedArray<S> states_;
  std::vector<std::uint32_t> table_;
};

}  // namespace ltlmp::search
