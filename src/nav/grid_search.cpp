#include "nav/grid_search.hpp"

#include "nav/bucket_queue.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace mba::nav {

namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();

// Searches add integer costs: a straight step is kStraight units, a diagonal
// kDiagonal (sqrt 2 to five digits). With floating-point sums, paths of
// equal cost come out a rounding error apart and A* loses its tie-breaking:
// on open ground it then expands every cell between start and goal.
using Units = std::int64_t;
constexpr Units kStraight = 10000;
constexpr Units kDiagonal = 14142;
constexpr Units kNever = std::numeric_limits<Units>::max();

struct Step {
  int dx;
  int dy;
  Units units;
  double length;  // in cells
};

constexpr std::array<Step, 8> kSteps{{{1, 0, kStraight, 1.0},
                                      {-1, 0, kStraight, 1.0},
                                      {0, 1, kStraight, 1.0},
                                      {0, -1, kStraight, 1.0},
                                      {1, 1, kDiagonal, std::numbers::sqrt2},
                                      {1, -1, kDiagonal, std::numbers::sqrt2},
                                      {-1, 1, kDiagonal, std::numbers::sqrt2},
                                      {-1, -1, kDiagonal, std::numbers::sqrt2}}};

}  // namespace

// What a search knows of each cell, together and in 16 bytes: large grids
// make a search wait on memory, one cache line per neighbour at best.
// `generation` says which search wrote it, so that a reused workspace need
// not be cleared (clearing a million cells costs more than most searches);
// its top bit says the cell is closed.
struct SearchWorkspace::Node {
  static constexpr std::uint32_t kClosed = 0x80000000U;
  Units cost = kNever;
  std::int32_t parent = -1;
  std::uint32_t tag = 0;  // generation | kClosed

  [[nodiscard]] bool closed() const { return (tag & kClosed) != 0; }
  [[nodiscard]] std::uint32_t generation() const { return tag & ~kClosed; }
};

namespace {

using Node = SearchWorkspace::Node;

// The node of cell i as the current search sees it.
Node& node_of(std::vector<Node>& nodes, std::size_t i, std::uint32_t generation) {
  Node& n = nodes[i];
  if (n.generation() != generation) n = {kNever, -1, generation};
  return n;
}

// A step's cost: never less than its length, so that the octile distance
// stays an admissible and consistent heuristic.
Units step_units(Units length, float cell_cost, const SearchOptions& options) {
  return length + static_cast<Units>(std::llround(static_cast<double>(length) * options.wall_penalty * cell_cost));
}

// Calls visit(neighbour index, neighbour cell, step cost) for each cell one
// step from `c` that can be entered from it.
template <class Visit>
void for_each_neighbour(const CostMap& map, Cell c, const SearchOptions& options, Visit&& visit) {
  const OccupancyGrid& grid = map.grid();
  const int w = grid.width();
  const int h = grid.height();
  const auto at = [w](int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
  };
  const auto passable = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && map.cost_at(at(x, y)) >= 0.0F;
  };
  for (const Step& s : kSteps) {
    const int nx = c.x + s.dx;
    const int ny = c.y + s.dy;
    if (!passable(nx, ny)) continue;
    if (s.dx != 0 && s.dy != 0 && (!passable(nx, c.y) || !passable(c.x, ny))) continue;  // no corner cutting
    const std::size_t ni = at(nx, ny);
    visit(ni, Cell{nx, ny}, step_units(s.units, map.cost_at(ni), options));
  }
}

Units octile(Cell a, Cell b) {
  const Units dx = std::abs(a.x - b.x);
  const Units dy = std::abs(a.y - b.y);
  return kStraight * std::max(dx, dy) + (kDiagonal - kStraight) * std::min(dx, dy);
}

double to_metres(Units u, double resolution) { return static_cast<double>(u) * resolution / kStraight; }

// The path that `parent` links from `goal` back to `start`.
template <class Parent>
GridPath trace_back(const OccupancyGrid& grid, Cell start, Cell goal, double cost, Parent&& parent) {
  GridPath path;
  path.cost = cost;
  for (std::int32_t i = static_cast<std::int32_t>(grid.index(goal)); i >= 0; i = parent(static_cast<std::size_t>(i))) {
    path.cells.push_back(grid.cell_at(static_cast<std::size_t>(i)));
    if (path.cells.back() == start) break;
  }
  std::reverse(path.cells.begin(), path.cells.end());
  for (std::size_t i = 1; i < path.cells.size(); ++i) {
    const Cell a = path.cells[i - 1];
    const Cell b = path.cells[i];
    path.length_m += (a.x != b.x && a.y != b.y ? std::numbers::sqrt2 : 1.0) * grid.resolution();
  }
  return path;
}

