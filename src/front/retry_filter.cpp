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
  ++used_;
  const auto [ends, inserted] = lists_.try_emplace(key, Ends{link, link});
  if (inserted) return;
  links_[ends->last].next = link;
  ends->last = link;
}

template <class Wake>
void RetryFilter::WaiterLists::fire(std::uint64_t key, Wake wake) {
  const Ends* found = lists_.find(key);
  if (found == nullptr) return;
  const Ends ends = *found;
  lists_.erase(key);
  for (int link = ends.first; link >= 0; link = links_[link].next, --used_)
    wake(links_[link].face, links_[link].ticket);
  links_[ends.last].next = free_;  // the whole list joins the free list
  free_ = ends.first;
}

template <class Current>
void RetryFilter::WaiterLists::drop_stale(Current current) {
  std::vector<std::uint64_t> emptied;  // erased after the walk, which a shift would upset
  lists_.for_each([&](std::uint64_t key, Ends& ends) {
    Ends kept{-1, -1};
    for (int link = ends.first; link >= 0;) {
      const int next = links_[link].next;
      if (current(links_[link].face, links_[link].ticket)) {
        links_[link].next = -1;
        if (kept.last >= 0)
          links_[kept.last].next = link;
        else
          kept.first = link;
        kept.last = link;
      } else {
        links_[link].next = free_;
        free_ = link;
        --used_;
      }
      link = next;
    }
    ends = kept;
    if (kept.first < 0) emptied.push_back(key);
  });
  for (std::uint64_t key : emptied) lists_.erase(key);
}

void RetryFilter::WaiterLists::clear() {
  lists_.clear();
  links_.clear();
  free_ = -1;
  used_ = 0;
}

void RetryFilter::rejected(int face, const std::array<int, 3>& base, const SearchSphere& sphere,
                           const std::vector<int>& tried,
                           const std::vector<Blocker>& blockers,
                           const std::vector<CandidateVerdict>& verdicts) {
  if (face >= int(ticket_.size())) ticket_.resize(2 * face + 16, 0);
  if (ticket_[face] != 0) return;
  const int ticket = next_ticket_++;
  ticket_[face] = ticket;
  // A NaN box would break the R-tree's covering boxes, and with them the
  // erase of other spheres; no new node can be a NaN sphere's candidate.
  if (sphere.is_finite()) spheres_.insert(face, sphere.box());
  const int used_before = waiters_.used();
  for (const Blocker& b : blockers) {
    switch (b.kind) {
      case Blocker::Kind::face: waiters_.add(face_key(b.a), face, ticket); break;
      case Blocker::Kind::node: waiters_.add(node_key(b.a), face, ticket); break;
      case Blocker::Kind::edge: waiters_.add(lost_edge_key(b.a, b.b), face, ticket); break;
      case Blocker::Kind::none: break;
    }
  }
  if (int(tried.size()) > kMaxEdgeWaitNodes) {
    for (int v : base) waiters_.add(new_face_at_key(v), face, ticket);
  } else {
    for (int q : tried)
      for (int v : base) waiters_.add(new_edge_key(v, q), face, ticket);
  }
  const int links = waiters_.used() - used_before;
  waiting_[face] = Waiting{base, sphere, links};
  live_links_ += links;
  verdicts_[face] = verdicts;
  drop_stale_waiters();
}

void RetryFilter::drop_stale_waiters() {
  constexpr long kSlack = 1 << 20;  // 12 MB of links: not worth a walk
  if (waiters_.used() <= 2 * live_links_ + kSlack) return;
  waiters_.drop_stale([this](int face, int ticket) { return ticket_[face] == ticket; });
}

const std::vector<CandidateVerdict>& RetryFilter::verdicts(int face) const {
  const auto it = verdicts_.find(face);
  return it == verdicts_.end() ? none_ : it->second;
}

void RetryFilter::wake(int face) {
  ticket_[face] = 0;
  woken_.push_back(face);
  const auto it = waiting_.find(face);
  live_links_ -= it->second.links;
  if (it->second.sphere.is_finite()) spheres_.erase(face, it->second.sphere.box());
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
  for (int i = 0; i < 3; ++i) {
    waiters_.fire(new_edge_key(vertices[i], vertices[(i + 1) % 3]),
                  [this](int f, int t) { wake_if_current(f, t); });
    waiters_.fire(new_face_at_key(vertices[i]), [this](int f, int t) { wake_if_current(f, t); });
  }
}

void RetryFilter::use_grid(const CGAL::Bbox_3& domain, double cell) {
  spheres_.use_grid(domain, cell);
}

void RetryFilter::node_added(const CGAL::Bbox_3& node_box, const CouldUse& could_use) {
  hits_.clear();
  spheres_.query(node_box, hits_);
  for (int face : hits_) {
    const Waiting& w = waiting_.find(face)->second;
    if (could_use(w.base, w.sphere)) wake(face);
  }
}

void RetryFilter::next_level(const StillRejected& still_rejected) {
  hits_.clear();
  for (const auto& [face, waiting] : waiting_)
    if (!still_rejected(face, verdicts(face))) hits_.push_back(face);
  for (int face : hits_) wake(face);
}

void RetryFilter::clear() {
  for (const auto& [face, waiting] : waiting_) woken_.push_back(face);
  spheres_.clear();
  waiting_.clear();
  std::fill(ticket_.begin(), ticket_.end(), 0);
  waiters_.clear();
  live_links_ = 0;
}

}  // namespace tetfront::front
