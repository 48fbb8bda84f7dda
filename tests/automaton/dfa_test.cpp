// The explicit Dfa: validation, distances, sink, minimisation.
#include <catch2/catch.hpp>

#include <stdexcept>

#include <ltlmp/automaton/minimize.hpp>

#include "test_util.hpp"

using namespace ltlmp;
using automaton::Cube;
using automaton::Edge;

TEST_CASE("Dfa refuses nondeterministic and incomplete edge sets") {
  // Two edges share letter a.
  CHECK_THROWS_AS(automaton::Dfa({"a"}, 0, {false}, {{Edge{Cube{}, 0}, Edge{Cube{1, 1}, 0}}}),
                  std::invalid_argument);
  // Letter !a has no edge.
  CHECK_THROWS_AS(automaton::Dfa({"a"}, 0, {false}, {{Edge{Cube{1, 1}, 0}}}), std::invalid_argument);
  CHECK_THROWS_AS(automaton::Dfa({"a"}, 3, {false}, {{Edge{Cube{}, 0}}}), std::invalid_argument);
}

TEST_CASE("minimize merges equivalent states, is_minimal sees them") {
  // F a with the waiting state duplicated: 0 -!a-> 1 -!a-> 0, a -> 2.
  automaton::Dfa d({"a"}, 0, {false, false, true},
                   {{Edge{Cube{1, 0}, 1}, Edge{Cube{1, 1}, 2}},
                    {Edge{Cube{1, 0}, 0}, Edge{Cube{1, 1}, 2}},
                    {Edge{Cube{}, 2}}});
  CHECK_FALSE(automaton::is_minimal(d));
  CHECK_FALSE(test::no_equivalent_states(d));
  auto m = automaton::minimize(d);
  CHECK(m.num_states() == 2);
  CHECK(automaton::is_minimal(m));
  CHECK(test::equivalent(d, m));
  CHECK(m.distance(m.initial()) == 1);
}

TEST_CASE("distances and the sink") {
  // a U b by hand: 0 waits on a, b accepts (2), neither is the sink (1).
  automaton::Dfa d({"a", "b"}, 0, {false, false, true},
                   {{Edge{Cube{3, 0}, 1}, Edge{Cube{2, 2}, 2}, Edge{Cube{3, 1}, 0}},
                    {Edge{Cube{}, 1}},
                    {Edge{Cube{}, 2}}});
  REQUIRE(d.sink());
  CHECK(*d.sink() == 1);
  CHECK(d.distance(0) == 1);
  CHECK(d.distance(1) == automaton::kUnreachable);
  CHECK(d.distance(2) == 0);
  CHECK(d.step(0, 0b01) == 0);
  CHECK(d.step(0, 0b10) == 2);
  CHECK(d.step(0, 0b00) == 1);
  CHECK(d.support(1) == 0);
}
