#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/pose.hpp"

namespace mba::nav {

struct Cell {
  int x = 0;
  int y = 0;
  friend constexpr bool operator==(Cell, Cell) = default;
};

// A 2D occupancy grid as ROS keeps one: cell (0, 0) is the lower-left corner
// of the map, at `origin`; values are -1 (unknown) or 0 (free) to 100
// (occupied).
class OccupancyGrid {
 public:
  static constexpr std::int8_t kUnknown = -1;
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;

  OccupancyGrid() = default;
  // Throws std::invalid_argument for a size that is not positive.
  OccupancyGrid(int width, int height, double resolution, Pose2 origin = {}, std::int8_t fill = kFree);

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] double resolution() const { return resolution_; }
  [[nodiscard]] const Pose2& origin() const { return origin_; }
  [[nodiscard]] std::size_t size() const { return cells_.size(); }

  [[nodiscard]] bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  [[nodiscard]] std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(c.x);
  }
  [[nodiscard]] Cell cell_at(std::size_t index) const {
    return {static_cast<int>(index % static_cast<std::size_t>(width_)),
            static_cast<int>(index / static_cast<std::size_t>(width_))};
  }
  [[nodiscard]] std::int8_t at(Cell c) const { return cells_[index(c)]; }
  void set(Cell c, std::int8_t value) { cells_[index(c)] = value; }
  [[nodiscard]] const std::vector<std::int8_t>& data() const { return cells_; }

  // What a value means, in one place: occupied at or above 50; free below
  // it; unknown (negative) is neither, and counts as blocked for anything
  // that must not drive there.
  [[nodiscard]] static constexpr bool is_occupied_value(std::int8_t v) { return v >= 50; }
  [[nodiscard]] static constexpr bool is_free_value(std::int8_t v) { return v >= 0 && !is_occupied_value(v); }
  [[nodiscard]] bool is_free(Cell c) const { return contains(c) && is_free_value(at(c)); }

  // The map frame (metres) against grid coordinates (cells, continuous).
  // Inline: they run twice for every laser beam and once per particle.
  [[nodiscard]] Vec2 to_grid(Vec2 world) const {
    const Vec2 d = world - origin_.position;
    return Vec2{cos_yaw_ * d.x + sin_yaw_ * d.y, -sin_yaw_ * d.x + cos_yaw_ * d.y} * (1.0 / resolution_);
  }
  [[nodiscard]] Vec2 to_world(Vec2 grid) const {
    const Vec2 g = grid * resolution_;
    return origin_.position + Vec2{cos_yaw_ * g.x - sin_yaw_ * g.y, sin_yaw_ * g.x + cos_yaw_ * g.y};
  }
  [[nodiscard]] std::optional<Cell> cell_of(Vec2 world) const;
  [[nodiscard]] Vec2 center_of(Cell c) const;
  [[nodiscard]] double width_m() const { return width_ * resolution_; }
  [[nodiscard]] double height_m() const { return height_ * resolution_; }

  friend bool operator==(const OccupancyGrid& a, const OccupancyGrid& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.resolution_ == b.resolution_ && a.origin_ == b.origin_ &&
           a.cells_ == b.cells_;
  }

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  Pose2 origin_;
  // The origin's rotation, computed once: conversions run for every laser
  // beam and every particle.
  double cos_yaw_ = 1.0;
  double sin_yaw_ = 0.0;
  std::vector<std::int8_t> cells_;
};

}  // namespace mba::nav
