#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "motivations/requests.hpp"

namespace mba::evaluation {

// A Guard as the oracle sees it: where, when it was requested, its period.
struct OracleGuard {
  std::string id;
  std::string area;
  double requested_s = 0.0;
  double start_s = 0.0;
  double duration_s = 0.0;

  [[nodiscard]] double end_s() const { return start_s + duration_s; }
};

struct OracleDelivery {
  std::string id;
  std::string from;
  std::string to;
  double requested_s = 0.0;
};

// The tasks a scenario's requests ask for, leaving out those a later request
// cancels: no robot can be expected to keep them.
struct OracleTasks {
  std::vector<OracleGuard> guards;
  std::vector<OracleDelivery> deliveries;
};
[[nodiscard]] OracleTasks oracle_tasks(const std::vector<UserRequest>& requests);

// Metres along the shortest path between two places; nothing when none.
using TravelMetres = std::function<std::optional<double>(const std::string& from, const std::string& to)>;

struct GuardBound {
  int keepable = 0;
  std::vector<std::string> chain;  // the ids of one largest set, in time order
};

// An upper bound, computed offline, on how many Guards any robot can keep on
// time: it travels at `top_speed` along the shortest paths, pursues a Guard
// only once it is requested, and must be at the area from the start to the
// end. The first Guard of a chain can be reached from anywhere (a bound
// needs no assumption of where the robot is) once requested, so it is
// feasible when requested no later than its start; Guard j can follow
// Guard i when max(end_i, requested_j) + travel(area_i, area_j) / top_speed
// <= start_j; Guards at the same area are kept together by staying there,
// even when their periods overlap (then the robot leaves at the later end).
// The largest chain, by dynamic programming over the Guards sorted by start.
[[nodiscard]] GuardBound guards_upper_bound(const std::vector<OracleGuard>& guards, const TravelMetres& metres,
                                            double top_speed);

// A lower bound on when the last delivery can be done: for each, its request
// plus the trip from `from` to `to` at `top_speed` plus getting and giving
// the message; the latest of these. Zero with no deliveries; infinity when
// some trip has no path.
[[nodiscard]] double deliveries_lower_bound_s(const std::vector<OracleDelivery>& deliveries, const TravelMetres& metres,
                                              double top_speed, double message_seconds = 5.0);

}  // namespace mba::evaluation
