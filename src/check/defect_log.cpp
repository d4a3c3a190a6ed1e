#include "check/defect_log.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace tetfront::check {

int DefectLog::open(const std::string& key, const std::string& title) {
  report_.defects.push_back({key, title, 0, {}});
  return static_cast<int>(report_.defects.size()) - 1;
}

void DefectLog::figure(const std::string& key, const std::string& text, double value) {
  report_.figures.push_back({key, text, value});
}

CheckReport DefectLog::finish() {
  auto& tets = report_.marked_tets;
  std::sort(tets.begin(), tets.end());
  tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
  auto& faces = report_.marked_faces;
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return std::move(report_);
}

std::string coordinates(const Point3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.17g, %.17g, %.17g)", p[0], p[1], p[2]);
  return text;
}

std::string index_list(const std::vector<long long>& indices) {
  std::string out;
  for (std::size_t i = 0; i < indices.size(); ++i)
    out += (i ? ", " : "") + std::to_string(indices[i]);
  return out;
}

std::string shortest(double x) {
  char digits[40];
  const auto end = std::to_chars(digits, digits + sizeof digits, x).ptr;
  return std::string(digits, end);
}

}  // namespace tetfront::check

namespace tetfront {

bool CheckReport::valid() const {
  return std::all_of(defects.begin(), defects.end(),
                     [](const DefectClass& c) { return c.count == 0; });
}

const DefectClass* CheckReport::find(const std::string& key) const {
  for (const DefectClass& c : defects)
    if (c.key == key) return &c;
  return nullptr;
}

const Figure* CheckReport::find_figure(const std::string& key) const {
  for (const Figure& f : figures)
    if (f.key == key) return &f;
  return nullptr;
}

}  // namespace tetfront
