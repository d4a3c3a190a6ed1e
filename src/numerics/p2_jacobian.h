// The sign of a quadratic (10-node) tet's Jacobian determinant over the
// whole element, decided exactly from the nodes' doubles.
//
// With curved edges, det J is a cubic polynomial over the element, and a
// tet whose corners are positively oriented can still fold inside. det J is
// written in the cubic Bernstein basis (its 20 coefficients are sums of
// determinants of J's columns at the corners): all coefficients positive
// proves det J > 0 everywhere, and a sub-tet corner with det J <= 0 proves a
// fold. Otherwise the element is bisected, longest edge first, and the
// halves are decided the same way (after Johnen, Remacle and Geuzaine,
// "Geometrical validity of curvilinear finite elements", 2013). Signs are
// taken on intervals, and again exactly (rationals) when an interval
// straddles zero. Free of mesh state.
#pragma once
#include <array>

namespace tetfront::numerics {

using Node = std::array<double, 3>;

enum class JacobianSign {
  positive,      // det J has the asked sign everywhere on the element
  not_positive,  // det J is zero or of the other sign at `where`
  undecided,     // neither proved within the sub-tet budget (det J touches 0)
};

struct JacobianVerdict {
  JacobianSign sign = JacobianSign::undecided;
  // not_positive: the barycentric coordinates of a point with det J <= 0
  // (times the asked sign): a corner of the element or of a sub-tet.
  std::array<double, 4> where{};
  int subtets = 1;        // sub-tets decided, the element itself included
  int exact_subtets = 0;  // of them, decided in rationals (an interval straddled 0)
};

// Sub-tets examined per element at most (each costs 64 3x3 determinants).
constexpr int kMaxJacobianSubtets = 1024;

// `nodes`: the corners 0-3, then the edge nodes of edges 01, 02, 03, 12,
// 13, 23 (TetMesh::tet_edge_nodes' order). `orientation`: +1 when det J
// must be positive, -1 when negative (a mesh of the other convention). The
// nodes must be finite.
JacobianVerdict p2_jacobian_sign(const std::array<Node, 10>& nodes, int orientation);

}  // namespace tetfront::numerics