// Best-first search from `start`: A* towards `goal` when one is given (the
// octile heuristic), Dijkstra otherwise. `settled(cell)` is told of each
// cell as its cost becomes final, and stops the search by returning true.
template <class Settled>
void search(const CostMap& map, Cell start, std::optional<Cell> goal, const SearchOptions& options,
            std::vector<Node>& nodes, std::uint32_t generation, Settled&& settled) {
  const OccupancyGrid& grid = map.grid();
  const auto heuristic = [&](Cell c) { return goal ? octile(c, *goal) : Units{0}; };
  // A step raises the priority by at most its cost plus the heuristic's
  // change over one step.
  const Units max_step = step_units(kDiagonal, 1.0F, options);
  BucketQueue<std::int32_t> open{max_step + (goal ? kDiagonal : 0)};
  node_of(nodes, grid.index(start), generation).cost = 0;
  open.push(heuristic(start), static_cast<std::int32_t>(grid.index(start)));
  while (!open.empty()) {
    const std::int32_t top = open.pop().second;
    const auto current = static_cast<std::size_t>(top);
    Node& node = node_of(nodes, current, generation);
    if (node.closed()) continue;  // a stale entry
    node.tag |= Node::kClosed;
    const Cell c = grid.cell_at(current);
    if (settled(c)) return;
    for_each_neighbour(map, c, options, [&](std::size_t ni, Cell n, Units step) {
      Node& next = node_of(nodes, ni, generation);
      const Units candidate = node.cost + step;
      if (next.closed() || candidate >= next.cost) return;
      next.cost = candidate;
      next.parent = top;
      open.push(candidate + heuristic(n), static_cast<std::int32_t>(ni));
    });
  }
}

}  // namespace

std::optional<Cell> nearest_traversable(const CostMap& map, Cell cell, double max_distance) {
  if (map.traversable(cell)) return cell;
  const int reach = static_cast<int>(std::ceil(max_distance / map.grid().resolution()));
  std::optional<Cell> best;
  int best_sq = reach * reach + 1;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const int sq = dx * dx + dy * dy;
      const Cell c{cell.x + dx, cell.y + dy};
      if (sq < best_sq && map.traversable(c)) {
        best = c;
        best_sq = sq;
      }
    }
  }
  return best;
}

SearchWorkspace::SearchWorkspace() = default;
SearchWorkspace::~SearchWorkspace() = default;
SearchWorkspace::SearchWorkspace(SearchWorkspace&&) noexcept = default;
SearchWorkspace& SearchWorkspace::operator=(SearchWorkspace&&) noexcept = default;

std::uint32_t SearchWorkspace::begin(std::size_t cells) {
  if (nodes_.size() != cells || generation_ + 1 >= Node::kClosed) {
    nodes_.assign(cells, Node{});
    generation_ = 0;
  }
  return ++generation_;
}

std::optional<GridPath> find_path(const CostMap& map, Cell start, Cell goal, SearchOptions options) {
  SearchWorkspace workspace;
  return find_path(map, start, goal, options, workspace);
}

std::optional<GridPath> find_path(const CostMap& map, Cell start, Cell goal, SearchOptions options,
                                  SearchWorkspace& workspace) {
  if (!map.traversable(start) || !map.traversable(goal)) return std::nullopt;
  const std::uint32_t generation = workspace.begin(map.grid().size());
  std::vector<Node>& nodes = workspace.nodes_;
  bool reached = false;
  search(map, start, goal, options, nodes, generation, [&](Cell c) { return reached = c == goal; });
  if (!reached) return std::nullopt;
  return trace_back(map.grid(), start, goal, to_metres(nodes[map.grid().index(goal)].cost, map.grid().resolution()),
                    [&](std::size_t i) { return nodes[i].parent; });
}

CostSweep::CostSweep(const CostMap& map, Cell start, SearchOptions options, std::vector<Cell> targets)
    : map_(&map), start_(start) {
  const OccupancyGrid& grid = map.grid();
  SearchWorkspace workspace;
  const std::uint32_t generation = workspace.begin(grid.size());
  std::vector<Node>& nodes = workspace.nodes_;
  if (map.traversable(start)) {
    std::vector<bool> pending(targets.empty() ? 0 : grid.size(), false);
    std::size_t left = 0;
    for (Cell t : targets) {
      if (grid.contains(t) && !pending[grid.index(t)]) {
        pending[grid.index(t)] = true;
        ++left;
      }
    }
    search(map, start, std::nullopt, options, nodes, generation, [&](Cell c) {
      if (targets.empty() || !pending[grid.index(c)]) return false;
      pending[grid.index(c)] = false;
      return --left == 0;
    });
  }
  cost_.reserve(nodes.size());
  parent_.reserve(nodes.size());
  for (const Node& n : nodes) {
    const bool settled = n.generation() == generation && n.closed();
    cost_.push_back(settled ? to_metres(n.cost, grid.resolution()) : kUnreached);
    parent_.push_back(settled ? n.parent : -1);
  }
}

bool CostSweep::reachable(Cell c) const { return map_->grid().contains(c) && cost_[index(c)] < kUnreached; }

std::optional<GridPath> CostSweep::path_to(Cell goal) const {
  if (!reachable(goal)) return std::nullopt;
  return trace_back(map_->grid(), start_, goal, cost_[index(goal)], [&](std::size_t i) { return parent_[i]; });
}

}  // namespace mba::nav
