// Skips base faces whose rejection cannot have changed. A face rejected at a
// quality level stays rejected at that level while
//   - everything that blocked one of its candidates stays on the front (a
//     face, a node or an edge: front::Blocker),
//   - no new node appears that could be one of its candidates (inside its
//     search sphere, on its unmeshed side and passing Q1), and
//   - no new front face has an edge from a base vertex to a tried node (it
//     could close a side of that candidate or make its edge a front edge);
//     a face that tried more than kMaxEdgeWaitNodes nodes waits instead for
//     any new front face at a base vertex, which wakes it more often but
//     costs 3 waits, not 3 per node (at the last levels, hundreds).
// New faces elsewhere only add obstacles. So a pass re-tries only the faces
// one of these events woke, and the mesh is the same as without the filter.
// A woken face keeps the verdicts of its candidates: on the retry, one whose
// blocker is still on the front and whose sides close as before fails again
// and is not tested (CandidateVerdict).
// A blocker is what the failed test measured: a node near a new edge (Q2,
// Q3, a front vertex in the tet) blocks while it is a front node, whichever
// of its faces leave; a front edge (Q4, Q6) while it is a front edge; else
// the front face itself.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <utility>
#include <vector>

#include <CGAL/Bbox_3.h>

#include "front/chunked_store.h"
#include "front/flat_key_map.h"
#include "front/front.h"
#include "kernel.h"
#include "search/tree_or_grid.h"

namespace tetfront::front {

// A failed candidate of a rejected base face. It fails again while
// `blocker` stays on the front, its sides close on the same faces, the
// same base-apex edges are front edges (a new front face there wakes it)
// and, for Q2-Q7, the level's bound still exceeds `measure`: the blocker's
// geometry is fixed, so the value measured on it is too.
struct CandidateVerdict {
  int apex;     // the node tried, or -1 - i for the i-th height of P_ideal
  Blocker blocker;  // what failed it; none: tested again
  std::array<int, 3> closes;  // as Candidate::closes
  std::uint8_t front_edges;   // bit i: edge (base i, apex) was a front edge
  FailedTest test = FailedTest::validity;
  // The value the failed test found below its bound, rounded up to a float
  // (36 bytes a verdict, not 48): "below a bound" stays true of the value.
  float measure = 0;
};

// `value` as a float no smaller than it.
float rounded_up(double value);

// The search sphere of a rejected face at its level, for telling whether
// a new node could have been one of its candidates.
struct SearchSphere {
  Point centre;        // P_ideal
  double radius;       // r_S, as the level scales it
  double min_quality;  // the level's min Q_E (Q1)

  double radius_sq() const { return radius * radius; }
  // The sphere's bounding box.
  CGAL::Bbox_3 box() const {
    return CGAL::Bbox_3(centre.x() - radius, centre.y() - radius, centre.z() - radius,
                        centre.x() + radius, centre.y() + radius, centre.z() + radius);
  }
  // False for the NaN sphere of a face whose ideal node could not be built.
  bool is_finite() const { return tetfront::is_finite(centre) && std::isfinite(radius); }
};

class RetryFilter {
 public:
  static constexpr int kMaxEdgeWaitNodes = 8;

  // Whether a new node could be a candidate of the face with vertices
  // `base` and search sphere `sphere` (the mesher's own Q1 ranking test).
  using CouldUse =
      std::function<bool(const std::array<int, 3>& base, const SearchSphere& sphere)>;

  // Face `face` with vertices `base` was rejected; `sphere` is its search
  // sphere, `tried` the front nodes it tried as apex, and `blockers` what
  // failed its candidates (the others failed by their own shape).
  void rejected(int face, const std::array<int, 3>& base, const SearchSphere& sphere,
                const std::vector<int>& tried, const std::vector<Blocker>& blockers,
                const std::vector<CandidateVerdict>& verdicts);
  // Events of the front: the faces a tet removed and added, a node and an
  // edge that left it, a new node (it wakes the faces whose sphere box holds
  // it and which `could_use` it).
  void face_removed(int face);
  void node_left(int node);
  void edge_left(int a, int b);
  void face_added(const std::array<int, 3>& vertices);
  void node_added(const CGAL::Bbox_3& node_box, const CouldUse& could_use);
  // Index the search spheres in a grid over `domain` of cells `cell` wide
  // instead of an R-tree (search/grid_index.h: for a uniform size), before
  // the first rejection. The same faces wake.
  void use_grid(const CGAL::Bbox_3& domain, double cell);

