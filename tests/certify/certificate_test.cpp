#include "certify/certificate.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <utility>
#include <vector>

#include "kernel.h"
#include "tetfront/tetfront.h"

using tetfront::Point3;
using tetfront::Tet;
using tetfront::TetMesh;
using tetfront::Triangle;
using tetfront::certify::Certificate;
using tetfront::certify::certify_mesh;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

tetfront::Point point(const TetMesh& m, int v) {
  return tetfront::Point(m.points[v][0], m.points[v][1], m.points[v][2]);
}

void orient_positively(const TetMesh& m, Tet& t) {
  if (CGAL::orientation(point(m, t[0]), point(m, t[1]), point(m, t[2]), point(m, t[3])) ==
      CGAL::NEGATIVE)
    std::swap(t[1], t[2]);
}

// The unit cube's corners; vertex x + 2y + 4z is at (x, y, z).
TetMesh cube_points() {
  TetMesh m;
  for (int v = 0; v < 8; ++v)
    m.points.push_back({double(v & 1), double((v >> 1) & 1), double(v >> 2)});
  return m;
}

// The six tets around the diagonal 0-7.
TetMesh cube_six_tets() {
  TetMesh m = cube_points();
  const int axis[3] = {1, 2, 4};
  int perm[3] = {0, 1, 2};
  do {
    const int a = axis[perm[0]], b = a + axis[perm[1]];
    Tet t = {0, a, b, 7};
    orient_positively(m, t);
    m.tets.push_back(t);
  } while (std::next_permutation(perm, perm + 3));
  return m;
}

// Four corner tets and the regular tet 1 2 4 7 in the middle.
TetMesh cube_five_tets() {
  TetMesh m = cube_points();
  m.tets = {{0, 1, 2, 4}, {3, 1, 2, 7}, {5, 1, 4, 7}, {6, 2, 4, 7}, {1, 2, 4, 7}};
  for (Tet& t : m.tets) orient_positively(m, t);
  return m;
}

// The cube's boundary triangles, found geometrically (not by the face
// pairing the certificate does): the tet faces lying in a face plane of the
// cube, oriented with their normal pointing away from the cube's centre.
std::vector<Triangle> cube_boundary(const TetMesh& m) {
  std::vector<Triangle> boundary;
  for (const Tet& t : m.tets)
    for (int skip = 0; skip < 4; ++skip) {
      Triangle f;
      int k = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip) f[k++] = t[i];
      bool on_cube_face = false;
      for (int axis = 0; axis < 3; ++axis)
        for (double side : {0.0, 1.0})
          on_cube_face |= m.points[f[0]][axis] == side && m.points[f[1]][axis] == side &&
                          m.points[f[2]][axis] == side;
      if (!on_cube_face) continue;
      // Outward: the centre lies on the negative side of the oriented face.
      if (CGAL::orientation(point(m, f[0]), point(m, f[1]), point(m, f[2]),
                            tetfront::Point(0.5, 0.5, 0.5)) == CGAL::POSITIVE)
        std::swap(f[1], f[2]);
      boundary.push_back(f);
    }
  return boundary;
}

std::string joined(const Certificate& c) {
  std::string s;
  for (const std::string& f : c.failures) s += f + "\n";
  return s;
}

bool has_line_starting(const Certificate& c, const std::string& prefix) {
  return std::any_of(c.failures.begin(), c.failures.end(),
                     [&](const std::string& f) { return f.rfind(prefix, 0) == 0; });
}

}  // namespace

TEST_CASE("certificate: valid cube meshes pass", "[certify]") {
  for (const TetMesh& m : {cube_six_tets(), cube_five_tets()}) {
    const std::vector<Triangle> boundary = cube_boundary(m);
    REQUIRE(boundary.size() == 12);
    const Certificate c = certify_mesh(m, boundary);
    INFO(joined(c));
    CHECK(c.ok);
    CHECK(c.failures.empty());
    // The input triangles may be given in any order and any rotation.
    std::vector<Triangle> shuffled = boundary;
    std::reverse(shuffled.begin(), shuffled.end());
    for (Triangle& t : shuffled) std::rotate(t.begin(), t.begin() + 1, t.end());
    CHECK(certify_mesh(m, shuffled).ok);
    // Tets may be given in any of their positive vertex orders.
    TetMesh rotated = m;
    for (Tet& t : rotated.tets) t = {t[1], t[2], t[0], t[3]};  // even permutation
    CHECK(certify_mesh(rotated, boundary).ok);
  }
}

