#include "stages/build_state.h"

namespace tetfront::stages {

BuildState::BuildState(const SurfaceMesh& surface, Parameters p, size::SizeField f)
    : params(std::move(p)), field(std::move(f)) {
  points.reserve(surface.points.size() * 4);
  for (const Point3& q : surface.points) points.emplace_back(q[0], q[1], q[2]);
  for (const Point& q : points) domain += q.bbox();
  if (!points.empty())
    front.set_origin(Point((domain.xmin() + domain.xmax()) / 2,
                           (domain.ymin() + domain.ymax()) / 2,
                           (domain.zmin() + domain.zmax()) / 2));
  if (uses_grids()) front.use_grid(domain, kNodeCell * field.cap(), kFaceCell * field.cap());
  if (!field.is_uniform())
    for (int v = 0; v < int(surface.points.size()); ++v) point_size.push_back(field.at_vertex(v));
  // An outward boundary triangle (a, b, c) has the domain on its negative
  // side; the front face (a, c, b) has it on its positive side.
  for (const Triangle& t : surface.triangles) front.add_or_close(t[0], t[2], t[1]);
}

std::array<int, 3> BuildState::add_tet(int base_face, int p, int stage) {
  const std::array<int, 3> v = front.face(base_face).v;
  tets.push_back({v[0], v[1], v[2], p});
  tet_stage.push_back(std::uint8_t(stage));
  tet_alive.push_back(true);
  (stage == 1 ? stage1_tets : stage2_tets) += 1;
  front.remove(base_face);
  // The three other faces of the positive tet (v0, v1, v2, p), outward.
  return {front.add_or_close(v[1], v[2], p), front.add_or_close(v[0], p, v[2]),
          front.add_or_close(v[0], v[1], p)};
}

}  // namespace tetfront::stages

namespace tetfront::stages {

void BuildState::remove_tet(int t) {
  if (!tet_alive[t]) return;
  tet_alive[t] = false;
  (tet_stage[t] == 1 ? stage1_tets : stage2_tets) -= 1;
  const Tet& v = tets[t];
  // The outward faces of the positive tet, each opened reversed.
  front.add_or_close(v[1], v[3], v[2]);
  front.add_or_close(v[0], v[2], v[3]);
  front.add_or_close(v[0], v[3], v[1]);
  front.add_or_close(v[0], v[1], v[2]);
}

}  // namespace tetfront::stages
