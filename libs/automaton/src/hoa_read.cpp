// HOA v1 reader for deterministic automata (as `ltl2tgba -D` writes them).
//
// The automaton read is a deterministic Buchi automaton (state- or
// transition-based marks, acceptance "Inf(0)", or "t"). Its good prefixes
// form a regular language: after a finite word, every continuation is
// accepted exactly when no cycle of unmarked transitions (the implicit sink
// of an incomplete automaton counts as one) is reachable. That is the DFA
// returned, minimised.
#include <ltlmp/automaton/io.hpp>

#include <cctype>
#include <deque>
#include <map>
#include <stdexcept>
#include <string>

#include "dd.hpp"
#include "raw.hpp"

namespace ltlmp::automaton {
namespace {

using detail::Diagram;
using detail::Ref;

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class T { End, Header, Int, Str, Ident, LBracket, RBracket, LBrace, RBrace, LParen, RParen, Not, And, Or };

struct Tok {
  T kind = T::End;
  std::string text;
  long value = 0;
  std::size_t line = 1;
};

class Lexer {
 public:
  explicit Lexer(std::string_view s) : s_(s) {}

  Tok next() {
    skip();
    Tok t;
    t.line = line_;
    if (i_ >= s_.size()) return t;
    const char c = s_[i_];
    auto one = [&](T k) {
      ++i_;
      t.kind = k;
      return t;
    };
    switch (c) {
      case '[': return one(T::LBracket);
      case ']': return one(T::RBracket);
      case '{': return one(T::LBrace);
      case '}': return one(T::RBrace);
      case '(': return one(T::LParen);
      case ')': return one(T::RParen);
      case '!': return one(T::Not);
      case '&': return one(T::And);
      case '|': return one(T::Or);
      default: break;
    }
    if (c == '"') {
      std::size_t j = i_ + 1;
      while (j < s_.size() && s_[j] != '"') {
        if (s_[j] == '\\') ++j;
        if (j < s_.size()) t.text += s_[j++];
      }
      if (j >= s_.size()) throw Error("line " + std::to_string(line_) + ": unterminated string");
      i_ = j + 1;
      t.kind = T::Str;
      return t;
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t j = i_;
      while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) ++j;
      t.kind = T::Int;
      t.text = std::string(s_.substr(i_, j - i_));
      t.value = t.text.size() > 9 ? 1000000000L : std::stol(t.text);
      i_ = j;
      return t;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '@') {
      std::size_t j = i_;
      while (j < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[j])) || s_[j] == '_' ||
                               s_[j] == '-' || s_[j] == '@'))
        ++j;
      t.text = std::string(s_.substr(i_, j - i_));
      i_ = j;
      if (i_ < s_.size() && s_[i_] == ':') {
        ++i_;
        t.kind = T::Header;
      } else {
        t.kind = T::Ident;
      }
      return t;
    }
    throw Error("line " + std::to_string(line_) + ": unexpected character '" + std::string(1, c) + "'");
  }

 private:
  void skip() {
    while (i_ < s_.size()) {
      if (s_[i_] == '\n') {
        ++line_;
        ++i_;
      } else if (std::isspace(static_cast<unsigned char>(s_[i_]))) {
        ++i_;
      } else if (s_.substr(i_, 2) == "/*") {
        const std::size_t e = s_.find("*/", i_ + 2);
        if (e == std::string_view::npos) throw Error("line " + std::to_string(line_) + ": unterminated comment");
        for (std::size_t k = i_; k < e; ++k) line_ += s_[k] == '\n';
        i_ = e + 2;
      } else {
        break;
      }
    }
  }

  std::string_view s_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
};

class Reader {
 public:
  explicit Reader(std::string_view text) : lex_(text) { advance(); }

  detail::RawDfa read() {
    header();
    body();
    return build();
  }

