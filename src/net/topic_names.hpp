#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace mba::net {

// Where each topic goes, as a ROS 2 user sets it: a namespace for relative
// names (ROS 2's __ns) and remapping rules (ROS 2's --remap scan:=/robot1/scan).
// Names follow ROS 2's rules (tokens of letters, digits and underscores, not
// starting with a digit, separated by '/'); the private '~' and
// substitutions are not supported. Bad names and rules throw
// std::invalid_argument, saying why.
class TopicNames {
 public:
  TopicNames() = default;

  // "/robot1": relative names resolve under it; "/" (the default) is none.
  void set_namespace(std::string_view ns);
  // "FROM:=TO". Both sides resolve in the namespace; the first rule whose
  // FROM matches a name applies, as in ROS 2.
  void remap(std::string_view rule);
  void remap(std::string_view from, std::string_view to);

  // The fully qualified ROS 2 name a topic ends up on: "scan" -> "/robot1/scan".
  [[nodiscard]] std::string ros_name(std::string_view name) const;
  // The DDS topic behind it: "rt/robot1/scan".
  [[nodiscard]] std::string dds_name(std::string_view name) const;

 private:
  [[nodiscard]] std::string resolve(std::string_view name) const;

  struct Rule {
    std::string from;
    std::string to;
  };
  std::string namespace_ = "/";
  std::vector<Rule> rules_;
};

// ROS 2's rule for its topics on DDS: "/a/b" is DDS topic "rt/a/b".
[[nodiscard]] std::string dds_topic_name(std::string_view fully_qualified_name);

}  // namespace mba::net
