#include "front/retry_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "front/front.h"

namespace tetfront::front {

float rounded_up(double value) {
  const float f = float(value);
  return double(f) < value ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

void RetryFilter::WaiterLists::add(std::uint64_t key, int face, int ticket) {
  int link = free_;
  if (link >= 0) {
    free_ = links_[link].next;
    links_[link] = {face, ticket, -1};
  } else {
    link = int(links_.size());
    links_.push_back({face, ticket, -1});
  }
  const auto [it, inserted] = lists_.try_emplace(key, Ends{link, link});
  if (inserted) return;
  links_[it->second.last].next = link;
  it->second.last = link;
}

template <class Wake>
void RetryFilter::WaiterLists::fire(std::uint64_t key, Wake wake) {
  const auto it = lists_.find(key);
  if (it == lists_.end()) return;
  const Ends ends = it->second;
  lists_.erase(it);
  for (int link = ends.first; link >= 0; link = links_[link].next)
    wake(links_[link].face, links_[link].ticket);
  links_[ends.last].next = free_;  // the whole list joins the free list
  free_ = ends.first;
}

void RetryFilter::WaiterLists::clear() {
  lists_.clear();
  links_.clear();
  free_ = -1;
}

void RetryFilter::rejected(int face, const std::array<int, 3>& base, const SearchSphere& sphere,
                           const std::vector<int>& tried,
                           const std::vector<Blocker>& blockers,
                           const std::vector<CandidateVerdict>& verdicts) {
  if (face >= int(ticket_.size())) ticket_.resize(2 * face + 16, 0);
  if (ticket_[face] != 0) return;
  const int ticket = next_ticket_++;
  ticket_[face] = ticket;
  waiting_[face] = Waiting{base, sphere};
  spheres_.insert(face, sphere.box());
  for (const Blocker& b : blockers) {
    switch (b.kind) {
      case Blocker::Kind::face: waiters_.add(face_key(b.a), face, ticket); break;
      case Blocker::Kind::node: waiters_.add(node_key(b.a), face, ticket); break;
      case Blocker::Kind::edge: waiters_.add(lost_edge_key(b.a, b.b), face, ticket); break;
      case Blocker::Kind::none: break;
    }
  }
  for (int q : tried)
    for (int v : base) waiters_.add(new_edge_key(v, q), face, ticket);
  verdicts_[face] = verdicts;
}

const std::vector<CandidateVerdict>& RetryFilter::verdicts(int face) const {
  const auto it = verdicts_.find(face);
  return it == verdicts_.end() ? none_ : it->second;
}

void RetryFilter::wake(int face) {
  ticket_[face] = 0;
  const auto it = waiting_.find(face);
  spheres_.erase(face, it->second.sphere.box());
  waiting_.erase(it);
}

void RetryFilter::face_removed(int face) {
  verdicts_.erase(face);
  // Face ids are never reused: its waiters are forgotten once woken.
  waiters_.fire(face_key(face), [this](int f, int t) { wake_if_current(f, t); });
}

void RetryFilter::node_left(int node) {
  waiters_.fire(node_key(node), [this](int f, int t) { wake_if_current(f, t); });
}

void RetryFilter::edge_left(int a, int b) {
  waiters_.fire(lost_edge_key(a, b), [this](int f, int t) { wake_if_current(f, t); });
}

void RetryFilter::face_added(const std::array<int, 3>& vertices) {
  for (int i = 0; i < 3; ++i)
    waiters_.fire(new_edge_key(vertices[i], vertices[(i + 1) % 3]),
                  [this](int f, int t) { wake_if_current(f, t); });
}

void RetryFilter::node_added(const CGAL::Bbox_3& node_box, const CouldUse& could_use) {
  hits_.clear();
  spheres_.query(node_box, hits_);
  for (int face : hits_) {
    const Waiting& w = waiting_.find(face)->second;
    if (could_use(w.base, w.sphere)) wake(face);
  }
}

void RetryFilter::clear() {
  spheres_.clear();
  waiting_.clear();
  std::fill(ticket_.begin(), ticket_.end(), 0);
  waiters_.clear();
}

}  // namespace tetfront::front
