#pragma once

#include <span>
#include <vector>

#include "core/recommendation.hpp"
#include "core/sources.hpp"
#include "core/task.hpp"

namespace mba {

class TaskWorkspace;

// The sums of the recommendations a task has from each class of source.
struct Desirability {
  int rational = 0;
  int instinctual = 0;
};

[[nodiscard]] Desirability desirability_of(std::span<const SourceRecommendation> recs, const SourceRegistry& sources);

// The paper's rule: a task is selected when it is more desirable than
// undesirable, and rational sources win conflicts with instinctual ones.
// Rational sources decide whenever their sum is not zero; when it is zero
// (no rational opinion, or a tie among them) the instinctual sum decides;
// a zero there too leaves the task unselected. docs/SELECTION.md has the
// whole truth table.
[[nodiscard]] bool is_selected(Desirability d);

// The tasks to accomplish now: the open tasks that the rule selects, in id order.
[[nodiscard]] std::vector<Task> select_tasks(const TaskWorkspace& workspace);
// The same into `out`, reusing its storage: a decision cycle runs many times
// a second, and reallocating thousands of tasks each time costs more than
// the selection itself.
void select_tasks(const TaskWorkspace& workspace, std::vector<Task>& out);

}  // namespace mba
