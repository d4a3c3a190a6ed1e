#include "io/triangulate_polygons.h"

#include <array>
#include <cmath>
#include <vector>

#include "kernel.h"

namespace tetfront::io {
namespace {

using Point2 = Kernel::Point_2;

// Polygons of more corners are refused: ear clipping is quadratic or worse.
constexpr std::size_t kMaxCorners = 10000;

std::string str(long long n) { return std::to_string(n); }

// The axis the polygon's Newell normal is largest along: dropping it
// projects the polygon with the least distortion (a choice; inexact is fine).
int dropped_axis(const std::vector<Point3>& p) {
  std::array<double, 3> n{0, 0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point3& a = p[i];
    const Point3& b = p[(i + 1) % p.size()];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(n[i]) > std::abs(n[k])) k = i;
  return k;
}

class EarClipper {
 public:
  EarClipper(const std::vector<Point3>& corners, int drop) {
    for (const Point3& c : corners) q_.emplace_back(c[(drop + 1) % 3], c[(drop + 2) % 3]);
    for (int i = 0; i < int(q_.size()); ++i) left_.push_back(i);
  }

  // The triangles (corner positions, in the polygon's turn), or false when
  // the projected polygon is not simple.
  bool split(std::vector<std::array<int, 3>>& out) {
    turn_ = turn_at_lowest();
    if (turn_ == CGAL::COLLINEAR) return false;
    while (left_.size() > 3) {
      bool clipped = false;
      for (std::size_t k = 0; k < left_.size() && !clipped; ++k) {
        const std::size_t at = (start_ + k) % left_.size();
        if (!is_ear(at)) continue;
        out.push_back(corners_at(at));
        left_.erase(left_.begin() + long(at));
        start_ = at % left_.size();
        clipped = true;
      }
      if (!clipped) return false;
    }
    if (CGAL::orientation(q_[left_[0]], q_[left_[1]], q_[left_[2]]) != turn_) return false;
    out.push_back({left_[0], left_[1], left_[2]});
    return true;
  }

 private:
  std::array<int, 3> corners_at(std::size_t at) const {
    const std::size_t n = left_.size();
    return {left_[(at + n - 1) % n], left_[at], left_[(at + 1) % n]};
  }
  // The turn at the lowest (then leftmost) corner: the polygon's, if simple.
  CGAL::Orientation turn_at_lowest() const {
    std::size_t low = 0;
    for (std::size_t i = 1; i < q_.size(); ++i)
      if (CGAL::compare_yx(q_[i], q_[low]) == CGAL::SMALLER) low = i;
    const std::size_t n = q_.size();
    return CGAL::orientation(q_[(low + n - 1) % n], q_[low], q_[(low + 1) % n]);
  }
  // A strictly convex corner whose triangle holds no other corner, not even
  // on its sides (that would leave a T-junction).
  bool is_ear(std::size_t at) const {
    const std::array<int, 3> t = corners_at(at);
    const Point2 &a = q_[t[0]], &b = q_[t[1]], &c = q_[t[2]];
    if (CGAL::orientation(a, b, c) != turn_) return false;
    for (int j : left_) {
      if (j == t[0] || j == t[1] || j == t[2]) continue;
      const Point2& p = q_[j];
      if (CGAL::orientation(a, b, p) != CGAL::opposite(turn_) && CGAL::orientation(b, c, p) != CGAL::opposite(turn_) &&
          CGAL::orientation(c, a, p) != CGAL::opposite(turn_))
        return false;
    }
    return true;
  }

  std::vector<Point2> q_;  // the corners, projected
  std::vector<int> left_;  // the corners not clipped yet, in order
  std::size_t start_ = 0;  // where the next ear is looked for first
  CGAL::Orientation turn_ = CGAL::COLLINEAR;
};

bool usable(const SoupFace& f, const Soup& soup) {
  for (long long v : f.vertices) {
    if (v < 0 || v >= static_cast<long long>(soup.points.size())) return false;
    for (double x : soup.points[std::size_t(v)])
      if (!std::isfinite(x)) return false;
  }
  return true;
}

Point cgal_point(const Point3& p) { return Point(p[0], p[1], p[2]); }

// Whether every corner lies in the plane of the first triangle (exactly).
bool planar(const std::vector<Point3>& p, const std::array<int, 3>& t) {
  const Point a = cgal_point(p[t[0]]), b = cgal_point(p[t[1]]), c = cgal_point(p[t[2]]);
  for (const Point3& x : p)
    if (CGAL::orientation(a, b, c, cgal_point(x)) != CGAL::COPLANAR) return false;
  return true;
}

}  // namespace

PolygonSplit triangulate_polygons(Soup& soup, const std::string& name) {
  PolygonSplit split;
  std::vector<SoupFace> faces;
  std::vector<int> markers;
  const bool marked = soup.face_markers.size() == soup.faces.size();
  std::vector<Point3> corners;
  std::vector<std::array<int, 3>> triangles;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const SoupFace& face = soup.faces[f];
    const auto keep = [&](SoupFace out) {
      faces.push_back(std::move(out));
      if (marked) markers.push_back(soup.face_markers[f]);
    };
    if (face.vertices.size() <= 3 || !usable(face, soup)) {
      keep(face);
      continue;
    }
    if (face.vertices.size() > kMaxCorners)
      throw_input_error(name, face.line, "face " + str(long(f)) + " has " + str(long(face.vertices.size())) +
                                             " corners: at most " + str(kMaxCorners) + " are split");
    corners.clear();
    for (long long v : face.vertices) corners.push_back(soup.points[std::size_t(v)]);
    triangles.clear();
    if (!EarClipper(corners, dropped_axis(corners)).split(triangles))
      throw_input_error(name, face.line, "face " + str(long(f)) + " (" + str(long(corners.size())) +
                                             " corners) cannot be split into triangles: it is "
                                             "not a simple polygon in its plane");
    ++split.polygons;
    split.triangles += int(triangles.size());
    split.not_planar += !planar(corners, triangles.front());
    for (const std::array<int, 3>& t : triangles)
      keep(SoupFace{{face.vertices[t[0]], face.vertices[t[1]], face.vertices[t[2]]}, face.line});
  }
  soup.faces = std::move(faces);
  if (marked) soup.face_markers = std::move(markers);
  return split;
}

}  // namespace tetfront::io
