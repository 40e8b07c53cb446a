#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "nav/distance_table.hpp"
#include "nav/waypoints.hpp"

namespace mba::evaluation {

// A map's places (its waypoints and the dock, by the names scenario files
// use) and the shortest-path distance between every two of them.
class PlaceDistances {
 public:
  explicit PlaceDistances(const std::filesystem::path& waypoints_file);

  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  [[nodiscard]] const nav::WaypointMap& places() const { return places_; }
  // The waypoints' names in file order, without the dock.
  [[nodiscard]] const std::vector<std::string>& waypoints() const { return waypoints_; }
  // Metres along the shortest path; nothing when no path joins them or a
  // name is unknown.
  [[nodiscard]] std::optional<double> metres(const std::string& from, const std::string& to) const;
  // The longest of the shortest paths between two places: crossing the map.
  [[nodiscard]] double diameter() const { return diameter_; }

 private:
  std::filesystem::path file_;
  nav::WaypointMap places_;
  std::vector<std::string> waypoints_;
  std::optional<nav::DistanceTable> table_;
  double diameter_ = 0.0;
};

}  // namespace mba::evaluation
