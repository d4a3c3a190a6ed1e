// A dynamic index by id over a uniform grid of cubic cells, for the front
// of a uniform size field: its faces and nodes are all about h_E apart, so
// cells about h_E wide hold a few of them each and a query reads a few
// dozen cells, where an R-tree descends a dozen levels and keeps its nodes
// in order (the R-trees were a fifth of the cube's generation).
//
// Exact like the R-trees: a query answers exactly the ids whose closed
// keys meet the closed query box. Cells come from a monotone map of each
// coordinate, clamped to the grid, so a key and a box that meet share the
// cell of the low corner of their overlap; a key outside the domain only
// makes the border cells fuller. The order of the answers is not specified
// (callers sort them or do not depend on it).
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include <CGAL/Bbox_3.h>

#include "kernel.h"

namespace tetfront::search {

template <class Key>  // CGAL::Bbox_3 or Point
class GridIndex {
 public:
  // Cells of side `cell` (> 0) over `domain`, or wider when that would
  // make more than kMaxCells cells.
  GridIndex(const CGAL::Bbox_3& domain, double cell);

  void insert(int id, const Key& key);
  // Erases id, inserted with this key.
  void erase(int id, const Key& key);
  std::size_t size() const { return size_; }
  void clear();
  // Appends the ids whose closed keys meet `box`.
  void query(const CGAL::Bbox_3& box, std::vector<int>& ids) const;

  double cell_side() const { return side_; }
  // At most this many cells (24 bytes each when empty).
  static constexpr std::size_t kMaxCells = std::size_t(1) << 20;

 private:
  struct Entry {
    Key key;
    int id;
    bool single;  // in one cell only
  };
  using Cell = std::array<int, 3>;
  int coordinate(int axis, double x) const;
  Cell cell_of(double x, double y, double z) const {
    return {coordinate(0, x), coordinate(1, y), coordinate(2, z)};
  }
  std::size_t slot(const Cell& c) const {
    return (std::size_t(c[2]) * std::size_t(count_[1]) + std::size_t(c[1])) *
               std::size_t(count_[0]) +
           std::size_t(c[0]);
  }
  // Whether a key is stored in the cell of its low corner alone: a point,
  // or a box no wider than a cell (box.max - side_ <= box.min, rounded, on
  // each axis, which is what query's reach needs).
  bool small(const Key& key) const;
  // The cells a key is stored in: one for a small key, else a block.
  void key_cells(const Key& key, Cell& low, Cell& high) const;

  double low_[3] = {0, 0, 0};
  double side_ = 1, inverse_side_ = 1;
  int count_[3] = {1, 1, 1};
  std::vector<std::vector<Entry>> cells_;
  std::size_t size_ = 0;
};

using BoxGrid = GridIndex<CGAL::Bbox_3>;
using PointGrid = GridIndex<Point>;

}  // namespace tetfront::search
