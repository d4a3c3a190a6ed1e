// check_tet_mesh on curved second-order tets (check/mesh_jacobian.cpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <utility>

#include "structured_mesh.h"
#include "tetfront/check.h"
#include "tetfront/tetfront.h"

using tetfront::TetMesh;
using namespace tetfront_test;

namespace {

// 2 x 2 x 2 unit cubes of 6 tets, second-order; the tets reversed when
// `negative` (a mesh of the other convention).
TetMesh p2_box(bool negative) {
  TetMesh m;
  add_box(m, 2, 2, 2, {0, 0, 0});
  m.boundary = boundary_surface(m).triangles;
  if (negative)
    for (tetfront::Tet& t : m.tets) std::swap(t[1], t[2]);
  return tetfront::make_second_order(m);
}

// The vertex at p.
int vertex_at(const TetMesh& m, const tetfront::Point3& p) {
  for (int v = 0; v < int(m.points.size()); ++v)
    if (m.points[v] == p) return v;
  return -1;
}

// The edge node of edge (a, b) and the tets around the edge.
std::pair<int, int> edge_node_and_tets(const TetMesh& m, int a, int b) {
  int node = -1, tets = 0;
  for (int t = 0; t < int(m.tets.size()); ++t)
    for (int e = 0; e < 6; ++e) {
      const int u = m.tets[t][tetfront::kTetEdges[e][0]], w = m.tets[t][tetfront::kTetEdges[e][1]];
      if ((u == a && w == b) || (u == b && w == a)) node = m.tet_edge_nodes[t][e], ++tets;
    }
  return {node, tets};
}

long long count_of(const tetfront::CheckReport& r, const char* key) {
  const tetfront::DefectClass* c = r.find(key);
  REQUIRE(c != nullptr);
  return c->count;
}

}  // namespace

TEST_CASE("check: straight and gently curved second-order tets are valid", "[check][jacobian]") {
  for (bool negative : {false, true}) {
    INFO("negative convention " << negative);
    TetMesh m = p2_box(negative);
    const tetfront::CheckReport straight = tetfront::check_tet_mesh(m, nullptr);
    CHECK(straight.valid());
    CHECK(count_of(straight, "jacobian_not_positive") == 0);
    const tetfront::Figure* subdivided = straight.find_figure("jacobian_subdivided_tets");
    REQUIRE(subdivided != nullptr);
    CHECK(subdivided->value == 0);
    // The centre's edge to (2, 2, 2), bent by a tenth of its length.
    const auto [node, around] =
        edge_node_and_tets(m, vertex_at(m, {1, 1, 1}), vertex_at(m, {2, 2, 2}));
    REQUIRE(node >= 0);
    REQUIRE(around > 0);
    m.points[node][0] += 0.1 * std::sqrt(3.0);
    m.points[node][1] -= 0.1 * std::sqrt(3.0);
    CHECK(tetfront::check_tet_mesh(m, nullptr).valid());
  }
}

TEST_CASE("check: an edge node past its quarter point folds every tet around the edge",
          "[check][jacobian]") {
  for (bool negative : {false, true}) {
    INFO("negative convention " << negative);
    TetMesh m = p2_box(negative);
    const int a = vertex_at(m, {1, 1, 1}), b = vertex_at(m, {2, 2, 2});
    const auto [node, around] = edge_node_and_tets(m, a, b);
    REQUIRE(around == 6);  // a Kuhn diagonal
    m.points[node] = {1.9, 1.9, 1.9};  // nearer b than a quarter of the edge
    const tetfront::CheckReport r = tetfront::check_tet_mesh(m, nullptr);
    CHECK_FALSE(r.valid());
    CHECK(count_of(r, "jacobian_not_positive") == around);
    CHECK(count_of(r, "jacobian_not_certified") == 0);
    CHECK(count_of(r, "inverted_tets") == 0);  // the corners are as before
    const tetfront::DefectClass* folded = r.find("jacobian_not_positive");
    REQUIRE(!folded->first.empty());
    const std::string text = folded->first.front().text;
    INFO(text);
    CHECK(text.find(negative ? "det J >= 0 at barycentric" : "det J <= 0 at barycentric") !=
          std::string::npos);
    CHECK(text.find("about (2, 2, 2)") != std::string::npos);  // the fold is at b
    CHECK(r.marked_tets.size() == std::size_t(around));
  }
}
