// Per-element quality samples of a tet mesh, for the pictures: the shape
// measures of each tet and the unique edges' lengths.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "tetfront/mesh.h"

namespace tetfront::plot {

// A shape measure of one tet; each is 1 for the regular tet and 0 for a flat one.
enum class Measure { sigma_min, rho, eta };

// "sigma_min", "rho" or "eta"; std::nullopt for any other name.
std::optional<Measure> measure_by_name(const std::string& name);
// The measure's symbol for a picture: "σ_min", "ρ" or "η".
const char* measure_symbol(Measure measure);

struct QualitySamples {
  std::vector<double> sigma_min, rho, eta;  // one per tet, in tet order
  std::vector<double> volume;               // signed V, one per tet
  std::vector<double> edge_length;          // ℓ, one per unique edge
};

// Throws std::invalid_argument when a tet refers to a vertex that does not
// exist, naming the tet.
void check_tet_indices(const TetMesh& mesh);

// Measures every tet and edge; checks the indices first (see above).
QualitySamples sample_quality(const TetMesh& mesh);

// One measure of every tet, in tet order; checks the indices first.
std::vector<double> measure_tets(const TetMesh& mesh, Measure measure);

}  // namespace tetfront::plot
