#include "optimize/smooth_vertices.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <future>
#include <initializer_list>
#include <utility>
#include <vector>

#include "optimize/objective.h"
#include "optimize/star_score.h"

namespace tetfront::optimize {
namespace {

// Smaller gains in a star's η sum are not worth a move. (3e-4 rather than
// 1e-4: as good a mesh or better on the cubes and the sphere, fewer moves.)
constexpr double kMinEtaGain = 3e-4;
// A comfortable star's move that gains less than this is not noticed by the
// neighbours (TetComplex::move_vertex): it changes their tets too little to
// be worth revisiting them and retrying their flips, and such moves are most
// of the late sweeps. (1e-2 rather than 1e-3: the optimisation of the cube at
// h = 1/20 takes 11% less time for the same mean η; 3e-2 saved no more.)
constexpr double kNoticedEtaGain = 1e-2;
constexpr int kGradientSteps = 6;  // line searches per visit, at most
constexpr double kMinObjectiveGain = 1e-12;

// The face of tet t opposite v.
std::array<int, 3> opposite_face(const Tet& t, int v) {
  std::array<int, 3> f{};
  int k = 0;
  for (int u : t)
    if (u != v) f[k++] = u;
  return f;
}

Point ideal_apex(const TetComplex& m, const std::array<int, 3>& f, const Point& side) {
  return optimize::ideal_apex(m.point(f[0]), m.point(f[1]), m.point(f[2]), side);
}

// Below kComfortableObjective the worst tet comes first; above it, the η
// sum, as long as the worst stays comfortable. Raising the worst tet of a
// comfortable star is no gain: it would undo the η moves, and cycle.
bool better(const TetComplex& m, const TetsScore& candidate, const TetsScore& current) {
  if (!candidate.valid) return false;
  const double floor = acceptable_floor(current.worst);
  if (current.worst < kComfortableObjective && candidate.worst > current.worst + kMinObjectiveGain &&
      keeps_mean_floor(m, current.eta_sum, candidate.eta_sum, 0))
    return true;
  return candidate.worst >= floor && candidate.eta_sum > current.eta_sum + kMinEtaGain;
}

// Target positions for v: mean ideal apex, neighbour centroid and, when
// asked, the worst tet's apex.
std::vector<Point> targets(const TetComplex& m, int v, bool worst_apex) {
  const Point& x = m.point(v);
  Vector apex_sum(0, 0, 0), neighbour_sum(0, 0, 0);
  int neighbours = 0;
  int worst = -1;
  for (int t : m.tets_around(v)) {
    apex_sum = apex_sum + (ideal_apex(m, opposite_face(m.tet(t), v), x) - CGAL::ORIGIN);
    for (int u : m.tet(t))
      if (u != v) neighbour_sum = neighbour_sum + (m.point(u) - CGAL::ORIGIN), ++neighbours;
    if (worst < 0 || m.objective(t) < m.objective(worst)) worst = t;
  }
  const double star = double(m.tets_around(v).size());
  std::vector<Point> out{CGAL::ORIGIN + apex_sum / star,
                         CGAL::ORIGIN + neighbour_sum / double(neighbours)};
  if (worst_apex) out.push_back(ideal_apex(m, opposite_face(m.tet(worst), v), x));
  return out;
}

// The gradient of the sum of η over the star's tets (or over its worst tet
// alone) with respect to v's position, and the mean length of v's edges:
// d ln η = (2/3) dV / V - dS / S, with S the sum of squared edge lengths.
std::pair<Vector, double> eta_gradient(const TetComplex& m, int v, bool worst_only) {
  const Point& x = m.point(v);
  Vector gradient(0, 0, 0);
  double edge_sum = 0;
  int worst = m.tets_around(v).front();
  for (int t : m.tets_around(v))
    if (m.objective(t) < m.objective(worst)) worst = t;
  for (int t : m.tets_around(v)) {
    if (worst_only && t != worst) continue;
    const std::array<int, 3> f = opposite_face(m.tet(t), v);
    const Point &p = m.point(f[0]), &q = m.point(f[1]), &r = m.point(f[2]);
    Vector normal = CGAL::cross_product(q - p, r - p);
    if (CGAL::scalar_product(normal, x - p) < 0) normal = -normal;
    const double six_volume = CGAL::scalar_product(normal, x - p);
    const double s = (x - p).squared_length() + (x - q).squared_length() +
                     (x - r).squared_length() + (q - p).squared_length() +
                     (r - q).squared_length() + (p - r).squared_length();
    const double eta = 12.0 * positive_cbrt(six_volume * six_volume / 4.0) / s;
    const Vector s_gradient = 2.0 * ((x - p) + (x - q) + (x - r));
    gradient = gradient + eta * ((2.0 / 3.0) * normal / six_volume - s_gradient / s);
    edge_sum += std::sqrt((x - p).squared_length()) + std::sqrt((x - q).squared_length()) +
                std::sqrt((x - r).squared_length());
  }
  return {gradient, edge_sum / (3.0 * (worst_only ? 1.0 : double(m.tets_around(v).size())))};
}

// v's star as it is, from the cached shapes (the same sums as scoring it).
TetsScore current_score(const TetComplex& m, int v) {
  TetsScore s;
  for (int t : m.tets_around(v)) {
    s.worst = std::min(s.worst, m.objective(t));
    s.eta_sum += m.eta(t);
  }
  s.valid = true;
  return s;
}

// Whether a move from `current` to `moved` counts as a change of the stars
// it touches: always while the star is uncomfortable, else on a large gain.
bool noticed(const TetsScore& moved, const TetsScore& current) {
  return current.worst < kComfortableObjective ||
         moved.eta_sum - current.eta_sum >= kNoticedEtaGain;
}

// Tries x + step * towards for each step, keeping the best in best.
void search_line(const TetComplex& m, const StarScore& star, const Point& x,
                 const Vector& towards, const std::initializer_list<double>& steps,
                 TetsScore& best, Point& best_position) {
  for (double step : steps) {
    const Point y = x + step * towards;
    const TetsScore s = star.at(y, acceptable_floor(best.worst));
    if (better(m, s, best)) best = s, best_position = y;
  }
}

// Moves v, its change stamps deferred to `touched` when given.
void commit_move(TetComplex& m, int v, const Point& x, bool noticed, std::vector<int>* touched) {
  if (touched != nullptr) m.move_vertex_deferred(v, x, noticed, *touched);
  else m.move_vertex(v, x, noticed);
}

// The best of the positions x + step (target - x), if better than x.
bool move_towards_targets(TetComplex& m, int v, const StarScore& star,
                          std::vector<int>* touched) {
  const Point x = m.point(v);
  const TetsScore current = current_score(m, v);
  TetsScore best = current;
  Point best_position = x;
  // The worst tet's apex pays off only for a poor star (on the cube at
  // h = 1/20 it gave one move in twenty, for a third of the target tries).
  for (const Point& target : targets(m, v, current.worst < kComfortableObjective))
    search_line(m, star, x, target - x, {1.0, 0.5, 0.25}, best, best_position);
  if (best_position == x) return false;
  commit_move(m, v, best_position, noticed(best, current), touched);
  return true;
}

// A line search along the gradient of the star's η sum; true if it moved.
// Below kComfortableObjective the search follows the worst tet's gradient.
bool gradient_step(TetComplex& m, int v, const StarScore& star, std::vector<int>* touched) {
  const Point x = m.point(v);
  const TetsScore current = current_score(m, v);
  TetsScore best = current;
  const auto [gradient, edge] = eta_gradient(m, v, best.worst < kComfortableObjective);
  const double norm = std::sqrt(gradient.squared_length());
  if (!(norm > 0)) return false;
  Point best_position = x;
  // (A step of 0.3 edge lengths won under one search in a thousand.)
  search_line(m, star, x, gradient * (edge / norm), {0.1, 0.03, 0.01}, best, best_position);
  if (best_position == x) return false;
  commit_move(m, v, best_position, noticed(best, current), touched);
  return true;
}

// One half of a sweep, its stamps held back: per vertex, whether its star
// changed before its visit (or with no visit), whether it was visited, and
// whether its star changed after. A later sweep compares changed_at(v) with
// visited_at(v), and the flips compare changed_at(v) with older stamps: the
// stamps are given after both halves in that order, which keeps both.
struct HalfSweep {
  static constexpr std::uint8_t kChangedBefore = 1, kVisited = 2, kChangedAfter = 4;
  std::vector<std::uint8_t> state;  // per vertex, the bits above
  int moved = 0;
};

void sweep_half(TetComplex& m, const std::vector<int>& vertices,
                const std::vector<long>& visited_at, HalfSweep& half) {
  half.state.assign(m.vertex_count(), 0);
  std::vector<int> touched;
  for (int v : vertices) {
    // As a sequential sweep: visit v if its star changed since its last visit.
    if (m.changed_at(v) <= visited_at[v] && !(half.state[v] & HalfSweep::kChangedBefore))
      continue;
    touched.clear();
    if (smooth_vertex(m, v, &touched)) ++half.moved;
    for (int u : touched)
      half.state[u] |= half.state[u] & HalfSweep::kVisited ? HalfSweep::kChangedAfter
                                                          : HalfSweep::kChangedBefore;
    half.state[v] |= HalfSweep::kVisited;  // after its own move's changes
  }
}

}  // namespace

bool smooth_vertex(TetComplex& m, int v, std::vector<int>* touched) {
  if (m.tets_around(v).empty()) return false;
  const StarScore star(m, v);  // v's moves leave the faces opposite it as they are
  bool moved = move_towards_targets(m, v, star, touched);
  for (int i = 0; i < kGradientSteps && gradient_step(m, v, star, touched); ++i) moved = true;
  return moved;
}

Halves split_at_median_x(const TetComplex& m) {
  std::vector<std::pair<double, int>> by_x;
  for (int v = 0; v < m.vertex_count(); ++v)
    if (!m.is_fixed(v) && !m.tets_around(v).empty()) by_x.push_back({m.point(v).x(), v});
  Halves h;
  if (int(by_x.size()) < kMinVerticesToSplit) {
    for (const auto& entry : by_x) h.separator.push_back(entry.second);
    std::sort(h.separator.begin(), h.separator.end());
    return h;
  }
  auto median = by_x.begin() + by_x.size() / 2;
  std::nth_element(by_x.begin(), median, by_x.end());
  const std::pair<double, int> cut = *median;  // ties in x go by index
  std::vector<std::uint8_t> upper(m.vertex_count(), 0);
  for (const auto& entry : by_x) upper[entry.second] = entry >= cut;
  const auto has_free_upper_neighbour = [&](int v) {
    for (int t : m.tets_around(v))
      for (int u : m.tet(t))
        if (!m.is_fixed(u) && upper[u]) return true;
    return false;
  };
  for (int v = 0; v < m.vertex_count(); ++v) {
    if (m.is_fixed(v) || m.tets_around(v).empty()) continue;
    if (upper[v]) h.upper.push_back(v);
    else (has_free_upper_neighbour(v) ? h.separator : h.lower).push_back(v);
  }
  return h;
}

Point ideal_apex(const Point& p, const Point& q, const Point& r, const Point& side) {
  Vector normal = CGAL::cross_product(q - p, r - p);
  const double length = std::sqrt(normal.squared_length());
  if (CGAL::scalar_product(normal, side - p) < 0) normal = -normal;
  const double mean_edge = (std::sqrt((q - p).squared_length()) +
                            std::sqrt((r - q).squared_length()) +
                            std::sqrt((p - r).squared_length())) / 3.0;
  return CGAL::centroid(p, q, r) + normal * (std::sqrt(2.0 / 3.0) * mean_edge / length);
}

Smoother::Smoother(const TetComplex& mesh, int threads)
    : visited_at_(mesh.vertex_count(), 0), threads_(threads) {}

int Smoother::sweep(TetComplex& mesh) {
  visited_at_.resize(mesh.vertex_count(), 0);
  const Halves halves = split_at_median_x(mesh);
  HalfSweep lower, upper;
  const bool both_threads = threads_ > 1 && alone_sweeps_ == 0 && !halves.lower.empty();
  if (!both_threads && alone_sweeps_ > 0 && !halves.lower.empty()) --alone_sweeps_;
  std::future<void> lower_done;  // its destructor waits, should the upper half throw
  if (!halves.lower.empty())
    lower_done = std::async(both_threads ? std::launch::async : std::launch::deferred,
                            [&] { sweep_half(mesh, halves.lower, visited_at_, lower); });
  const auto start = std::chrono::steady_clock::now();
  if (!halves.upper.empty()) sweep_half(mesh, halves.upper, visited_at_, upper);
  const auto worked = std::chrono::steady_clock::now();
  if (lower_done.valid()) lower_done.get();
  // Timing decides only which thread sweeps the lower half, not the result.
  if (both_threads)
    alone_sweeps_ = backoff_.after_batch(
        parallel::lag_of(worked - start, std::chrono::steady_clock::now() - worked));
  // The stamps held back: the changes before the visits, the visits, the
  // changes after them.
  for (const std::uint8_t bit :
       {HalfSweep::kChangedBefore, HalfSweep::kVisited, HalfSweep::kChangedAfter})
    for (const HalfSweep* half : {&lower, &upper})
      for (int v = 0; v < int(half->state.size()); ++v) {
        if (!(half->state[v] & bit)) continue;
        if (bit == HalfSweep::kVisited) visited_at_[v] = mesh.changes();
        else mesh.stamp_vertex(v);
      }
  int moved = lower.moved + upper.moved;
  for (int v : halves.separator) {
    if (mesh.changed_at(v) <= visited_at_[v]) continue;
    if (smooth_vertex(mesh, v)) ++moved;
    visited_at_[v] = mesh.changes();
  }
  return moved;
}

}  // namespace tetfront::optimize
