// What every move of the optimiser is judged by: the worst objective and the
// η sum of the tets it would make, and the rule that decides whether that
// beats the tets it would replace.
#pragma once
#include <algorithm>
#include <vector>

#include "optimize/tet_complex.h"

namespace tetfront::optimize {

// Below this objective a tet is "uncomfortable": moves then serve its worst
// tet first; above it they serve the mean η, keeping the worst comfortable.
constexpr double kComfortableObjective = 0.51;

struct TetsScore {
  bool valid = false;  // every tet positively oriented (exact)
  double worst = 2.0;  // their worst objective
  double eta_sum = 0;  // their sum of η
};

// `tets` scored with vertex v placed at x (v = -1: as they are). Scoring
// stops, returning an invalid score, at the first tet below `floor` or the
// mesh's floor: callers pass the level that no acceptable move may go
// below, so that most rejected candidates cost a few tets, not the whole set.
TetsScore score_with_vertex_at(const TetComplex& mesh, const std::vector<Tet>& tets, int v,
                               const Point& x, double floor = -1.0);

// A tet a move would make may serve it: its objective reaches `floor` and
// its η and dihedral sine the mesh's floor (TetComplex::floor).
inline bool reaches(const TetShape& shape, double floor, const ShapeFloor& mesh_floor) {
  return shape.objective >= floor && shape.eta >= mesh_floor.eta &&
         shape.sine >= mesh_floor.sine;
}

// The lowest worst objective that a move from tets whose worst is
// `old_worst` may leave: below it, neither rule below can hold.
inline double acceptable_floor(double old_worst) {
  return std::min(old_worst, kComfortableObjective);
}

// The worst tet of an uncomfortable set improves.
inline bool worst_gains(double old_worst, double new_worst) {
  return old_worst < kComfortableObjective && new_worst > old_worst + 1e-9;
}

// Keeping the worst above min(old worst, comfortable), the mesh's mean η
// (now mean_eta) rises: the η sum gains more than mean_eta per added tet.
inline bool mean_gains(double old_worst, double old_eta_sum, double new_worst,
                       double new_eta_sum, double added_tets, double mean_eta) {
  return new_worst >= std::min(old_worst, kComfortableObjective) &&
         new_eta_sum - old_eta_sum > added_tets * mean_eta + 1e-6;
}

// Under the mesh's mean floor (TetComplex::mean_floor), a move for the
// worst tet must keep the mean above it too: the η sum of its tets gains the
// floor per added tet (and may not fall when it adds none).
inline bool keeps_mean_floor(const TetComplex& mesh, double old_eta_sum, double new_eta_sum,
                             double added_tets) {
  return !mesh.mean_floor() || new_eta_sum - old_eta_sum >= added_tets * *mesh.mean_floor();
}

// The first rule: the worst tet gains, within the mesh's mean floor.
inline bool worst_pays(const TetComplex& mesh, double old_worst, double old_eta_sum,
                       double new_worst, double new_eta_sum, double added_tets) {
  return worst_gains(old_worst, new_worst) &&
         keeps_mean_floor(mesh, old_eta_sum, new_eta_sum, added_tets);
}

// A move from (old_worst, old_eta_sum) to `fresh` that adds `added_tets`
// tets (negative: removes) pays when either rule holds.
inline bool move_pays(const TetComplex& mesh, double old_worst, double old_eta_sum,
                      const TetsScore& fresh, double added_tets, double mean_eta) {
  return fresh.valid &&
         (worst_pays(mesh, old_worst, old_eta_sum, fresh.worst, fresh.eta_sum, added_tets) ||
          mean_gains(old_worst, old_eta_sum, fresh.worst, fresh.eta_sum, added_tets, mean_eta));
}

}  // namespace tetfront::optimize
