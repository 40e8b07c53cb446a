#include "core/behavior_layer.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <stdexcept>

namespace mba {

BehaviorLayer::BehaviorLayer(TaskWorkspace& workspace, const SystemKnowHow& snow, std::unique_ptr<Arbiter> arbiter)
    : workspace_(workspace), snow_(snow), arbiter_(std::move(arbiter)) {
  if (!arbiter_) throw std::invalid_argument("BehaviorLayer needs an arbiter");
}

void BehaviorLayer::add_behavior(std::string name, std::unique_ptr<Behavior> behavior) {
  if (!behavior) throw std::invalid_argument(fmt::format("behavior '{}' is null", name));
  if (slot(name) != nullptr) throw std::invalid_argument(fmt::format("behavior '{}' is already added", name));
  slots_.push_back({std::move(name), std::move(behavior), {}, {}, false});
}

const BehaviorLayer::Slot* BehaviorLayer::slot(std::string_view name) const {
  const auto it = std::find_if(slots_.begin(), slots_.end(), [&](const Slot& s) { return s.name == name; });
  return it == slots_.end() ? nullptr : &*it;
}

bool BehaviorLayer::is_active(std::string_view behavior) const {
  const Slot* s = slot(behavior);
  return s != nullptr && s->task;
}

bool BehaviorLayer::is_exploited(std::string_view behavior) const {
  const Slot* s = slot(behavior);
  return s != nullptr && s->exploited;
}

std::vector<std::string> BehaviorLayer::behavior_names() const {
  std::vector<std::string> names;
  for (const auto& s : slots_) names.push_back(s.name);
  return names;
}

void BehaviorLayer::update_selection(const std::vector<Task>& selected, TimePoint now) {
  std::vector<TaskId> ids;
  ids.reserve(selected.size());
  for (const auto& t : selected) ids.push_back(t.id);
  if (ids == selected_) return;
  std::vector<TaskId> added;
  std::vector<TaskId> dropped;
  std::set_difference(ids.begin(), ids.end(), selected_.begin(), selected_.end(), std::back_inserter(added));
  std::set_difference(selected_.begin(), selected_.end(), ids.begin(), ids.end(), std::back_inserter(dropped));
  selected_ = std::move(ids);
  for (auto* o : observers_) o->on_selection(now, added, dropped);
}

// A task interrupted before it finished goes back to waiting, so that it can
// be taken up again when it is selected again.
void BehaviorLayer::release_task(Slot& s) {
  const auto task = workspace_.find(s.task);
  if (task && task->status == TaskStatus::Active) {
    try {
      workspace_.set_status(s.task, TaskStatus::Pending);
    } catch (const TaskError&) {
      // Finished by another thread meanwhile: its status stands.
    }
  }
}

void BehaviorLayer::update_activations(const std::vector<BehaviorActivation>& activations, TimePoint now) {
  for (Slot& s : slots_) {
    const auto it = std::find_if(activations.begin(), activations.end(),
                                 [&](const BehaviorActivation& a) { return a.behavior == s.name; });
    if (it == activations.end()) {
      if (!s.task) continue;
      s.behavior->deactivate();
      release_task(s);
      for (auto* o : observers_) o->on_activation(now, s.name, s.task, false);
      s.task = {};
      s.params = {};
      continue;
    }
    if (s.task == it->task && s.params == it->params) continue;
    if (s.task && s.task != it->task) {
      release_task(s);
      for (auto* o : observers_) o->on_activation(now, s.name, s.task, false);
    }
    const bool newly = s.task != it->task;
    s.task = it->task;
    s.params = it->params;
    s.behavior->activate(s.params);
    if (newly) {
      for (auto* o : observers_) o->on_activation(now, s.name, s.task, true);
    }
  }
}

CycleOutput BehaviorLayer::cycle(Percepts percepts, TimePoint now) {
  select_tasks(workspace_, selected_tasks_);
  const std::vector<Task>& selected = selected_tasks_;
  update_selection(selected, now);
  update_activations(snow_.activations(selected), now);

  CycleOutput output;
  std::vector<BehaviorProposal> proposals;
  std::vector<Slot*> proposers;
  for (Slot& s : slots_) {
    if (!s.task) continue;
    BehaviorOutput out = s.behavior->compute(percepts, now);
    if (out.pose_estimate) {
      percepts.localization = out.pose_estimate;
      output.pose_estimate = out.pose_estimate;
    }
    const auto task = std::find_if(selected.begin(), selected.end(), [&](const Task& t) { return t.id == s.task; });
    snow_.report(workspace_, *task, out.result);
    proposals.push_back({s.name, out.command});
    proposers.push_back(&s);
  }

  const ArbitrationResult arbitration = arbiter_->arbitrate(proposals);
  output.command = arbitration.command;
  for (Slot& s : slots_) {
    const auto proposer = std::find(proposers.begin(), proposers.end(), &s);
    const bool exploited =
        proposer != proposers.end() &&
        std::find(arbitration.exploited.begin(), arbitration.exploited.end(),
                  static_cast<std::size_t>(proposer - proposers.begin())) != arbitration.exploited.end();
    if (exploited == s.exploited) continue;
    s.exploited = exploited;
    for (auto* o : observers_) o->on_exploitation(now, s.name, exploited);
  }
  return output;
}

}  // namespace mba
