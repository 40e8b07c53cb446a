#include "viz/svg_canvas.hpp"

#include <fmt/format.h>

namespace mba::viz {

namespace {

std::string paint(const char* what, const Colour& c) {
  if (c.opacity >= 1.0) return fmt::format("{}=\"{}\"", what, c.hex);
  return fmt::format("{0}=\"{1}\" {0}-opacity=\"{2:.2f}\"", what, c.hex, c.opacity);
}

std::string num(double v) { return fmt::format("{:.1f}", v); }

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgCanvas::SvgCanvas(double width, double height, std::string_view title) {
  out_ << fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n<title>{2}</title>\n"
      "<rect x=\"0\" y=\"0\" width=\"{0}\" height=\"{1}\" fill=\"#ffffff\"/>\n",
      num(width), num(height), xml_escape(title));
}

void SvgCanvas::rect(Vec2 at, Vec2 size, const Colour& fill) {
  out_ << fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" {}/>\n", num(at.x), num(at.y), num(size.x),
                      num(size.y), paint("fill", fill));
}

void SvgCanvas::rects(const std::vector<std::pair<Vec2, Vec2>>& rects, const Colour& fill) {
  out_ << "<path d=\"";
  for (const auto& [at, size] : rects) {
    out_ << fmt::format("M{} {}h{}v{}h{}z", num(at.x), num(at.y), num(size.x), num(size.y), num(-size.x));
  }
  out_ << "\" " << paint("fill", fill) << "/>\n";
}

void SvgCanvas::line(Vec2 a, Vec2 b, const Colour& stroke, double width, bool dashed) {
  out_ << fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {} stroke-width=\"{}\"{}/>\n", num(a.x), num(a.y),
                      num(b.x), num(b.y), paint("stroke", stroke), num(width),
                      dashed ? " stroke-dasharray=\"4 3\"" : "");
}

void SvgCanvas::polyline(const std::vector<Vec2>& points, const Colour& stroke, double width) {
  if (points.size() < 2) return;
  out_ << "<polyline fill=\"none\" points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) out_ << (i ? " " : "") << num(points[i].x) << ',' << num(points[i].y);
  out_ << fmt::format("\" {} stroke-width=\"{}\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n",
                      paint("stroke", stroke), num(width));
}

void SvgCanvas::circle(Vec2 centre, double radius, const Colour& fill, const Colour& stroke, double width) {
  out_ << fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {} {} stroke-width=\"{}\"/>\n", num(centre.x),
                      num(centre.y), num(radius), paint("fill", fill), paint("stroke", stroke), num(width));
}

void SvgCanvas::text(Vec2 at, std::string_view text, double size, const Colour& fill, Anchor anchor, bool bold) {
  const char* a = anchor == Anchor::Start ? "start" : anchor == Anchor::Middle ? "middle" : "end";
  out_ << fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{}\"{} {}>{}</text>\n", num(at.x),
                      num(at.y), num(size), a, bold ? " font-weight=\"bold\"" : "", paint("fill", fill),
                      xml_escape(text));
}

std::string SvgCanvas::finish() {
  out_ << "</svg>\n";
  return out_.str();
}

}  // namespace mba::viz
