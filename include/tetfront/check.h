// tetfront check: exact validation of a tet mesh (optionally against the
// surface it should fill) and of a triangle surface. Every validity decision
// is an exact CGAL predicate on the file's doubles; nothing is repaired.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tetfront/mesh.h"

namespace tetfront {

// One offending element: the indices it is named by (0-based; a tet, a
// vertex, a face as its three vertices, or a pair of tets) and a one-line
// description with coordinates.
struct Offender {
  std::vector<long long> indices;
  std::string text;
};

// One class of defect: how many there are and the first few of them.
struct DefectClass {
  std::string key;    // JSON key, e.g. "inverted_tets"
  std::string title;  // human name, e.g. "inverted tets"
  long long count = 0;
  std::vector<Offender> first;  // at most CheckReport::kMaxListed, in index order
};

// An informational figure that decides nothing (sizes, volumes, convention).
struct Figure {
  std::string key;
  std::string text;    // the value as printed
  double value = 0;    // the value as a number (NaN when not numeric)
};

// What a check found. Every class that was checked is listed, also with a
// zero count, in a fixed order, so that the output is deterministic.
struct CheckReport {
  static constexpr int kMaxListed = 5;
  std::vector<DefectClass> defects;
  std::vector<Figure> figures;
  // For --mark: the tets (input indices) and faces (input vertex indices)
  // named by any defect, each sorted and without repeats.
  std::vector<int> marked_tets;
  std::vector<Triangle> marked_faces;
  // Wall-clock seconds per check family, in the order run (for --timing;
  // not part of the printed report).
  std::vector<std::pair<std::string, double>> phase_seconds;

  // True when no class has a non-zero count.
  bool valid() const;
  // The class with `key`, or nullptr.
  const DefectClass* find(const std::string& key) const;
  // The figure with `key`, or nullptr.
  const Figure* find_figure(const std::string& key) const;
};

// Which tet-mesh checks to run (all by default).
struct TetCheckOptions {
  bool overlap = true;  // the box-pair contact and overlap tests, the costliest part
  // Test every box pair, also where the orientation and face checks prove
  // that the pairs with a boundary tet suffice (for tests of that proof).
  bool all_box_pairs = false;
};

// Checks a tet mesh as read from a file, taken as it is (nothing reoriented,
// nothing welded in the input). Vertices at identical coordinates are one
// point for every check after the one that reports them. With `surface`, the
// mesh must fill it: its vertices, its triangles as the boundary faces, and
// the enclosed volume (a figure). `surface` may be any soup; its own validity
// is checked by check_surface.
CheckReport check_tet_mesh(const TetMesh& mesh, const SurfaceMesh* surface,
                           const TetCheckOptions& options = {});

// A point that a TetGen .poly or .smesh names as a volume hole.
struct SurfaceHole {
  Point3 point;
  int number = 0;  // as the file numbers it
  int line = 0;    // of the file, 1-based; 0 when not from a file
};

// A triangle surface as read, before any validation: faces may have any
// size and indices may be out of range.
struct SurfaceSoup {
  std::vector<Point3> points;
  std::vector<std::vector<long long>> faces;
  std::vector<SurfaceHole> holes;  // from .poly / .smesh; empty for other formats
  std::vector<SurfaceHole> region_points;  // a .poly's region list (SurfaceMesh::region_seeds)
};

// Checks a surface: finite coordinates, triangles only, indices in range,
// degenerate triangles, duplicate faces, unused and coincident vertices,
// closed, edge- and vertex-manifold, consistently oriented, self-intersecting
// pairs (exact), and outward (every component's signed volume has the sign
// its nesting asks for). Figures: components and their enclosed volumes.
// With holes, also that each lies outside the volume (class holes_inside,
// exact; decided only where the outward test is), as `tetfront mesh` asks;
// with region points, that each lies inside it (class regions_outside).
CheckReport check_surface(const SurfaceSoup& soup);

}  // namespace tetfront
