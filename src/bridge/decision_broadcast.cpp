#include "bridge/decision_broadcast.hpp"

#include <string>
#include <vector>

#include "net/fields.hpp"
#include "net/time_conversions.hpp"
#include "trace/event_log.hpp"
#include "trace/trace_format.hpp"

namespace mba {

DecisionBroadcast::DecisionBroadcast(TaskWorkspace& workspace, const net::Participant& participant,
                                     const net::TopicNames& names)
    : workspace_(workspace),
      events_(participant, names, net::topics::task_events),
      decisions_(participant, names, net::topics::decision) {
  subscription_ = workspace.subscribe({}, [this](const TaskEvent& e) { on_task_event(e); });
}

void DecisionBroadcast::on_task_event(const TaskEvent& e) {
  net::Sample<net::msgs::TaskEvent> m;
  m->stamp = net::to_ros_time(e.time);
  m->seq = e.sequence;
  net::assign(m->kind, to_string(e.kind));
  m->task_id = e.task.id.value;
  m->parent_id = e.task.parent ? e.task.parent.value : 0;
  net::assign(m->type, e.task.type);
  net::assign(m->status, to_string(e.task.status));
  net::assign(m->source, workspace_.sources().info(e.task.source).name);
  net::assign(m->params_json, to_json(e.task.params).dump());
  if (e.kind == TaskEventKind::RecommendationChanged) {
    net::assign(m->recommender, workspace_.sources().info(e.recommender).name);
    m->recommendation = value_of(e.recommendation);
  }
  if (events_.write(m)) {
    ++counts_.events;
  } else {
    ++counts_.unsent;
  }
}

void DecisionBroadcast::publish_decision(TimePoint now, const BehaviorLayer& layer) {
  std::vector<std::string> selected;
  for (const TaskId id : layer.selected()) {
    if (const auto task = workspace_.find(id)) {
      selected.push_back(format_task(*task, workspace_.types(), workspace_.sources()));
    }
  }
  std::vector<std::string> activated;
  std::vector<std::string> exploited;
  for (const std::string& name : layer.behavior_names()) {
    if (layer.is_active(name)) activated.push_back(name);
    if (layer.is_exploited(name)) exploited.push_back(name);
  }
  net::Sample<net::msgs::Decision> m;
  m->stamp = net::to_ros_time(now);
  net::assign(m->selected, selected);
  net::assign(m->activated, activated);
  net::assign(m->exploited, exploited);
  if (decisions_.write(m)) {
    ++counts_.decisions;
  } else {
    ++counts_.unsent;
  }
}

}  // namespace mba
