// Disjoint sets over 0..n-1 (path halving), for grouping faces into
// vertex fans and shells, and tets into solids: used by the surface
// validation, check, and the mesher's region labels.
#pragma once
#include <cstddef>
#include <numeric>
#include <vector>

namespace tetfront::io {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace tetfront::io