 private:
  [[noreturn]] void fail(const std::string& msg) const {
    throw Error("line " + std::to_string(cur_.line) + ": " + msg);
  }
  void advance() { cur_ = lex_.next(); }
  bool at_header(std::string_view name) const { return cur_.kind == T::Header && cur_.text == name; }
  long integer(const char* what) {
    if (cur_.kind != T::Int) fail(std::string("expected ") + what);
    const long v = cur_.value;
    advance();
    return v;
  }

  void header() {
    if (!at_header("HOA")) fail("expected 'HOA: v1' at the start");
    advance();
    if (cur_.kind != T::Ident || cur_.text != "v1") fail("only HOA v1 is supported");
    advance();
    bool have_acc = false;
    while (true) {
      if (cur_.kind == T::End) fail("missing --BODY--");
      if (cur_.kind == T::Ident && cur_.text == "--BODY--") {
        advance();
        break;
      }
      if (cur_.kind != T::Header) fail("expected a header item, found '" + cur_.text + "'");
      const std::string h = cur_.text;
      advance();
      if (h == "States") {
        states_ = integer("a number of states");
      } else if (h == "Start") {
        if (start_ >= 0) fail("several Start: lines: the automaton is not deterministic");
        start_ = integer("a start state");
        if (cur_.kind == T::And) fail("a conjunction of start states is not deterministic");
      } else if (h == "AP") {
        const long n = integer("the number of atomic propositions");
        for (long k = 0; k < n; ++k) {
          if (cur_.kind != T::Str) fail("expected " + std::to_string(n) + " quoted proposition names");
          aps_.push_back(cur_.text);
          advance();
        }
        if (aps_.size() > kMaxAps) fail("more than 64 atomic propositions");
      } else if (h == "Acceptance") {
        acceptance();
        have_acc = true;
      } else if (h == "Alias") {
        fail("aliases (Alias:) are not supported");
      } else {
        // name, tool, acc-name, properties, and unknown headers: skip values.
        while (cur_.kind != T::Header && cur_.kind != T::End &&
               !(cur_.kind == T::Ident && cur_.text == "--BODY--"))
          advance();
      }
    }
    if (!have_acc) fail("missing Acceptance: header");
    if (start_ < 0) fail("missing Start: header");
  }

  void acceptance() {
    const long sets = integer("the number of acceptance sets");
    if (cur_.kind == T::Ident && cur_.text == "t" && sets == 0) {
      all_accepting_ = true;
      advance();
      return;
    }
    if (sets == 1 && cur_.kind == T::Ident && cur_.text == "Inf") {
      advance();
      if (cur_.kind != T::LParen) fail("expected Inf(0)");
      advance();
      if (integer("0") != 0) fail("expected Inf(0)");
      if (cur_.kind != T::RParen) fail("expected Inf(0)");
      advance();
      return;
    }
    fail("unsupported acceptance condition: only Buchi ('1 Inf(0)') and '0 t' are read");
  }

  // Label expressions: |, &, !, parentheses, t, f and AP numbers.
  Ref label_or() {
    Ref r = label_and();
    while (cur_.kind == T::Or) {
      advance();
      r = dd_.bdd_or(r, label_and());
    }
    return r;
  }
  Ref label_and() {
    Ref r = label_not();
    while (cur_.kind == T::And) {
      advance();
      r = dd_.bdd_and(r, label_not());
    }
    return r;
  }
  Ref label_not() {
    if (cur_.kind == T::Not) {
      advance();
      return dd_.bdd_not(label_not());
    }
    if (cur_.kind == T::LParen) {
      advance();
      Ref r = label_or();
      if (cur_.kind != T::RParen) fail("expected ')' in label");
      advance();
      return r;
    }
    if (cur_.kind == T::Ident && (cur_.text == "t" || cur_.text == "f")) {
      const bool t = cur_.text == "t";
      advance();
      return t ? detail::kTrue : detail::kFalse;
    }
    if (cur_.kind == T::Int) {
      const long v = cur_.value;
      if (v >= static_cast<long>(aps_.size())) fail("label names proposition " + std::to_string(v) + ", but AP: declares " + std::to_string(aps_.size()));
      advance();
      return dd_.bdd_var(static_cast<std::uint32_t>(v));
    }
    if (cur_.kind == T::Ident && !cur_.text.empty() && cur_.text[0] == '@') fail("aliases are not supported");
    fail("expected a label expression");
  }

