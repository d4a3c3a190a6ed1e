// The optimisation pass after generation: sweeps of vertex smoothing and
// topological moves (edge removal, 2-3 face flips, short-edge collapse, edge
// split) on the worst tets, until a sweep changes nothing, gains too little
// or the pass budget is spent. The first
// `fixed_vertices` points and the boundary triangles never change: flips only
// touch interior faces and edges, smoothing and collapses only free vertices.
#pragma once
#include <functional>

#include "tetfront/mesh.h"

namespace tetfront::optimize {

struct OptimizeCounts {
  int passes = 0;          // sweeps run
  int vertices_moved = 0;  // smoothing moves
  int edges_removed = 0;   // 3-2, 4-4, ... n -> 2n-4 flips
  int faces_flipped = 0;   // 2-3 flips
  int edges_collapsed = 0; // short edges collapsed (a Steiner vertex removed)
  int edges_split = 0;     // edges split by a new Steiner vertex
  int sweeps_undone = 0;   // undone as they left the mean η too low (see optimize_mesh)
};

// Tets below this objective get the topological moves.
constexpr double kFlipObjective = 0.75;

// Optimises `mesh` (positively oriented tets; the first `fixed_vertices`
// points are the input surface). Deterministic: every sweep visits vertices
// and tets in a fixed order. It stops after `max_passes` sweeps, or after
// one that changes nothing, or after one that raises the mean η by less
// than `min_gain` and leaves no fewer tets below kComfortableObjective.
// The result is never worse than `mesh` in mean η, minimum η or minimum
// dihedral angle: no move goes below the mesh's floor (TetComplex::floor),
// and when the last sweep leaves the mean η below `mesh`'s, the sweeps since
// the last state that kept it are undone (`sweeps_undone`, and the counts
// are as they were then, but `passes`). From that state the sweeps left to
// max_passes run again with TetComplex::mean_floor set: moves for the worst
// tet must then keep the mean too. A sweep in between may go below: a thin
// plate's first sweep does, on the way from a minimum dihedral of 0° to
// 20.7°. Where every tet is poor, raising the worst tet may take the good
// ones with it: a thin pin of needle triangles went from mean η 0.129 to
// 0.004, and now goes to 0.218 (minimum dihedral 0.06° → 0.10°).
// `should_stop` is asked before each sweep; the mesh returned is valid
// whenever it stops. `threads` (1 or 2) runs the smoothing's halves at
// once or in turn, and plans the flip sweeps' moves on two threads or one:
// the same mesh either way.
TetMesh optimize_mesh(const TetMesh& mesh, int fixed_vertices, int max_passes, double min_gain,
                      const std::function<bool()>& should_stop, OptimizeCounts& counts,
                      int threads = 2);

}  // namespace tetfront::optimize
