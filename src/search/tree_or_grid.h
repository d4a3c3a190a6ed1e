// One interface over an R-tree (search/box_index.h) and a grid
// (search/grid_index.h): the R-tree until use_grid is called. Both answer
// a query with the same ids, in orders of their own.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include <CGAL/Bbox_3.h>

#include "search/box_index.h"
#include "search/grid_index.h"

namespace tetfront::search {

template <class Tree, class Key, bool kCompact = false>  // kCompact: see GridIndex
class TreeOrGrid {
 public:
  // A grid of cells `cell` wide over `domain` from now on; call while empty.
  void use_grid(const CGAL::Bbox_3& domain, double cell) { grid_.emplace(domain, cell); }

  void insert(int id, const Key& key) {
    if (grid_) grid_->insert(id, key);
    else tree_.insert(id, key);
  }
  void erase(int id, const Key& key) {
    if (grid_) grid_->erase(id, key);
    else tree_.erase(id, key);
  }
  void clear() {
    if (grid_) grid_->clear();
    else tree_.clear();
  }
  std::size_t size() const { return grid_ ? grid_->size() : tree_.size(); }
  // Appends the ids whose closed keys meet `box`.
  void query(const CGAL::Bbox_3& box, std::vector<int>& ids) const {
    if (grid_) grid_->query(box, ids);
    else tree_.query(box, ids);
  }

 private:
  Tree tree_;
  std::optional<GridIndex<Key, kCompact>> grid_;
};

// The front's face boxes give back their doubles from float offsets.
using FaceIndex = TreeOrGrid<BoxIndex, CGAL::Bbox_3, true>;
using NodeIndex = TreeOrGrid<PointIndex, Point>;
using SphereIndex = TreeOrGrid<LinearBoxIndex, CGAL::Bbox_3>;

}  // namespace tetfront::search
