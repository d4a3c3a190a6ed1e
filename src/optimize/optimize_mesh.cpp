#include "optimize/optimize_mesh.h"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "optimize/collapse_edges.h"
#include "optimize/flip_faces.h"
#include "optimize/remove_edges.h"
#include "optimize/smooth_vertices.h"
#include "optimize/split_edges.h"
#include "optimize/tet_complex.h"

namespace tetfront::optimize {
namespace {

constexpr int kTetEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// Tet t's edges, shortest first.
std::vector<std::array<int, 2>> edges_by_length(const TetComplex& m, int t) {
  std::vector<std::pair<double, std::array<int, 2>>> edges;
  for (const auto& e : kTetEdges) {
    const int a = m.tet(t)[e[0]], b = m.tet(t)[e[1]];
    edges.push_back({(m.point(a) - m.point(b)).squared_length(), {a, b}});
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::array<int, 2>> result;
  for (const auto& e : edges) result.push_back(e.second);
  return result;
}

// Tries the flips, then the collapses, on tet t; true when one was made (t is then dead).
bool improve_tet(TetComplex& m, int t, double mean_eta, OptimizeCounts& counts) {
  for (const auto& e : kTetEdges) {
    if (remove_edge(m, m.tet(t)[e[0]], m.tet(t)[e[1]], mean_eta)) {
      ++counts.edges_removed;
      return true;
    }
  }
  for (int corner = 0; corner < 4; ++corner) {
    if (flip_face_2_3(m, t, corner, mean_eta)) {
      ++counts.faces_flipped;
      return true;
    }
  }
  // An uncomfortable tet may lose any of its edges, not only a short one.
  const bool any_length = m.objective(t) < kComfortableObjective;
  for (const auto& e : edges_by_length(m, t)) {
    if (collapse_edge(m, e[0], e[1], mean_eta, any_length) ||
        collapse_edge(m, e[1], e[0], mean_eta, any_length)) {
      ++counts.edges_collapsed;
      return true;
    }
  }
  if (!any_length) return false;
  // Last resort: a new vertex on an edge, longest first.
  const std::vector<std::array<int, 2>> edges = edges_by_length(m, t);
  for (auto e = edges.rbegin(); e != edges.rend(); ++e) {
    if (split_edge(m, (*e)[0], (*e)[1])) {
      ++counts.edges_split;
      return true;
    }
  }
  return false;
}

// Per tet slot, mesh.changes() when improve_tet last failed on it (-1:
// never). Every move it tries reads only tets around t's vertices, so it
// fails again until one of their stars changes (but for unnoticed smoothing
// moves and the small drift of the mean η between sweeps).
using FailedAt = std::vector<long>;

bool worth_trying(const TetComplex& m, int t, const FailedAt& failed_at) {
  if (t >= int(failed_at.size()) || failed_at[t] < 0) return true;
  for (int v : m.tet(t))
    if (m.changed_at(v) > failed_at[t]) return true;
  return false;
}

// One sweep of flips over the tets below kFlipObjective, worst first.
int flip_sweep(TetComplex& m, FailedAt& failed_at, OptimizeCounts& counts) {
  std::vector<std::pair<double, int>> worst;
  double eta_sum = 0;
  int alive = 0;
  for (int t = 0; t < m.tet_slots(); ++t)
    if (m.alive(t)) eta_sum += m.eta(t), ++alive;
  const double mean_eta = alive > 0 ? eta_sum / alive : 0.0;
  for (int t = 0; t < m.tet_slots(); ++t)
    if (m.alive(t) && m.objective(t) < kFlipObjective && worth_trying(m, t, failed_at))
      worst.push_back({m.objective(t), t});
  std::sort(worst.begin(), worst.end());
  int flips = 0;
  for (const auto& [objective, t] : worst) {
    if (!m.alive(t)) continue;
    const long now = m.changes();
    if (improve_tet(m, t, mean_eta, counts)) {
      ++flips;
    } else {
      failed_at.resize(m.tet_slots(), -1);
      failed_at[t] = now;
    }
  }
  return flips;
}

}  // namespace

TetMesh optimize_mesh(const TetMesh& mesh, int fixed_vertices, int max_passes,
                      const std::function<bool()>& should_stop, OptimizeCounts& counts) {
  TetComplex m(mesh, fixed_vertices);
  Smoother smoother(m);
  FailedAt failed_at;
  for (int pass = 0; pass < max_passes && !should_stop(); ++pass) {
    ++counts.passes;
    const int moved = smoother.sweep(m);
    counts.vertices_moved += moved;
    if (moved + flip_sweep(m, failed_at, counts) == 0) break;
  }
  return m.to_tet_mesh(mesh.boundary);
}

}  // namespace tetfront::optimize
