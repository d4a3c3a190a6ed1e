#include "stages/stages.h"

#include <iterator>
#include <optional>

#include "front/face_heap.h"
#include "front/retry_filter.h"
#include "stages/candidate.h"
#include "stages/lookahead.h"
#include "stages/place_tet.h"
#include "stages/stall_counter.h"

namespace tetfront::stages {
namespace {

// Tells the retry filter what the last tet changed on the front.
void report_changes(BuildState& s, std::size_t points_before, front::RetryFilter& retry) {
  for (int f : s.front.removed_since_clear()) retry.face_removed(f);
  // A node or edge that lost its last face may have got a new one since.
  for (int v : s.front.nodes_left_since_clear())
    if (s.front.faces_around(v).empty()) retry.node_left(v);
  for (const auto& [a, b] : s.front.edges_left_since_clear())
    if (s.front.edge_count(a, b) == 0) retry.edge_left(a, b);
  for (int f : s.front.added_since_clear()) retry.face_added(s.front.face(f).v);
  if (s.points.size() > points_before) {
    const Point& p = s.points.back();
    // The faces waiting at one level share their Q1 threshold: one tan, not one per face.
    std::optional<quality::SigmaMinThreshold> q1;
    double q1_level = -1;
    retry.node_added(p.bbox(), [&](const std::array<int, 3>& base,
                                   const front::SearchSphere& sphere) {
      if (!q1 || q1_level != sphere.min_quality) {
        q1.emplace(sphere.min_quality);
        q1_level = sphere.min_quality;
      }
      return could_be_candidate(s.points[base[0]], s.points[base[1]], s.points[base[2]], sphere,
                                *q1, p);
    });
  }
  s.front.clear_changes();
}

// Where the faces the retry filter woke go: with key 0, as rejected faces,
// into the pass's own heap when that key comes after its last pop (they
// would have been popped later in this pass), else into the next pass's.
void requeue_woken(front::RetryFilter& retry, front::FaceHeap& active,
                   front::FaceHeap& rejected) {
  for (int face : retry.woken()) (active.ahead(0.0, face) ? active : rejected).push(0.0, face);
  retry.clear_woken();
}

// One advancing-front pass (Alg. 3 / 4) over the faces of `active`. New
// faces go to `rejected` keyed by area; a rejected base face goes there with
// key 0, so the oldest faces lead the next pass (paper §2.4). A rejected
// face sleeps in the retry filter instead until an event wakes it (it
// would be popped and skipped meanwhile), then takes that place.
int run_pass(BuildState& s, const LoopCriteria& k, front::FaceHeap& active,
             front::FaceHeap& rejected, front::RetryFilter& retry, Lookahead& ahead,
             Progress& progress, int level, int loop) {
  int created = 0;
  Rejection why;
  Choice choice;
  while (!active.empty() && !progress.stopped()) {
    const int face = active.pop();
    if (!s.front.alive(face) || retry.unchanged(face)) continue;
    const std::size_t points_before = s.points.size();
    if (!ahead.choose(s, face, active, k, retry, choice, why)) {
      retry.rejected(face, s.front.face(face).v, why.sphere, why.tried, why.blockers,
                     why.verdicts);  // asleep now
      progress.rejected();
      continue;
    }
    ahead.built(chosen_tet_box(s, face, choice));
    const std::array<int, 3> new_faces = build_chosen_tet(s, face, k, choice);
    ++created;
    report_changes(s, points_before, retry);
    requeue_woken(retry, active, rejected);
    for (int f : new_faces)
      if (f >= 0) rejected.push(s.front.face(f).area, f);
    progress.update(k.stage, level, loop, std::size_t(s.alive_tets()), s.front.size());
  }
  return created;
}

// Whether a face has the same candidates at both levels (Q1 and the search
// sphere decide which nodes and P_ideal heights it tries).
bool same_candidates(const LoopCriteria& a, const LoopCriteria& b) {
  return a.stage == b.stage && a.min_quality == b.min_quality &&
         a.search_radius_factor == b.search_radius_factor && a.ideal_heights == b.ideal_heights;
}

// Whether every failed candidate of a face (of size `length`) fails again
// at level k; a candidate with no verdict failed make_candidate, at any level.
bool still_rejected(const LoopCriteria& k, double length,
                    const std::vector<front::CandidateVerdict>& verdicts) {
  for (const front::CandidateVerdict& v : verdicts)
    if (!still_fails(k, length, v.test, v.measure)) return false;
  return true;
}

// The levels of one stage, in order, each while it creates tets.
void run_levels(BuildState& s, const std::vector<LoopCriteria>& levels, front::RetryFilter& retry,
                Progress& progress) {
  Lookahead ahead(s.params.threads);
  front::FaceHeap active;
  for (int f : s.front.alive_faces()) active.push(s.front.face(f).area, f);
  s.front.clear_changes();  // what happened before this stage is in the faces read now
  for (int level = 0; level < int(levels.size()); ++level) {
    if (level > 0 && same_candidates(levels[level - 1], levels[level]))
      retry.next_level([&](int face, const std::vector<front::CandidateVerdict>& verdicts) {
        return still_rejected(levels[level], s.face_size(face), verdicts);
      });
    else
      retry.clear();
    requeue_woken(retry, active, active);  // between passes: all into the next one
    const bool stall_stops =
        levels[level].stage == 2 && level + 1 == int(levels.size()) &&
        s.params.last_level_stall_passes > 0;
    StallCounter stall(s.front.size());
    for (int loop = 0; loop < s.params.max_passes_per_level && s.front.size() > 0; ++loop) {
      if (progress.poll()) return;
      front::FaceHeap rejected;
      const int created = run_pass(s, levels[level], active, rejected, retry, ahead, progress,
                                   level + 1, loop + 1);
      active = std::move(rejected);  // F_Ω <- F_Rej
      if (created == 0) break;
      const int stalled = stall.after_round(s.front.size());
      if (stall_stops && stalled >= s.params.last_level_stall_passes) break;  // to the fallbacks
    }
  }
}

}  // namespace

void run_stage(BuildState& s, const std::vector<LoopCriteria>& levels, Progress& progress) {
  // Faces filled or retreated from since the last stage left with their verdicts.
  for (auto it = s.verdicts.begin(); it != s.verdicts.end();)
    it = s.front.alive(it->first) ? std::next(it) : s.verdicts.erase(it);
  front::RetryFilter retry;
  if (s.uses_grids() && !levels.empty())
    retry.use_grid(s.domain, kSphereCell * levels.front().search_radius_factor * s.field.cap());
  retry.adopt_verdicts(std::move(s.verdicts));
  run_levels(s, levels, retry, progress);
  s.verdicts = retry.take_verdicts();
}

}  // namespace tetfront::stages
