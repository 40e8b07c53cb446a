#include "motivations/explore.hpp"

#include "motivations/framework_tasks.hpp"
#include "motivations/task_queries.hpp"

namespace mba {

Explore::Explore(Settings& s)
    : localize_(s.flag("localize", true, "asks for Localize too")),
      period_(seconds(s.number("period", 0.5, {0.01, 3600}, "seconds between its ticks"))) {}

void Explore::start(MotivationContext& c) {
  c.recommend(c.submit(std::string{tasks::kExplore}), Recommendation::Recommend);
  if (localize_) c.recommend(c.submit(std::string{tasks::kLocalize}), Recommendation::Recommend);
  tick(c);
}

void Explore::tick(MotivationContext& c) {
  const bool busy = !open_tasks(c.workspace(), tasks::kProceedTo).empty();
  if (busy && wander_) {
    if (c.workspace().find(wander_)) c.workspace().remove(wander_);
    wander_ = {};
  } else if (!busy && !wander_) {
    wander_ = c.submit(std::string{tasks::kWander});
    c.recommend(wander_, Recommendation::Recommend);
  }
}

}  // namespace mba
