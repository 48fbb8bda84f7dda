#pragma once
// A small reduced ordered decision diagram package, private to the
// automaton library. One structure serves two uses:
//  - BDDs (leaves 0 and 1) over proposition variables followed by
//    obligation variables, for symbolic formula progression;
//  - multi-terminal diagrams over proposition variables whose leaves are
//    state or block numbers, the canonical form of a state's transition
//    function used by minimisation.
// A reference is a 32-bit word: the high bit marks a leaf, whose value is the
// low 31 bits; otherwise it indexes an internal node. Nodes are never freed:
// a diagram lives for one translation.
#include <cstdint>
#include <vector>

namespace ltlmp::automaton::detail {

using Ref = std::uint32_t;
inline constexpr Ref kLeafBit = 0x80000000u;
inline constexpr Ref leaf(std::uint32_t v) { return kLeafBit | v; }
inline constexpr bool is_leaf(Ref r) { return (r & kLeafBit) != 0; }
inline constexpr std::uint32_t leaf_value(Ref r) { return r & ~kLeafBit; }
inline constexpr Ref kFalse = leaf(0);
inline constexpr Ref kTrue = leaf(1);
inline constexpr std::uint32_t kLeafVar = 0xFFFFFFFFu;

// Thrown by a diagram past its limit (set_limit) and by a progression past
// its budget (Progression::set_budget), caught by translate(): which budget.
struct TooLarge {
  enum class What : std::uint8_t { Memory, States } what = What::Memory;
};

class Diagram {
 public:
  Diagram();

  Ref mk(std::uint32_t var, Ref lo, Ref hi);
  std::uint32_t var(Ref r) const { return is_leaf(r) ? kLeafVar : nodes_[r].var; }
  Ref lo(Ref r) const { return nodes_[r].lo; }
  Ref hi(Ref r) const { return nodes_[r].hi; }
  std::size_t size() const { return nodes_.size(); }
  std::size_t bytes() const {
    return nodes_.capacity() * sizeof(Node) + buckets_.capacity() * sizeof(Ref) + cache_.capacity() * sizeof(CacheEntry);
  }
  // mk() throws TooLarge once `n` nodes exist.
  void set_limit(std::size_t n) { limit_ = n; }
  // Bytes one node costs with its share of the hash table and the operation
  // cache at their fullest (both double with the nodes).
  static constexpr std::size_t kBytesPerNode = 2 * (sizeof(std::uint32_t) + 2 * sizeof(Ref)) + 4 * sizeof(Ref) + 32;

  // BDD operations (leaves kFalse / kTrue only).
  Ref bdd_var(std::uint32_t v) { return mk(v, kFalse, kTrue); }
  Ref bdd_nvar(std::uint32_t v) { return mk(v, kTrue, kFalse); }
  Ref bdd_and(Ref a, Ref b);
  Ref bdd_or(Ref a, Ref b);
  Ref bdd_not(Ref a);
  // r with variable v fixed to `value`.
  Ref restrict(Ref r, std::uint32_t v, bool value);

 private:
  struct Node {
    std::uint32_t var;
    Ref lo, hi;
  };
  struct CacheEntry {
    Ref a = 0, b = 0, r = 0;
    std::uint32_t op = 0xFFFFFFFFu;
  };

  Ref apply(std::uint32_t op, Ref a, Ref b);
  void grow();
  static std::uint64_t hash(std::uint32_t v, Ref lo, Ref hi) {
    std::uint64_t h = (static_cast<std::uint64_t>(lo) << 32 | hi) * 0x9E3779B97F4A7C15ull;
    return h ^ (static_cast<std::uint64_t>(v) * 0xC2B2AE3D27D4EB4Full) ^ (h >> 29);
  }

  std::vector<Node> nodes_;
  std::vector<Ref> buckets_;  // open addressing over node indices; kFalse = empty
  std::vector<CacheEntry> cache_;
  std::size_t limit_ = ~std::size_t{0};
};

}  // namespace ltlmp::automaton::detail
