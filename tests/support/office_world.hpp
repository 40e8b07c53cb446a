#pragma once

// The office's waypoints, the paper's application and the world model the
// motivations see: what a test that ticks motivations by hand stands on.
// A fixture derives from it (after ::testing::Test), so that its members
// are made before the fixture's own.
#include "application/paper_application.hpp"
#include "motivations/world_model.hpp"
#include "nav/cost_map.hpp"
#include "nav/sweep_cache.hpp"
#include "nav/waypoints.hpp"

namespace mba::test {

struct OfficeWorld {
  nav::WaypointMap places = nav::load_waypoints(MBA_SOURCE_DIR "/maps/office.waypoints.yaml");
  nav::CostMap costs{places.map.grid, {.robot_radius = 0.32}};
  app::Application application = app::paper_application();
  nav::SweepCache sweeps{costs};
  WorldModel world{places, costs, application, sweeps};
};

}  // namespace mba::test
