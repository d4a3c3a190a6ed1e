#include "numerics/p2_jacobian.h"

#include <optional>
#include <utility>
#include <vector>

#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>

namespace tetfront::numerics {
namespace {

// The node on edge (a, b) of the 10 (kTetEdges' order after the corners).
constexpr int kEdgeNode[4][4] = {{-1, 4, 5, 6}, {4, -1, 7, 8}, {5, 7, -1, 9}, {6, 8, 9, -1}};

template <class NT>
using Vec = std::array<NT, 3>;

// J's three columns (d x / d xi_k, xi = (lambda_1, lambda_2, lambda_3)) at
// each of four points: columns[point][k].
template <class NT>
using Columns = std::array<std::array<Vec<NT>, 3>, 4>;

// d x / d lambda_j at corner v, from the quadratic shape functions
// lambda_i (2 lambda_i - 1) and 4 lambda_i lambda_j.
template <class NT>
Vec<NT> lambda_derivative(const std::array<Node, 10>& x, int v, int j) {
  Vec<NT> d;
  for (int i = 0; i < 3; ++i) {
    if (j == v) d[i] = NT(3) * NT(x[v][i]);
    else d[i] = NT(4) * NT(x[kEdgeNode[v][j]][i]) - NT(x[j][i]);
  }
  return d;
}

template <class NT>
Columns<NT> corner_columns(const std::array<Node, 10>& x) {
  Columns<NT> c;
  for (int v = 0; v < 4; ++v) {
    const Vec<NT> base = lambda_derivative<NT>(x, v, 0);
    for (int k = 0; k < 3; ++k) {
      const Vec<NT> d = lambda_derivative<NT>(x, v, k + 1);
      for (int i = 0; i < 3; ++i) c[v][k][i] = d[i] - base[i];
    }
  }
  return c;
}

using Barycentric = std::array<double, 4>;
using SubTet = std::array<Barycentric, 4>;  // its corners in the element's coordinates

// Bisections deep at most: coordinates stay multiples of 2^-kMaxDepth in
// [0, 1], so that midpoints are exact doubles and halves tile their parent.
constexpr int kMaxDepth = 40;

// J is linear: its columns at a point are the corners' mixed by its
// barycentric coordinates (halves of halves: exact doubles).
template <class NT>
Columns<NT> columns_at(const Columns<NT>& corners, const SubTet& s) {
  Columns<NT> c;
  for (int w = 0; w < 4; ++w)
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) {
        NT sum(0);
        for (int v = 0; v < 4; ++v)
          if (s[w][v] != 0) sum += NT(s[w][v]) * corners[v][k][i];
        c[w][k][i] = sum;
      }
  return c;
}

template <class NT>
NT det3(const Vec<NT>& a, const Vec<NT>& b, const Vec<NT>& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// sign(x) when certain; else `uncertain` is set and 0 returned.
int certain_sign(const CGAL::Interval_nt_advanced& x, bool& uncertain) {
  if (x.inf() > 0) return 1;
  if (x.sup() < 0) return -1;
  if (x.inf() == 0 && x.sup() == 0) return 0;
  uncertain = true;
  return 0;
}

int certain_sign(const CGAL::Exact_rational& x, bool&) { return int(CGAL::sign(x)); }

enum class Outcome { positive, not_positive, split, uncertain };

// det J on the sub-tet whose corners have columns `c`: the Bernstein
// coefficient of corners {a, b, c} is, up to a positive factor, the sum
// over the orderings of det(col_1(.), col_2(.), col_3(.)) (det's blossom).
// A corner's coefficient is det J there.
template <class NT>
Outcome decide(const Columns<NT>& c, int orientation, int& corner) {
  NT d[4][4][4];
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int e = 0; e < 4; ++e) d[a][b][e] = det3(c[a][0], c[b][1], c[e][2]);
  bool uncertain = false;
  for (int v = 0; v < 4; ++v) {
    const int s = orientation * certain_sign(d[v][v][v], uncertain);
    if (uncertain) return Outcome::uncertain;
    if (s <= 0) {
      corner = v;
      return Outcome::not_positive;
    }
  }
  bool all_positive = true;
  for (int a = 0; a < 4 && all_positive; ++a)
    for (int b = a; b < 4 && all_positive; ++b)
      for (int e = b; e < 4 && all_positive; ++e) {
        if (a == e) continue;  // a corner: done
        const NT sum = d[a][b][e] + d[a][e][b] + d[b][a][e] + d[b][e][a] + d[e][a][b] + d[e][b][a];
        bool unsure = false;  // not certainly positive: split, and decide the halves
        all_positive = orientation * certain_sign(sum, unsure) > 0 && !unsure;
      }
  return all_positive ? Outcome::positive : Outcome::split;
}

// The halves of s at the midpoint of its longest edge in xi coordinates
// (ties: the first in 01, 02, 03, 12, 13, 23), so that sub-tets shrink.
std::array<SubTet, 2> bisect(const SubTet& s) {
  static constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  int best = 0;
  double longest = -1;
  for (int e = 0; e < 6; ++e) {
    double length = 0;
    for (int k = 1; k < 4; ++k) {
      const double d = s[kEdges[e][0]][k] - s[kEdges[e][1]][k];
      length += d * d;
    }
    if (length > longest) longest = length, best = e;
  }
  const int i = kEdges[best][0], j = kEdges[best][1];
  Barycentric mid;
  for (int k = 0; k < 4; ++k) mid[k] = 0.5 * s[i][k] + 0.5 * s[j][k];
  std::array<SubTet, 2> halves = {s, s};
  halves[0][j] = mid;
  halves[1][i] = mid;
  return halves;
}

// Decides sub-tets on intervals, and a sub-tet again exactly when an
// interval could not give the sign that decides it.
class SubTetDecider {
 public:
  SubTetDecider(const std::array<Node, 10>& nodes, int orientation)
      : nodes_(nodes), orientation_(orientation) {
    CGAL::Protect_FPU_rounding<true> upward;  // for Interval_nt_advanced
    fast_ = corner_columns<CGAL::Interval_nt_advanced>(nodes);
  }
  int exact_decisions = 0;

