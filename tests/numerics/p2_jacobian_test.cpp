// The Jacobian sign of quadratic tets (numerics/p2_jacobian.h), against
// exact values at the witness and dense sampling.
#include "numerics/p2_jacobian.h"

#include <CGAL/Exact_rational.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

using tetfront::numerics::JacobianSign;
using tetfront::numerics::JacobianVerdict;
using tetfront::numerics::Node;
using tetfront::numerics::p2_jacobian_sign;
using Nodes = std::array<Node, 10>;

namespace {

constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// A tet with its edge nodes at the midpoints.
Nodes straight(const std::array<Node, 4>& corners) {
  Nodes x;
  for (int v = 0; v < 4; ++v) x[v] = corners[v];
  for (int e = 0; e < 6; ++e)
    for (int i = 0; i < 3; ++i)
      x[4 + e][i] = 0.5 * corners[kEdges[e][0]][i] + 0.5 * corners[kEdges[e][1]][i];
  return x;
}

const std::array<Node, 4> kUnit = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

int edge_node(int a, int b) {
  for (int e = 0; e < 6; ++e)
    if ((kEdges[e][0] == a && kEdges[e][1] == b) || (kEdges[e][0] == b && kEdges[e][1] == a))
      return 4 + e;
  return -1;
}

// det J at barycentric l, in number type NT, straight from the shape
// functions' derivatives (independent of the code under test).
template <class NT>
NT det_j(const Nodes& x, const std::array<double, 4>& l) {
  NT col[3][3];
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) {
      // d/d lambda_j of the map, then d/d xi_k = d/d lambda_{k+1} - d/d lambda_0.
      auto d = [&](int j) {
        NT s = NT(x[j][i]) * (NT(4) * NT(l[j]) - NT(1));
        for (int w = 0; w < 4; ++w)
          if (w != j) s += NT(4) * NT(x[edge_node(j, w)][i]) * NT(l[w]);
        return s;
      };
      col[k][i] = d(k + 1) - d(0);
    }
  return col[0][0] * (col[1][1] * col[2][2] - col[1][2] * col[2][1]) -
         col[0][1] * (col[1][0] * col[2][2] - col[1][2] * col[2][0]) +
         col[0][2] * (col[1][0] * col[2][1] - col[1][1] * col[2][0]);
}

// The least det J on a lattice of the element, n steps an edge.
double sampled_min(const Nodes& x, int n) {
  double least = std::numeric_limits<double>::infinity();
  for (int a = 0; a <= n; ++a)
    for (int b = 0; a + b <= n; ++b)
      for (int c = 0; a + b + c <= n; ++c) {
        const std::array<double, 4> l = {double(n - a - b - c) / n, double(a) / n, double(b) / n,
                                         double(c) / n};
        least = std::min(least, det_j<double>(x, l));
      }
  return least;
}

// A small deterministic generator: values in [-1, 1).
struct Lcg {
  std::uint64_t state;
  double next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(state >> 11) / double(1ULL << 52) - 1.0;
  }
};

}  // namespace

TEST_CASE("p2 jacobian: straight-sided tets are positive without subdividing", "[numerics]") {
  const JacobianVerdict v = p2_jacobian_sign(straight(kUnit), 1);
  CHECK(v.sign == JacobianSign::positive);
  CHECK(v.subtets == 1);
  // The same tet, mirrored: negative, which is right for the other convention.
  std::array<Node, 4> mirrored = kUnit;
  std::swap(mirrored[1], mirrored[2]);
  CHECK(p2_jacobian_sign(straight(mirrored), -1).sign == JacobianSign::positive);
  CHECK(p2_jacobian_sign(straight(mirrored), 1).sign == JacobianSign::not_positive);
  // Huge and tiny coordinates.
  for (double scale : {1e-150, 1e150}) {
    std::array<Node, 4> c = kUnit;
    for (Node& p : c)
      for (double& u : p) u *= scale;
    CHECK(p2_jacobian_sign(straight(c), 1).sign == JacobianSign::positive);
  }
}

