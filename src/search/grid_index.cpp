#include "search/grid_index.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <type_traits>

#include "search/closed_boxes_meet.h"

namespace tetfront::search {

template <class Key, bool kCompact>
GridIndex<Key, kCompact>::GridIndex(const CGAL::Bbox_3& domain, double cell) : side_(cell) {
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
  for (int a = 0; a < 3; ++a) {
    low_[a] = domain.min(a);
    centre_[a] = (domain.min(a) + domain.max(a)) / 2;
  }
  inverse_side_ = 1.0 / side_;
  cells_.resize(std::size_t(count_[0]) * std::size_t(count_[1]) * std::size_t(count_[2]));
}

template <class Key, bool kCompact>
int GridIndex<Key, kCompact>::coordinate(int axis, double x) const {
  // Monotone in x: a rounded difference, a positive factor, floor, clamp.
  const double t = std::floor((x - low_[axis]) * inverse_side_);
  if (!(t > 0)) return 0;
  if (t >= double(count_[axis] - 1)) return count_[axis] - 1;
  return int(t);
}

template <class Key, bool kCompact>
bool GridIndex<Key, kCompact>::small(const Key& key) const {
  if constexpr (std::is_same_v<Key, Point>) {
    return true;
  } else {
    for (int a = 0; a < 3; ++a)
      if (key.max(a) - side_ > key.min(a)) return false;
    return true;
  }
}

namespace {

// A float f with origin + f == x in double, if float(x - origin) or a
// neighbour is one.
bool exact_offset(double origin, double x, float& f) {
  f = float(x - origin);
  for (const float g : {f, std::nextafter(f, -HUGE_VALF), std::nextafter(f, HUGE_VALF)})
    if (origin + double(g) == x) {
      f = g;
      return true;
    }
  return false;
}

}  // namespace

template <class Key, bool kCompact>
bool GridIndex<Key, kCompact>::store(const Key& key, StoredKey& stored) const {
  if constexpr (kCompact) {
    for (int a = 0; a < 3; ++a)
      if (!exact_offset(centre_[a], key.min(a), stored.low[a]) ||
          !exact_offset(centre_[a], key.max(a), stored.high[a]))
        return false;
  } else {
    stored = key;
  }
  return true;
}

namespace {

// Floats in the order of their values as integers (-0 and +0 alike).
std::int64_t float_order(float f) {
  std::int32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return bits >= 0 ? std::int64_t(bits) : -std::int64_t(bits & 0x7fffffff);
}

float float_at_order(std::int64_t k) {
  const std::int32_t bits = k >= 0 ? std::int32_t(k) : std::int32_t(std::uint32_t(-k) | 0x80000000u);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// The least float f with origin + f >= x in double (origin finite). As
// origin + f rises with f, key.max < x holds exactly when the float offset of
// key.max is below it. NaN for a NaN x: every comparison is then false, as
// with the doubles.
float least_offset_reaching(double origin, double x) {
  if (std::isnan(x)) return std::numeric_limits<float>::quiet_NaN();
  const auto reaches = [&](float f) { return origin + double(f) >= x; };
  const float guess = float(x - origin);
  const float below = std::nextafter(guess, -HUGE_VALF), above = std::nextafter(guess, HUGE_VALF);
  if (reaches(guess) && !reaches(below)) return guess;
  if (!reaches(guess) && reaches(above)) return above;
  // Far from the guess (an origin much larger than x - origin): bisect.
  if (reaches(-HUGE_VALF)) return -HUGE_VALF;
  std::int64_t low = float_order(-HUGE_VALF), high = float_order(HUGE_VALF);  // fails, reaches
  while (high - low > 1) {
    const std::int64_t mid = low + (high - low) / 2;
    (reaches(float_at_order(mid)) ? high : low) = mid;
  }
  return float_at_order(high);
}

// The greatest float f with origin + f <= x: the mirror of the above.
float greatest_offset_within(double origin, double x) {
  return -least_offset_reaching(-origin, -x);
}

}  // namespace

template <class Key, bool kCompact>
typename GridIndex<Key, kCompact>::CompactKey GridIndex<Key, kCompact>::compact_query(
    const CGAL::Bbox_3& box) const {
  CompactKey q;
  for (int a = 0; a < 3; ++a) {
    q.low[a] = least_offset_reaching(centre_[a], box.min(a));
    q.high[a] = greatest_offset_within(centre_[a], box.max(a));
  }
  return q;
}

template <class Key, bool kCompact>
bool GridIndex<Key, kCompact>::meets(const StoredKey& key, const CGAL::Bbox_3& box,
                                     const CompactKey& query) const {
  if constexpr (kCompact) {
    // centre + key.high < box.min iff key.high < query.low, and likewise
    // above (compact_query): the doubles' answer, in floats.
    return !(key.high[0] < query.low[0]) & !(query.high[0] < key.low[0]) &
           !(key.high[1] < query.low[1]) & !(query.high[1] < key.low[1]) &
           !(key.high[2] < query.low[2]) & !(query.high[2] < key.low[2]);
  } else {
    return closed_boxes_meet(key, box);
  }
}

template <class Key, bool kCompact>
std::vector<typename GridIndex<Key, kCompact>::Entry>& GridIndex<Key, kCompact>::cell(const Key& key) {
  if constexpr (std::is_same_v<Key, Point>) return cells_[slot(cell_of(key.x(), key.y(), key.z()))];
  else return cells_[slot(cell_of(key.xmin(), key.ymin(), key.zmin()))];
}

template <class Key, bool kCompact>
void GridIndex<Key, kCompact>::insert(int id, const Key& key) {
  ++size_;
  Entry entry{StoredKey{}, id};
  if (!small(key) || !store(key, entry.key)) {
    if constexpr (std::is_same_v<Key, CGAL::Bbox_3>) wide_.insert(id, key);
    return;  // (a point is always small and stored)
  }
  cell(key).push_back(entry);
}

template <class Key, bool kCompact>
void GridIndex<Key, kCompact>::erase(int id, const Key& key) {
  if constexpr (std::is_same_v<Key, CGAL::Bbox_3>) {
    StoredKey stored;
    if (!small(key) || !store(key, stored)) {
      const std::size_t before = wide_.size();
      wide_.erase(id, key);
      size_ -= wide_.size() < before;
      return;
    }
  }
  std::vector<Entry>& entries = cell(key);
  const auto it =
      std::find_if(entries.begin(), entries.end(), [id](const Entry& e) { return e.id == id; });
  if (it == entries.end()) return;
  *it = entries.back();
  entries.pop_back();
  --size_;
}

template <class Key, bool kCompact>
void GridIndex<Key, kCompact>::query(const CGAL::Bbox_3& box, std::vector<int>& ids) const {
  // A small box lies in the cell of its low corner, which is no lower than
  // box.min - side_ when it meets the box; a point's box is its cell.
  const double reach = std::is_same_v<Key, Point> ? 0.0 : side_;
  const Cell low = cell_of(box.xmin() - reach, box.ymin() - reach, box.zmin() - reach);
  const Cell high = cell_of(box.xmax(), box.ymax(), box.zmax());
  const CompactKey query = kCompact ? compact_query(box) : CompactKey{};
  for (int k = low[2]; k <= high[2]; ++k)
    for (int j = low[1]; j <= high[1]; ++j)
      for (int i = low[0]; i <= high[0]; ++i) {
        // Each id is written, and kept only if it meets the box.
        const std::vector<Entry>& entries = cells_[slot({i, j, k})];
        std::size_t n = ids.size();
        ids.resize(n + entries.size());
        for (const Entry& e : entries) {
          ids[n] = e.id;
          n += meets(e.key, box, query);
        }
        ids.resize(n);
      }
  if (wide_.size() > 0) wide_.query(box, ids);
}

template <class Key, bool kCompact>
void GridIndex<Key, kCompact>::clear() {
  for (std::vector<Entry>& entries : cells_) entries.clear();
  wide_.clear();
  size_ = 0;
}

template class GridIndex<CGAL::Bbox_3>;
template class GridIndex<CGAL::Bbox_3, true>;
template class GridIndex<Point>;

}  // namespace tetfront::search
