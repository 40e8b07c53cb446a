#include "motivations/requests.hpp"

namespace mba {

TaskRequest to_task_request(const GuardRequest& g) {
  return {"Guard", {{"area", WaypointRef{g.area}}, {"start", g.start}, {"duration", g.duration}}, g.priority};
}

TaskRequest to_task_request(const DeliverRequest& d) {
  return {"Deliver-Message", {{"from", WaypointRef{d.from}}, {"to", WaypointRef{d.to}}}, d.priority};
}

}  // namespace mba
