#include "stages/stages.h"
#include <cstdio>
#include <cstdlib>

#include "front/face_heap.h"
#include "stages/place_tet.h"

namespace tetfront::stages {
namespace {

// One advancing-front pass (Alg. 3 / 4) over the faces of `active`. New
// faces go to `rejected` keyed by area; a rejected base face goes there with
// key 0, so the oldest faces lead the next pass (paper §2.4).
int run_pass(BuildState& s, const LoopCriteria& k, front::FaceHeap& active,
             front::FaceHeap& rejected, PlacementWorkspace& ws, Progress& progress, int level,
             int loop) {
  int created = 0;
  std::array<int, 3> new_faces;
  while (!active.empty()) {
    const int face = active.pop();
    if (!s.front.alive(face)) continue;
    if (!place_tet(s, face, k, ws, new_faces)) {
      rejected.push(0.0, face);
      continue;
    }
    ++created;
    for (int f : new_faces)
      if (f >= 0) rejected.push(s.front.face(f).area, f);
    progress.update(k.stage, level, loop, s.tets.size(), s.front.size());
  }
  return created;
}

}  // namespace

void run_stage(BuildState& s, const std::vector<LoopCriteria>& levels, Progress& progress) {
  PlacementWorkspace ws;
  front::FaceHeap active;
  for (int f : s.front.alive_faces()) active.push(s.front.face(f).area, f);
  for (int level = 0; level < int(levels.size()); ++level) {
    for (int loop = 0; loop < s.params.max_passes_per_level && s.front.size() > 0; ++loop) {
      front::FaceHeap rejected;
      const int created = run_pass(s, levels[level], active, rejected, ws, progress,
                                   level + 1, loop + 1);
      if (std::getenv("TF_TRACE")) std::fprintf(stderr, "stage %d level %d loop %d created %d front %zu tets %zu pts %zu\n", levels[level].stage, level+1, loop+1, created, s.front.size(), s.tets.size(), s.points.size());
      active = std::move(rejected);  // F_Ω <- F_Rej
      if (created == 0) break;
    }
  }
}

}  // namespace tetfront::stages
