#pragma once
// The interned formula node. Private to ltlmp::ltl.
#include <cstdint>
#include <string>
#include <vector>

#include <ltlmp/ltl/formula.hpp>

namespace ltlmp::ltl::detail {

struct Node {
  Op op;
  std::uint32_t id;
  std::vector<Formula> operands;
  std::string name;               // Ap only
  std::size_t size = 1;
  // Syntactic classes of the node and of its negation (see formula.cpp).
  bool guarantee = true, guarantee_neg = true;
  bool safety = true, safety_neg = true;
  bool boolean = true;
  std::vector<Formula> aps;       // sorted by name, unique
};

}  // namespace ltlmp::ltl::detail
