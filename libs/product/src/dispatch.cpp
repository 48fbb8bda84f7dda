#include <ltlmp/product/dispatch.hpp>

namespace ltlmp::product {

std::string too_wide_message(const scene::Scenario& s, const automaton::Dfa& dfa, unsigned action_bits, unsigned arms) {
  using abstraction::bits_for;
  const auto O = static_cast<std::uint32_t>(s.num_objects());
  const unsigned pos = bits_for(s.num_locations() + arms), ee = bits_for(s.num_nodes()), held = bits_for(O + 1);
  const unsigned act = action_bits == 0 ? 1 : action_bits, q = dfa_state_bits(dfa);
  const unsigned total = O * pos + arms * (ee + held + act) + q;
  const std::string per = arms == 1 ? "" : " (per arm, " + std::to_string(arms) + " arms)";
  return "a product state needs " + std::to_string(total) + " bits (" + std::to_string(O) + " objects x " +
         std::to_string(pos) + " bits for " + std::to_string(s.num_locations()) + " locations and the " +
         (arms == 1 ? "gripper, " : "grippers, ") + std::to_string(ee) + " for the end effector, " +
         std::to_string(held) + " for the held object, " + std::to_string(act) + " for the action" + per + ", " +
         std::to_string(q) + " for " + std::to_string(dfa.num_states()) +
         " DFA states); ltlmp packs a state into at most " + std::to_string(abstraction::kMaxWords) + " words (" +
         std::to_string(64 * abstraction::kMaxWords) + " bits, no field split across words)";
}

}  // namespace ltlmp::product
