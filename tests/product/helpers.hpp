#pragma once
#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/abstraction/naive.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/product/heuristic.hpp>
#include <ltlmp/search/best_first.hpp>
#include <ltlmp/scene/load.hpp>

#include "cosafe_eval.hpp"

namespace testing {

inline ltlmp::scene::Scenario load(const std::string& rel) {
  auto r = ltlmp::scene::load_scenario_file(std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + rel);
  INFO(r.error);
  REQUIRE(r);
  return *r.scenario;
}
inline ltlmp::scene::Scenario from_yaml(const std::string& y) {
  auto r = ltlmp::scene::load_scenario_string(y);
  INFO(r.error);
  REQUIRE(r);
  return *r.scenario;
}
inline ltlmp::automaton::Dfa dfa_of(const std::string& f) {
  auto t = ltlmp::automaton::translate(f);
  INFO(t.error);
  REQUIRE(t);
  return *t.dfa;
}

// The word of explicit steps over the formula's propositions: the initial
// letter, then a letter whenever the labelling changes.
inline Word word_of(const ltlmp::scene::Scenario& s, ltlmp::ltl::Formula f,
                    const std::vector<ltlmp::product::GuideStep>& steps) {
  Word w;
  for (const auto& st : steps) {
    std::set<std::string> letter;
    for (auto a : f.aps()) {
      auto p = s.proposition(a.ap_name());
      REQUIRE(p.proposition);
      const auto loc = st.step.objects[p.proposition->object];
      if (loc != ltlmp::abstraction::kGripper && s.has_label(loc, p.proposition->label)) letter.insert(a.ap_name());
    }
    if (w.empty() || w.back() != letter) w.push_back(letter);
  }
  return w;
}

}  // namespace testing