  bool marks() {
    if (cur_.kind != T::LBrace) return false;
    advance();
    bool zero = false;
    while (cur_.kind == T::Int) {
      if (cur_.value != 0) fail("acceptance set " + std::to_string(cur_.value) + " is not declared");
      zero = true;
      advance();
    }
    if (cur_.kind != T::RBrace) fail("expected '}'");
    advance();
    return zero;
  }

  struct Trans {
    Ref label;
    long target;
    bool acc;
  };

  void body() {
    if (states_ < 0) fail("missing States: header");
    if (start_ >= states_) fail("Start: " + std::to_string(start_) + " is not a state");
    (void)dense(start_);
    while (true) {
      if (cur_.kind == T::Ident && cur_.text == "--END--") return;
      if (!at_header("State")) fail("expected 'State:' or '--END--'");
      advance();
      if (cur_.kind == T::LBracket) fail("state labels are not supported; label the transitions");
      const long s = integer("a state number");
      if (s < 0 || s >= states_) fail("state " + std::to_string(s) + " is out of range (States: " + std::to_string(states_) + ")");
      if (cur_.kind == T::Str) advance();  // state name
      const std::size_t ds = dense(s);
      state_acc_[ds] = marks() || all_accepting_;
      while (cur_.kind == T::LBracket) {
        advance();
        const Ref l = label_or();
        if (cur_.kind != T::RBracket) fail("expected ']' after a label");
        advance();
        const long t = integer("a target state");
        if (cur_.kind == T::And) fail("universal branching is not deterministic");
        if (t < 0 || t >= states_) fail("target " + std::to_string(t) + " is out of range");
        const bool acc = marks() || all_accepting_;
        const long dt = static_cast<long>(dense(t));
        // Against the union of the state's labels so far: linear in its
        // transitions, not quadratic.
        if (dd_.bdd_and(covered_[ds], l) != detail::kFalse)
          fail("state " + std::to_string(s) + " has two transitions on a common letter: not deterministic");
        covered_[ds] = dd_.bdd_or(covered_[ds], l);
        trans_[ds].push_back({l, dt, acc});
      }
      if (cur_.kind == T::Int) fail("implicit labels are not supported: write [label] before each target");
    }
  }

  void paths(Ref r, Cube c, std::vector<Cube>& out) const {
    if (r == detail::kFalse) return;
    if (r == detail::kTrue) {
      out.push_back(c);
      return;
    }
    const Letter bit = Letter{1} << dd_.var(r);
    paths(dd_.lo(r), {c.care | bit, c.value}, out);
    paths(dd_.hi(r), {c.care | bit, c.value | bit}, out);
  }

