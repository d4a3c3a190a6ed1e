// Statistics of a tetrahedral mesh in the layout of Table 1 of Batista,
// Ribeiro & Santiago (CILAMCE 2014): min, mean μ, max and standard deviation σ
// of each measure, the same normalised by the mean, and the fraction above 0.5.
#pragma once
#include <cstddef>
#include <string>

#include "io/json_writer.h"
#include "tetfront/mesh.h"

namespace tetfront::quality {

// Summary of one measure over a population of samples. Every field is NaN
// when there are no samples; the normalised ones are NaN when μ = 0.
struct Stats {
  std::size_t count = 0;  // samples
  double min = 0, mean = 0, max = 0;  // min, μ, max
  double std = 0;                     // σ, population standard deviation
  double norm_min = 0, norm_max = 0;  // min/μ, max/μ
  double norm_std = 0;                // σ/μ
  // Fraction of the samples above 0.5. For the unit-free shape measures
  // σ_min, ρ, η it is of the values themselves, as in the paper's text. For
  // the measures with a unit (ℓ, V, and the dihedral angle) a raw threshold
  // of 0.5 would depend on the unit, so there it is of the normalised values
  // x/μ: e.g. the fraction of edges longer than half the mean edge.
  double frac_above_half = 0;
};

// The tets on the mesh's boundary triangles (TetMesh::boundary; the first
// tet in order with the triangle as a face): their mean η, and the mean of
// each such triangle's best_mean_ratio_on_triangle, a bound that no mesh
// keeping those triangles can pass. Both NaN when no triangle has a tet.
struct BoundaryFaceReport {
  std::size_t triangles = 0;  // boundary triangles
  std::size_t tets = 0;       // triangles with a tet on them
  double eta_mean = 0;        // of those tets
  double eta_bound_mean = 0;  // of their triangles' bounds
};
BoundaryFaceReport measure_boundary_faces(const TetMesh& mesh);

struct QualityReport {
  std::size_t vertices = 0, edges = 0, faces = 0, tets = 0;  // unique edges and triangles
  std::size_t edge_nodes = 0;  // of a second-order mesh (not among the vertices)
  std::size_t regions = 1;     // distinct TetMesh::tet_regions labels (1 without)
  Stats edge_length;  // ℓ, over unique edges
  Stats volume;       // V, signed: an inverted tet shows as a negative minimum
  Stats sigma_min;    // σ_min, minimum solid angle / that of the regular tet
  Stats rho;          // ρ = 3 r / R
  Stats eta;          // η, mean ratio
  Stats dihedral;     // interior dihedral angles in degrees, all six per tet
  std::size_t dihedrals_below_10_deg = 0;          // angles
  std::size_t tets_with_dihedral_below_10_deg = 0;  // tets with at least one
  BoundaryFaceReport boundary_faces;
};

// The shape measures alone: η and the dihedral angles, the same values as
// measure_quality's, for callers that need no more (the optimiser's before
// and after lines), at a fraction of its cost.
struct ShapeReport {
  std::size_t tets = 0;
  Stats eta;       // η, mean ratio
  Stats dihedral;  // interior dihedral angles in degrees, all six per tet
  std::size_t dihedrals_below_10_deg = 0;          // angles
  std::size_t tets_with_dihedral_below_10_deg = 0;  // tets with at least one
};

// The mesh's distinct edges (u, w), u < w, in order of u then w.
std::vector<std::pair<int, int>> unique_edge_list(const TetMesh& mesh);

// Measures every tet of the mesh. Throws std::invalid_argument when a tet
// refers to a vertex that does not exist.
QualityReport measure_quality(const TetMesh& mesh);

// η and the dihedral angles of every tet; throws like measure_quality.
ShapeReport measure_shapes(const TetMesh& mesh);

// A fraction as printed to `resolution` (e.g. 1e-4 for a percentage with two
// decimals): below 1 it is at most 1 - resolution, so a mesh with one tet
// below the threshold never reads as 100.00%; otherwise it is `fraction`.
double printable_fraction(double fraction, double resolution);

// The counts and the paper's Table 1 (plus a dihedral row), as text.
std::string format_table(const QualityReport& report);

// {"vertices", "edges", "faces", "tets", "dihedrals_below_10_deg",
//  "tets_with_dihedral_below_10_deg",
//  "edge_length", "volume", "sigma_min", "rho", "eta", "dihedral",
//  "boundary_faces"}, each measure an object {"min", "mean", "max", "std", "frac_above_half",
// "norm_min", "norm_max", "norm_std"}, "boundary_faces" {"triangles", "tets",
// "eta_mean", "eta_bound_mean"}. The object form lets a caller add keys.
io::JsonObject to_json_object(const QualityReport& report);
std::string to_json(const QualityReport& report);

}  // namespace tetfront::quality
