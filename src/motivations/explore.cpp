#include "motivations/explore.hpp"

#include "motivations/framework_tasks.hpp"
#include "motivations/task_queries.hpp"

namespace mba {

Explore::Explore(const PluginConfig& c)
    : localize_(c.value("localize", true)), period_(seconds(c.value("period", 0.5))) {}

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