TEST_CASE("certificate: planted defects fail naming the defect", "[certify]") {
  const TetMesh valid = cube_six_tets();
  const std::vector<Triangle> boundary = cube_boundary(valid);
  REQUIRE(boundary.size() == 12);
  REQUIRE(certify_mesh(valid, boundary).ok);

  SECTION("a flipped tet (two vertices swapped)") {
    TetMesh m = valid;
    std::swap(m.tets[2][0], m.tets[2][1]);
    const Certificate c = certify_mesh(m, boundary);
    INFO(joined(c));
    CHECK_FALSE(c.ok);
    CHECK(has_line_starting(c, "tet not positively oriented: 1 (first: tet 2)"));
  }
  SECTION("a flat tet (zero volume)") {
    TetMesh m = valid;
    m.tets[0] = {0, 1, 2, 3};  // the four corners of the face z = 0
    const Certificate c = certify_mesh(m, boundary);
    INFO(joined(c));
    CHECK_FALSE(c.ok);
    CHECK(has_line_starting(c, "tet not positively oriented: 1 (first: tet 0)"));
  }
  SECTION("a removed tet: the boundary no longer matches") {
    TetMesh m = valid;
    m.tets.erase(m.tets.begin() + 3);
    const Certificate c = certify_mesh(m, boundary);
    INFO(joined(c));
    CHECK_FALSE(c.ok);
    // Its two faces on the cube are missing; its two inner faces are exposed.
    CHECK(has_line_starting(c, "input triangle that is not a boundary face: 2 (first: triangle "));
    CHECK(has_line_starting(c, "boundary face that is not an input triangle: 2 (first: face of tet "));
    CHECK_FALSE(has_line_starting(c, "tet not positively oriented"));
  }
  SECTION("a duplicated tet: faces shared by more than two tets") {
    TetMesh m = valid;
    m.tets.push_back(m.tets[1]);
    const Certificate c = certify_mesh(m, boundary);
    INFO(joined(c));
    CHECK_FALSE(c.ok);
    CHECK(has_line_starting(c, "face shared by more than two tets: "));
    CHECK_FALSE(has_line_starting(c, "tet not positively oriented"));
  }
  SECTION("a duplicated tet with another vertex order") {
    TetMesh m = valid;
    const Tet t = m.tets[1];
    m.tets.push_back({t[2], t[0], t[1], t[3]});
    const Certificate c = certify_mesh(m, boundary);
    INFO(joined(c));
    CHECK_FALSE(c.ok);
    CHECK(has_line_starting(c, "face shared by more than two tets: "));
  }
  SECTION("a vertex moved through an interior face") {
    // Vertex 1 = (1, 0, 0) belongs to the tets 0 1 3 7 and 0 5 1 7; the face
    // 0 3 7 lies in the plane x = y, with 2 = (0, 1, 0) beyond it. Moving 1
    // to the side of 2 puts both tets of face 0 3 7 on the same side.
    TetMesh m = valid;
    m.points[1] = {0.25, 0.75, 0.0};
    const Certificate c = certify_mesh(m, boundary);
    INFO(joined(c));
    CHECK_FALSE(c.ok);
    CHECK(has_line_starting(c, "interior face whose two tets lie on the same side: "));
  }
  SECTION("a fold: positive tets on the same side of their shared face") {
    // Two positive tets on the triangle a b c with their apexes both above
    // it: every check but the side of the shared face passes.
    TetMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 1}, {0.3, 0.3, 2}};
    m.tets = {{0, 1, 2, 3}, {0, 1, 2, 4}};
    for (Tet& t : m.tets) orient_positively(m, t);
    REQUIRE(m.tets[0] == Tet{0, 1, 2, 3});
    REQUIRE(m.tets[1] == Tet{0, 1, 2, 4});
    // The input: the six tet faces with an apex, outward (the face opposite
    // vertex i of a positive tet, in the certificate's convention).
    std::vector<Triangle> input;
    for (const Tet& t : m.tets)
      for (int skip = 0; skip < 4; ++skip) {
        static const int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
        const Triangle f{t[kFace[skip][0]], t[kFace[skip][1]], t[kFace[skip][2]]};
        if (t[skip] == 3 || t[skip] == 4) continue;  // the face 0 1 2
        input.push_back(f);
      }
    REQUIRE(input.size() == 6);
    const Certificate c = certify_mesh(m, input);
    INFO(joined(c));
    CHECK_FALSE(c.ok);
    REQUIRE(c.failures.size() == 1);
    CHECK_THAT(c.failures[0],
               StartsWith("interior face whose two tets lie on the same side: 1 (first: tets 0 and 1)"));
  }
  SECTION("a boundary triangle reversed in the input (inward)") {
    std::vector<Triangle> input = boundary;
    std::swap(input[5][1], input[5][2]);
    const Certificate c = certify_mesh(valid, input);
    INFO(joined(c));
    CHECK_FALSE(c.ok);
    REQUIRE(c.failures.size() == 1);
    CHECK(c.failures[0] == "boundary face oriented inward: 1 (first: triangle 5)");
  }
  SECTION("an input triangle missing") {
    std::vector<Triangle> input = boundary;
    input.pop_back();
    const Certificate c = certify_mesh(valid, input);
    INFO(joined(c));
    CHECK_FALSE(c.ok);
    CHECK(has_line_starting(c, "boundary face that is not an input triangle: 1 "));
  }
  SECTION("a tet with a vertex index out of range (no crash)") {
    for (int bad : {8, -1, 1 << 30}) {
      TetMesh m = valid;
      m.tets[4][2] = bad;
      const Certificate c = certify_mesh(m, boundary);
      INFO(joined(c));
      CHECK_FALSE(c.ok);
      REQUIRE(c.failures.size() == 1);
      CHECK_THAT(c.failures[0], Contains("tet 4") && Contains(std::to_string(bad)) &&
                                    Contains("out of range"));
    }
  }
  SECTION("an empty mesh of a nonempty boundary") {
    TetMesh m = valid;
    m.tets.clear();
    const Certificate c = certify_mesh(m, boundary);
    CHECK_FALSE(c.ok);
    CHECK(has_line_starting(c, "input triangle that is not a boundary face: 12 "));
  }
}

