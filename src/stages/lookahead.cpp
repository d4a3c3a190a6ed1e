#include "stages/lookahead.h"

#include <functional>
#include <utility>

#include "parallel/batch_helper.h"

namespace tetfront::stages {

Lookahead::Lookahead(int threads, bool pause)
    : workspaces_(threads > 1 ? 2 : 1), pause_(pause) {
  if (threads > 1) helper_ = std::make_unique<parallel::BatchHelper>();
}

Lookahead::~Lookahead() = default;

// Where tets meet most searches' reads (a thin plate: every needle's box
// holds the plate), searching ahead is work thrown away: the next faces are
// searched as they pop for a while.
void Lookahead::note_taken(bool stood) {
  ++window_taken_;
  if (!stood) ++window_stale_;
  if (window_taken_ < kWindow) return;
  if (2 * window_stale_ > window_taken_ && pause_) sequential_faces_ = kPauseFaces;
  window_taken_ = window_stale_ = 0;
}

bool Lookahead::search_now(const BuildState& s, int face, const LoopCriteria& k,
                           const front::RetryFilter& retry, Choice& choice, Rejection& why) {
  return choose_tet(s, face, k, retry.verdicts(face), workspaces_[0], choice, why);
}

bool Lookahead::stands(const Search& search) const {
  for (const CGAL::Bbox_3& box : built_)
    if (CGAL::do_overlap(box, search.read)) return false;
  return true;
}

// Whether a search ahead is still to be taken (its face may yet pop).
bool Lookahead::any_left(const BuildState& s) const {
  for (const Search& search : searches_)
    if (search.face >= 0 && s.front.alive(search.face)) return true;
  return false;
}

void Lookahead::search_batch(const BuildState& s, const LoopCriteria& k,
                             const front::RetryFilter& retry) {
  const std::function<void(int, int)> job = [&](int i, int thread) {
    Search& search = searches_[i];
    PlacementWorkspace& ws = workspaces_[thread];
    search.found = choose_tet(s, search.face, k, retry.verdicts(search.face), ws,
                              search.choice, search.why);
    search.read = ws.near.read_box;
  };
  // A helper that keeps this thread waiting has no core of its own (another
  // process has it): the next faces are searched as they pop, then batches
  // are tried again, after longer pauses while they lag (LagBackoff).
  // Timing decides only where a search is made, not its answer.
  const parallel::Lag lag = helper_->run(int(searches_.size()), job);
  if (pause_)
    if (const int pause = lag_backoff_.after_batch(lag); pause > 0) sequential_faces_ = pause;
  built_.clear();
  ++counts_.batches;
  counts_.searched_ahead += long(searches_.size());
}

bool Lookahead::choose(const BuildState& s, int face, const front::FaceHeap& active,
                       const LoopCriteria& k, const front::RetryFilter& retry, Choice& choice,
                       Rejection& why) {
  if (!helper_) return search_now(s, face, k, retry, choice, why);
  // Searches ahead answer for the criteria they were made with (a pass
  // drains its heap, so none is left when the level changes; this keeps it so).
  if (&k != searched_with_) searches_.clear();
  if (sequential_faces_ > 0) {
    --sequential_faces_;
    searches_.clear();
    return search_now(s, face, k, retry, choice, why);
  }
  for (Search& search : searches_) {
    if (search.face != face) continue;
    search.face = -1;
    const bool stood = stands(search);
    note_taken(stood);
    if (!stood) {
      ++counts_.searched_again;
      return search_now(s, face, k, retry, choice, why);
    }
    ++counts_.stood;
    choice = search.choice;
    std::swap(why, search.why);
    return search.found;
  }
  // Popped out of the order guessed (a face woken meanwhile): searched alone
  // while searches ahead are left.
  if (any_left(s)) return search_now(s, face, k, retry, choice, why);
  searches_.clear();
  searches_.push_back(Search{face, false, {}, {}, {}});
  std::vector<int> next;
  active.peek_sorted(kBatch - 1, next);
  for (int f : next)
    if (s.front.alive(f)) searches_.push_back(Search{f, false, {}, {}, {}});
  search_batch(s, k, retry);
  searched_with_ = &k;
  Search& first = searches_.front();
  first.face = -1;
  choice = first.choice;
  std::swap(why, first.why);
  return first.found;
}

}  // namespace tetfront::stages
