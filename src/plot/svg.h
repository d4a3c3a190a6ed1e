// A minimal SVG document builder. Numbers are printed with a fixed number of
// decimals, so the same drawing always gives the same bytes.
#pragma once
#include <string>
#include <string_view>

namespace tetfront::plot {

// Escapes &, <, > and " for SVG text and attribute values.
std::string escape_xml(std::string_view text);

// A coordinate or length with two decimals ("12.50").
std::string svg_number(double value);

class SvgDocument {
 public:
  // An SVG of `width` x `height` pixels on a white background.
  SvgDocument(int width, int height);

  // Text anchored at (x, y); `anchor` is "start", "middle" or "end".
  // `rotate_deg` rotates it about (x, y).
  void text(double x, double y, std::string_view content, double font_size,
            std::string_view anchor = "start", double rotate_deg = 0);
  void line(double x1, double y1, double x2, double y2, std::string_view stroke,
            double stroke_width = 1);
  void rect(double x, double y, double width, double height, std::string_view fill,
            std::string_view stroke = "none", double stroke_width = 0);
  // A closed polygon through the (x, y) pairs xy[0..2n).
  void polygon(const double* xy, int n, std::string_view fill, std::string_view stroke,
               double stroke_width);

  // The whole document, ending with "</svg>\n".
  std::string str() const;

 private:
  std::string body_;
  int width_, height_;
};

}  // namespace tetfront::plot
