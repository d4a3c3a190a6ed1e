// The Jacobian of second-order tets over the whole element: curved edges
// can fold a tet whose corners are positively oriented.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "check/mesh_checks.h"
#include "elements/second_order.h"
#include "numerics/p2_jacobian.h"

namespace tetfront::check {
namespace {

// The point of the quadratic tet at barycentric coordinates `l`.
Point3 map_point(const std::array<numerics::Node, 10>& x, const std::array<double, 4>& l) {
  Point3 p{0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    for (int v = 0; v < 4; ++v) p[i] += x[v][i] * l[v] * (2 * l[v] - 1);
    for (int e = 0; e < 6; ++e) p[i] += 4 * x[4 + e][i] * l[kTetEdges[e][0]] * l[kTetEdges[e][1]];
  }
  return p;
}

std::string barycentric_text(const std::array<double, 4>& l) {
  return "(" + shortest(l[0]) + ", " + shortest(l[1]) + ", " + shortest(l[2]) + ", " +
         shortest(l[3]) + ")";
}

std::string folded_text(const MeshState& s, int t, const std::array<numerics::Node, 10>& x,
                        const numerics::JacobianVerdict& v) {
  const Tet& c = s.mesh.tets[t];
  char point[96];
  const Point3 p = map_point(x, v.where);
  std::snprintf(point, sizeof point, "(%.6g, %.6g, %.6g)", p[0], p[1], p[2]);
  return "tet " + std::to_string(t) + " (vertices " + index_list({c[0], c[1], c[2], c[3]}) +
         "): det J " + (s.convention > 0 ? "<= 0" : ">= 0") + " at barycentric " +
         barycentric_text(v.where) + ", about " + point;
}

// The tet's 10 nodes, when its edge nodes are in range and all finite.
bool gather_nodes(const MeshState& s, int t, std::array<numerics::Node, 10>& x) {
  const int n = int(s.mesh.points.size());
  const elements::ElementNodes ids = elements::tet_nodes(s.mesh, t, elements::kOwnTetEdges);
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i] < 0 || ids[i] >= n || !s.finite[ids[i]]) return false;
  x = elements::tet_node_points(s.mesh, t);
  return true;
}

}  // namespace

void check_curved_jacobians(const MeshState& s, DefectLog& log) {
  if (!is_second_order(s.mesh) || s.mesh.tet_edge_nodes.size() != s.mesh.tets.size()) return;
  const int folded = log.open("jacobian_not_positive",
                              "second-order tets whose Jacobian is not positive everywhere "
                              "(curved edges fold them)");
  const int undecided = log.open("jacobian_not_certified",
                                 "second-order tets whose Jacobian could not be proved positive "
                                 "(it nears zero inside)");
  long long subdivided = 0;
  std::array<numerics::Node, 10> x;
  for (int t = 0; t < int(s.mesh.tets.size()); ++t) {
    // Tets against the convention or degenerate are reported already.
    if (s.sign[t] != s.convention || !gather_nodes(s, t, x)) continue;
    const numerics::JacobianVerdict v = numerics::p2_jacobian_sign(x, s.convention);
    subdivided += v.subtets > 1;
    if (v.sign == numerics::JacobianSign::positive) continue;
    if (v.sign == numerics::JacobianSign::not_positive)
      log.note(folded, {t}, [&] { return folded_text(s, t, x, v); });
    else
      log.note(undecided, {t}, [&] {
        return "tet " + std::to_string(t) + ": undecided after " + std::to_string(v.subtets) +
               " sub-tets";
      });
    log.mark_tet(t);
  }
  log.figure("jacobian_subdivided_tets", std::to_string(subdivided), double(subdivided));
  // The contact and face tests that follow read the corners only.
  log.figure("curved_faces_in_contact_tests",
             "not followed: contacts are tested between the straight tets of the corners",
             std::nan(""));
}

}  // namespace tetfront::check
