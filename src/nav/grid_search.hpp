#pragma once

#include <optional>
#include <vector>

#include "nav/cost_map.hpp"

namespace mba::nav {

// How a search weighs a step: its length in metres times
// (1 + wall_penalty * cost of the cell entered). With no penalty a search
// finds the shortest path; with one, paths keep away from walls. Costs are
// added in fixed point (diagonals count 1.4142 cells), so equal paths tie
// exactly.
struct SearchOptions {
  double wall_penalty = 0.0;
};

struct GridPath {
  std::vector<Cell> cells;  // start to goal
  double cost = 0.0;        // what the search minimised
  double length_m = 0.0;    // the path's length through the cell centres
};

// The scratch memory of searches, kept between them: a robot replans often,
// and allocating and clearing a node per cell of a large map each time
// costs more than the search. Not thread-safe; one per planning thread.
class SearchWorkspace {
 public:
  struct Node;
  SearchWorkspace();
  ~SearchWorkspace();
  SearchWorkspace(SearchWorkspace&&) noexcept;
  SearchWorkspace& operator=(SearchWorkspace&&) noexcept;

 private:
  friend std::optional<GridPath> find_path(const CostMap&, Cell, Cell, SearchOptions, SearchWorkspace&);
  friend class CostSweep;
  std::uint32_t begin(std::size_t cells);
  std::vector<Node> nodes_;
  std::uint32_t generation_ = 0;
};

// 8-connected A* with the octile distance as heuristic (admissible: every
// step costs at least its length). Diagonal steps do not cut corners.
// Nothing when start or goal is not traversable or no path joins them.
[[nodiscard]] std::optional<GridPath> find_path(const CostMap& map, Cell start, Cell goal, SearchOptions options = {});
[[nodiscard]] std::optional<GridPath> find_path(const CostMap& map, Cell start, Cell goal, SearchOptions options,
                                                SearchWorkspace& workspace);

// The traversable cell nearest to `cell` (itself if it is one), within
// `max_distance` metres: where to start a plan when the robot stands a
// little too close to a wall for its inflated map.
[[nodiscard]] std::optional<Cell> nearest_traversable(const CostMap& map, Cell cell, double max_distance);

// Dijkstra from one cell: the cost to reach each cell (infinity where
// unreachable) and the predecessor on a cheapest path. Given `targets`, it
// stops once all of them are settled: the costs of the cells settled by
// then are final, the others read as unreachable.
class CostSweep {
 public:
  CostSweep(const CostMap& map, Cell start, SearchOptions options = {}, std::vector<Cell> targets = {});
  [[nodiscard]] double cost_to(Cell c) const { return cost_[index(c)]; }
  [[nodiscard]] bool reachable(Cell c) const;
  // The cheapest path from the start to `goal`; nothing if unreachable.
  [[nodiscard]] std::optional<GridPath> path_to(Cell goal) const;

 private:
  [[nodiscard]] std::size_t index(Cell c) const { return map_->grid().index(c); }
  const CostMap* map_;
  Cell start_;
  std::vector<double> cost_;
  std::vector<std::int32_t> parent_;
};

}  // namespace mba::nav
