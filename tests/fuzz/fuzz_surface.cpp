// libFuzzer target for one surface reader and the surface validation, the
// path of `tetfront mesh SURFACE` (read_surface = validate_soup(read_soup)),
// the format chosen at compile time by TETFRONT_FUZZ_FORMAT (off, obj, stl,
// ply, or the mesh formats read for their triangles: mesh, msh, vtu, vtk).
// The bytes go to parse_soup, the in-memory reader behind read_soup.
//
// Expected for garbage: an InputError whose what() is one line
// "fuzz.FMT[:LINE]: error: ..." (":byte N" in binary .msh data). A finding
// is anything else: a crash, a sanitizer report, another exception
// (libFuzzer reports the abort), a message breaking that form or whose text
// begins "internal error", --orient and the default disagreeing (below), or
// an accepted surface whose markers are not one per triangle.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

#include "io/read_surface.h"
#include "io/triangulate_polygons.h"
#include "io/validate_surface.h"
#include "tetfront/tetfront.h"

namespace {

const std::string kFormat = TETFRONT_FUZZ_FORMAT;
const std::string kName = "fuzz." + kFormat;
const std::string kInward = ": error: inward orientation at face ";  // after NAME[:LINE]
const std::string kInconsistent = ": error: inconsistent orientation at face";
const std::string kHole = ": error: hole ";
const std::string kRegion = ": error: region ";

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_surface finding: %s\n", what.c_str());
  std::abort();
}

void check_message(const tetfront::InputError& e) {
  const std::string m = e.what();
  const std::size_t colon = m.find(": error: ");
  // After "NAME:", a line number, or "byte " and an offset.
  std::size_t digits = kName.size() + 1;
  if (m.size() >= digits && m.compare(digits, 5, "byte ") == 0) digits += 5;
  const bool where_ok =
      colon != std::string::npos && m.compare(0, kName.size(), kName) == 0 &&
      (colon == kName.size() ||
       (m[kName.size()] == ':' && colon > digits &&
        m.find_first_not_of("0123456789", digits) == colon));
  // The reader may quote the file's bytes in a message: "internal error"
  // counts only where the message itself begins.
  if (!where_ok || colon + 9 == m.size() || m.find('\n') != std::string::npos ||
      m.compare(colon + 9, 14, "internal error") == 0)
    finding("bad InputError message: " + m);
}

// The validation's outcome: the surface, or the message of its InputError.
struct Outcome {
  std::optional<tetfront::SurfaceMesh> surface;
  std::string error;
};

Outcome validate(const tetfront::io::Soup& soup, bool orient) {
  try {
    return {tetfront::io::validate_soup(soup, kName, orient), ""};
  } catch (const tetfront::InputError& e) {
    check_message(e);
    return {std::nullopt, e.what()};
  }
}

bool same(const tetfront::SurfaceMesh& a, const tetfront::SurfaceMesh& b) {
  const auto seed_points = [](const tetfront::SurfaceMesh& s) {
    std::vector<std::pair<tetfront::Point3, int>> seeds;
    for (const tetfront::RegionSeed& r : s.region_seeds) seeds.push_back({r.point, r.label});
    return seeds;
  };
  return a.points == b.points && a.triangles == b.triangles &&
         a.triangle_markers == b.triangle_markers && seed_points(a) == seed_points(b);
}

// A surface that passes has no markers or one per triangle.
void check_markers(const tetfront::SurfaceMesh& s) {
  if (!s.triangle_markers.empty() && s.triangle_markers.size() != s.triangles.size())
    finding(std::to_string(s.triangle_markers.size()) + " markers for " +
            std::to_string(s.triangles.size()) + " triangles");
}

// What --orient returns is valid as it is.
void passes_without_orient(const tetfront::SurfaceMesh& surface) {
  try {
    tetfront::validate_surface(surface, kName, false);
  } catch (const tetfront::InputError& e) {
    finding(std::string("the surface --orient returned is invalid: ") + e.what());
  }
}

// --triangulate splits polygons or names one it cannot split; a soup of
// triangles it leaves as it is; what it makes is validated like any soup.
void check_triangulated(const tetfront::io::Soup& soup) {
  tetfront::io::Soup split = soup;
  try {
    const tetfront::io::PolygonSplit counts = tetfront::io::triangulate_polygons(split, kName);
    if (counts.polygons == 0 && (split.faces.size() != soup.faces.size() ||
                                 split.face_markers != soup.face_markers))
      finding("--triangulate changed a soup without polygons");
    if (counts.triangles < 2 * counts.polygons) finding("a polygon split into fewer than 2 triangles");
  } catch (const tetfront::InputError& e) {
    check_message(e);
    return;
  }
  if (const Outcome o = validate(split, false); o.surface) check_markers(*o.surface);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  tetfront::io::Soup soup;
  try {
    soup = tetfront::io::parse_soup(bytes, kFormat, kName);
  } catch (const tetfront::InputError& e) {
    check_message(e);
    return 0;
  }
  check_triangulated(soup);
  // --orient changes only what happens to an inconsistently oriented or an
  // inward surface: anything else gets the same verdict, and what it
  // reorients then passes without it.
  const Outcome plain = validate(soup, false);
  const Outcome oriented = validate(soup, true);
  if (plain.surface) {
    check_markers(*plain.surface);
    if (!oriented.surface || !same(*plain.surface, *oriented.surface))
      finding("accepted as is but not identically with --orient: " + oriented.error);
    return 0;
  }
  if (plain.error.find(kInconsistent) != std::string::npos) {
    // Made consistent, it may still fail a later check, but not this one.
    if (oriented.error.find(kInconsistent) != std::string::npos)
      finding("--orient left the orientation inconsistent: " + oriented.error);
    if (oriented.surface) passes_without_orient(*oriented.surface);
    return 0;
  }
  if (plain.error.compare(0, kName.size(), kName) != 0 ||
      plain.error.find(kInward) == std::string::npos) {
    if (oriented.error != plain.error)
      finding("--orient changed the error '" + plain.error + "' to '" + oriented.error + "'");
    return 0;
  }
  // Every other check passed, so the shells are closed, consistently
  // oriented and disjoint: orienting them cannot fail. Only the check after
  // it may: a .poly's hole point inside or on the oriented surface, or a
  // region point outside it, on it, or in the solid of another label.
  if (!oriented.surface) {
    if (oriented.error.find(kHole) != std::string::npos) return 0;
    if (oriented.error.find(kRegion) != std::string::npos) return 0;
    finding("--orient failed on an inward surface: " + oriented.error);
  }
  check_markers(*oriented.surface);
  passes_without_orient(*oriented.surface);
  return 0;
}
