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

#include <ltlmp/search/packed_state.hpp>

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

template <PackedState S>
class StateRegistry {
 public:
  // A bucket holds a state id in its low id_bits bits and bits of the
  // state's hash above them, so that most probes that miss are told apart
  // without touching the state array (the registry's cache misses dominate a
  // Dijkstra search). Ids start with 27 bits (5 tag bits); a registry that
  // outgrows them is rebuilt with 31-bit ids (1 tag bit). The top bit of an
  // id is left to the search (its "closed" flag), so at most 2^31 - 2 states.
  static constexpr std::size_t kMaxStates = (std::size_t{1} << 31) - 2;

  // `id_bits` and `max_states` below their defaults only serve tests of the
  // widening and of the limit.
  explicit StateRegistry(unsigned id_bits = 27, std::size_t max_states = kMaxStates)
      : id_bits_(id_bits), id_mask_((std::uint32_t{1} << id_bits) - 1), max_states_(max_states) {
    table_.assign(1024, kEmpty);
  }

  std::size_t size() const noexcept { return states_.size(); }
  S operator[](StateId id) const noexcept { return states_[id]; }

  // The id of `s` and whether it was new; {kNoState, false} when `s` is new
  // and the registry is full (kMaxStates states, or the limit given).
  std::pair<StateId, bool> insert(const S& s) {
    if ((states_.size() + 1) * 4 > table_.size() * 3) rebuild(table_.size() * 2, id_bits_);
    const std::uint64_t h = state_hash(s);
    const std::uint32_t tag = tag_of(h);
    const std::size_t mask = table_.size() - 1;
    for (std::size_t i = h & mask;; i = (i + 1) & mask) {
      const std::uint32_t e = table_[i];
      if (e == kEmpty) {
        if (states_.size() >= max_states_) return {kNoState, false};
        if (states_.size() >= id_limit()) {
          rebuild(table_.size(), 31);
          return insert(s);
        }
        const auto fresh = static_cast<StateId>(states_.size());
        table_[i] = tag | fresh;
        states_.push_back(s);
        return {fresh, true};
      }
      if ((e & ~id_mask_) == tag && states_[e & id_mask_] == s) return {e & id_mask_, false};
    }
  }
  std::size_t bytes() const noexcept { return states_.bytes() + table_bytes(); }
  std::size_t table_bytes() const noexcept { return table_.capacity() * sizeof(std::uint32_t); }

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffffu;   // all tag bits and id id_mask_: never a real entry

  std::size_t id_limit() const noexcept { return id_bits_ == 31 ? kMaxStates : id_mask_; }
  std::uint32_t tag_of(std::uint64_t h) const noexcept {
    return static_cast<std::uint32_t>(h >> (32 + id_bits_)) << id_bits_;
  }

  void rebuild(std::size_t buckets, unsigned id_bits) {
    const std::uint32_t old_mask = id_mask_;
    id_bits_ = id_bits;
    id_mask_ = (std::uint32_t{1} << id_bits_) - 1;
    std::vector<std::uint32_t> t(buckets, kEmpty);
    const std::size_t mask = t.size() - 1;
    for (std::uint32_t e : table_) {
      if (e == kEmpty) continue;
      const StateId id = e & old_mask;
      const std::uint64_t h = state_hash(states_[id]);
      std::size_t i = h & mask;
      while (t[i] != kEmpty) i = (i + 1) & mask;
      t[i] = tag_of(h) | id;
    }
    table_.swap(t);
  }

  ChunkedArray<S> states_;
  std::vector<std::uint32_t> table_;
  unsigned id_bits_;
  std::uint32_t id_mask_;
  std::size_t max_states_;
};

}  // namespace ltlmp::search