TEST_CASE("p2 jacobian: an edge node past the quarter point folds its corner", "[numerics]") {
  Nodes x = straight(kUnit);
  x[4] = {0.8, 0, 0};  // edge 01's node, nearer vertex 1 than a quarter of the edge
  const JacobianVerdict v = p2_jacobian_sign(x, 1);
  REQUIRE(v.sign == JacobianSign::not_positive);
  CHECK(v.where == std::array<double, 4>{0, 1, 0, 0});  // vertex 1
  CHECK(det_j<CGAL::Exact_rational>(x, v.where) < 0);
  x[4] = {0.74, 0, 0};  // inside the middle half: still valid
  CHECK(p2_jacobian_sign(x, 1).sign == JacobianSign::positive);
  x[4] = {0.75, 0, 0};  // the quarter point: det J = 0 at vertex 1
  const JacobianVerdict at_quarter = p2_jacobian_sign(x, 1);
  CHECK(at_quarter.sign == JacobianSign::not_positive);
  CHECK(det_j<CGAL::Exact_rational>(x, at_quarter.where) == 0);
}

TEST_CASE("p2 jacobian: a corner within rounding of zero is decided exactly", "[numerics]") {
  // Edge 01 of length 0.1 (not a double), its node next to the quarter
  // point: det J at vertex 1 is near 1e-17 of either sign.
  std::array<Node, 4> c = kUnit;
  c[1] = {0.1, 0, 0};
  const Nodes base = straight(c);
  int exact = 0, positive = 0;
  double m = std::nextafter(0.075, 0.0);
  for (int step = 0; step < 8; ++step, m = std::nextafter(m, 1.0)) {
    Nodes x = base;
    x[4] = {m, 0, 0};
    const CGAL::Exact_rational at_1 = det_j<CGAL::Exact_rational>(x, {0, 1, 0, 0});
    const JacobianVerdict v = p2_jacobian_sign(x, 1);
    INFO("node at " << x[4][0] << ", exact det J at vertex 1 " << CGAL::to_double(at_1));
    CHECK(v.sign == (at_1 > 0 ? JacobianSign::positive : JacobianSign::not_positive));
    exact += v.exact_subtets > 0;
    positive += v.sign == JacobianSign::positive;
  }
  CHECK(exact > 0);  // rationals decided some
  CHECK(positive > 0);  // on both sides of zero
  CHECK(positive < 8);
}

TEST_CASE("p2 jacobian: a degenerate straight tet is not positive", "[numerics]") {
  std::array<Node, 4> flat = kUnit;
  flat[3] = {0.25, 0.25, 0};  // in the plane of the others
  CHECK(p2_jacobian_sign(straight(flat), 1).sign == JacobianSign::not_positive);
  CHECK(p2_jacobian_sign(straight(flat), -1).sign == JacobianSign::not_positive);
}

TEST_CASE("p2 jacobian: agrees with sampling on random curved tets", "[numerics]") {
  Lcg rng{12345};
  int positive = 0, folded = 0, folded_inside = 0, subdivided_positive = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Nodes x = straight(kUnit);
    for (int v = 0; v < 4; ++v)
      for (double& u : x[v]) u += 0.15 * rng.next();
    x = straight({x[0], x[1], x[2], x[3]});
    const double bend = trial % 3 == 0 ? 0.1 : 0.3;
    for (int e = 4; e < 10; ++e)
      for (double& u : x[e]) u += bend * rng.next();
    const JacobianVerdict v = p2_jacobian_sign(x, 1);
    const double least = sampled_min(x, 24);
    INFO("trial " << trial << ", sampled min " << least);
    REQUIRE(v.sign != JacobianSign::undecided);
    if (v.sign == JacobianSign::positive) {
      ++positive;
      subdivided_positive += v.subtets > 1;
      CHECK(least > 0);
    } else {
      ++folded;
      // The witness is exact: det J there is not positive.
      CHECK(det_j<CGAL::Exact_rational>(x, v.where) <= 0);
      const bool at_corner = std::count(v.where.begin(), v.where.end(), 1.0) == 1;
      folded_inside += !at_corner;
    }
    if (least < -1e-9) CHECK(v.sign == JacobianSign::not_positive);
  }
  // The sample holds every kind of verdict, with subdivision both ways.
  CHECK(positive > 100);
  CHECK(folded > 100);
  CHECK(folded_inside > 5);
  CHECK(subdivided_positive > 5);
}
