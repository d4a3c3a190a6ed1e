// Result of tetfront::mesh_surface: status, the mesh, and what happened.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "tetfront/mesh.h"

namespace tetfront {

// Process exit codes of the CLI; Status values equal them.
enum class Status : int {
  ok = 0,
  usage = 2,                // bad command line
  invalid_input = 3,        // unreadable file or invalid surface
  not_converged = 4,        // front not empty after all restarts
  certificate_failed = 5,   // the exact certificate found a defect (a bug)
  cancelled = 7,            // Options::should_stop asked to stop (library only)
};

// Thrown by the readers and the surface validation. what() is one line that
// names the defect and where it is: "FILE:LINE: ..." or "FILE: face K: ...".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StageTimes {
  double stage1 = 0, stage2 = 0, optimize = 0, certify = 0, total = 0;  // seconds
  double fallbacks = 0;  // the part of stage2 spent in the convergence fallbacks
};

// The shape of a mesh in a few figures, to compare before and after the
// optimisation.
struct QualitySummary {
  int tets = 0;
  double eta_mean = 0, eta_min = 0;   // mean ratio η
  double eta_frac_above_half = 0;     // fraction of tets with η > 0.5
  double dihedral_min = 0, dihedral_max = 0;  // degrees
  int dihedrals_below_10 = 0;         // dihedral angles below 10 degrees
  int tets_with_dihedral_below_10 = 0;  // tets with at least one
};

struct OptimizationReport {
  bool ran = false;
  int passes = 0;          // sweeps run
  int vertices_moved = 0;  // smoothing moves
  int edges_removed = 0;   // edge removal flips (3-2, 4-4, ..., n -> 2n-4)
  int faces_flipped = 0;   // 2-3 flips
  int edges_collapsed = 0; // short edges collapsed, each removing a Steiner vertex
  int edges_split = 0;     // edges split by a new Steiner vertex (last resort on a bad tet)
  bool cut_by_time_limit = false;  // stopped (or skipped) at Options::time_limit
  // Sweeps undone because the last of them left the mean η below the
  // generated mesh's. The pass then went on from the last state that kept
  // it, with moves for the worst tet that keep it too. The counts above are
  // of the sweeps kept, but `passes`, which counts all sweeps run.
  int sweeps_undone = 0;
  QualitySummary before, after;
};

// The size field used and how well the mesh follows it.
struct SizeFieldReport {
  bool graded = false;
  double gradation = 0;              // graded only
  double h_min = 0, h_max = 0;       // h over the mesh vertices
  // Achieved edge length over the target, ℓ / h, h the mean at the ends.
  double ratio_mean = 0, ratio_std = 0;
  double ratio_frac_within = 0;      // fraction of edges with ℓ/h in [0.7, 1.4]
};

// An edge-connected part of the front that a run which did not converge
// left: where the mesher got stuck (see --partial for the tets around it).
struct FrontRegion {
  int faces = 0;
  Point3 min{}, max{};  // the box of its faces' vertices
};

struct MeshResult {
  Status status = Status::ok;
  bool converged = false;
  TetMesh mesh;                      // whole mesh, or what was built if !converged
  int stage1_tets = 0, stage2_tets = 0;  // as generated, before the optimisation's flips
  int restarts = 0;                  // size perturbations used
  int star_fills = 0;                // fallback: cavities filled from a kernel point
  int retreats = 0;                  // fallback: tets removed behind stuck faces
  int steiner_fills = 0;             // fallback: Steiner points joined to a non-star cavity
  double size_used = 0;              // h_E (uniform) or the cap (graded) of the last try
  SizeFieldReport size_field;
  int front_faces_left = 0;          // 0 when converged
  int front_components_left = 0;     // the front left's edge-connected components
  // The largest of them (at most 5), most faces first; ties by lowest face id.
  std::vector<FrontRegion> front_regions;
  bool time_limit_reached = false;   // Options::time_limit passed (see there)
  bool certified = false;            // true only if the certificate ran and passed
  std::vector<std::string> certificate_failures;
  OptimizationReport optimization;
  StageTimes seconds;
};

}  // namespace tetfront