  Outcome operator()(const SubTet& s, bool whole, int& corner) {
    {
      CGAL::Protect_FPU_rounding<true> upward;
      const Outcome fast = decide(whole ? fast_ : columns_at(fast_, s), orientation_, corner);
      if (fast != Outcome::uncertain) return fast;
    }
    if (!exact_) exact_ = corner_columns<CGAL::Exact_rational>(nodes_);
    ++exact_decisions;
    return decide(whole ? *exact_ : columns_at(*exact_, s), orientation_, corner);
  }

 private:
  const std::array<Node, 10>& nodes_;
  int orientation_;
  Columns<CGAL::Interval_nt_advanced> fast_;
  std::optional<Columns<CGAL::Exact_rational>> exact_;
};

}  // namespace

JacobianVerdict p2_jacobian_sign(const std::array<Node, 10>& nodes, int orientation) {
  SubTetDecider decide_subtet(nodes, orientation);
  const SubTet element = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
  std::vector<std::pair<SubTet, int>> stack = {{element, 0}};  // with its depth
  JacobianVerdict verdict;
  verdict.subtets = 0;
  bool cut = false;  // a sub-tet was left undecided at kMaxDepth
  while (!stack.empty() && verdict.subtets < kMaxJacobianSubtets) {
    const auto [s, depth] = stack.back();
    stack.pop_back();
    int corner = -1;
    const Outcome outcome = decide_subtet(s, ++verdict.subtets == 1, corner);
    verdict.exact_subtets = decide_subtet.exact_decisions;
    if (outcome == Outcome::not_positive) {
      verdict.sign = JacobianSign::not_positive;
      verdict.where = s[corner];
      return verdict;
    }
    if (outcome == Outcome::split) {
      if (depth == kMaxDepth) cut = true;
      else
        for (const SubTet& half : bisect(s)) stack.push_back({half, depth + 1});
    }
  }
  verdict.sign = stack.empty() && !cut ? JacobianSign::positive : JacobianSign::undecided;
  return verdict;
}

}  // namespace tetfront::numerics
