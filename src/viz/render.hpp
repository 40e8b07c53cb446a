#pragma once

#include <filesystem>

#include "nav/occupancy_grid.hpp"

namespace mba::viz {

// Draws map.svg and timeline.svg (and, with `png`, map.png and
// timeline.png) into a run's folder from its events.jsonl. The same log
// gives the same files. Throws FileError for a folder without a readable
// log or whose map cannot be read.
void render_run(const std::filesystem::path& run_dir, bool png = false);
// The same, with the run's map as the run had it loaded (not read again).
void render_run(const std::filesystem::path& run_dir, bool png, const nav::OccupancyGrid& grid);

}  // namespace mba::viz
