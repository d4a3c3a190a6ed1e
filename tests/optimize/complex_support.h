// Exact checks of an optimize::TetComplex for the optimiser's tests: its
// alive tets as a TetMesh, measured by tests/exact_volume.h.
#pragma once
#include <algorithm>

#include "exact_volume.h"
#include "optimize/tet_complex.h"

namespace tetfront_test {

inline Exact six_volume(const tetfront::optimize::TetComplex& m) {
  return six_volume(m.to_tet_mesh({}));
}

inline bool all_positive(const tetfront::optimize::TetComplex& m) {
  return all_positive(m.to_tet_mesh({}));
}

inline int alive_tets(const tetfront::optimize::TetComplex& m) {
  int n = 0;
  for (int t = 0; t < m.tet_slots(); ++t) n += m.alive(t);
  return n;
}

// The worst objective of the alive tets.
inline double worst_objective(const tetfront::optimize::TetComplex& m) {
  double w = 2;
  for (int t = 0; t < m.tet_slots(); ++t)
    if (m.alive(t)) w = std::min(w, m.objective(t));
  return w;
}

}  // namespace tetfront_test
