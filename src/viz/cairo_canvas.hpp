#pragma once

#include <filesystem>
#include <memory>

#include "viz/canvas.hpp"

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace mba::viz {

// Paints with cairo into an image, for PNG files.
class CairoCanvas final : public Canvas {
 public:
  CairoCanvas(int width, int height);
  ~CairoCanvas() override;
  CairoCanvas(const CairoCanvas&) = delete;
  CairoCanvas& operator=(const CairoCanvas&) = delete;

  void rect(Vec2 at, Vec2 size, const Colour& fill) override;
  void rects(const std::vector<std::pair<Vec2, Vec2>>& rects, const Colour& fill) override;
  void line(Vec2 a, Vec2 b, const Colour& stroke, double width, bool dashed) override;
  void polyline(const std::vector<Vec2>& points, const Colour& stroke, double width) override;
  void circle(Vec2 centre, double radius, const Colour& fill, const Colour& stroke, double width) override;
  void text(Vec2 at, std::string_view text, double size, const Colour& fill, Anchor anchor, bool bold) override;

  // Throws FileError when the file cannot be written.
  void write_png(const std::filesystem::path& file) const;

 private:
  void set(const Colour& c);
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

}  // namespace mba::viz
