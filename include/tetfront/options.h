// Options of tetfront::mesh_surface. The defaults are the values of
// Batista, Ribeiro & Santiago (CILAMCE 2014), section 2; each field names the
// paper's symbol. Lengths are relative to the element size h_E unless noted.
#pragma once
#include <array>
#include <functional>

namespace tetfront {

// How the target edge length varies over the domain.
enum class SizeMode {
  automatic,  // graded when the surface triangle sizes vary (see below), else uniform
  uniform,    // the paper's constant h_E
  graded,     // h(x) from the surface triangles, graded into the interior
};

struct Options {
  // h_E: the target element size (absolute length). 0 means the mean
  // boundary edge length of the input. A graded field is capped by it; with
  // 0 it is capped by the largest h_v of the surface.
  double size = 0.0;

  // Graded size field (beyond the paper): h(x) = min(cap, min over surface
  // vertices v of h_v + (gradation - 1)|x - v|), h_v the mean surface edge
  // length at v. `automatic` grades a surface whose h_v vary: 95th
  // percentile > 3 x 5th. The paper's criteria (P_ideal height, r_S, Q2-Q7
  // distances) then scale with the local h of each base face.
  SizeMode size_mode = SizeMode::automatic;
  double gradation = 1.3;  // h grows by at most (gradation - 1) per unit length

  // Reorient a closed surface that is inconsistently oriented (triangles
  // reversed until each edge is traversed once each way), inward or
  // mis-nested (PMP::orient_to_bound_a_volume), instead of rejecting it.
  // Nothing else is ever repaired.
  bool orient = false;

  // Certify the result exactly after meshing (orientation, face pairing,
  // boundary = input).
  bool certify = true;

  // Print progress on stderr when it is a terminal.
  bool progress = true;

  // Polled now and then while meshing (every 256 tets made or base faces
  // rejected, or a second after the last poll, between passes, Steiner fills and
  // optimisation sweeps); when it returns true, mesh_surface stops and
  // returns Status::cancelled with what was built. Empty: never stops. It
  // runs on the meshing thread.
  std::function<bool()> should_stop;

  // Wall-clock seconds for the run; 0: no limit. Checked where should_stop is
  // polled. Past it, generation stops (Status::not_converged, with
  // MeshResult::time_limit_reached); once the front is empty, the
  // optimisation stops before its next sweep (or does not start) and the mesh
  // as it is then is certified and returned. Certifying it comes after the limit.
  double time_limit = 0.0;

  // Threads: 1, or 2 to search faces ahead in the generation, and in the
  // optimisation to smooth the two halves of the mesh at once and plan the
  // flips of 64 tets at a time; 0: 2 on a
  // machine with two cores or more, else 1. More than 2 counts as 2. The
  // mesh is the same, bit for bit, whatever the value.
  int threads = 0;

  // Restarts by size perturbation (paper §2): h_E <- h_E (1 + delta_k) for
  // the k-th restart, |delta_k| <= 0.15.
  std::array<double, 6> restart_deltas = {0.05, -0.05, 0.10, -0.10, 0.15, -0.15};
  int max_restarts = 6;

  // --- Stage 1 (Alg. 2-3): four quality levels ---
  std::array<double, 4> stage1_min_quality = {0.60, 0.60, 0.40, 0.40};  // min Q_E
  double min_face_point_distance = 0.67;  // min d_fp, x h_E, level 1
  double min_edge_point_distance = 0.67;  // min d_lp, x h_E, level 1
  double min_edge_edge_distance = 0.60;   // min d_ll, x h_E, level 1
  double min_face_edge_angle_deg = 45.0;  // min theta_fl, level 1
  double min_face_face_angle_deg = 60.0;  // min theta_ff, level 1
  double criteria_decay = 0.85;           // Q2-Q7 bounds x this per loop (-15%)
  double min_point_face_distance = 0.67;  // min d_pf (Q5), x h_E

  // --- Stage 2 (Alg. 4): four loops ---
  std::array<double, 4> stage2_min_quality = {0.40, 0.30, 0.20, 0.0};  // min Q_E
  double point_face_distance_decay = 0.5;  // min d_pf halves per loop
  double ideal_height_shrink = 0.8;        // P_ideal height x0.8 per try
  double ideal_height_floor = 0.2;         // down to 20% of the original

  // Convergence fallback after Stage 2 (beyond the paper): rounds of
  // star-filling closed cavities from a kernel point, then retreating one
  // layer of tets behind the stuck faces and running Stage 2 again. A plate
  // thinner than h_E (data/hard/plate.off) needs more than 8: with 8, every
  // restart ended with a cavity of 40 faces through it (12, 16, 24 converge).
  int fallback_rounds = 12;
  // Within a round, before retreating: at most this many Steiner fills
  // (a point where a non-star-shaped component is narrow, joined to the
  // faces that see it), each followed by star fills, in components of at
  // most steiner_fill_max_faces faces.
  int steiner_fills_per_round = 200;
  int steiner_fill_max_faces = 5000;
  // A round's Steiner fills stop after this many fills in a row that leave
  // the front no smaller than its smallest size in the round: such fills
  // only move the front around (a thin cavity), and a retreat does better.
  int steiner_fill_stall = 10;

  // Optimisation after generation (beyond the paper): sweeps of
  // quality-driven smoothing of interior vertices and topological moves on
  // the worst tets (edge removal, 2-3 flips, short-edge collapse, edge
  // split). The surface never changes.
  bool optimize = true;
  int optimize_passes = 10;  // at most this many sweeps; stops when one changes nothing
  // It also stops after a sweep that raised the mean η by less than this
  // without leaving fewer poor tets (objective min(η, dihedral sine ratio)
  // below 0.51); 0: never. On the cube at h = 1/20 the four sweeps after the
  // first below 1e-3 took 15% of the pass and gained 0.0006 of mean η.
  double optimize_min_gain = 1e-3;

  // 1: linear (4-node) tets. 2: the result is made second-order
  // (make_second_order: 10-node tets, a node at each edge's midpoint) before
  // the certificate, which checks its corners' linear mesh and proves every
  // 10-node tet's Jacobian positive over the whole tet.
  int element_order = 1;

  // Safety bound on the passes of one quality level ("repeat while elements
  // are created"); each pass creates at least one tet, so this never binds
  // on a converging run.
  int max_passes_per_level = 100000;
  // Stage 2's last level (min Q_E 0) also stops after this many passes in a
  // row that leave the front no smaller than its smallest size at that level
  // (beyond the paper; 0: never), and the fallbacks take the stuck front. On
  // thin-walled parts such passes made a few tets each, seconds apiece, for
  // minutes.
  int last_level_stall_passes = 20;
};

}  // namespace tetfront
