#include "front/retry_filter.h"

#include <algorithm>

#include "front/front.h"

namespace tetfront::front {

void RetryFilter::rejected(int face, const std::array<int, 3>& base,
                           const CGAL::Bbox_3& sphere_box, const std::vector<int>& tried,
                           const std::vector<int>& blockers,
                           const std::vector<CandidateVerdict>& verdicts) {
  if (face >= int(ticket_.size())) ticket_.resize(2 * face + 16, 0);
  if (ticket_[face] != 0) return;
  const int ticket = next_ticket_++;
  ticket_[face] = ticket;
  sphere_box_[face] = sphere_box;
  spheres_.insert(face, sphere_box);
  for (int b : blockers) by_blocker_[b].push_back({face, ticket});
  for (int q : tried)
    for (int v : base) by_edge_[Front::edge_key(v, q)].push_back({face, ticket});
  verdicts_[face] = verdicts;
}

const std::vector<CandidateVerdict>& RetryFilter::verdicts(int face) const {
  const auto it = verdicts_.find(face);
  return it == verdicts_.end() ? none_ : it->second;
}

void RetryFilter::wake(int face) {
  ticket_[face] = 0;
  const auto box = sphere_box_.find(face);
  spheres_.erase(face, box->second);
  sphere_box_.erase(box);
}

void RetryFilter::wake_all(std::vector<Waiter>& waiters) {
  for (const Waiter& w : waiters)
    if (ticket_[w.face] == w.ticket) wake(w.face);
}

void RetryFilter::face_removed(int face) {
  verdicts_.erase(face);
  const auto it = by_blocker_.find(face);
  if (it == by_blocker_.end()) return;
  wake_all(it->second);
  by_blocker_.erase(it);  // face ids are never reused
}

void RetryFilter::face_added(const std::array<int, 3>& vertices) {
  for (int i = 0; i < 3; ++i) {
    const auto it = by_edge_.find(Front::edge_key(vertices[i], vertices[(i + 1) % 3]));
    if (it == by_edge_.end()) continue;
    wake_all(it->second);
    by_edge_.erase(it);
  }
}

void RetryFilter::node_added(const CGAL::Bbox_3& node_box) {
  hits_.clear();
  spheres_.query(node_box, hits_);
  for (int face : hits_) wake(face);
}

void RetryFilter::clear() {
  spheres_.clear();
  sphere_box_.clear();
  std::fill(ticket_.begin(), ticket_.end(), 0);
  by_blocker_.clear();
  by_edge_.clear();
  verdicts_.clear();
}

}  // namespace tetfront::front
