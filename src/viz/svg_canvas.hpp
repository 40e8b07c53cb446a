#pragma once

#include <sstream>

#include "viz/canvas.hpp"

namespace mba::viz {

// Writes SVG 1.1, with text as text (searchable, and the same bytes for the
// same drawing).
class SvgCanvas final : public Canvas {
 public:
  SvgCanvas(double width, double height, std::string_view title);
  void rect(Vec2 at, Vec2 size, const Colour& fill) override;
  void rects(const std::vector<std::pair<Vec2, Vec2>>& rects, const Colour& fill) override;
  void line(Vec2 a, Vec2 b, const Colour& stroke, double width, bool dashed) override;
  void polyline(const std::vector<Vec2>& points, const Colour& stroke, double width) override;
  void circle(Vec2 centre, double radius, const Colour& fill, const Colour& stroke, double width) override;
  void text(Vec2 at, std::string_view text, double size, const Colour& fill, Anchor anchor, bool bold) override;

  [[nodiscard]] std::string finish();

 private:
  std::ostringstream out_;
};

// Escapes &, <, > and quotes for XML.
[[nodiscard]] std::string xml_escape(std::string_view text);

}  // namespace mba::viz
