// The quality histograms of a tet mesh as SVG: the paper's Figure 2
// (Batista, Ribeiro & Santiago 2014). Row (a): σ_min, ρ and η over [0, 1];
// row (b): the volume V and the edge length ℓ normalised by their means,
// beside a summary of the counts.
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "tetfront/mesh.h"

namespace tetfront::plot {

// Counts of values in `bins` equal bins over [lo, hi]. A value equal to hi
// (within 1e-9 of the range, for rounding) falls in the last bin.
struct Histogram {
  double lo = 0, hi = 1;
  std::vector<std::size_t> counts;
  std::size_t outside = 0;     // finite values out of [lo, hi]
  std::size_t not_finite = 0;  // NaN or infinite values
};

// Requires bins > 0 and lo < hi (else std::invalid_argument).
Histogram bin_values(const std::vector<double>& values, double lo, double hi, int bins);

// The range of a histogram of values / mean: [min(0, ⌊2 min⌋/2), max(1, ⌈2 max⌉/2)]
// over the finite values, so that the bins start at 0 and end on a half.
std::pair<double, double> normalised_range(const std::vector<double>& normalised);

// The whole picture. `title` heads it (e.g. the mesh's file name).
// Throws std::invalid_argument when a tet refers to a missing vertex.
std::string quality_histograms_svg(const TetMesh& mesh, const std::string& title);

}  // namespace tetfront::plot
