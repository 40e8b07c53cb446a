#include "pddl/sexpr.hpp"

#include <cctype>

#include "pddl/syntax_error.hpp"

namespace mba::pddl {

const std::string& SExpr::head() const {
  static const std::string none;
  if (is_list && !items.empty() && items.front().is_atom()) return items.front().atom;
  return none;
}

namespace {

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  std::vector<SExpr> read_all() {
    std::vector<SExpr> top;
    skip_blank();
    while (pos_ < text_.size()) {
      top.push_back(read_one());
      skip_blank();
    }
    return top;
  }

 private:
  SExpr read_one() {
    SExpr node;
    node.line = line_;
    node.column = column_;
    const char c = text_[pos_];
    if (c == ')') throw SyntaxError(file_, line_, column_, "unexpected ')'");
    if (c == '(') {
      node.is_list = true;
      advance();
      // An explicit stack would avoid recursion, but PDDL nests a few dozen
      // levels at most; the depth guard keeps hostile input from overflowing.
      if (++depth_ > kMaxDepth) throw SyntaxError(file_, node.line, node.column, "expressions nested too deeply");
      skip_blank();
      while (pos_ < text_.size() && text_[pos_] != ')') {
        node.items.push_back(read_one());
        skip_blank();
      }
      if (pos_ >= text_.size()) throw SyntaxError(file_, node.line, node.column, "'(' is never closed");
      advance();
      --depth_;
      return node;
    }
    while (pos_ < text_.size()) {
      const char d = text_[pos_];
      if (d == '(' || d == ')' || d == ';' || std::isspace(static_cast<unsigned char>(d)) != 0) break;
      node.atom.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(d))));
      advance();
    }
    return node;
  }

  void skip_blank() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ';') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
      } else if (std::isspace(static_cast<unsigned char>(c)) != 0) {
        advance();
      } else {
        return;
      }
    }
  }

  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  static constexpr int kMaxDepth = 200;
  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
  int depth_ = 0;
};

}  // namespace

std::vector<SExpr> read_sexprs(std::string_view text, const std::string& file) { return Reader(text, file).read_all(); }

}  // namespace mba::pddl
