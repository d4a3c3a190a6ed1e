// The public surface functions of tetfront.h: read, then validate.
#include "io/read_surface.h"
#include "io/triangulate_polygons.h"
#include "io/validate_surface.h"
#include "tetfront/tetfront.h"

namespace tetfront {
namespace {

io::Soup soup_of(const SurfaceMesh& surface) {
  io::Soup soup;
  soup.points = surface.points;
  soup.point_lines.assign(surface.points.size(), 0);
  soup.faces.reserve(surface.triangles.size());
  for (const Triangle& t : surface.triangles)
    soup.faces.push_back(io::SoupFace{{t[0], t[1], t[2]}, 0});
  soup.face_markers = surface.triangle_markers;
  for (std::size_t i = 0; i < surface.region_seeds.size(); ++i)
    soup.regions.push_back({surface.region_seeds[i].point, int(i), surface.region_seeds[i].label, 0});
  return soup;
}

}  // namespace

SurfaceMesh read_surface(const std::string& path, bool orient, bool triangulate) {
  io::Soup soup = io::read_soup(path);
  if (triangulate) io::triangulate_polygons(soup, path);
  return io::validate_soup(soup, path, orient);
}

SurfaceMesh validate_surface(const SurfaceMesh& surface, const std::string& name, bool orient) {
  return io::validate_soup(soup_of(surface), name, orient);
}

}  // namespace tetfront
