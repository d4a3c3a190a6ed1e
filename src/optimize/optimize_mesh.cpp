#include "optimize/optimize_mesh.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "optimize/collapse_edges.h"
#include "optimize/flip_faces.h"
#include "optimize/remove_edges.h"
#include "optimize/smooth_vertices.h"
#include "optimize/split_edges.h"
#include "optimize/tet_complex.h"
#include "parallel/batch_helper.h"
#include "parallel/lag_backoff.h"

namespace tetfront::optimize {
namespace {

// Tets planned at once in a flip sweep with two threads (a plan takes some
// microseconds; most find nothing and change nothing).
constexpr std::size_t kFlipBatch = 64;
// Batches planned on this thread alone after three in a row whose helper
// lagged (the first pause; parallel::LagBackoff doubles it while they lag).
constexpr int kFlipPauseBatches = 16;

// Tet t's edges, shortest first.
std::vector<std::array<int, 2>> edges_by_length(const TetComplex& m, int t) {
  std::vector<std::pair<double, std::array<int, 2>>> edges;
  for (const auto& e : kTetEdges) {
    const int a = m.tet(t)[e[0]], b = m.tet(t)[e[1]];
    edges.push_back({(m.point(a) - m.point(b)).squared_length(), {a, b}});
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::array<int, 2>> result;
  for (const auto& e : edges) result.push_back(e.second);
  return result;
}

// The edge removals and collapses that failed in this flip sweep, with
// mesh.changes() then. Poor tets come in clusters that share edges; a move
// reads only the stars of its edge's ends (every change in them touches
// both), so it fails again while neither end changed: the sweep skips it,
// with the same result. Cleared each sweep, as the mean η and the smoothing
// moves in between are not tracked.
class FailedMoves {
 public:
  bool removal_fails(const TetComplex& m, int a, int b) const {
    return fails(m, removals_, edge_key(std::min(a, b), std::max(a, b)), a, b);
  }
  // The move failed when the mesh's changes() was `at`.
  void removal_failed(int a, int b, long at) {
    removals_[edge_key(std::min(a, b), std::max(a, b))] = at;
  }
  bool collapse_fails(const TetComplex& m, int u, int v, bool any_length) const {
    return fails(m, collapses_[any_length], edge_key(u, v), u, v);
  }
  void collapse_failed(int u, int v, bool any_length, long at) {
    collapses_[any_length][edge_key(u, v)] = at;
  }
  void clear() {
    removals_.clear();
    collapses_[0].clear();
    collapses_[1].clear();
  }

 private:
  using FailedAt = std::unordered_map<std::uint64_t, long>;
  static std::uint64_t edge_key(int a, int b) {
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
  }
  static bool fails(const TetComplex& m, const FailedAt& failed, std::uint64_t key, int a,
                    int b) {
    const auto it = failed.find(key);
    return it != failed.end() && m.changed_at(a) <= it->second && m.changed_at(b) <= it->second;
  }
  FailedAt removals_;
  FailedAt collapses_[2];  // by any_length
};

// The move a flip sweep makes on tet t, found with the mesh left as it is
// (so two threads may plan at once): the first edge removal, 2-3 flip or
// collapse that pays, with the removals and collapses that failed before it.
struct TetPlan {
  enum class Kind { none, removal, flip, collapse };
  Kind kind = Kind::none;
  std::optional<Replacement> move;
  bool then_split = false;  // nothing paid and t is uncomfortable: splits are next
  struct Failure {
    bool removal;  // else a collapse
    int u, v;
    bool any_length;
  };
  std::vector<Failure> failures;
  long planned_at = 0;  // mesh.changes() then
};

TetPlan plan_improvement(const TetComplex& m, int t, double mean_eta, const FailedMoves& failed) {
  TetPlan plan;
  plan.planned_at = m.changes();
  // A move pays and stays within one region (TetComplex::one_region).
  const auto take = [&](std::optional<Replacement> move, TetPlan::Kind kind) {
    if (!move || !m.one_region(move->old)) return false;
    plan.move = std::move(move);
    plan.kind = kind;
    return true;
  };
  for (const auto& e : kTetEdges) {
    const int a = m.tet(t)[e[0]], b = m.tet(t)[e[1]];
    if (failed.removal_fails(m, a, b)) continue;
    if (take(plan_edge_removal(m, a, b, mean_eta), TetPlan::Kind::removal)) return plan;
    plan.failures.push_back({true, a, b, false});
  }
  for (int corner = 0; corner < 4; ++corner)
    if (take(plan_face_flip_2_3(m, t, corner, mean_eta), TetPlan::Kind::flip)) return plan;
  // An uncomfortable tet may lose any of its edges, not only a short one.
  const bool any_length = m.objective(t) < kComfortableObjective;
  for (const auto& e : edges_by_length(m, t))
    for (const auto& [u, v] : {std::pair(e[0], e[1]), std::pair(e[1], e[0])}) {
      if (failed.collapse_fails(m, u, v, any_length)) continue;
      if (take(plan_edge_collapse(m, u, v, mean_eta, any_length), TetPlan::Kind::collapse))
        return plan;
      plan.failures.push_back({false, u, v, any_length});
    }
  plan.then_split = any_length;
  return plan;
}

// Makes t's plan: its failures noted, its move made, else (last resort) a
// new vertex on one of t's edges, longest first. True when t was changed
// (it is then dead).
bool carry_out(TetComplex& m, int t, const TetPlan& plan, FailedMoves& failed,
               OptimizeCounts& counts) {
  for (const TetPlan::Failure& f : plan.failures) {
    if (f.removal) failed.removal_failed(f.u, f.v, plan.planned_at);
    else failed.collapse_failed(f.u, f.v, f.any_length, plan.planned_at);
  }
  if (plan.move) {
    m.apply(*plan.move, kOptimizedStage);
    switch (plan.kind) {
      case TetPlan::Kind::removal: ++counts.edges_removed; break;
      case TetPlan::Kind::flip: ++counts.faces_flipped; break;
      case TetPlan::Kind::collapse: ++counts.edges_collapsed; break;
      case TetPlan::Kind::none: break;
    }
    return true;
  }
  if (!plan.then_split) return false;
  const std::vector<std::array<int, 2>> edges = edges_by_length(m, t);
  for (auto e = edges.rbegin(); e != edges.rend(); ++e) {
    if (split_edge(m, (*e)[0], (*e)[1])) {
      ++counts.edges_split;
      return true;
    }
  }
  return false;
}

// Per tet slot, mesh.changes() when its plan last failed (-1:
// never). Every move it tries reads only tets around t's vertices, so it
// fails again until one of their stars changes (but for unnoticed smoothing
// moves and the small drift of the mean η between sweeps).
using FailedAt = std::vector<long>;

bool worth_trying(const TetComplex& m, int t, const FailedAt& failed_at) {
  if (t >= int(failed_at.size()) || failed_at[t] < 0) return true;
  for (int v : m.tet(t))
    if (m.changed_at(v) > failed_at[t]) return true;
  return false;
}

// The mean η of the alive tets and how many are below kComfortableObjective.
struct MeanAndPoor {
  double mean_eta = 0;
  int poor = 0;
};

MeanAndPoor mean_and_poor(const TetComplex& m) {
  MeanAndPoor r;
  int alive = 0;
  for (int t = 0; t < m.tet_slots(); ++t) {
    if (!m.alive(t)) continue;
    ++alive;
    r.mean_eta += m.eta(t);
    r.poor += m.objective(t) < kComfortableObjective;
  }
  if (alive > 0) r.mean_eta /= alive;
  return r;
}

// Whether a vertex of t changed after `stamp`: a plan made then reads only
// the stars of t's vertices, so it still holds when none did.
bool changed_since(const TetComplex& m, int t, long stamp) {
  for (int v : m.tet(t))
    if (m.changed_at(v) > stamp) return true;
  return false;
}

// The flip sweeps' second thread (none with one thread), and the batches
// to plan without it after it lagged.
struct PlanningThreads {
  std::unique_ptr<parallel::BatchHelper> helper;
  parallel::LagBackoff backoff{kFlipPauseBatches, 3};
  int alone_batches = 0;
};

// One sweep of flips over the tets below kFlipObjective, worst first. With
// a helper, kFlipBatch tets at a time are planned on two threads, then
// carried out in order, each plan made again first if an earlier tet's move
// touched its tet's vertices: the same moves as planning each tet in turn.
int flip_sweep(TetComplex& m, FailedAt& failed_at, FailedMoves& failed_moves,
               OptimizeCounts& counts, PlanningThreads& threads) {
  failed_moves.clear();
  std::vector<std::pair<double, int>> worst;
  const double mean_eta = mean_and_poor(m).mean_eta;
  for (int t = 0; t < m.tet_slots(); ++t)
    if (m.alive(t) && m.objective(t) < kFlipObjective && worth_trying(m, t, failed_at))
      worst.push_back({m.objective(t), t});
  std::sort(worst.begin(), worst.end());
  int flips = 0;
  std::vector<TetPlan> plans;
  for (std::size_t start = 0; start < worst.size(); start += kFlipBatch) {
    const std::size_t n = std::min(kFlipBatch, worst.size() - start);
    const long planned_at = m.changes();
    const bool planned_ahead = threads.helper && threads.alone_batches == 0;
    if (planned_ahead) {
      plans.assign(n, TetPlan{});
      const parallel::Lag lag = threads.helper->run(int(n), [&](int i, int) {
        const int t = worst[start + i].second;
        if (m.alive(t)) plans[i] = plan_improvement(m, t, mean_eta, failed_moves);
      });
      threads.alone_batches = threads.backoff.after_batch(lag);
    } else if (threads.alone_batches > 0) {
      --threads.alone_batches;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const int t = worst[start + i].second;
      if (!m.alive(t)) continue;
      const long now = m.changes();
      const TetPlan plan = planned_ahead && !changed_since(m, t, planned_at)
                               ? std::move(plans[i])
                               : plan_improvement(m, t, mean_eta, failed_moves);
      if (carry_out(m, t, plan, failed_moves, counts)) {
        ++flips;
      } else {
        failed_at.resize(m.tet_slots(), -1);
        failed_at[t] = now;
      }
    }
  }
  return flips;
}

// The last state of a run of sweeps that kept the generated mesh's mean η,
// once a later sweep has left it below (none: the generated mesh itself),
// and the counts then.
struct KeptState {
  std::optional<TetMesh> mesh;
  OptimizeCounts counts;
};

// Sweeps over m until a stop rule or `max_passes` sweeps in all (counted in
// counts.passes); true when m keeps `generated_mean` at the end.
bool run_sweeps(TetComplex& m, const std::vector<Triangle>& boundary, int max_passes,
                double min_gain, const std::function<bool()>& should_stop, int threads,
                PlanningThreads& planning, double generated_mean, OptimizeCounts& counts,
                KeptState& kept) {
  Smoother smoother(m, threads);
  FailedAt failed_at;
  FailedMoves failed_moves;  // scratch of each flip sweep
  MeanAndPoor before = mean_and_poor(m);
  bool keeps_mean = true;  // the mesh as it is now
  for (bool first = true; counts.passes < max_passes && !should_stop(); first = false) {
    if (!first && keeps_mean) {
      kept.mesh.reset();  // one copy at a time: hammer's is 20 MB
      kept = {m.to_tet_mesh(boundary), counts};
    }
    ++counts.passes;
    const int moved = smoother.sweep(m);
    counts.vertices_moved += moved;
    if (moved + flip_sweep(m, failed_at, failed_moves, counts, planning) == 0) break;
    const MeanAndPoor after = mean_and_poor(m);
    keeps_mean = after.mean_eta >= generated_mean;
    if (after.poor >= before.poor && after.mean_eta - before.mean_eta < min_gain) break;
    before = after;
  }
  return keeps_mean;
}

// Back to the kept state, the sweeps since then counted as undone.
void undo_to_kept(KeptState& kept, OptimizeCounts& counts) {
  const int passes = counts.passes;
  const int undone = passes - kept.counts.passes;
  counts = kept.counts;
  counts.sweeps_undone += undone;
  counts.passes = passes;
}

}  // namespace

TetMesh optimize_mesh(const TetMesh& mesh, int fixed_vertices, int max_passes, double min_gain,
                      const std::function<bool()>& should_stop, OptimizeCounts& counts,
                      int threads) {
  PlanningThreads planning;
  if (threads > 1) planning.helper = std::make_unique<parallel::BatchHelper>();
  TetComplex m(mesh, fixed_vertices);
  const double generated_mean = mean_and_poor(m).mean_eta;  // the result may not end below it
  KeptState kept{std::nullopt, counts};
  if (run_sweeps(m, mesh.boundary, max_passes, min_gain, should_stop, threads, planning,
                 generated_mean, counts, kept)) {
    kept.mesh.reset();  // before the result's copy
    return m.to_tet_mesh(mesh.boundary);
  }
  // Again from the last state that kept the mean, now with moves for the
  // worst tet that keep it too (TetComplex::mean_floor), in the sweeps left.
  // The kept state has had `effective` sweeps: it gets the rest of max_passes.
  const int effective = kept.counts.passes;
  undo_to_kept(kept, counts);
  kept.counts = counts;
  m = TetComplex(kept.mesh ? *kept.mesh : mesh, fixed_vertices);
  m.set_mean_floor(generated_mean);
  if (run_sweeps(m, mesh.boundary, counts.passes + max_passes - effective, min_gain, should_stop,
                 threads, planning, generated_mean, counts, kept)) {
    kept.mesh.reset();  // before the result's copy, as above
    return m.to_tet_mesh(mesh.boundary);
  }
  // Each move kept the mean but for rounding and, in the mean-gain rule,
  // the drift of the mean since its sweep began: rarely, this is reached.
  undo_to_kept(kept, counts);
  return kept.mesh ? std::move(*kept.mesh) : mesh;
}

}  // namespace tetfront::optimize