TEST_CASE("certificate: a second-order mesh passes only with unfolded tets", "[certify]") {
  const TetMesh linear = cube_six_tets();
  const std::vector<Triangle> boundary = cube_boundary(linear);
  TetMesh p2 = tetfront::make_second_order(linear);
  CHECK(certify_mesh(p2, boundary).ok);
  // The diagonal 0-7's node nearer 7 than a quarter of it folds all six tets
  // at 7; their corners, and so the linear certificate, are as before.
  int diagonal = -1;
  for (std::size_t t = 0; t < p2.tets.size(); ++t)
    for (int e = 0; e < 6; ++e) {
      const int a = p2.tets[t][tetfront::kTetEdges[e][0]], b = p2.tets[t][tetfront::kTetEdges[e][1]];
      if (std::min(a, b) == 0 && std::max(a, b) == 7) diagonal = p2.tet_edge_nodes[t][e];
    }
  REQUIRE(diagonal >= 8);
  p2.points[diagonal] = {0.9, 0.9, 0.9};
  const Certificate folded = certify_mesh(p2, boundary);
  INFO(joined(folded));
  CHECK_FALSE(folded.ok);
  CHECK(folded.failures.size() == 1);
  CHECK(has_line_starting(folded, "second-order tet whose Jacobian is not proved positive everywhere: 6"));
  p2.tet_edge_nodes[2][1] = int(p2.points.size());
  CHECK_THAT(joined(certify_mesh(p2, boundary)), Contains("tet 2 has edge node index"));
}
