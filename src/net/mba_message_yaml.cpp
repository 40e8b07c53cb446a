// to_yaml for MBA's own messages.
#include "net/fields.hpp"
#include "net/message_yaml.hpp"
#include "net/yaml_text.hpp"

namespace mba::net {
namespace {

void put(YamlText& y, std::string_view key, const ros::Time& t) {
  y.nested(key, [&] {
    y.integer("sec", t.sec);
    y.integer("nanosec", t.nanosec);
  });
}

// uint64 ids beyond int64 do not occur (the workspace counts from 1).
std::int64_t id(std::uint64_t v) { return static_cast<std::int64_t>(v); }

}  // namespace

std::string to_yaml(const msgs::UserRequest& msg) {
  YamlText y;
  y.text("request_id", text(msg.request_id));
  y.text("kind", text(msg.kind));
  y.real("priority", msg.priority);
  y.text("target_id", text(msg.target_id));
  y.boolean("planner_on", msg.planner_on);
  y.text("task_type", text(msg.task_type));
  y.text("params_json", text(msg.params_json));
  return y.str();
}

std::string to_yaml(const msgs::RequestAnswer& msg) {
  YamlText y;
  y.text("request_id", text(msg.request_id));
  y.boolean("accepted", msg.accepted);
  y.integer("task_id", id(msg.task_id));
  y.text("reason", text(msg.reason));
  return y.str();
}

std::string to_yaml(const msgs::TaskEvent& msg) {
  YamlText y;
  put(y, "stamp", msg.stamp);
  y.integer("seq", id(msg.seq));
  y.text("kind", text(msg.kind));
  y.integer("task_id", id(msg.task_id));
  y.integer("parent_id", id(msg.parent_id));
  y.text("type", text(msg.type));
  y.text("status", text(msg.status));
  y.text("source", text(msg.source));
  y.text("params_json", text(msg.params_json));
  y.text("recommender", text(msg.recommender));
  y.integer("recommendation", msg.recommendation);
  return y.str();
}

std::string to_yaml(const msgs::Decision& msg) {
  YamlText y;
  put(y, "stamp", msg.stamp);
  y.texts("selected", strings(msg.selected));
  y.texts("activated", strings(msg.activated));
  y.texts("exploited", strings(msg.exploited));
  return y.str();
}

std::string to_yaml(const msgs::PlanningRequest& msg) {
  YamlText y;
  y.text("call_id", text(msg.call_id));
  y.text("domain", text(msg.domain));
  y.text("problem", text(msg.problem));
  y.real("time_limit", msg.time_limit);
  y.boolean("anytime", msg.anytime);
  y.integer("max_expansions", id(msg.max_expansions));
  return y.str();
}

std::string to_yaml(const msgs::PlanningResult& msg) {
  YamlText y;
  y.text("call_id", text(msg.call_id));
  y.text("status", text(msg.status));
  y.text("plan", text(msg.plan));
  y.real("makespan", msg.makespan);
  y.real("cpu_seconds", msg.cpu_seconds);
  y.text("message", text(msg.message));
  y.real("separation", msg.separation);
  return y.str();
}

}  // namespace mba::net
