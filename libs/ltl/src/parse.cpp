// Recursive-descent parser for the Spot-compatible syntax (docs/ltl.md).
//
// Precedence, loosest first: <-> (left), -> (right), |, &, U R W M (right),
// unary ! X X[!] F G. As in Spot, a word starting with F, G or X followed by
// more word characters is split: "GFa" is G F a (quote an atom to keep it
// whole: "Fred").
#include <ltlmp/ltl/parse.hpp>

#include <string>
#include <vector>

#include "lexical.hpp"

namespace ltlmp::ltl {
namespace {

enum class Tok {
  End, Atom, True, False, Not, X, StrongX, F, G, And, Or, Implies, Equiv,
  U, R, W, M, LParen, RParen, Error,
};

struct Token {
  Tok kind = Tok::End;
  std::size_t pos = 0;   // 0-based offset
  std::size_t len = 0;
  std::string text;      // atom name, or the error message for Tok::Error
};

std::string describe(const Token& t, std::string_view src) {
  switch (t.kind) {
    case Tok::End: return "end of formula";
    case Tok::Atom: return "proposition " + excerpt(t.text);
    default: return excerpt(src.substr(t.pos, t.len));
  }
}

class Lexer {
 public:
  explicit Lexer(std::string_view s) : s_(s) {}

  Token next() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
    Token t;
    t.pos = i_;
    if (i_ >= s_.size()) return t;
    const char c = s_[i_];
    auto sym = [&](Tok k, std::size_t n) {
      t.kind = k;
      t.len = n;
      i_ += n;
      return t;
    };
    auto at = [&](std::string_view p) { return s_.substr(i_, p.size()) == p; };
    if (at("<->")) return sym(Tok::Equiv, 3);
    if (at("<=>")) return sym(Tok::Equiv, 3);
    if (at("<>")) return sym(Tok::F, 2);
    if (at("->")) return sym(Tok::Implies, 2);
    if (at("=>")) return sym(Tok::Implies, 2);
    if (at("[]")) return sym(Tok::G, 2);
    if (at("||")) return sym(Tok::Or, 2);
    if (at("&&")) return sym(Tok::And, 2);
    if (at("\\/")) return sym(Tok::Or, 2);
    if (at("/\\")) return sym(Tok::And, 2);
    switch (c) {
      case '!': case '~': return sym(Tok::Not, 1);
      case '|': return sym(Tok::Or, 1);
      case '&': return sym(Tok::And, 1);
      case '(': return sym(Tok::LParen, 1);
      case ')': return sym(Tok::RParen, 1);
      case '"': return quoted(t);
      default: break;
    }
    if (c >= '0' && c <= '9') {
      std::size_t j = i_;
      while (j < s_.size() && s_[j] >= '0' && s_[j] <= '9') ++j;
      std::string_view num = s_.substr(i_, j - i_);
      if (num == "1") return sym(Tok::True, 1);
      if (num == "0") return sym(Tok::False, 1);
      t.kind = Tok::Error;
      t.len = j - i_;
      t.text = "unexpected number '" + std::string(num) + "' (only 0 and 1 are constants; quote it to use it as a proposition)";
      return t;
    }
    if (detail::is_ident_start(c)) return word(t);
    // Name the whole character, not the first byte of a UTF-8 sequence.
    std::size_t n = 1;
    if (static_cast<unsigned char>(c) >= 0xC0)
      while (i_ + n < s_.size() && (static_cast<unsigned char>(s_[i_ + n]) & 0xC0) == 0x80) ++n;
    t.kind = Tok::Error;
    t.len = 1;   // one character on screen
    t.text = "unexpected character '" + std::string(s_.substr(i_, n)) + "'";
    return t;
  }

 private:
  Token quoted(Token t) {
    std::size_t j = i_ + 1;
    std::string name;
    while (j < s_.size() && s_[j] != '"') {
      if (s_[j] == '\\' && j + 1 < s_.size()) ++j;
      name += s_[j++];
    }
    if (j >= s_.size()) {
      t.kind = Tok::Error;
      t.len = s_.size() - i_;
      t.text = "unterminated quoted proposition (missing closing '\"')";
      i_ = s_.size();
      return t;
    }
    if (name.empty()) {
      t.kind = Tok::Error;
      t.len = 2;
      t.text = "empty quoted proposition";
      i_ = j + 1;
      return t;
    }
    t.kind = Tok::Atom;
    t.len = j + 1 - i_;
    t.text = std::move(name);
    i_ = j + 1;
    return t;
  }

