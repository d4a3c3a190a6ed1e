// Collects defects per class into a CheckReport: counts everything, keeps
// the first few offenders and the tets and faces to mark.
#pragma once
#include <string>
#include <vector>

#include "tetfront/check.h"

namespace tetfront::check {

class DefectLog {
 public:
  // Adds a class (zero count) and returns its handle. Classes print in the
  // order they are opened.
  int open(const std::string& key, const std::string& title);

  // Counts one defect of class `handle`; keeps it if fewer than
  // CheckReport::kMaxListed are kept. `text` is built only when kept.
  template <class Describe>
  void note(int handle, std::vector<long long> indices, Describe describe) {
    DefectClass& c = report_.defects[handle];
    ++c.count;
    if (c.first.size() < static_cast<std::size_t>(CheckReport::kMaxListed))
      c.first.push_back({std::move(indices), describe()});
  }
  void mark_tet(int tet) { report_.marked_tets.push_back(tet); }
  void mark_face(const Triangle& face) { report_.marked_faces.push_back(face); }

  // The count so far of the class with `key` (0 when there is none).
  long long count(const std::string& key) const {
    const DefectClass* c = report_.find(key);
    return c ? c->count : 0;
  }

  // An informational figure; `value` NaN when it is not a number.
  void figure(const std::string& key, const std::string& text, double value);

  // The report, with the marks sorted and unique.
  CheckReport finish();

 private:
  CheckReport report_;
};

// "(x, y, z)" with every digit needed to read the doubles back.
std::string coordinates(const Point3& p);
// "a, b, c"
std::string index_list(const std::vector<long long>& indices);
// The shortest decimal that reads back as x.
std::string shortest(double x);

}  // namespace tetfront::check
