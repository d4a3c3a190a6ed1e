#include "plot/slice_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "plot/svg.h"

namespace tetfront::plot {
namespace {

constexpr double kDrawSize = 560;  // the longer side of the section's drawing
constexpr double kMargin = 52, kTitleHeight = 40, kLegendWidth = 130;

std::string format(const char* fmt, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, value);
  return buffer;
}

// The plane's two in-plane coordinates, as drawn horizontally and vertically.
std::array<int, 2> view_axes(int axis) {
  if (axis == 0) return {1, 2};
  if (axis == 1) return {0, 2};
  return {0, 1};
}

// Orders a convex polygon's corners counter-clockwise around their centroid.
void sort_around_centroid(std::vector<std::array<double, 2>>& corners) {
  double cx = 0, cy = 0;
  for (const auto& c : corners) cx += c[0], cy += c[1];
  cx /= corners.size();
  cy /= corners.size();
  std::sort(corners.begin(), corners.end(), [&](const auto& a, const auto& b) {
    return std::atan2(a[1] - cy, a[0] - cx) < std::atan2(b[1] - cy, b[0] - cx);
  });
}

// The section of one tet; fewer than 3 corners when the plane only touches it.
std::vector<std::array<double, 2>> section_of(const TetMesh& mesh, const Tet& t,
                                              const SlicePlane& plane) {
  static constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  const auto [u, v] = view_axes(plane.axis);
  std::array<double, 4> d;  // signed distances to the plane
  for (int i = 0; i < 4; ++i) d[i] = mesh.points[t[i]][plane.axis] - plane.position;
  std::vector<std::array<double, 2>> corners;
  for (int i = 0; i < 4; ++i)
    if (d[i] == 0) corners.push_back({mesh.points[t[i]][u], mesh.points[t[i]][v]});
  for (const auto& e : kEdges) {
    const double da = d[e[0]], db = d[e[1]];
    if (!((da < 0 && db > 0) || (da > 0 && db < 0))) continue;
    const Point3& a = mesh.points[t[e[0]]];
    const Point3& b = mesh.points[t[e[1]]];
    const double s = da / (da - db);
    corners.push_back({a[u] + s * (b[u] - a[u]), a[v] + s * (b[v] - a[v])});
  }
  return corners;
}

// Maps model coordinates to picture pixels (the vertical axis points up).
struct View {
  double min_u, min_v, scale, width, height;
  double x(double model_u) const { return kMargin + (model_u - min_u) * scale; }
  double y(double model_v) const { return kTitleHeight + height - (model_v - min_v) * scale; }
};

View fit_view(const TetMesh& mesh, const SlicePlane& plane) {
  const auto [u, v] = view_axes(plane.axis);
  double lo_u = 0, hi_u = 1, lo_v = 0, hi_v = 1;
  if (!mesh.points.empty()) {
    lo_u = hi_u = mesh.points[0][u];
    lo_v = hi_v = mesh.points[0][v];
  }
  for (const Point3& p : mesh.points) {
    lo_u = std::min(lo_u, p[u]), hi_u = std::max(hi_u, p[u]);
    lo_v = std::min(lo_v, p[v]), hi_v = std::max(hi_v, p[v]);
  }
  const double extent = std::max({hi_u - lo_u, hi_v - lo_v, 1e-300});
  const double scale = kDrawSize / extent;
  return {lo_u, lo_v, scale, (hi_u - lo_u) * scale, (hi_v - lo_v) * scale};
}

const char* axis_name(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

// The in-plane coordinates at the ends and the middle of each side of the view.
void draw_axes(SvgDocument& svg, const View& view, const SlicePlane& plane) {
  const auto [u, v] = view_axes(plane.axis);
  const double bottom = kTitleHeight + view.height;
  for (int k = 0; k <= 2; ++k) {
    const double x = kMargin + view.width * k / 2, y = bottom - view.height * k / 2;
    svg.line(x, bottom, x, bottom + 4, "black");
    svg.text(x, bottom + 16, format("%.4g", view.min_u + view.width * k / 2 / view.scale), 10,
             "middle");
    svg.line(kMargin - 4, y, kMargin, y, "black");
    svg.text(kMargin - 6, y + 3.5, format("%.4g", view.min_v + view.height * k / 2 / view.scale),
             10, "end");
  }
  svg.text(kMargin + view.width / 2, bottom + 32, axis_name(u), 12, "middle");
  svg.text(12, kTitleHeight + view.height / 2, axis_name(v), 12, "middle", -90);
}

void draw_legend(SvgDocument& svg, double x, double y, Measure measure) {
  constexpr int kSteps = 100;
  constexpr double kBarHeight = 300, kBarWidth = 22;
  svg.text(x, y - 12, measure_symbol(measure), 14);
  for (int k = 0; k < kSteps; ++k) {
    const double value = (k + 0.5) / kSteps;
    const double top = y + kBarHeight * (1 - double(k + 1) / kSteps);
    svg.rect(x, top, kBarWidth, kBarHeight / kSteps + 0.3, quality_colour(value));
  }
  svg.rect(x, y, kBarWidth, kBarHeight, "none", "black", 1);
  for (int k = 0; k <= 4; ++k) {
    const double ty = y + kBarHeight * (1 - k / 4.0);
    svg.line(x + kBarWidth, ty, x + kBarWidth + 5, ty, "black");
    svg.text(x + kBarWidth + 8, ty + 4, format("%.2f", k / 4.0), 11);
  }
}


}  // namespace

SlicePlane parse_slice_plane(const std::string& text) {
  const std::string bad = "slice plane '" + text + "': expected AXIS=POS with AXIS x, y or z";
  if (text.size() < 3 || text[1] != '=') throw std::invalid_argument(bad);
  SlicePlane plane;
  if (text[0] == 'x' || text[0] == 'X') plane.axis = 0;
  else if (text[0] == 'y' || text[0] == 'Y') plane.axis = 1;
  else if (text[0] == 'z' || text[0] == 'Z') plane.axis = 2;
  else throw std::invalid_argument(bad);
  const char* number = text.c_str() + 2;
  char* end = nullptr;
  plane.position = std::strtod(number, &end);
  if (end == number || *end != '\0' || !std::isfinite(plane.position))
    throw std::invalid_argument(bad + " and POS a finite number");
  return plane;
}

std::string slice_plane_name(const SlicePlane& plane) {
  return std::string(axis_name(plane.axis)) + "=" + format("%g", plane.position);
}

std::vector<SectionPolygon> section_polygons(const TetMesh& mesh, const SlicePlane& plane) {
  check_tet_indices(mesh);
  std::vector<SectionPolygon> sections;
  for (std::size_t i = 0; i < mesh.tets.size(); ++i) {
    const Tet& t = mesh.tets[i];
    double lo = mesh.points[t[0]][plane.axis], hi = lo;
    for (const int v : t)
      lo = std::min(lo, mesh.points[v][plane.axis]), hi = std::max(hi, mesh.points[v][plane.axis]);
    if (!(lo < plane.position && hi >= plane.position)) continue;
    auto corners = section_of(mesh, t, plane);
    if (corners.size() < 3) continue;
    sort_around_centroid(corners);
    sections.push_back({i, std::move(corners)});
  }
  return sections;
}

std::string quality_colour(double value) {
  // Viridis at 0, 0.25, 0.5, 0.75 and 1, interpolated linearly.
  static constexpr double kStops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double t = std::clamp(std::isfinite(value) ? value : 0.0, 0.0, 1.0) * 4;
  const int k = std::min(3, int(t));
  const double f = t - k;
  char buffer[8];
  int rgb[3];
  for (int c = 0; c < 3; ++c)
    rgb[c] = int(std::lround(kStops[k][c] + f * (kStops[k + 1][c] - kStops[k][c])));
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buffer;
}

std::string slice_svg(const TetMesh& mesh, const SlicePlane& plane, Measure measure,
                      const std::string& title) {
  const std::vector<SectionPolygon> sections = section_polygons(mesh, plane);
  const std::vector<double> values = measure_tets(mesh, measure);
  const View view = fit_view(mesh, plane);
  const int width = int(std::ceil(2 * kMargin + view.width + kLegendWidth));
  const int height = int(std::ceil(kTitleHeight + view.height + 2 * kMargin));
  SvgDocument svg(width, std::max(height, int(kTitleHeight + 380)));
  svg.text(kMargin, 26,
           title + ": section " + slice_plane_name(plane) + ", " +
               std::to_string(sections.size()) + " tets cut, coloured by " +
               measure_symbol(measure),
           15);
  std::vector<double> xy;
  for (const SectionPolygon& s : sections) {
    xy.clear();
    for (const auto& c : s.corners) xy.push_back(view.x(c[0])), xy.push_back(view.y(c[1]));
    svg.polygon(xy.data(), int(s.corners.size()), quality_colour(values[s.tet]), "#202020", 0.4);
  }
  if (sections.empty())
    svg.text(kMargin + view.width / 2, kTitleHeight + view.height / 2,
             "the plane " + slice_plane_name(plane) + " cuts no tet", 14, "middle");
  draw_axes(svg, view, plane);
  draw_legend(svg, 2 * kMargin + view.width, kTitleHeight + 30, measure);
  return svg.str();
}

}  // namespace tetfront::plot
