// Searches of the faces a pass pops next, made ahead on a second thread
// while this one searches too, against the state of the moment (choose_tet
// reads and never writes). When a face pops, its search stands if no tet
// built since met the part of the front it read (Neighbourhood::read_box);
// else it is searched again. Either way the face gets the answer the
// sequential pass gives it, so the mesh depends neither on the number of
// threads nor on timing (tests/stages/lookahead_test.cpp).
#pragma once
#include <memory>
#include <vector>

#include <CGAL/Bbox_3.h>

#include "front/face_heap.h"
#include "front/retry_filter.h"
#include "parallel/lag_backoff.h"
#include "stages/build_state.h"
#include "stages/parameters.h"
#include "stages/place_tet.h"

namespace tetfront::parallel {
class BatchHelper;
}

namespace tetfront::stages {

class Lookahead {
 public:
  // threads 1: every face is searched when it pops, on this thread;
  // 2 (or more): faces are searched ahead in batches on two threads, and,
  // if `pause`, as they pop for a while after a batch whose helper thread
  // kept this one waiting (which depends on timing: tests that count the
  // searches turn it off) or after mostly stale searches.
  explicit Lookahead(int threads, bool pause = true);
  ~Lookahead();
  Lookahead(const Lookahead&) = delete;
  Lookahead& operator=(const Lookahead&) = delete;

  // choose_tet(face) as the state is now: the search made ahead when it
  // stands, else one made now, with up to kBatch - 1 of the faces that
  // `active` pops next searched beside it.
  bool choose(const BuildState& s, int face, const front::FaceHeap& active,
              const LoopCriteria& k, const front::RetryFilter& retry, Choice& choice,
              Rejection& why);
  // A tet was built in `box`: the searches ahead that read it no longer stand.
  // (With one thread there are none, and nothing to keep.)
  void built(const CGAL::Bbox_3& box) {
    if (helper_) built_.push_back(box);
  }

  // How the faces were searched (with two threads).
  struct Counts {
    long batches = 0;         // rounds of searches ahead
    long searched_ahead = 0;  // faces searched in them
    long stood = 0;           // searches ahead taken as they were
    long searched_again = 0;  // taken after a tet met what they read: redone
  };
  const Counts& counts() const { return counts_; }

  // Faces per batch. (On the cube at h = 1/20: 16 and 64 were no faster;
  // a larger batch makes more searches stale before their face pops.)
  static constexpr std::size_t kBatch = 32;
  // Faces searched as they pop after a batch whose helper thread lagged
  // (the first such pause; see parallel::LagBackoff), or after kWindow
  // searches ahead of which more than half were stale.
  static constexpr int kPauseFaces = 1024;
  static constexpr int kWindow = 64;

 private:
  struct Search {
    int face = -1;  // -1 once taken
    bool found = false;
    Choice choice;
    Rejection why;
    CGAL::Bbox_3 read;
  };
  bool search_now(const BuildState& s, int face, const LoopCriteria& k,
                  const front::RetryFilter& retry, Choice& choice, Rejection& why);
  void search_batch(const BuildState& s, const LoopCriteria& k, const front::RetryFilter& retry);
  bool stands(const Search& search) const;
  bool any_left(const BuildState& s) const;
  void note_taken(bool stood);

  std::unique_ptr<parallel::BatchHelper> helper_;         // null with one thread
  std::vector<PlacementWorkspace> workspaces_;  // one per thread
  std::vector<Search> searches_;
  const LoopCriteria* searched_with_ = nullptr;  // the criteria of searches_
  std::vector<CGAL::Bbox_3> built_;  // boxes of the tets built since searches_ were made
  Counts counts_;
  bool pause_;
  int sequential_faces_ = 0;  // to search as they pop before the next batch
  parallel::LagBackoff lag_backoff_{kPauseFaces};
  int window_taken_ = 0, window_stale_ = 0;  // searches ahead taken, and stale, lately
};

}  // namespace tetfront::stages
