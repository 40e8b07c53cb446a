#include "paper_problems/robot_optimum.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace mba::paper {
namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();
constexpr int kMaxTasks = 26;

// Every task set of one size gets a dense row: masks of k bits are ranked in
// colexicographic order, which is the order of their numeric values, so the
// layer is walked with Gosper's next-mask step and a counter, and a successor
// mask's rank is a sum of binomials.
class MaskRanks {
 public:
  explicit MaskRanks(int bits) : bits_(bits), binomial_(static_cast<std::size_t>((bits + 1) * (bits + 2)), 0) {
    for (int n = 0; n <= bits; ++n) {
      at(n, 0) = 1;
      for (int k = 1; k <= n; ++k) at(n, k) = at(n - 1, k - 1) + (k <= n - 1 ? at(n - 1, k) : 0);
    }
  }
  [[nodiscard]] std::size_t count(int k) const { return binomial(bits_, k); }
  [[nodiscard]] std::size_t rank(std::uint32_t mask) const {
    std::size_t r = 0;
    int j = 0;
    for (std::uint32_t m = mask; m != 0; m &= m - 1) r += binomial(std::countr_zero(m), ++j);
    return r;
  }

 private:
  [[nodiscard]] std::size_t binomial(int n, int k) const { return k > n ? 0 : binomial_[index(n, k)]; }
  std::size_t& at(int n, int k) { return binomial_[index(n, k)]; }
  [[nodiscard]] std::size_t index(int n, int k) const { return static_cast<std::size_t>(n * (bits_ + 2) + k); }
  int bits_;
  std::vector<std::size_t> binomial_;
};

std::uint32_t next_mask_of_same_size(std::uint32_t mask) {
  const std::uint32_t lowest = mask & (~mask + 1U);
  const std::uint32_t ripple = mask + lowest;
  return ripple | (((mask ^ ripple) >> 2U) / lowest);
}

// Where the robot can be, as slots of a row: nothing carried, at the start or
// where task t ended (1 + t); or carrying delivery d, at its pick-up or at the
// place of a Guard done since. Each slot has one place.
struct Slots {
  int deliveries = 0;
  int guards = 0;
  std::vector<int> place;
  [[nodiscard]] int size() const { return static_cast<int>(place.size()); }
  [[nodiscard]] int empty_after(int task) const { return 1 + task; }
  [[nodiscard]] int carrying(int d) const { return 1 + deliveries + guards + d * (1 + guards); }
  [[nodiscard]] int carrying_after_guard(int d, int g) const { return carrying(d) + 1 + g; }
};

}  // namespace

double optimal_makespan(const RobotInstance& inst) {
  const auto& w = inst.world;
  const auto index = [&](const std::string& name) {
    return static_cast<int>(std::ranges::find(w.waypoints, name) - w.waypoints.begin());
  };
  const auto travel = [&](int a, int b) {
    return a == b ? 0.0 : w.distances[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] / w.speed;
  };
  const auto& deliveries = inst.goals.deliveries;
  const auto& guards = inst.goals.guards;
  Slots slots{static_cast<int>(deliveries.size()), static_cast<int>(guards.size()), {}};
  const int tasks = slots.deliveries + slots.guards;
  if (tasks > kMaxTasks) throw std::invalid_argument("optimal_makespan: more than 26 tasks");
  slots.place.push_back(index(inst.now.at));
  for (const auto& d : deliveries) slots.place.push_back(index(d.to));
  for (const auto& g : guards) slots.place.push_back(index(g.place));
  for (const auto& d : deliveries) {
    slots.place.push_back(index(d.from));
    for (const auto& g : guards) slots.place.push_back(index(g.place));
  }
  const auto row_size = static_cast<std::size_t>(slots.size());
  const std::uint32_t all = (1U << static_cast<unsigned>(tasks)) - 1U;
  const MaskRanks ranks(tasks);

  std::vector<double> layer(row_size, kUnreached);
  layer[0] = 0.0;
  double best = kUnreached;
  for (int k = 0; k <= tasks; ++k) {
    std::vector<double> next(k < tasks ? ranks.count(k + 1) * row_size : 0, kUnreached);
    std::uint32_t mask = k == 0 ? 0U : (1U << static_cast<unsigned>(k)) - 1U;
    for (std::size_t r = 0; r < ranks.count(k); ++r, mask = k == 0 ? mask : next_mask_of_same_size(mask)) {
      double* row = &layer[r * row_size];
      if (mask == all) {
        for (int s = 0; s <= tasks; ++s) best = std::min(best, row[s]);
        continue;
      }
      // Picking a message up keeps the task set: within the row, from the
      // slots with nothing carried to the carrying ones.
      for (int s = 0; s <= tasks; ++s) {
        if (row[s] == kUnreached) continue;
        for (int d = 0; d < slots.deliveries; ++d) {
          if ((mask >> static_cast<unsigned>(d) & 1U) != 0) continue;
          const int at = slots.carrying(d);
          row[at] = std::min(
              row[at], row[s] +
                           travel(slots.place[static_cast<std::size_t>(s)], slots.place[static_cast<std::size_t>(at)]) +
                           w.message_time);
        }
      }
      for (int task = 0; task < tasks; ++task) {
        if ((mask >> static_cast<unsigned>(task) & 1U) != 0) continue;
        double* to = &next[ranks.rank(mask | 1U << static_cast<unsigned>(task)) * row_size];
        const auto relax = [&](int into, double t) { to[into] = std::min(to[into], t); };
        const auto distance_from = [&](int from, int into) {
          return row[from] +
                 travel(slots.place[static_cast<std::size_t>(from)], slots.place[static_cast<std::size_t>(into)]);
        };
        if (task < slots.deliveries) {
          const int d = task;
          const int into = slots.empty_after(d);
          for (int j = 0; j <= slots.guards; ++j)
            relax(into, distance_from(slots.carrying(d) + j, into) + w.message_time);
          continue;
        }
        const int g = task - slots.deliveries;
        const auto& guard = guards[static_cast<std::size_t>(g)];
        const double opens = guard.start - inst.now.time;
        const double closes = guard.latest_end - inst.now.time;
        const auto guard_from = [&](int from, int into) {
          if (row[from] == kUnreached) return;
          const double begin = std::max(distance_from(from, into), opens);
          if (begin + guard.duration <= closes) relax(into, begin + guard.duration);
        };
        for (int s = 0; s <= tasks; ++s) guard_from(s, slots.empty_after(task));
        for (int d = 0; d < slots.deliveries; ++d) {
          if ((mask >> static_cast<unsigned>(d) & 1U) != 0) continue;
          for (int j = 0; j <= slots.guards; ++j) guard_from(slots.carrying(d) + j, slots.carrying_after_guard(d, g));
        }
      }
    }
    layer = std::move(next);
  }
  return best;
}

}  // namespace mba::paper
