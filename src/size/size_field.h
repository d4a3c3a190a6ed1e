// The target edge length h(x). The paper meshes with one constant h_E; a
// graded field (beyond the paper) follows the sizes of the surface
// triangles and grows into the interior by at most `gradation - 1` per unit
// length:
//     h(x) = min(cap, min over surface vertices v of  h_v + (gradation - 1) |x - v|),
// with h_v the mean length of the surface edges at v. The minimum of cones
// of slope g is g-Lipschitz, so the field never changes faster than that.
// The surface vertices sit in a CGAL kd-tree; a query visits them by
// distance and stops when no farther cone can be lower, so h is exact.
#pragma once
#include <memory>
#include <vector>

#include "kernel.h"
#include "tetfront/mesh.h"

namespace tetfront::size {

class SizeField {
 public:
  // The paper's constant h_E.
  static SizeField uniform(double h);
  // Graded from the surface, whose vertex_edge_sizes are `vertex_sizes`,
  // capped at `cap` (> 0).
  static SizeField graded(const SurfaceMesh& surface, std::vector<double> vertex_sizes,
                          double gradation, double cap);

  bool is_uniform() const { return graded_ == nullptr; }
  // h(x).
  double at(const Point& x) const;
  // h at input vertex `v` (precomputed).
  double at_vertex(int v) const;
  // The largest h: h_E of a uniform field, the (scaled) cap of a graded one.
  double cap() const;
  // The same field times `factor` (the paper's restarts, h_E (1 + δ)).
  SizeField scaled(double factor) const;

 private:
  struct Graded;
  SizeField(double h, std::shared_ptr<const Graded> graded, double scale)
      : uniform_h_(h), graded_(std::move(graded)), scale_(scale) {}

  double uniform_h_ = 0;
  std::shared_ptr<const Graded> graded_;  // null for a uniform field
  double scale_ = 1;
};

// h_v of every input vertex: the mean length of the surface edges at it.
std::vector<double> vertex_edge_sizes(const SurfaceMesh& surface);

// True when the surface triangles have clearly different sizes: the 95th
// percentile of h_v is more than 3 times the 5th, or the 95th percentile
// weighted by the surface area at each vertex (a third of each triangle's)
// is more than 4 times that 5th. Such surfaces get a graded field by
// default. (At factors near 2, e.g. a scanned bunny, the uniform h_E meshed
// faster in our corpus; from about 4 on, grading won clearly.) The area
// weights catch CAD surfaces whose few large triangles cover most of the
// area, as a coarse box around finely tessellated holes: by count the fine
// vertices hide them, the mean edge (h_E) is a tenth of those triangles,
// and the uniform mesh took 17 times as long, with 5 times the tets. (In
// the corpus the weighted figure is at most 3.3 times the 5th: hammer.)
bool sizes_vary(const SurfaceMesh& surface, const std::vector<double>& vertex_sizes);

}  // namespace tetfront::size
