#include "search/grid_index.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "search/closed_boxes_meet.h"

namespace tetfront::search {

template <class Key>
GridIndex<Key>::GridIndex(const CGAL::Bbox_3& domain, double cell) : side_(cell) {
  double widest = 0;
  for (int a = 0; a < 3; ++a) widest = std::max(widest, domain.max(a) - domain.min(a));
  // No usable cell size: one cell (the loop below would not end on 0).
  if (!(side_ > 0 && std::isfinite(side_))) side_ = widest > 0 && std::isfinite(widest) ? widest : 1;
  for (;;) {
    std::size_t cells = 1;
    for (int a = 0; a < 3; ++a) {
      const double extent = std::max(domain.max(a) - domain.min(a), 0.0);
      count_[a] = int(std::min(std::ceil(extent / side_), double(kMaxCells)));
      count_[a] = std::max(count_[a], 1);
      cells *= std::size_t(count_[a]);
    }
    if (cells <= kMaxCells) break;
    side_ *= 1.25;
  }
  for (int a = 0; a < 3; ++a) low_[a] = domain.min(a);
  inverse_side_ = 1.0 / side_;
  cells_.resize(std::size_t(count_[0]) * std::size_t(count_[1]) * std::size_t(count_[2]));
}

template <class Key>
int GridIndex<Key>::coordinate(int axis, double x) const {
  // Monotone in x: a rounded difference, a positive factor, floor, clamp.
  const double t = std::floor((x - low_[axis]) * inverse_side_);
  if (!(t > 0)) return 0;
  if (t >= double(count_[axis] - 1)) return count_[axis] - 1;
  return int(t);
}

template <>
bool GridIndex<CGAL::Bbox_3>::small(const CGAL::Bbox_3& key) const {
  for (int a = 0; a < 3; ++a)
    if (key.max(a) - side_ > key.min(a)) return false;
  return true;
}

template <>
bool GridIndex<Point>::small(const Point&) const {
  return true;
}

template <class Key>
std::vector<typename GridIndex<Key>::Entry>& GridIndex<Key>::cell(const Key& key) {
  if constexpr (std::is_same_v<Key, Point>) return cells_[slot(cell_of(key.x(), key.y(), key.z()))];
  else return cells_[slot(cell_of(key.xmin(), key.ymin(), key.zmin()))];
}

template <class Key>
void GridIndex<Key>::insert(int id, const Key& key) {
  ++size_;
  if constexpr (std::is_same_v<Key, CGAL::Bbox_3>)
    if (!small(key)) return wide_.insert(id, key);
  cell(key).push_back({key, id});
}

template <class Key>
void GridIndex<Key>::erase(int id, const Key& key) {
  if constexpr (std::is_same_v<Key, CGAL::Bbox_3>)
    if (!small(key)) {
      const std::size_t before = wide_.size();
      wide_.erase(id, key);
      size_ -= wide_.size() < before;
      return;
    }
  std::vector<Entry>& entries = cell(key);
  const auto it =
      std::find_if(entries.begin(), entries.end(), [id](const Entry& e) { return e.id == id; });
  if (it == entries.end()) return;
  *it = entries.back();
  entries.pop_back();
  --size_;
}

template <class Key>
void GridIndex<Key>::query(const CGAL::Bbox_3& box, std::vector<int>& ids) const {
  // A small box lies in the cell of its low corner, which is no lower than
  // box.min - side_ when it meets the box; a point's box is its cell.
  const double reach = std::is_same_v<Key, Point> ? 0.0 : side_;
  const Cell low = cell_of(box.xmin() - reach, box.ymin() - reach, box.zmin() - reach);
  const Cell high = cell_of(box.xmax(), box.ymax(), box.zmax());
  for (int k = low[2]; k <= high[2]; ++k)
    for (int j = low[1]; j <= high[1]; ++j)
      for (int i = low[0]; i <= high[0]; ++i) {
        // Each id is written, and kept only if it meets the box.
        const std::vector<Entry>& entries = cells_[slot({i, j, k})];
        std::size_t n = ids.size();
        ids.resize(n + entries.size());
        for (const Entry& e : entries) {
          ids[n] = e.id;
          n += closed_boxes_meet(e.key, box);
        }
        ids.resize(n);
      }
  if (wide_.size() > 0) wide_.query(box, ids);
}

template <class Key>
void GridIndex<Key>::clear() {
  for (std::vector<Entry>& entries : cells_) entries.clear();
  wide_.clear();
  size_ = 0;
}

template class GridIndex<CGAL::Bbox_3>;
template class GridIndex<Point>;

}  // namespace tetfront::search
