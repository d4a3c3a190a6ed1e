#include "stages/neighbourhood.h"

#include <algorithm>

namespace tetfront::stages {

void gather_neighbourhood(const front::Front& front, int base, const CGAL::Bbox_3& box,
                          Neighbourhood& out) {
  out.faces.clear();
  out.nodes.clear();
  ++out.stamp;
  front.faces_near(box, out.faces);
  out.faces.erase(std::remove(out.faces.begin(), out.faces.end(), base), out.faces.end());
  auto add_node = [&](int v, int face) {
    if (v >= int(out.node_stamp.size())) {
      out.node_stamp.resize(2 * v + 16, 0);
      out.node_face.resize(out.node_stamp.size(), -1);
    }
    if (out.node_stamp[v] == out.stamp) return;
    out.node_stamp[v] = out.stamp;
    out.node_face[v] = face;
    out.nodes.push_back(v);
  };
  for (int x : front.face(base).v) add_node(x, base);
  for (int f : out.faces) {
    const auto& v = front.face(f).v;
    for (int x : v) add_node(x, f);
  }
}

CGAL::Bbox_3 grown(const CGAL::Bbox_3& b, double m) {
  return CGAL::Bbox_3(b.xmin() - m, b.ymin() - m, b.zmin() - m, b.xmax() + m, b.ymax() + m,
                      b.zmax() + m);
}

}  // namespace tetfront::stages
