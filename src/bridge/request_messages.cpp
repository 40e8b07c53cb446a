#include "bridge/request_messages.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string_view>
#include <variant>
#include <vector>

#include "net/fields.hpp"

namespace mba {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ReadRequest refused(std::string why) { return {std::nullopt, std::move(why)}; }

// A ROS 2 message has no optional doubles: NaN says "not given".
std::optional<double> given(double value) { return std::isnan(value) ? std::nullopt : std::optional{value}; }

// An empty name is a missing field: a ROS 2 message always carries its strings.
std::optional<std::string> missing(const char* field, std::string_view name, std::string_view kind,
                                   std::string_view what) {
  if (!net::text(field).empty()) return std::nullopt;
  return fmt::format("{}: missing field '{}' ({})", kind, name, what);
}

// A request of kind task: its type, its parameters as JSON, its priority.
void task_fields(net::msgs::UserRequest& m, const std::string& type, const nlohmann::json& params,
                 std::optional<double> priority) {
  net::assign(m.kind, "task");
  net::assign(m.task_type, type);
  net::assign(m.params_json, params.dump());
  m.priority = priority.value_or(kNaN);
}

// A task's parameters as text, from a JSON object of strings and numbers.
std::variant<std::vector<std::pair<std::string, std::string>>, std::string> read_params_json(std::string_view text) {
  if (text.size() > kMaxRequestText * 16)
    return fmt::format("params_json: longer than {} characters", kMaxRequestText * 16);
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text.empty() ? std::string_view{"{}"} : text);
  } catch (const nlohmann::json::parse_error& e) {
    return fmt::format("params_json: expected a JSON object of the task's parameters: {}", e.what());
  }
  if (!json.is_object()) return std::string{"params_json: expected a JSON object of the task's parameters"};
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [name, value] : json.items()) {
    if (value.is_string()) {
      out.emplace_back(name, value.get<std::string>());
    } else if (value.is_number()) {
      out.emplace_back(name, fmt::format("{}", value.get<double>()));
    } else {
      return fmt::format("params_json {}: expected a text or a number", name);
    }
  }
  return out;
}

}  // namespace

ReadRequest read_request(const net::msgs::UserRequest& m) {
  const std::pair<const char*, std::string_view> texts[] = {
      {m.request_id, "request_id"}, {m.kind, "kind"}, {m.target_id, "target_id"}, {m.task_type, "task_type"}};
  for (const auto& [field, name] : texts) {
    if (net::text(field).size() > kMaxRequestText)
      return refused(fmt::format("{}: longer than {} characters", name, kMaxRequestText));
  }
  const std::string_view kind = net::text(m.kind);
  if (kind.empty()) return refused("missing field 'kind' (task, cancel or planner)");
  if (!std::isnan(m.priority) && !std::isfinite(m.priority))
    return refused(fmt::format("priority: expected a number, or NaN for the default, got {}", m.priority));
  const std::optional<double> priority = given(m.priority);

  IncomingRequest r;
  r.id = std::string{net::text(m.request_id)};
  // An id names a task in traces and tables: one word, no control character.
  if (std::ranges::any_of(r.id, [](char c) { return static_cast<unsigned char>(c) <= ' ' || c == '\x7f'; }))
    return refused("request_id: expected no spaces and no control characters (a newline, a tab)");
  if (kind == "cancel") {
    if (auto why = missing(m.target_id, "target_id", kind, "the request_id to cancel")) return refused(std::move(*why));
    r.what = CancelRequest{std::string{net::text(m.target_id)}};
  } else if (kind == "planner") {
    r.what = PlannerRequest{m.planner_on};
  } else if (kind == "task") {
    if (auto why = missing(m.task_type, "task_type", kind, "a task type of the application"))
      return refused(std::move(*why));
    auto params = read_params_json(net::text(m.params_json));
    if (auto* why = std::get_if<std::string>(&params)) return refused(std::move(*why));
    r.what = NamedTaskRequest{std::string{net::text(m.task_type)},
                              std::get<std::vector<std::pair<std::string, std::string>>>(std::move(params)), priority};
  } else {
    return refused(
        fmt::format("unknown kind '{}' (expected task, cancel or planner; a Guard or a delivery is a "
                    "task of its type)",
                    kind));
  }
  return {std::move(r), {}};
}

net::Sample<net::msgs::UserRequest> request_message(const IncomingRequest& r) {
  net::Sample<net::msgs::UserRequest> m;
  net::assign(m->request_id, r.id);
  m->priority = kNaN;
  if (const auto* t = std::get_if<NamedTaskRequest>(&r.what)) {
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [name, value] : t->params) params[name] = value;
    task_fields(*m, t->type, params, t->priority);
  } else if (const auto* c = std::get_if<CancelRequest>(&r.what)) {
    net::assign(m->kind, "cancel");
    net::assign(m->target_id, c->id);
  } else if (const auto* p = std::get_if<PlannerRequest>(&r.what)) {
    net::assign(m->kind, "planner");
    m->planner_on = p->on;
  }
  // Every string filled, as a ROS 2 sender's are: empty, never null.
  for (char** field : {&m->request_id, &m->target_id, &m->task_type, &m->params_json})
    if (*field == nullptr) net::assign(*field, "");
  return m;
}

net::Sample<net::msgs::RequestAnswer> answer_message(const RequestAnswer& a) {
  net::Sample<net::msgs::RequestAnswer> m;
  net::assign(m->request_id, a.request_id);
  m->accepted = a.accepted;
  m->task_id = a.task.value;
  net::assign(m->reason, a.reason);
  return m;
}

RequestAnswer read_answer(const net::msgs::RequestAnswer& m) {
  return {std::string{net::text(m.request_id)}, m.accepted, TaskId{m.task_id}, std::string{net::text(m.reason)}};
}

}  // namespace mba
