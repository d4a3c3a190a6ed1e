#include "plot/svg.h"

#include <cstdio>

namespace tetfront::plot {

std::string escape_xml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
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

std::string svg_number(double value) {
  char buffer[32];
  // -0.00 and 0.00 must print alike, or equal drawings could differ in bytes.
  std::snprintf(buffer, sizeof buffer, "%.2f", value == 0 ? 0.0 : value);
  std::string text = buffer;
  return text == "-0.00" ? "0.00" : text;
}

SvgDocument::SvgDocument(int width, int height) : width_(width), height_(height) {
  rect(0, 0, width, height, "white");
}

void SvgDocument::text(double x, double y, std::string_view content, double font_size,
                       std::string_view anchor, double rotate_deg) {
  body_ += "<text x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" font-size=\"" +
           svg_number(font_size) + "\" text-anchor=\"" + std::string(anchor) + "\"";
  if (rotate_deg != 0)
    body_ += " transform=\"rotate(" + svg_number(rotate_deg) + " " + svg_number(x) + " " +
             svg_number(y) + ")\"";
  body_ += ">" + escape_xml(content) + "</text>\n";
}

void SvgDocument::line(double x1, double y1, double x2, double y2, std::string_view stroke,
                       double stroke_width) {
  body_ += "<line x1=\"" + svg_number(x1) + "\" y1=\"" + svg_number(y1) + "\" x2=\"" +
           svg_number(x2) + "\" y2=\"" + svg_number(y2) + "\" stroke=\"" +
           std::string(stroke) + "\" stroke-width=\"" + svg_number(stroke_width) + "\"/>\n";
}

void SvgDocument::rect(double x, double y, double width, double height, std::string_view fill,
                       std::string_view stroke, double stroke_width) {
  body_ += "<rect x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" width=\"" +
           svg_number(width) + "\" height=\"" + svg_number(height) + "\" fill=\"" +
           std::string(fill) + "\"";
  if (stroke != "none")
    body_ += " stroke=\"" + std::string(stroke) + "\" stroke-width=\"" +
             svg_number(stroke_width) + "\"";
  body_ += "/>\n";
}

void SvgDocument::polygon(const double* xy, int n, std::string_view fill,
                          std::string_view stroke, double stroke_width) {
  body_ += "<polygon points=\"";
  for (int i = 0; i < n; ++i) {
    if (i > 0) body_ += ' ';
    body_ += svg_number(xy[2 * i]) + "," + svg_number(xy[2 * i + 1]);
  }
  body_ += "\" fill=\"" + std::string(fill) + "\" stroke=\"" + std::string(stroke) +
           "\" stroke-width=\"" + svg_number(stroke_width) + "\"/>\n";
}

std::string SvgDocument::str() const {
  const std::string w = std::to_string(width_), h = std::to_string(height_);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
         "\" viewBox=\"0 0 " + w + " " + h +
         "\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n" + body_ + "</svg>\n";
}

}  // namespace tetfront::plot
