// The mesh under construction M_Ω and its front F_Ω.
#pragma once
#include <cstdint>
#include <vector>

#include "front/front.h"
#include "front/retry_filter.h"
#include "kernel.h"
#include "size/size_field.h"
#include "stages/parameters.h"
#include "tetfront/mesh.h"

namespace tetfront::stages {

// With a uniform size the front's nodes and faces and the retry filter's
// search spheres are indexed in grids (search/grid_index.h) of cells this
// many h_E wide (spheres: times the stage's search radius factor), measured
// on the cube at h = 1/30 with one thread: nodes 1 and 1.5 alike, 2.5
// slower; faces 2 best of 1 to 3; spheres 3 better than 2, like 4.
constexpr double kNodeCell = 1.5;
constexpr double kFaceCell = 2.0;
constexpr double kSphereCell = 3.0;

class BuildState {
 public:
  BuildState(const SurfaceMesh& surface, Parameters params, size::SizeField field);
  BuildState(const BuildState&) = delete;
  BuildState& operator=(const BuildState&) = delete;

  int add_point(const Point& p) {
    points.push_back(p);
    if (!field.is_uniform()) point_size.push_back(field.at(p));
    return int(points.size()) - 1;
  }
  // The target edge length ℓ* at a front face: h_E, or the mean of h at
  // its vertices for a graded field.
  double face_size(int face) const {
    if (field.is_uniform()) return params.size;
    const auto& v = front.face(face).v;
    return (point_size[v[0]] + point_size[v[1]] + point_size[v[2]]) / 3.0;
  }
  // Adds the positive tet (base face a, b, c; apex p), removes the base face
  // from the front and adds or closes the three other faces. Returns the ids
  // of the new front faces (-1 where a face closed).
  std::array<int, 3> add_tet(int base_face, int p, int stage);

  // Removes tet t: its faces on the front close, its other faces open
  // (reversed), so the front again bounds the unmeshed region.
  void remove_tet(int t);

  int alive_tets() const { return stage1_tets + stage2_tets; }
  // One size: the front's items are about h_E apart, and grids of cells a
  // few h_E wide answer its queries faster than R-trees, with the same ids.
  bool uses_grids() const { return field.is_uniform() && !points.empty(); }

  std::vector<Point> points;  // input vertices first, bit-exact
  std::vector<Tet> tets;
  std::vector<std::uint8_t> tet_stage;
  std::vector<bool> tet_alive;  // false for tets removed by a retreat
  front::Front front{points};
  const Parameters params;
  const size::SizeField field;
  std::vector<double> point_size;  // h at each point (graded fields only)
  CGAL::Bbox_3 domain;             // the input vertices' box
  // The retry filter's verdicts, from one run_stage to the next (Stage 1 to
  // Stage 2, and the Stage 2 runs after fallback retreats): a face that Stage 1
  // rejected need not test again the candidates that fail again.
  front::RetryFilter::VerdictsByFace verdicts;
  int stage1_tets = 0, stage2_tets = 0;
};

}  // namespace tetfront::stages
