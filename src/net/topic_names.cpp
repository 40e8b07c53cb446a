#include "net/topic_names.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mba::net {
namespace {

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// ROS 2's topic name rules (rcl_validate_topic_name), less '~' and '{}'.
void validate(std::string_view name, std::string_view what) {
  auto bad = [&](std::string_view why) { return std::invalid_argument(fmt::format("{} '{}': {}", what, name, why)); };
  if (name.empty()) throw bad("empty");
  if (name.front() == '~' || name.find('{') != std::string_view::npos)
    throw bad("private names and substitutions are not supported");
  if (name.size() > 1 && name.back() == '/') throw bad("ends with '/'");
  bool token_start = true;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '/') {
      if (i > 0 && name[i - 1] == '/') throw bad("has an empty token ('//')");
      token_start = true;
      continue;
    }
    if (!is_name_char(c)) throw bad(fmt::format("'{}' is not a letter, digit, '_' or '/'", c));
    if (token_start && c >= '0' && c <= '9') throw bad("a token starts with a digit");
    token_start = false;
  }
}

}  // namespace

void TopicNames::set_namespace(std::string_view ns) {
  validate(ns, "namespace");
  if (ns.front() != '/')
    throw std::invalid_argument(fmt::format("namespace '{}': not absolute (begin it with '/')", ns));
  namespace_ = std::string{ns};
}

void TopicNames::remap(std::string_view rule) {
  const auto sep = rule.find(":=");
  if (sep == std::string_view::npos)
    throw std::invalid_argument(fmt::format("remapping '{}': expected FROM:=TO, e.g. scan:=/robot1/scan", rule));
  remap(rule.substr(0, sep), rule.substr(sep + 2));
}

void TopicNames::remap(std::string_view from, std::string_view to) {
  validate(from, "remapped name");
  validate(to, "remapping target");
  rules_.push_back({std::string{from}, std::string{to}});
}

std::string TopicNames::resolve(std::string_view name) const {
  validate(name, "topic name");
  if (name.front() == '/') return std::string{name};
  if (namespace_ == "/") return fmt::format("/{}", name);
  return fmt::format("{}/{}", namespace_, name);
}

std::string TopicNames::ros_name(std::string_view name) const {
  const std::string resolved = resolve(name);
  for (const Rule& rule : rules_)
    if (resolve(rule.from) == resolved) return resolve(rule.to);
  return resolved;
}

std::string TopicNames::dds_name(std::string_view name) const { return dds_topic_name(ros_name(name)); }

std::string dds_topic_name(std::string_view fully_qualified_name) {
  validate(fully_qualified_name, "topic name");
  if (fully_qualified_name.front() != '/' || fully_qualified_name.size() < 2)
    throw std::invalid_argument(fmt::format("topic name '{}': not fully qualified", fully_qualified_name));
  return fmt::format("rt{}", fully_qualified_name);
}

}  // namespace mba::net
