#include "application/expression.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace mba::app {

struct Expression::Node {
  enum class Kind { Number, Name, Add, Sub, Mul, Div, Neg, Min, Max };
  Kind kind = Kind::Number;
  double value = 0.0;
  std::string name;
  std::vector<std::shared_ptr<const Node>> operands;
};

namespace {

using Node = Expression::Node;
using NodePtr = std::shared_ptr<const Node>;

// Recursive descent over: sum := product (('+'|'-') product)*;
// product := unary (('*'|'/') unary)*; unary := '-' unary | atom;
// atom := number | '{' name '}' | '(' sum ')' | ('min'|'max') '(' sum (',' sum)* ')'.
class Reader {
 public:
  // Deeper nesting than any formula needs, shallow enough that reading,
  // evaluating and freeing it never exhaust the stack; and a length that
  // bounds the chains of operators (each one level of the tree) likewise.
  static constexpr int kMaxDepth = 64;
  static constexpr std::size_t kMaxLength = 4096;

  explicit Reader(std::string_view text) : text_(text) {}

  NodePtr whole() {
    if (text_.size() > kMaxLength)
      fail(fmt::format("longer than {} characters (an expression is a short formula)", kMaxLength));
    NodePtr n = sum();
    skip();
    if (at_ < text_.size()) fail("expected an operator or the end");
    return n;
  }
  std::vector<std::string> names;

 private:
  [[noreturn]] void fail(std::string_view what) const {
    constexpr std::size_t kShown = 60;
    const std::string shown =
        text_.size() <= kShown ? std::string{text_} : fmt::format("{}...", text_.substr(0, kShown));
    throw std::invalid_argument(fmt::format("'{}' at column {}: {}", shown, at_ + 1, what));
  }
  // One level deeper for as long as it lives: parentheses, min(, max(, a minus.
  class Deeper {
   public:
    explicit Deeper(Reader& r) : r_(r) {
      if (++r_.depth_ > kMaxDepth) r_.fail(fmt::format("nested deeper than {} levels", kMaxDepth));
    }
    ~Deeper() { --r_.depth_; }
    Deeper(const Deeper&) = delete;
    Deeper& operator=(const Deeper&) = delete;

   private:
    Reader& r_;
  };
  void skip() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_])) != 0) ++at_;
  }
  bool take(char c) {
    skip();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  static NodePtr make(Node::Kind kind, std::vector<NodePtr> operands) {
    auto n = std::make_shared<Node>();
    n->kind = kind;
    n->operands = std::move(operands);
    return n;
  }
  NodePtr sum() {
    NodePtr left = product();
    for (;;) {
      if (take('+')) {
        left = make(Node::Kind::Add, {left, product()});
      } else if (take('-')) {
        left = make(Node::Kind::Sub, {left, product()});
      } else {
        return left;
      }
    }
  }
  NodePtr product() {
    NodePtr left = unary();
    for (;;) {
      if (take('*')) {
        left = make(Node::Kind::Mul, {left, unary()});
      } else if (take('/')) {
        left = make(Node::Kind::Div, {left, unary()});
      } else {
        return left;
      }
    }
  }
  NodePtr unary() {
    if (take('-')) {
      const Deeper deeper{*this};
      return make(Node::Kind::Neg, {unary()});
    }
    return atom();
  }
  NodePtr atom() {
    skip();
    if (at_ >= text_.size()) fail("expected a number, a {name} or '('");
    if (take('(')) {
      const Deeper deeper{*this};
      NodePtr inner = sum();
      if (!take(')')) fail("expected ')'");
      return inner;
    }
    if (take('{')) {
      const std::size_t from = at_;
      while (at_ < text_.size() && text_[at_] != '}') ++at_;
      if (at_ >= text_.size()) fail("expected '}'");
      auto n = std::make_shared<Node>();
      n->kind = Node::Kind::Name;
      n->name = std::string{text_.substr(from, at_ - from)};
      ++at_;
      if (n->name.empty()) fail("expected a name between the braces");
      if (std::ranges::find(names, n->name) == names.end()) names.push_back(n->name);
      return n;
    }
    for (const auto& [word, kind] :
         {std::pair{std::string_view{"min"}, Node::Kind::Min}, std::pair{std::string_view{"max"}, Node::Kind::Max}}) {
      if (text_.substr(at_, word.size()) != word) continue;
      at_ += word.size();
      if (!take('(')) fail(fmt::format("expected '(' after {}", word));
      const Deeper deeper{*this};
      std::vector<NodePtr> operands{sum()};
      while (take(',')) operands.push_back(sum());
      if (!take(')')) fail("expected ',' or ')'");
      return make(kind, std::move(operands));
    }
    const char* begin = text_.data() + at_;
    const char* end = text_.data() + text_.size();
    double value = 0.0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error != std::errc{} || stop == begin) fail("expected a number, a {name}, '(', min( or max(");
    if (!std::isfinite(value)) fail("expected a finite number");
    at_ += static_cast<std::size_t>(stop - begin);
    auto n = std::make_shared<Node>();
    n->value = value;
    return n;
  }

  std::string_view text_;
  std::size_t at_ = 0;
  int depth_ = 0;
};

double evaluate_node(const Node& n, const Expression::Lookup& value) {
  const auto operand = [&](std::size_t i) { return evaluate_node(*n.operands[i], value); };
  switch (n.kind) {
    case Node::Kind::Number: return n.value;
    case Node::Kind::Name: {
      const auto v = value(n.name);
      if (!v) throw std::out_of_range(fmt::format("unknown name {{{}}}", n.name));
      return *v;
    }
    case Node::Kind::Add: return operand(0) + operand(1);
    case Node::Kind::Sub: return operand(0) - operand(1);
    case Node::Kind::Mul: return operand(0) * operand(1);
    case Node::Kind::Div: return operand(0) / operand(1);
    case Node::Kind::Neg: return -operand(0);
    case Node::Kind::Min:
    case Node::Kind::Max: {
      double out = operand(0);
      for (std::size_t i = 1; i < n.operands.size(); ++i)
        out = n.kind == Node::Kind::Min ? std::min(out, operand(i)) : std::max(out, operand(i));
      return out;
    }
  }
  return 0.0;
}

}  // namespace

Expression Expression::parse(std::string_view text) {
  Reader reader{text};
  Expression e;
  e.root_ = reader.whole();
  e.text_ = std::string{text};
  e.names_ = std::move(reader.names);
  return e;
}

double Expression::evaluate(const Lookup& value) const { return root_ ? evaluate_node(*root_, value) : 0.0; }

}  // namespace mba::app
