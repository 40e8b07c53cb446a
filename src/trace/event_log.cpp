#include "trace/event_log.hpp"

#include "trace/trace_format.hpp"

namespace mba {

namespace {

struct JsonValue {
  nlohmann::json operator()(const WaypointRef& w) const { return {{"waypoint", w.name}}; }
  nlohmann::json operator()(Vec2 p) const { return {{"x", p.x}, {"y", p.y}}; }
  nlohmann::json operator()(TimePoint t) const { return {{"time_s", to_seconds(t)}}; }
  nlohmann::json operator()(Duration d) const { return {{"duration_s", to_seconds(d)}}; }
  nlohmann::json operator()(double n) const { return n; }
  nlohmann::json operator()(const std::string& s) const { return s; }
};

nlohmann::json ids_to_json(std::span<const TaskId> ids) {
  auto list = nlohmann::json::array();
  for (TaskId id : ids) list.push_back(id.value);
  return list;
}

}  // namespace

nlohmann::json to_json(const Parameters& params) {
  auto object = nlohmann::json::object();
  for (const auto& [name, value] : params) object[name] = std::visit(JsonValue{}, value);
  return object;
}

EventLog::EventLog(TaskWorkspace& workspace, std::ostream& out) : workspace_(workspace), out_(out) {
  subscription_ = workspace.subscribe({}, [this](const TaskEvent& e) { on_task_event(e); });
}

void EventLog::write_line(nlohmann::json line) {
  out_ << line.dump() << '\n';
  out_.flush();
}

void EventLog::write(TimePoint now, std::string_view event, nlohmann::json fields) {
  nlohmann::json line = {{"t", to_seconds(now)}, {"event", event}};
  if (fields.is_object()) line.update(fields);
  write_line(std::move(line));
}

void EventLog::on_task_event(const TaskEvent& e) {
  nlohmann::json line = {{"t", to_seconds(e.time)}, {"event", to_string(e.kind)},
                         {"seq", e.sequence},       {"task", e.task.id.value},
                         {"type", e.task.type},     {"source", workspace_.sources().info(e.task.source).name}};
  switch (e.kind) {
    case TaskEventKind::Added:
    case TaskEventKind::Modified:
      line["params"] = to_json(e.task.params);
      if (e.task.parent) line["parent"] = e.task.parent.value;
      line["label"] = format_task(e.task, workspace_.types(), workspace_.sources());
      line["in_trace"] = workspace_.types().at(e.task.type).in_trace;
      break;
    case TaskEventKind::StatusChanged:
      line["status"] = to_string(e.task.status);
      line["previous"] = to_string(e.previous_status);
      break;
    case TaskEventKind::Removed: break;
    case TaskEventKind::RecommendationChanged:
      line["by"] = workspace_.sources().info(e.recommender).name;
      line["value"] = value_of(e.recommendation);
      line["previous"] = value_of(e.previous_recommendation);
      if (!e.reason.empty()) line["reason"] = e.reason;
      break;
  }
  write_line(std::move(line));
}

void EventLog::on_selection(TimePoint now, std::span<const TaskId> selected, std::span<const TaskId> deselected) {
  write(now, "selection", {{"selected", ids_to_json(selected)}, {"deselected", ids_to_json(deselected)}});
}

void EventLog::on_activation(TimePoint now, std::string_view behavior, TaskId task, bool active) {
  write(now, "activation", {{"behavior", behavior}, {"task", task.value}, {"active", active}});
}

void EventLog::on_exploitation(TimePoint now, std::string_view behavior, bool exploited) {
  write(now, "exploitation", {{"behavior", behavior}, {"exploited", exploited}});
}

}  // namespace mba