  detail::RawDfa build() {
    // The states the file names (Start:, State:, targets), densely: a state
    // it declares (States: N) but never names is unreachable, so that N
    // costs nothing — a 1 kB file declaring 10^26 states made the reader
    // allocate for all of them (found by fuzz/targets/hoa.cpp).
    const std::size_t n = trans_.size();
    const std::size_t sink = n;  // implicit rejecting sink for missing letters
    std::vector<std::vector<Edge>> edges(n + 1);
    std::vector<std::vector<State>> unmarked(n + 1);
    bool sink_used = false;
    for (std::size_t s = 0; s < n; ++s) {
      Ref covered = detail::kFalse;
      for (const Trans& t : trans_[s]) {
        std::vector<Cube> cubes;
        paths(t.label, {}, cubes);
        for (const Cube& c : cubes) edges[s].push_back({c, static_cast<State>(t.target)});
        if (!t.acc && !state_acc_[s]) unmarked[s].push_back(static_cast<State>(t.target));
        covered = dd_.bdd_or(covered, t.label);
      }
      std::vector<Cube> missing;
      paths(dd_.bdd_not(covered), {}, missing);
      for (const Cube& c : missing) edges[s].push_back({c, static_cast<State>(sink)});
      if (!missing.empty()) sink_used = true, unmarked[s].push_back(static_cast<State>(sink));
    }
    edges[sink] = {Edge{Cube{}, static_cast<State>(sink)}};
    unmarked[sink] = {static_cast<State>(sink)};
    const std::size_t total = sink_used ? n + 1 : n;
    edges.resize(total);
    unmarked.resize(total);

    // Live: an infinite path of unmarked transitions starts here (prune
    // states without unmarked successors until nothing changes).
    // A worklist, linear in the transitions: a state dies when its last
    // unmarked successor has died.
    std::vector<std::uint8_t> live(total, 1);
    std::vector<std::size_t> alive_successors(total);
    std::vector<std::vector<State>> unmarked_preds(total);
    std::deque<State> dying;
    for (std::size_t s = 0; s < total; ++s) {
      alive_successors[s] = unmarked[s].size();
      for (State t : unmarked[s]) unmarked_preds[t].push_back(static_cast<State>(s));
      if (unmarked[s].empty()) live[s] = 0, dying.push_back(static_cast<State>(s));
    }
    while (!dying.empty()) {
      const State t = dying.front();
      dying.pop_front();
      for (State p : unmarked_preds[t])
        if (live[p] && --alive_successors[p] == 0) live[p] = 0, dying.push_back(p);
    }
    // Rejecting for good prefixes: a live state is reachable.
    std::vector<std::vector<State>> preds(total);
    for (std::size_t s = 0; s < total; ++s)
      for (const Edge& e : edges[s]) preds[e.target].push_back(static_cast<State>(s));
    std::vector<std::uint8_t> bad(total, 0);
    std::deque<State> q;
    for (std::size_t s = 0; s < total; ++s)
      if (live[s]) bad[s] = 1, q.push_back(static_cast<State>(s));
    while (!q.empty()) {
      const State t = q.front();
      q.pop_front();
      for (State p : preds[t])
        if (!bad[p]) bad[p] = 1, q.push_back(p);
    }
    detail::RawDfa raw;
    raw.aps = aps_;
    raw.initial = static_cast<State>(dense_.at(start_));
    raw.edges = std::move(edges);
    raw.accepting.resize(total);
    for (std::size_t s = 0; s < total; ++s) {
      raw.accepting[s] = bad[s] ? 0 : 1;
      if (!bad[s]) raw.edges[s] = {Edge{Cube{}, static_cast<State>(s)}};
    }
    return raw;
  }

  Lexer lex_;
  Tok cur_;
  Diagram dd_;
  long states_ = -1, start_ = -1;
  bool all_accepting_ = false;
  std::vector<std::string> aps_;
  std::vector<std::vector<Trans>> trans_;     // by dense index
  std::vector<std::uint8_t> state_acc_;      // by dense index
  std::vector<Ref> covered_;                 // by dense index: the union of its labels
  std::map<long, std::size_t> dense_;        // state number -> dense index

  // The dense index of state number `id`, given on first sight.
  std::size_t dense(long id) {
    auto [it, fresh] = dense_.try_emplace(id, trans_.size());
    if (fresh) {
      trans_.emplace_back();
      state_acc_.push_back(0);
      covered_.push_back(detail::kFalse);
    }
    return it->second;
  }
};

}  // namespace

HoaImport from_hoa(std::string_view text) {
  HoaImport r;
  try {
    Reader reader(text);
    r.dfa = detail::minimize_raw(reader.read());
  } catch (const Error& e) {
    r.error = e.what();
  }
  return r;
}

}  // namespace ltlmp::automaton
