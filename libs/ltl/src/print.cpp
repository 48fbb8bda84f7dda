// Spot-style printer whose output parse() reads back to the same formula.
#include <cctype>
#include <string>

#include <ltlmp/ltl/formula.hpp>

#include "lexical.hpp"

namespace ltlmp::ltl {
namespace {

// Binding strength, loosest first; see parse.cpp.
enum Level : int { kEquiv = 1, kImplies, kOr, kAnd, kTemporal, kUnary, kAtom };

int level(Op op) {
  switch (op) {
    case Op::Equiv: return kEquiv;
    case Op::Implies: return kImplies;
    case Op::Or: return kOr;
    case Op::And: return kAnd;
    case Op::U: case Op::R: case Op::W: case Op::M: return kTemporal;
    case Op::Not: case Op::X: case Op::StrongX: case Op::F: case Op::G: return kUnary;
    default: return kAtom;
  }
}

void print(Formula f, std::string& out);

void print_child(Formula f, int min_level, std::string& out) {
  if (level(f.op()) < min_level) {
    out += '(';
    print(f, out);
    out += ')';
  } else {
    print(f, out);
  }
}

const char* binary_symbol(Op op) {
  switch (op) {
    case Op::Equiv: return " <-> ";
    case Op::Implies: return " -> ";
    case Op::U: return " U ";
    case Op::R: return " R ";
    case Op::W: return " W ";
    case Op::M: return " M ";
    default: return "?";
  }
}

void print(Formula f, std::string& out) {
  switch (f.op()) {
    case Op::True: out += "true"; return;
    case Op::False: out += "false"; return;
    case Op::Ap:
      if (detail::is_plain_atom(f.ap_name())) {
        out += f.ap_name();
      } else {
        out += '"';
        for (char c : f.ap_name()) {
          if (c == '"' || c == '\\') out += '\\';
          out += c;
        }
        out += '"';
      }
      return;
    case Op::Not: case Op::X: case Op::StrongX: case Op::F: case Op::G: {
      out += f.op() == Op::Not ? "!" : f.op() == Op::X ? "X" : f.op() == Op::StrongX ? "X[!]"
           : f.op() == Op::F ? "F" : "G";
      Formula c = f[0];
      // "F a", "F(a | b)", "!a", "G F a": a space only where a word follows.
      if (f.op() != Op::Not && level(c.op()) >= kUnary) out += ' ';
      print_child(c, kUnary, out);
      return;
    }
    case Op::And: case Op::Or: {
      const char* sep = f.op() == Op::And ? " & " : " | ";
      const int lv = level(f.op());
      for (std::size_t i = 0; i < f.arity(); ++i) {
        if (i) out += sep;
        print_child(f[i], lv + 1, out);
      }
      return;
    }
    case Op::Equiv:  // both sides tighter: no chains to re-associate
      print_child(f[0], kEquiv + 1, out);
      out += binary_symbol(f.op());
      print_child(f[1], kEquiv + 1, out);
      return;
    case Op::Implies: case Op::U: case Op::R: case Op::W: case Op::M: {
      // Right associative: the left operand must bind tighter.
      const int lv = level(f.op());
      print_child(f[0], lv + 1, out);
      out += binary_symbol(f.op());
      print_child(f[1], lv, out);
      return;
    }
  }
}

}  // namespace

std::string Formula::to_string() const {
  std::string out;
  print(*this, out);
  return out;
}

}  // namespace ltlmp::ltl