  Token word(Token t) {
    std::size_t j = i_;
    while (j < s_.size() && detail::is_ident_char(s_[j])) ++j;
    std::string_view w = s_.substr(i_, j - i_);
    const char c = w[0];
    // Spot's rule: a leading F, G or X of a longer word is an operator.
    if (w.size() > 1 && (c == 'F' || c == 'G' || c == 'X')) j = i_ + 1, w = w.substr(0, 1);
    t.len = j - i_;
    i_ = j;
    if (w == "X") {
      if (s_.substr(i_, 3) == "[!]") {
        i_ += 3;
        t.len += 3;
        t.kind = Tok::StrongX;
      } else {
        t.kind = Tok::X;
      }
      return t;
    }
    if (w == "F") t.kind = Tok::F;
    else if (w == "G") t.kind = Tok::G;
    else if (w == "U") t.kind = Tok::U;
    else if (w == "R") t.kind = Tok::R;
    else if (w == "W") t.kind = Tok::W;
    else if (w == "M") t.kind = Tok::M;
    else if (w == "true") t.kind = Tok::True;
    else if (w == "false") t.kind = Tok::False;
    else {
      t.kind = Tok::Atom;
      t.text = std::string(w);
    }
    return t;
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

struct Failure {
  Diagnostic d;
};

class Parser {
 public:
  explicit Parser(std::string_view s) : src_(s), lex_(s) { advance(); }

  Formula parse_all() {
    if (cur_.kind == Tok::End) fail(cur_, "empty formula: expected a formula");
    Formula f = equiv();
    if (cur_.kind == Tok::RParen) fail(cur_, "unbalanced ')': no matching '('");
    if (cur_.kind != Tok::End)
      fail(cur_, "expected a binary operator or end of formula, found " + describe(cur_, src_));
    return f;
  }

 private:
  [[noreturn]] void fail(const Token& t, std::string msg) {
    throw Failure{{t.pos + 1, t.len == 0 ? 1 : t.len, std::move(msg)}};
  }

  void advance() {
    prev_ = cur_;
    cur_ = lex_.next();
    if (cur_.kind == Tok::Error) fail(cur_, cur_.text);
  }

  Formula equiv() {
    Formula f = implication();
    while (cur_.kind == Tok::Equiv) {
      advance();
      f = ltl::equiv(f, operand(&Parser::implication));
    }
    return f;
  }

  Formula implication() {
    Formula f = disjunction();
    if (cur_.kind == Tok::Implies) {
      advance();
      return implies(f, operand(&Parser::implication));
    }
    return f;
  }

  Formula disjunction() {
    std::vector<Formula> fs{conjunction()};
    while (cur_.kind == Tok::Or) {
      advance();
      fs.push_back(operand(&Parser::conjunction));
    }
    return fs.size() == 1 ? fs[0] : or_(std::move(fs));
  }

  Formula conjunction() {
    std::vector<Formula> fs{temporal()};
    while (cur_.kind == Tok::And) {
      advance();
      fs.push_back(operand(&Parser::temporal));
    }
    return fs.size() == 1 ? fs[0] : and_(std::move(fs));
  }

  Formula temporal() {
    Formula f = unary();
    const Tok k = cur_.kind;
    if (k == Tok::U || k == Tok::R || k == Tok::W || k == Tok::M) {
      advance();
      Formula g = operand(&Parser::temporal);
      switch (k) {
        case Tok::U: return U(f, g);
        case Tok::R: return R(f, g);
        case Tok::W: return W(f, g);
        default: return M(f, g);
      }
    }
    return f;
  }

  // The right operand of a binary operator (prev_ is the operator).
  Formula operand(Formula (Parser::*rule)()) {
    if (starts_formula(cur_.kind)) {
      Nest nest(*this, cur_);
      return (this->*rule)();
    }
    fail(cur_, "expected a formula after " + describe(prev_, src_) + ", found " + describe(cur_, src_));
  }

  static bool starts_formula(Tok k) {
    switch (k) {
      case Tok::Atom: case Tok::True: case Tok::False: case Tok::Not: case Tok::X:
      case Tok::StrongX: case Tok::F: case Tok::G: case Tok::LParen: return true;
      default: return false;
    }
  }

  Formula unary() {
    const Token t = cur_;
    switch (t.kind) {
      case Tok::Not: advance(); return not_(operand(&Parser::unary));
      case Tok::X: advance(); return X(operand(&Parser::unary));
      case Tok::StrongX: advance(); return strong_X(operand(&Parser::unary));
      case Tok::F: advance(); return F(operand(&Parser::unary));
      case Tok::G: advance(); return G(operand(&Parser::unary));
      default: return primary();
    }
  }

  Formula primary() {
    const Token t = cur_;
    switch (t.kind) {
      case Tok::Atom: advance(); return ap(t.text);
      case Tok::True: advance(); return tt();
      case Tok::False: advance(); return ff();
      case Tok::LParen: {
        Nest nest(*this, t);
        advance();
        if (cur_.kind == Tok::RParen) fail(cur_, "empty parentheses: expected a formula after '('");
        Formula f = equiv();
        if (cur_.kind != Tok::RParen) {
          if (cur_.kind == Tok::End)
            fail(t, "unbalanced '(': expected ')' before the end of the formula");
          fail(cur_, "expected ')' or a binary operator, found " + describe(cur_, src_));
        }
        advance();
        return f;
      }
      case Tok::End: fail(t, "expected a formula, found end of formula");
      case Tok::RParen: fail(t, "expected a formula, found ')'");
      default:
        fail(t, "expected a formula (a proposition, a constant, a unary operator or '('), found " +
                    describe(t, src_));
    }
  }

  // Bounds the recursion (parentheses, unary operators, right-associative
  // chains), so that hostile input gets a diagnostic, not a stack overflow.
  static constexpr int kMaxDepth = 1000;
  struct Nest {
    Nest(Parser& p, const Token& t) : p_(p) {
      if (++p_.depth_ > kMaxDepth)
        p_.fail(t, "formula nested too deeply (more than " + std::to_string(kMaxDepth) + " levels)");
    }
    ~Nest() { --p_.depth_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;
    Parser& p_;
  };

  std::string_view src_;
  Lexer lex_;
  Token cur_, prev_;
  int depth_ = 0;
};

}  // namespace

ParseResult parse(std::string_view text) {
  ParseResult r;
  r.input = std::string(text);
  try {
    Parser p(text);
    r.formula = p.parse_all();
  } catch (const Failure& f) {
    r.diagnostics.push_back(f.d);
  }
  return r;
}

std::string excerpt(std::string_view text, std::size_t max_chars) {
  if (text.size() <= max_chars) return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, max_chars)) + "...' (" + std::to_string(text.size()) + " characters)";
}

std::string ParseResult::error_line() const {
  if (diagnostics.empty()) return {};
  const Diagnostic& d = diagnostics.front();
  return "column " + std::to_string(d.column) + ": " + d.message;
}

std::string ParseResult::error_report() const {
  if (diagnostics.empty()) return {};
  const Diagnostic& d = diagnostics.front();
  // A long formula (a generated one can be megabytes) is quoted as a window
  // of kWindow characters around the error, "..." where it is cut, so the
  // report stays a few lines.
  constexpr std::size_t kWindow = 80;
  const std::size_t at = std::min(d.column - 1, input.size());
  std::size_t begin = 0, end = input.size();
  if (input.size() > kWindow) {
    begin = at > kWindow / 2 ? at - kWindow / 2 : 0;
    end = std::min(input.size(), begin + kWindow);
    begin = end - std::min(end, kWindow);
  }
  const std::string lead = begin > 0 ? "..." : "";
  const std::string tail = end < input.size() ? "..." : "";
  std::string out = "syntax error at " + error_line() + "\n  " + lead + input.substr(begin, end - begin) + tail + "\n  ";
  out.append(lead.size() + (at - begin), ' ');
  out += '^';
  if (d.length > 1) out.append(std::min(d.length, end + 1 - at) - 1, '~');
  return out;
}

}  // namespace ltlmp::ltl
