#include "core/selection.hpp"

#include "core/task_workspace.hpp"

namespace mba {

Desirability desirability_of(std::span<const SourceRecommendation> recs, const SourceRegistry& sources) {
  Desirability d;
  for (const auto& r : recs) {
    int& sum = sources.info(r.source).kind == SourceKind::Rational ? d.rational : d.instinctual;
    sum += value_of(r.value);
  }
  return d;
}

bool is_selected(Desirability d) {
  if (d.rational != 0) return d.rational > 0;
  return d.instinctual > 0;
}

void select_tasks(const TaskWorkspace& workspace, std::vector<Task>& out) {
  std::size_t count = 0;
  workspace.visit_open([&](const Task& task, std::span<const SourceRecommendation> recs) {
    if (!is_selected(desirability_of(recs, workspace.sources()))) return;
    if (count < out.size()) {
      out[count] = task;  // assignment keeps the element's allocations
    } else {
      out.push_back(task);
    }
    ++count;
  });
  out.resize(count);
}

std::vector<Task> select_tasks(const TaskWorkspace& workspace) {
  std::vector<Task> selected;
  select_tasks(workspace, selected);
  return selected;
}

}  // namespace mba
