#pragma once

#include <optional>
#include <vector>

#include "nav/distance_field.hpp"
#include "sim/door.hpp"
#include "sim/people.hpp"

namespace mba::sim {

// What the robot moves in: the static map, and the people and doors that
// change with time.
class World {
 public:
  World(nav::OccupancyGrid map, std::vector<Person> people = {}, std::vector<Door> doors = {});

  [[nodiscard]] const nav::OccupancyGrid& map() const { return map_; }
  [[nodiscard]] const std::vector<Person>& people() const { return people_; }
  [[nodiscard]] const std::vector<Door>& doors() const { return doors_; }

  // How far a disc centred at p is from touching anything at time t: walls
  // (and unknown space and the map's edge), people, closed doors. Negative
  // when it overlaps.
  [[nodiscard]] double clearance(Vec2 p, double radius, TimePoint t) const;

  // The range to the first thing a ray from `origin` along `heading` (or
  // the unit vector `direction`) hits at time t, up to `max_range`.
  [[nodiscard]] double cast_ray(Vec2 origin, double heading, double max_range, TimePoint t) const;
  [[nodiscard]] double cast_ray(Vec2 origin, Vec2 direction, double max_range, TimePoint t) const;

 private:
  [[nodiscard]] double cast_ray_on_map(Vec2 origin, Vec2 direction, double max_range) const;
  [[nodiscard]] double distance_to_walls(Vec2 p, double reach) const;

  nav::OccupancyGrid map_;
  nav::DistanceField walls_;
  std::vector<Person> people_;
  std::vector<Door> doors_;
};

}  // namespace mba::sim
