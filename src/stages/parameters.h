// Parameters: the per-loop thresholds of both stages, derived once from the
// Options (the paper's values) and the element size h_E. Lengths here are
// relative: the criteria multiply them by the base face's target edge
// length ℓ*, which is h_E for a face of about that size.
#pragma once
#include <vector>

#include "tetfront/options.h"

namespace tetfront::stages {

// The thresholds of one loop over the front (one "quality level").
struct LoopCriteria {
  int stage = 1;                    // 1 or 2
  double min_quality = 0;           // min Q_E (Q1)
  double min_face_point = 0;        // min d_fp / ℓ* (Q2)
  double min_edge_point = 0;        // min d_lp / ℓ* (Q3)
  double min_edge_edge = 0;         // min d_ll / ℓ* (Q4)
  double min_point_face = 0;        // min d_pf / ℓ* (Q5)
  double min_face_edge_angle = 0;   // min θ_fl, radians (Q6)
  double min_face_face_angle = 0;   // min θ_ff, radians (Q7)
  std::vector<double> ideal_heights;  // P_ideal heights tried, x the full height
  double search_radius_factor = 1;  // search sphere radius, x r_S
};

struct Parameters {
  double size = 0;  // h_E
  std::vector<LoopCriteria> stage1, stage2;
  int max_passes_per_level = 0;
  int last_level_stall_passes = 0;  // Options::last_level_stall_passes
  int threads = 1;                  // 1 or 2, from Options::threads
};

// Options::threads resolved: 0 gives 2 on a machine with two cores or more.
int resolved_threads(int requested);

// Stage 1: min Q_E per level as given; Q2-Q7 start at the paper's values and
// drop by `criteria_decay` per level. Stage 2 continues that decay, zeroes
// Q2-Q7 in its last loop, halves min d_pf per loop, and tries P_ideal at
// heights 1, 0.8, 0.64, ... down to 0.2.
Parameters derive_parameters(const Options& options, double size);

}  // namespace tetfront::stages
