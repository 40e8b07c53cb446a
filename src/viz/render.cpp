#include "viz/render.hpp"

#include <cmath>
#include <fstream>

#include "io/file_error.hpp"
#include "nav/map_io.hpp"
#include "viz/cairo_canvas.hpp"
#include "viz/pictures.hpp"
#include "viz/svg_canvas.hpp"

namespace mba::viz {

namespace {

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw FileError(file, "cannot write the picture");
}

template <class Draw>
void draw_both(const std::filesystem::path& base, Size size, std::string_view title, bool png, Draw&& draw) {
  SvgCanvas svg{size.width, size.height, title};
  draw(svg);
  write_text(base.string() + ".svg", svg.finish());
  if (!png) return;
  CairoCanvas image{static_cast<int>(std::ceil(size.width)), static_cast<int>(std::ceil(size.height))};
  draw(image);
  image.write_png(base.string() + ".png");
}

void draw_run(const std::filesystem::path& run_dir, const RunRecord& run, const nav::OccupancyGrid& grid, bool png) {
  draw_both(run_dir / "map", map_picture_size(grid), run.scenario + " — map", png,
            [&](Canvas& c) { draw_map_picture(run, grid, c); });
  draw_both(run_dir / "timeline", timeline_size(run), run.scenario + " — timeline", png,
            [&](Canvas& c) { draw_timeline(run, c); });
}

}  // namespace

void render_run(const std::filesystem::path& run_dir, bool png) {
  const RunRecord run = read_run(run_dir / "events.jsonl");
  nav::LoadedMap map;
  try {
    map = nav::load_map(run.map_file);
  } catch (const FileError& e) {
    throw FileError(run_dir / "events.jsonl", std::string{"the run's map: "} + e.what());
  }
  draw_run(run_dir, run, map.grid, png);
}

void render_run(const std::filesystem::path& run_dir, bool png, const nav::OccupancyGrid& grid) {
  draw_run(run_dir, read_run(run_dir / "events.jsonl"), grid, png);
}

}  // namespace mba::viz
