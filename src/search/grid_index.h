// A dynamic index by id over a uniform grid of cubic cells, for the front
// of a uniform size field: its faces and nodes are all about h_E apart, so
// cells about h_E wide hold a few of them each and a query reads a few
// dozen cells, where an R-tree descends a dozen levels and keeps its nodes
// in order (the R-trees were a fifth of the cube's generation).
//
// Exact like the R-trees: a query answers exactly the ids whose closed
// keys meet the closed query box. A point is kept in its cell, a box no
// wider than a cell in the cell of its low corner, and a query reads the
// cells from that of box.min - side to that of box.max: cells come from a
// monotone map of each coordinate, clamped to the grid, so no key that
// meets the box is missed, and a key outside the domain only makes the
// border cells fuller. Wider boxes (an input needle, say) go to an R-tree
// beside the grid. The order of the answers is not specified (callers sort
// them or do not depend on it).
#pragma once
#include <array>
#include <cstddef>
#include <type_traits>
#include <vector>

#include <CGAL/Bbox_3.h>

#include "kernel.h"
#include "search/box_index.h"

namespace tetfront::search {

// With kCompact (boxes only), a box is kept as float offsets from the
// domain's centre when they give back its doubles exactly, as the front's
// boxes do (front/front.h): 28 bytes, not 56, which halves what a cell scan
// reads from memory, where the scans outgrow the caches on large inputs.
// Other boxes then go to the R-tree beside the grid.
template <class Key, bool kCompact = false>  // CGAL::Bbox_3 or Point
class GridIndex {
  static_assert(!kCompact || std::is_same_v<Key, CGAL::Bbox_3>, "only boxes are compact");

 public:
  // Cells of side `cell` (> 0) over `domain`, or wider when that would
  // make more than kMaxCells cells.
  GridIndex(const CGAL::Bbox_3& domain, double cell);

  void insert(int id, const Key& key);
  // Erases id, inserted with this key.
  void erase(int id, const Key& key);
  std::size_t size() const { return size_; }
  // How many keys the cells hold (the rest are in the R-tree beside them).
  std::size_t in_cells() const { return size_ - wide_.size(); }
  void clear();
  // Appends the ids whose closed keys meet `box`.
  void query(const CGAL::Bbox_3& box, std::vector<int>& ids) const;

  double cell_side() const { return side_; }
  // At most this many cells (24 bytes each when empty).
  static constexpr std::size_t kMaxCells = std::size_t(1) << 20;

 private:
  struct CompactKey {
    float low[3], high[3];
  };
  using StoredKey = std::conditional_t<kCompact, CompactKey, Key>;
  struct Entry {
    StoredKey key;
    int id;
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
  // Whether a key goes in the grid: a point, or a box no wider than a cell
  // (box.max - side_ <= box.min, rounded, on each axis, which is what the
  // query's reach needs).
  bool small(const Key& key) const;
  // The key as stored in a cell; false when compact offsets would not give
  // it back exactly (it then goes to `wide_`).
  bool store(const Key& key, StoredKey& stored) const;
  // The query box as compact offsets that compare with the stored ones as
  // the doubles would (kCompact); `meets` takes it.
  CompactKey compact_query(const CGAL::Bbox_3& box) const;
  bool meets(const StoredKey& key, const CGAL::Bbox_3& box, const CompactKey& query) const;
  // The cell of a small key.
  std::vector<Entry>& cell(const Key& key);

  double low_[3] = {0, 0, 0};
  double centre_[3] = {0, 0, 0};  // the compact keys' origin
  double side_ = 1, inverse_side_ = 1;
  int count_[3] = {1, 1, 1};
  std::vector<std::vector<Entry>> cells_;
  BoxIndex wide_;  // the boxes that are not small (none for points)
  std::size_t size_ = 0;
};

using BoxGrid = GridIndex<CGAL::Bbox_3>;
using CompactBoxGrid = GridIndex<CGAL::Bbox_3, true>;
using PointGrid = GridIndex<Point>;

}  // namespace tetfront::search
