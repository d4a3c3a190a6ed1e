#include "stages/place_tet.h"

#include <algorithm>
#include <cmath>

#include "quality/tet_metrics.h"
#include "stages/candidate.h"
#include "stages/ideal_node.h"

namespace tetfront::stages {
namespace {

// Front nodes in the search sphere on the unmeshed side that pass Q1, best
// Q_E first (ties by index, so the order is deterministic). ws.nodes stays in
// the index's order: its users do not depend on it.
void rank_nodes(const BuildState& s, const std::array<int, 3>& base,
                const front::SearchSphere& sphere, const CGAL::Bbox_3& sphere_box,
                PlacementWorkspace& ws) {
  const Point& a = s.points[base[0]];
  const Point& b = s.points[base[1]];
  const Point& c = s.points[base[2]];
  ws.nodes.clear();
  ws.ranked.clear();
  s.front.nodes_near(sphere_box, ws.nodes);
  const quality::SigmaMinThreshold q1(sphere.min_quality);
  for (int q : ws.nodes) {
    if (q == base[0] || q == base[1] || q == base[2]) continue;
    const Point& p = s.points[q];
    if (!could_be_candidate(a, b, c, sphere, q1, p)) continue;
    ws.ranked.emplace_back(-quality::sigma_min(a, b, c, p), q);  // Q_E
  }
  std::sort(ws.ranked.begin(), ws.ranked.end());
}

// The heights of P_ideal to try that pass Q1.
void rank_ideal_points(const Point& a, const Point& b, const Point& c, const IdealNode& ideal,
                       const LoopCriteria& k, PlacementWorkspace& ws) {
  ws.ideal_points.clear();
  ws.ideal_keys.clear();
  const quality::SigmaMinThreshold q1(k.min_quality);
  for (int i = 0; i < int(k.ideal_heights.size()); ++i) {
    const Point p = ideal_point_at(ideal, k.ideal_heights[i]);
    if (!is_finite(p) || !q1.reached_by(a, b, c, p)) continue;
    ws.ideal_points.push_back(p);
    ws.ideal_keys.push_back(-1 - i);
  }
}

// One R-tree query for all candidates, when first needed: the faces within
// reach of any of them (each test's box lies inside this one).
void fetch_neighbourhood_when_needed(const BuildState& s, const std::array<int, 3>& base,
                                     const LoopCriteria& k, double length,
                                     PlacementWorkspace& ws) {
  CGAL::Bbox_3 box = s.points[base[0]].bbox() + s.points[base[1]].bbox() +
                     s.points[base[2]].bbox();
  for (const auto& ranked : ws.ranked) box += s.points[ranked.second].bbox();
  for (const Point& p : ws.ideal_points) box += p.bbox();
  fetch_faces_when_needed(grown(box, criteria_reach(k, length)), ws.near);
}

front::CandidateVerdict verdict_of(const front::Front& front, const Candidate& c, int key,
                                   const Failure& failure) {
  std::uint8_t front_edges = 0;
  if (c.apex >= 0)
    for (int i = 0; i < 3; ++i) front_edges |= (front.edge_count(c.base[i], c.apex) > 0) << i;
  return {key, failure.blocker, c.closes, front_edges, failure.test,
          front::rounded_up(failure.measure)};
}

// Up to this many verdicts are scanned; more are looked up in a sorted
// index (a needle face of a thin part has thousands: scans were quadratic).
constexpr std::size_t kScannedVerdicts = 16;

void index_verdicts(const std::vector<front::CandidateVerdict>& before, PlacementWorkspace& ws) {
  ws.verdict_index.clear();
  if (before.size() <= kScannedVerdicts) return;
  for (int i = 0; i < int(before.size()); ++i) ws.verdict_index.emplace_back(before[i].apex, i);
  std::sort(ws.verdict_index.begin(), ws.verdict_index.end());
}

// The first verdict of candidate `key` in `before`, or null.
const front::CandidateVerdict* verdict_for(const std::vector<front::CandidateVerdict>& before,
                                           const PlacementWorkspace& ws, int key) {
  if (before.size() <= kScannedVerdicts) {
    for (const front::CandidateVerdict& v : before)
      if (v.apex == key) return &v;
    return nullptr;
  }
  const auto it = std::lower_bound(ws.verdict_index.begin(), ws.verdict_index.end(),
                                   std::make_pair(key, -1));
  return it != ws.verdict_index.end() && it->first == key ? &before[it->second] : nullptr;
}

// Where a blocker is: its face's, node's or edge's box.
CGAL::Bbox_3 blocker_box(const std::vector<Point>& points, const front::Front& front,
                         const front::Blocker& b) {
  switch (b.kind) {
    case front::Blocker::Kind::face: {
      const auto& v = front.face(b.a).v;
      return points[v[0]].bbox() + points[v[1]].bbox() + points[v[2]].bbox();
    }
    case front::Blocker::Kind::node: return points[b.a].bbox();
    case front::Blocker::Kind::edge: return points[b.a].bbox() + points[b.b].bbox();
    case front::Blocker::Kind::none: break;
  }
  return CGAL::Bbox_3();
}

// The candidate failed at the face's last rejection and must fail again: its
// blocker is still on the front, nothing about its sides changed and this
// level's bound on the failed test still exceeds what it measured.
const front::CandidateVerdict* fails_again(const std::vector<Point>& points,
                                           const front::Front& front, const Neighbourhood& near,
                                           const front::CandidateVerdict* v, const Candidate& c,
                                           int key, const LoopCriteria& k, double length) {
  if (v == nullptr || !v->blocker.some()) return nullptr;
  note_read(near, blocker_box(points, front, v->blocker));
  if (!front.on_front(v->blocker)) return nullptr;
  if (!still_fails(k, length, v->test, v->measure)) return nullptr;
  const front::CandidateVerdict now = verdict_of(front, c, key, {v->blocker});
  return now.closes == v->closes && now.front_edges == v->front_edges ? v : nullptr;
}

// Q2-Q7 and V1-V2, unless `before` says it fails again; a failure is
// recorded in `why` under `key` (see CandidateVerdict::apex).
bool passes(const BuildState& s, PlacementWorkspace& ws, const Candidate& c, int key,
            const LoopCriteria& k, double length,
            const std::vector<front::CandidateVerdict>& before, Rejection& why) {
  Failure failure;
  if (const front::CandidateVerdict* old =
          fails_again(s.points, s.front, ws.near, verdict_for(before, ws, key), c, key, k,
                      length)) {
    failure = {old->blocker, old->test, old->measure};
  } else {
    if (is_suitable(s.points, s.front, ws.near, c, k, length, ws.nodes, failure) &&
        is_valid(s.points, s.front, ws.near, c, failure.blocker))
      return true;
  }
  if (failure.blocker.some()) why.blockers.push_back(failure.blocker);
  why.verdicts.push_back(verdict_of(s.front, c, key, failure));
  return false;
}

}  // namespace

bool could_be_candidate(const Point& a, const Point& b, const Point& c,
                        const front::SearchSphere& sphere, const quality::SigmaMinThreshold& q1,
                        const Point& p) {
  return (p - sphere.centre).squared_length() <= sphere.radius_sq() &&
         CGAL::orientation(a, b, c, p) == CGAL::POSITIVE && q1.reached_by(a, b, c, p);
}

bool choose_tet(const BuildState& s, int base_face, const LoopCriteria& k,
                const std::vector<front::CandidateVerdict>& before, PlacementWorkspace& ws,
                Choice& choice, Rejection& why) {
  const std::array<int, 3> base = s.front.face(base_face).v;
  const Point& a = s.points[base[0]];
  const Point& b = s.points[base[1]];
  const Point& c = s.points[base[2]];
  const double size = s.face_size(base_face);  // ℓ*
  const IdealNode ideal = ideal_node(a, b, c, size);
  const double radius = ideal.search_radius * k.search_radius_factor;
  why.sphere = {ideal.point, radius, k.min_quality};
  const CGAL::Bbox_3 sphere_box = why.sphere.box();
  why.tried.clear();
  why.blockers.clear();
  why.verdicts.clear();
  forget_faces(ws.near);
  // The base face's own vertices and edges are read too (candidates' sides).
  note_read(ws.near, sphere_box + a.bbox() + b.bbox() + c.bbox());
  choice = Choice{};
  rank_nodes(s, base, why.sphere, sphere_box, ws);  // Q1
  rank_ideal_points(a, b, c, ideal, k, ws);
  // Q1 depends on E alone: with no candidate left the front is not needed.
  if (ws.ranked.empty() && ws.ideal_points.empty()) return false;

  ws.near.base = base_face;
  index_verdicts(before, ws);
  fetch_neighbourhood_when_needed(s, base, k, size, ws);
  Candidate cand;
  for (const auto& [neg_quality, q] : ws.ranked) {
    why.tried.push_back(q);
    int blocker = -1;
    if (!make_candidate(s.front, base, q, s.points[q], cand, blocker)) {
      why.blockers.push_back(front::Blocker::face(blocker));
      continue;
    }
    if (!passes(s, ws, cand, q, k, size, before, why)) continue;
    choice.found = true;
    choice.apex = q;
    return true;
  }
  for (int i = 0; i < int(ws.ideal_points.size()); ++i) {
    const Point& p = ws.ideal_points[i];
    int unused = -1;
    make_candidate(s.front, base, -1, p, cand, unused);  // a new node closes nothing
    if (!passes(s, ws, cand, ws.ideal_keys[i], k, size, before, why)) continue;
    choice.found = true;
    choice.apex = -1;
    choice.new_point = p;
    return true;
  }
  return false;
}

CGAL::Bbox_3 chosen_tet_box(const BuildState& s, int base_face, const Choice& choice) {
  const auto& v = s.front.face(base_face).v;
  const Point& apex = choice.apex >= 0 ? s.points[choice.apex] : choice.new_point;
  return s.points[v[0]].bbox() + s.points[v[1]].bbox() + s.points[v[2]].bbox() + apex.bbox();
}

std::array<int, 3> build_chosen_tet(BuildState& s, int base_face, const LoopCriteria& k,
                                    const Choice& choice) {
  const int apex = choice.apex >= 0 ? choice.apex : s.add_point(choice.new_point);
  return s.add_tet(base_face, apex, k.stage);
}

}  // namespace tetfront::stages
