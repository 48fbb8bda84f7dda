#include "dd.hpp"

#include <utility>

namespace ltlmp::automaton::detail {
namespace {
constexpr std::uint32_t kAnd = 0, kOr = 1, kNot = 2;
constexpr std::size_t kCacheSize = 256;  // grows with the node table
}  // namespace

Diagram::Diagram() : buckets_(1024, kFalse), cache_(kCacheSize) {}

Ref Diagram::mk(std::uint32_t v, Ref lo, Ref hi) {
  if (lo == hi) return lo;
  if (nodes_.size() * 2 >= buckets_.size()) grow();
  const std::size_t mask = buckets_.size() - 1;
  for (std::size_t i = hash(v, lo, hi) & mask;; i = (i + 1) & mask) {
    const Ref b = buckets_[i];
    if (b == kFalse) {
      if (nodes_.size() >= limit_) throw TooLarge{};
      const Ref r = static_cast<Ref>(nodes_.size());
      nodes_.push_back({v, lo, hi});
      buckets_[i] = r;
      return r;
    }
    const Node& n = nodes_[b];
    if (n.var == v && n.lo == lo && n.hi == hi) return b;
  }
}

void Diagram::grow() {
  std::vector<Ref> fresh(buckets_.size() * 2, kFalse);
  const std::size_t mask = fresh.size() - 1;
  for (Ref r = 0; r < nodes_.size(); ++r) {
    std::size_t i = hash(nodes_[r].var, nodes_[r].lo, nodes_[r].hi) & mask;
    while (fresh[i] != kFalse) i = (i + 1) & mask;
    fresh[i] = r;
  }
  buckets_ = std::move(fresh);
  if (cache_.size() < buckets_.size() / 4) cache_.assign(buckets_.size() / 4, CacheEntry{});
}

Ref Diagram::bdd_and(Ref a, Ref b) { return apply(kAnd, a, b); }
Ref Diagram::bdd_or(Ref a, Ref b) { return apply(kOr, a, b); }
Ref Diagram::bdd_not(Ref a) { return apply(kNot, a, a); }

Ref Diagram::restrict(Ref r, std::uint32_t v, bool value) {
  if (is_leaf(r) || var(r) > v) return r;
  if (var(r) == v) return value ? hi(r) : lo(r);
  const Ref a = restrict(lo(r), v, value), b = restrict(hi(r), v, value);
  return mk(var(r), a, b);
}

Ref Diagram::apply(std::uint32_t op, Ref a, Ref b) {
  switch (op) {
    case kAnd:
      if (a == kFalse || b == kFalse) return kFalse;
      if (a == kTrue) return b;
      if (b == kTrue || a == b) return a;
      if (a > b) std::swap(a, b);
      break;
    case kOr:
      if (a == kTrue || b == kTrue) return kTrue;
      if (a == kFalse) return b;
      if (b == kFalse || a == b) return a;
      if (a > b) std::swap(a, b);
      break;
    default:
      if (a == kFalse) return kTrue;
      if (a == kTrue) return kFalse;
      break;
  }
  CacheEntry& e = cache_[(hash(op, a, b) >> 7) & (cache_.size() - 1)];
  if (e.op == op && e.a == a && e.b == b) return e.r;
  const std::uint32_t va = var(a), vb = var(b);
  const std::uint32_t v = va < vb ? va : vb;
  const Ref a0 = va == v ? lo(a) : a, a1 = va == v ? hi(a) : a;
  const Ref b0 = vb == v ? lo(b) : b, b1 = vb == v ? hi(b) : b;
  const Ref r0 = apply(op, a0, op == kNot ? a0 : b0);
  const Ref r1 = apply(op, a1, op == kNot ? a1 : b1);
  const Ref r = mk(v, r0, r1);
  // mk may have grown the cache: look the slot up again.
  CacheEntry& slot = cache_[(hash(op, a, b) >> 7) & (cache_.size() - 1)];
  slot = {a, b, r, op};
  return r;
}

}  // namespace ltlmp::automaton::detail
