#include "net/planning_wire.hpp"

#include <fmt/format.h>

#include <charconv>

#include "net/fields.hpp"

namespace mba::net {

std::string format_call_id(const CallId& id) { return fmt::format("{}:{}", id.client, id.number); }

CallId parse_call_id(std::string_view text) {
  const std::size_t colon = text.rfind(':');
  if (colon != std::string_view::npos && colon > 0 && colon + 1 < text.size()) {
    std::uint64_t number = 0;
    const char* first = text.data() + colon + 1;
    const char* last = text.data() + text.size();
    const auto [end, error] = std::from_chars(first, last, number);
    if (error == std::errc{} && end == last && number > 0) return {std::string{text.substr(0, colon)}, number};
  }
  return {std::string{text}, 0};
}

Sample<msgs::PlanningRequest> to_message(const PlanningCall& call) {
  Sample<msgs::PlanningRequest> m;
  assign(m->call_id, call.call_id);
  assign(m->domain, call.domain);
  assign(m->problem, call.problem);
  m->time_limit = call.time_limit;
  m->anytime = call.anytime;
  m->max_expansions = call.max_expansions;
  return m;
}

PlanningCall from_message(const msgs::PlanningRequest& m) {
  return {std::string{text(m.call_id)},
          std::string{text(m.domain)},
          std::string{text(m.problem)},
          m.time_limit,
          m.anytime,
          m.max_expansions};
}

Sample<msgs::PlanningResult> to_message(const PlanningAnswer& answer) {
  Sample<msgs::PlanningResult> m;
  assign(m->call_id, answer.call_id);
  assign(m->status, answer.status);
  assign(m->plan, answer.plan);
  m->makespan = answer.makespan;
  m->cpu_seconds = answer.cpu_seconds;
  assign(m->message, answer.message);
  m->separation = answer.separation;
  return m;
}

PlanningAnswer from_message(const msgs::PlanningResult& m) {
  return {std::string{text(m.call_id)},
          std::string{text(m.status)},
          std::string{text(m.plan)},
          m.makespan,
          m.cpu_seconds,
          std::string{text(m.message)},
          m.separation};
}

}  // namespace mba::net
