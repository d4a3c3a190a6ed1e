// The mesh under construction M_Ω and its front F_Ω.
#pragma once
#include <cstdint>
#include <vector>

#include "front/front.h"
#include "kernel.h"
#include "stages/parameters.h"
#include "tetfront/mesh.h"

namespace tetfront::stages {

class BuildState {
 public:
  BuildState(const SurfaceMesh& surface, Parameters params);
  BuildState(const BuildState&) = delete;
  BuildState& operator=(const BuildState&) = delete;

  int add_point(const Point& p) {
    points.push_back(p);
    return int(points.size()) - 1;
  }
  // Adds the positive tet (base face a, b, c; apex p), removes the base face
  // from the front and adds or closes the three other faces. Returns the ids
  // of the new front faces (-1 where a face closed).
  std::array<int, 3> add_tet(int base_face, int p, int stage);

  // Removes tet t: its faces on the front close, its other faces open
  // (reversed), so the front again bounds the unmeshed region.
  void remove_tet(int t);

  int alive_tets() const { return stage1_tets + stage2_tets; }

  std::vector<Point> points;  // input vertices first, bit-exact
  std::vector<Tet> tets;
  std::vector<std::uint8_t> tet_stage;
  std::vector<bool> tet_alive;  // false for tets removed by a retreat
  front::Front front{points};
  const Parameters params;
  int stage1_tets = 0, stage2_tets = 0;
};

}  // namespace tetfront::stages
