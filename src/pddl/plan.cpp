#include "pddl/plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "pddl/model.hpp"
#include "pddl/number.hpp"
#include "pddl/syntax_error.hpp"

namespace mba::pddl {

std::string PlanStep::signature() const { return call_text(action, args); }

double Plan::makespan() const {
  double end = 0.0;
  for (const auto& s : steps) end = std::max(end, s.end());
  return end;
}

namespace {

bool blank(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

class LineReader {
 public:
  LineReader(std::string_view line, int number, const std::string& file) : line_(line), number_(number), file_(file) {}

  PlanStep step() {
    PlanStep s;
    s.line = number_;
    skip();
    s.time = number_until(':', "a start time followed by ':'");
    expect(':');
    skip();
    expect('(');
    skip();
    s.action = word("an action name");
    skip();
    while (pos_ < line_.size() && line_[pos_] != ')') {
      s.args.push_back(word("an object name or ')'"));
      skip();
    }
    expect(')');
    skip();
    if (pos_ < line_.size() && line_[pos_] == '[') {
      ++pos_;
      skip();
      s.duration = number_until(']', "a duration followed by ']'");
      expect(']');
      if (*s.duration < 0) fail("a duration cannot be negative");
    }
    skip();
    if (pos_ < line_.size()) fail(fmt::format("unexpected '{}' after the step", line_.substr(pos_)));
    if (s.time < 0) fail("a step cannot start before time 0");
    return s;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw SyntaxError(file_, number_, static_cast<int>(pos_) + 1, message);
  }

  void skip() {
    while (pos_ < line_.size() && blank(line_[pos_])) ++pos_;
  }

  void expect(char c) {
    if (pos_ >= line_.size() || line_[pos_] != c) fail(fmt::format("expected '{}'", c));
    ++pos_;
  }

  double number_until(char stop, const char* expected) {
    const std::size_t begin = pos_;
    while (pos_ < line_.size() && line_[pos_] != stop && !blank(line_[pos_])) ++pos_;
    const auto value = parse_number(line_.substr(begin, pos_ - begin));
    if (!value) {
      pos_ = begin;
      fail(fmt::format("expected {}", expected));
    }
    skip();
    return *value;
  }

  std::string word(const char* expected) {
    const std::size_t begin = pos_;
    std::string out;
    while (pos_ < line_.size() && std::string_view("()[]").find(line_[pos_]) == std::string_view::npos &&
           !blank(line_[pos_]))
      out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(line_[pos_++]))));
    if (out.empty()) {
      pos_ = begin;
      fail(fmt::format("expected {}", expected));
    }
    return out;
  }

  std::string_view line_;
  std::size_t pos_ = 0;
  int number_;
  const std::string& file_;
};

// POPF and OPTIC announce each plan of an anytime run with a comment such as
// "; Plan found with metric 93.0" or ";;;; Solution Found".
bool announces_plan(std::string_view comment) {
  std::string lower;
  for (const char c : comment) lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  return lower.find("plan found") != std::string::npos || lower.find("solution found") != std::string::npos;
}

template <typename OnStep, typename OnAnnouncement>
void for_each_step(std::string_view text, const std::string& file, OnStep on_step, OnAnnouncement on_announcement) {
  int number = 0;
  while (!text.empty()) {
    ++number;
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    if (const std::size_t comment = line.find(';'); comment != std::string_view::npos) {
      if (announces_plan(line.substr(comment))) on_announcement();
      line = line.substr(0, comment);
    }
    if (std::ranges::all_of(line, blank)) continue;
    on_step(LineReader(line, number, file).step());
  }
}

}  // namespace

Plan parse_plan(std::string_view text, const std::string& file) {
  Plan plan;
  for_each_step(
      text, file, [&](PlanStep s) { plan.steps.push_back(std::move(s)); }, [] {});
  return plan;
}

std::vector<Plan> parse_plans(std::string_view text, const std::string& file) {
  std::vector<Plan> plans;
  double last_time = 0.0;
  bool announced = false;
  for_each_step(
      text, file,
      [&](PlanStep s) {
        if (plans.empty() || announced || s.time < last_time) plans.emplace_back();
        announced = false;
        last_time = s.time;
        plans.back().steps.push_back(std::move(s));
      },
      [&] { announced = true; });
  return plans;
}

std::string write_plan(const Plan& plan, int decimals) {
  std::string out;
  for (const auto& s : plan.steps) {
    out += fmt::format("{:.{}f}: {}", s.time, decimals, s.signature());
    if (s.duration) out += fmt::format(" [{:.{}f}]", *s.duration, decimals);
    out += '\n';
  }
  return out;
}

Plan on_print_grid(const Plan& plan, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const auto round = [scale](double t) { return std::round(t * scale) / scale; };
  Plan out = plan;
  for (auto& s : out.steps) {
    const double end = round(s.end());
    s.time = round(s.time);
    if (s.duration) s.duration = round(end - s.time);
  }
  return out;
}

// A line shaped like a plan step ("12.5: (..."), or a comment.
std::string plan_lines(std::string_view text) {
  std::string kept;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(begin, end - begin);
    const std::size_t i = line.find_first_not_of(" \t");
    const bool comment = i != std::string_view::npos && line[i] == ';';
    bool step = false;
    if (i != std::string_view::npos && std::isdigit(static_cast<unsigned char>(line[i])) != 0) {
      const std::size_t colon = line.find(':', i);
      const std::size_t paren = line.find('(', i);
      step = colon != std::string_view::npos && paren != std::string_view::npos && colon < paren &&
             line.find_first_not_of("0123456789.eE+- \t", i) == colon;
    }
    if (comment || step) kept.append(line);
    kept.push_back('\n');  // a line dropped stays a line: the reader's line numbers hold
    begin = end + 1;
  }
  return kept;
}

void sort_by_time(Plan& plan) { std::ranges::stable_sort(plan.steps, {}, &PlanStep::time); }

}  // namespace mba::pddl
