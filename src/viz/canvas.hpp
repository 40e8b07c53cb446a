#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "geometry/vec2.hpp"

namespace mba::viz {

// A colour as "#rrggbb", with an opacity.
struct Colour {
  std::string hex = "#000000";
  double opacity = 1.0;
};

enum class Anchor { Start, Middle, End };

// What the pictures are drawn with, in pixels (y down). Two painters: SVG
// text, and cairo for PNG; the pictures are drawn once for both.
class Canvas {
 public:
  virtual ~Canvas() = default;
  virtual void rect(Vec2 at, Vec2 size, const Colour& fill) = 0;
  // Many filled rectangles as one shape (a map's walls).
  virtual void rects(const std::vector<std::pair<Vec2, Vec2>>& rects, const Colour& fill) = 0;
  virtual void line(Vec2 a, Vec2 b, const Colour& stroke, double width, bool dashed = false) = 0;
  virtual void polyline(const std::vector<Vec2>& points, const Colour& stroke, double width) = 0;
  virtual void circle(Vec2 centre, double radius, const Colour& fill, const Colour& stroke, double width) = 0;
  virtual void text(Vec2 at, std::string_view text, double size, const Colour& fill, Anchor anchor = Anchor::Start,
                    bool bold = false) = 0;
};

}  // namespace mba::viz