  // True when the face was rejected and no event woke it since.
  bool unchanged(int face) const { return face < int(ticket_.size()) && ticket_[face] != 0; }
  // The rejected faces woken since the last clear_woken(), by an event,
  // next_level or clear: the mesher's passes hold only the awake faces, and
  // put these back (a pass then never pops a face only to skip it).
  const std::vector<int>& woken() const { return woken_; }
  void clear_woken() { woken_.clear(); }
  // The verdicts of the face's last rejection (empty if none), in this
  // stage or, handed over (take_verdicts), an earlier one. They outlive a
  // level: a verdict says at which levels it holds.
  const std::vector<CandidateVerdict>& verdicts(int face) const;
  // A new quality level: every face must be tried again.
  void clear();
  // A new quality level with the same candidates as the last (the same Q1
  // threshold, search spheres and P_ideal heights) and looser Q2-Q7: a
  // waiting face stays asleep when still_rejected(face, its verdicts) says
  // each of them fails again under the new bounds (nothing woke it, so its
  // candidates and their blockers are as they were); the others wake.
  using StillRejected =
      std::function<bool(int face, const std::vector<CandidateVerdict>& verdicts)>;
  void next_level(const StillRejected& still_rejected);
  // The verdicts of the faces on the front, by face. They hold across stages
  // too: a verdict names its candidate by node, or by the index of a P_ideal
  // height (Stage 1's one height is Stage 2's first), and it says by its
  // blocker, its sides and its measure when it fails again.
  using VerdictsByFace = std::unordered_map<int, std::vector<CandidateVerdict>>;
  // Hands the verdicts over (this filter keeps none), and takes them in.
  VerdictsByFace take_verdicts() {
    VerdictsByFace out = std::move(verdicts_);
    verdicts_.clear();
    return out;
  }
  void adopt_verdicts(VerdictsByFace verdicts) { verdicts_ = std::move(verdicts); }
  // The waiters held, live and stale: at most about twice the live ones.
  int waiter_links() const { return waiters_.used(); }

 private:
  // The faces waiting on each event key (a blocker leaving the front, or a
  // base-apex edge joining it), in the order they began to wait: lists in
  // one pool of links, so that a key costs one slot of a flat hash table and
  // a waiter 12 bytes (a vector per key was most of the filter's memory, itself a
  // third of the mesher's peak).
  class WaiterLists {
   public:
    void add(std::uint64_t key, int face, int ticket);
    // Calls wake(face, ticket) for each waiter of `key`, then forgets them.
    template <class Wake>
    void fire(std::uint64_t key, Wake wake);
    // Forgets the waiters for which current(face, ticket) is false, keeping
    // the order of the others.
    template <class Current>
    void drop_stale(Current current);
    int used() const { return used_; }  // links in lists
    void clear();

   private:
    struct Link {
      int face;
      int ticket;  // the rejection it waits on; a newer one makes it stale
      int next;    // the next link of its list, or of the free list; -1 ends
    };
    struct Ends {
      int first, last;
    };
    FlatKeyMap<Ends> lists_;
    ChunkedStore<Link, 17> links_;  // 1.5 MB chunks: mmapped, returned whole
    int free_ = -1;
    int used_ = 0;
  };

  void wake(int face);
  void wake_if_current(int face, int ticket) {
    if (ticket_[face] == ticket) wake(face);
  }
  // A woken face's waiters on the events that did not wake it stay in their
  // lists until those events come, and many never do (a tried node that never
  // forms an edge with the base): at the last levels, with hundreds of tried
  // nodes a face and dozens of passes, they grew to gigabytes. So when the
  // stale ones outnumber the live, they are dropped.
  void drop_stale_waiters();

  std::vector<int> ticket_;  // per face: 0, or the ticket of its current rejection
  std::vector<int> woken_;
  // Per waiting face, its search sphere (whose box it is indexed by): a
  // map, since only rejected faces wait and a vector over all face ids ever
  // made was a third of the peak heap.
  struct Waiting {
    std::array<int, 3> base;
    SearchSphere sphere;
    int links;  // its waiters: live while it waits, stale once woken
  };
  std::unordered_map<int, Waiting> waiting_;
  long live_links_ = 0;  // the waiters of the waiting faces
  // The waiters of every event, in one pool (four pools' growth slack was
  // 3% of the peak). An event's key tags a front edge key (bits 0-30 and
  // 32-62, ids being below 2^31) or an id (bits 0-30) with bits 31, 62 and 63.
  static std::uint64_t new_edge_key(int a, int b) { return Front::edge_key(a, b); }
  static std::uint64_t lost_edge_key(int a, int b) { return Front::edge_key(a, b) | kBit63; }
  static std::uint64_t face_key(int face) { return std::uint64_t(face) | kBit31; }
  static std::uint64_t node_key(int node) { return std::uint64_t(node) | kBit31 | kBit63; }
  // A new front face at a base vertex: a node key with bit 62 as well.
  static std::uint64_t new_face_at_key(int vertex) { return node_key(vertex) | kBit62; }
  static constexpr std::uint64_t kBit31 = std::uint64_t(1) << 31;
  static constexpr std::uint64_t kBit62 = std::uint64_t(1) << 62;
  static constexpr std::uint64_t kBit63 = std::uint64_t(1) << 63;
  WaiterLists waiters_;
  VerdictsByFace verdicts_;
  const std::vector<CandidateVerdict> none_{};
  search::SphereIndex spheres_;
  std::vector<int> hits_;
  int next_ticket_ = 1;
};

}  // namespace tetfront::front
