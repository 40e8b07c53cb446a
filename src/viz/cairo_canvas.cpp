#include "viz/cairo_canvas.hpp"

#include <cairo.h>

#include <string>

#include "io/file_error.hpp"

namespace mba::viz {

CairoCanvas::CairoCanvas(int width, int height)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height)), cr_(cairo_create(surface_)) {
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

CairoCanvas::~CairoCanvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void CairoCanvas::set(const Colour& c) {
  const unsigned v = static_cast<unsigned>(std::stoul(c.hex.substr(1), nullptr, 16));
  cairo_set_source_rgba(cr_, ((v >> 16) & 0xFF) / 255.0, ((v >> 8) & 0xFF) / 255.0, (v & 0xFF) / 255.0, c.opacity);
}

void CairoCanvas::rect(Vec2 at, Vec2 size, const Colour& fill) {
  set(fill);
  cairo_rectangle(cr_, at.x, at.y, size.x, size.y);
  cairo_fill(cr_);
}

void CairoCanvas::rects(const std::vector<std::pair<Vec2, Vec2>>& rects, const Colour& fill) {
  set(fill);
  for (const auto& [at, size] : rects) cairo_rectangle(cr_, at.x, at.y, size.x, size.y);
  cairo_fill(cr_);
}

void CairoCanvas::line(Vec2 a, Vec2 b, const Colour& stroke, double width, bool dashed) {
  set(stroke);
  cairo_set_line_width(cr_, width);
  const double dash[] = {4.0, 3.0};
  cairo_set_dash(cr_, dash, dashed ? 2 : 0, 0);
  cairo_move_to(cr_, a.x, a.y);
  cairo_line_to(cr_, b.x, b.y);
  cairo_stroke(cr_);
  cairo_set_dash(cr_, nullptr, 0, 0);
}

void CairoCanvas::polyline(const std::vector<Vec2>& points, const Colour& stroke, double width) {
  if (points.size() < 2) return;
  set(stroke);
  cairo_set_line_width(cr_, width);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
  cairo_move_to(cr_, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr_, points[i].x, points[i].y);
  cairo_stroke(cr_);
}

void CairoCanvas::circle(Vec2 centre, double radius, const Colour& fill, const Colour& stroke, double width) {
  cairo_new_sub_path(cr_);  // or the arc would be joined to the last point drawn
  cairo_arc(cr_, centre.x, centre.y, radius, 0.0, 6.283185307179586);
  set(fill);
  cairo_fill_preserve(cr_);
  set(stroke);
  cairo_set_line_width(cr_, width);
  cairo_stroke(cr_);
}

void CairoCanvas::text(Vec2 at, std::string_view text, double size, const Colour& fill, Anchor anchor, bool bold) {
  const std::string s{text};
  cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, s.c_str(), &extents);
  const double shift = anchor == Anchor::Start    ? 0.0
                       : anchor == Anchor::Middle ? extents.x_advance / 2
                                                  : extents.x_advance;
  set(fill);
  cairo_move_to(cr_, at.x - shift, at.y);
  cairo_show_text(cr_, s.c_str());
}

void CairoCanvas::write_png(const std::filesystem::path& file) const {
  cairo_surface_flush(surface_);
  if (cairo_surface_write_to_png(surface_, file.c_str()) != CAIRO_STATUS_SUCCESS) {
    throw FileError(file, "cannot write the PNG file");
  }
}

}  // namespace mba::viz
