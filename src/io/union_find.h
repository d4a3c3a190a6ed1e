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

// Per triangle, its shell: the triangles joined through shared vertices (a
// valid surface's shells share none), numbered 0, 1, ... in the order of
// each shell's first triangle.
template <class Triangles>
std::vector<int> shell_of_triangles(std::size_t vertex_count, const Triangles& triangles) {
  UnionFind sets(vertex_count);
  for (const auto& t : triangles) {
    sets.join(std::size_t(t[1]), std::size_t(t[0]));
    sets.join(std::size_t(t[2]), std::size_t(t[0]));
  }
  std::vector<int> shell_of_root(vertex_count, -1), shells;
  shells.reserve(triangles.size());
  int count = 0;
  for (const auto& t : triangles) {
    int& shell = shell_of_root[sets.find(std::size_t(t[0]))];
    if (shell < 0) shell = count++;
    shells.push_back(shell);
  }
  return shells;
}

}  // namespace tetfront::io
