#pragma once

// A map's waypoints, an application and the world model the motivations
// see: what a test that ticks motivations by hand stands on. The office and
// the paper's application unless the test names others (the conference
// floor and the Challenge, say). A fixture derives from it (after
// ::testing::Test), so that its members are made before the fixture's own.
#include <filesystem>
#include <optional>

#include "application/paper_application.hpp"
#include "motivations/world_model.hpp"
#include "nav/cost_map.hpp"
#include "nav/sweep_cache.hpp"
#include "nav/waypoints.hpp"

namespace mba::test {

struct WorldFiles {
  std::filesystem::path waypoints = MBA_SOURCE_DIR "/maps/office.waypoints.yaml";
  std::filesystem::path application;  // empty: the paper's
  // Where the robot stands at first; none: at the dock.
  std::optional<Vec2> start = Vec2{3.25, 4.5};  // by the office's p1
};

// The conference floor and the AAAI Challenge application, as shipped.
inline WorldFiles challenge_files() {
  return {MBA_SOURCE_DIR "/maps/conference.waypoints.yaml", MBA_SOURCE_DIR "/applications/challenge.yaml",
          std::nullopt};
}

struct OfficeWorld {
  explicit OfficeWorld(const WorldFiles& files = {})
      : places(nav::load_waypoints(files.waypoints)), application(app::application_or_paper(files.application)) {}

  nav::WaypointMap places;
  nav::CostMap costs{places.map.grid, {.robot_radius = 0.32}};
  app::Application application;
  nav::SweepCache sweeps{costs};
  WorldModel world{places, costs, application, sweeps};
};

}  // namespace mba::test
