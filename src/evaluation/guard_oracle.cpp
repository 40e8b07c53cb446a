#include "evaluation/guard_oracle.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <set>

#include "application/paper_application.hpp"

namespace mba::evaluation {

namespace {

// Times in the oracle are sums of a few doubles: a chain that fits exactly
// must not be refused for a rounding error.
constexpr double kEpsilon = 1e-6;

}  // namespace

OracleTasks oracle_tasks(const std::vector<UserRequest>& requests) {
  // A Guard cancelled before its end, or a delivery cancelled at all, is out.
  std::set<std::string> cancelled_deliveries;
  std::vector<std::pair<std::string, double>> cancels;
  for (const auto& r : requests) {
    if (const auto* c = std::get_if<CancelRequest>(&r.what)) {
      cancels.emplace_back(c->id, to_seconds(r.at));
      cancelled_deliveries.insert(c->id);
    }
  }
  const auto cancelled_before = [&](const std::string& id, double t) {
    return std::any_of(cancels.begin(), cancels.end(), [&](const auto& c) { return c.first == id && c.second < t; });
  };
  OracleTasks tasks;
  for (const auto& r : requests) {
    const auto* t = std::get_if<TaskRequest>(&r.what);
    if (t == nullptr) continue;
    const auto place = [&](const char* name) { return t->params.get<WaypointRef>(name)->name; };
    if (t->type == app::kGuardType) {
      OracleGuard guard{r.id, place("area"), to_seconds(r.at), to_seconds(*t->params.get<TimePoint>("start")),
                        to_seconds(*t->params.get<Duration>("duration"))};
      if (!cancelled_before(r.id, guard.end_s())) tasks.guards.push_back(std::move(guard));
    } else if (t->type == app::kDeliveryType) {
      if (!cancelled_deliveries.contains(r.id))
        tasks.deliveries.push_back({r.id, place("from"), place("to"), to_seconds(r.at)});
    }
  }
  return tasks;
}

GuardBound guards_upper_bound(const std::vector<OracleGuard>& guards, const TravelMetres& metres, double top_speed) {
  // Only Guards requested by their start can be kept; sorted by start (then
  // end, then id, so that ties break the same way every time).
  std::vector<OracleGuard> g;
  std::copy_if(guards.begin(), guards.end(), std::back_inserter(g),
               [](const OracleGuard& x) { return x.requested_s <= x.start_s + kEpsilon; });
  std::sort(g.begin(), g.end(), [](const OracleGuard& a, const OracleGuard& b) {
    if (a.start_s != b.start_s) return a.start_s < b.start_s;
    if (a.end_s() != b.end_s()) return a.end_s() < b.end_s();
    return a.id < b.id;
  });
  const std::size_t n = g.size();
  if (n == 0) return {};

  // State (j, r): the chain's last Guard is j, and r is the Guard of the
  // current stay at j's area that ends last (when the robot can leave).
  // best[j][r] is the longest such chain; from[j][r] the state before it.
  constexpr int kNone = -1;
  std::vector<std::vector<int>> best(n, std::vector<int>(n, kNone));
  std::vector<std::vector<std::pair<int, int>>> from(n, std::vector<std::pair<int, int>>(n, {kNone, kNone}));
  for (std::size_t j = 0; j < n; ++j) best[j][j] = 1;

  const auto improve = [&](std::size_t k, std::size_t r, int length, std::size_t j, std::size_t jr) {
    if (length > best[k][r]) {
      best[k][r] = length;
      from[k][r] = {static_cast<int>(j), static_cast<int>(jr)};
    }
  };
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t r = 0; r <= j; ++r) {
      if (best[j][r] == kNone) continue;
      const double leave = g[r].end_s();
      for (std::size_t k = j + 1; k < n; ++k) {
        if (g[k].area == g[j].area) {
          improve(k, g[k].end_s() > leave ? k : r, best[j][r] + 1, j, r);
          continue;
        }
        const auto d = metres(g[j].area, g[k].area);
        if (!d) continue;
        if (std::max(leave, g[k].requested_s) + *d / top_speed <= g[k].start_s + kEpsilon)
          improve(k, k, best[j][r] + 1, j, r);
      }
    }
  }

  GuardBound bound;
  std::pair<int, int> at{kNone, kNone};
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t r = 0; r <= j; ++r) {
      if (best[j][r] > bound.keepable) {
        bound.keepable = best[j][r];
        at = {static_cast<int>(j), static_cast<int>(r)};
      }
    }
  }
  for (; at.first != kNone; at = from[static_cast<std::size_t>(at.first)][static_cast<std::size_t>(at.second)])
    bound.chain.push_back(g[static_cast<std::size_t>(at.first)].id);
  std::reverse(bound.chain.begin(), bound.chain.end());
  return bound;
}

double deliveries_lower_bound_s(const std::vector<OracleDelivery>& deliveries, const TravelMetres& metres,
                                double top_speed, double message_seconds) {
  double latest = 0.0;
  for (const auto& d : deliveries) {
    const auto trip = d.from == d.to ? std::optional<double>{0.0} : metres(d.from, d.to);
    if (!trip) return std::numeric_limits<double>::infinity();
    latest = std::max(latest, d.requested_s + *trip / top_speed + 2.0 * message_seconds);
  }
  return latest;
}

}  // namespace mba::evaluation
