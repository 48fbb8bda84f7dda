#pragma once
// Packed states stored once, named by dense 32-bit ids (Fast Downward's state
// registry): the states live in a chunked array indexed by id, and an
// open-addressing hash set holds only ids (4 bytes a bucket). Chunks keep the
// memory per state flat instead of doubling like a vector.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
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
  StateRegistry() { table_.assign(1024, kNoState); }

  std::size_t size() const noexcept { return states_.size(); }
  S operator[](StateId id) const noexcept { return states_[id]; }

  // The id of `s`, and whether it was new.
  std::pair<StateId, bool> insert(S s) {
    if ((states_.size() + 1) * 4 > table_.size() * 3) grow();
    const std::size_t mask = table_.size() - 1;
    std::size_t i = mix_hash(static_cast<std::uint64_t>(s)) & mask;
    while (true) {
      const StateId id = table_[i];
      if (id == kNoState) {
        const auto fresh = static_cast<StateId>(states_.size());
        table_[i] = fresh;
        states_.push_back(s);
        return {fresh, true};
      }
      if (states_[id] == s) return {id, false};
      i = (i + 1) & mask;
    }
  }
  std::size_t bytes() const noexcept { return states_.bytes() + table_.capacity() * sizeof(StateId); }

 private:
  void grow() {
    std::vector<StateId> t(table_.size() * 2, kNoState);
    const std::size_t mask = t.size() - 1;
    for (StateId id = 0; id < states_.size(); ++id) {
      std::size_t i = mix_hash(static_cast<std::uint64_t>(states_[id])) & mask;
      while (t[i] != kNoState) i = (i + 1) & mask;
      t[i] = id;
    }
    table_.swap(t);
  }

  ChunkedArray<S> states_;
  std::vector<StateId> table_;
};

}  // namespace ltlmp::search
