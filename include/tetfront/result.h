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
};

// Thrown by the readers and the surface validation. what() is one line that
// names the defect and where it is: "FILE:LINE: ..." or "FILE: face K: ...".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StageTimes {
  double stage1 = 0, stage2 = 0, certify = 0, total = 0;  // seconds
};

struct MeshResult {
  Status status = Status::ok;
  bool converged = false;
  TetMesh mesh;                      // whole mesh, or what was built if !converged
  int stage1_tets = 0, stage2_tets = 0;
  int restarts = 0;                  // size perturbations used
  int star_fills = 0;                // fallback: cavities filled from a kernel point
  int retreats = 0;                  // fallback: tets removed behind stuck faces
  double size_used = 0;              // h_E of the successful (or last) try
  int front_faces_left = 0;          // 0 when converged
  bool certified = false;            // true only if the certificate ran and passed
  std::vector<std::string> certificate_failures;
  StageTimes seconds;
};

}  // namespace tetfront
