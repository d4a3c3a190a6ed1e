// Unit tests of the surface readers and the surface validation, on small
// files written to a temporary directory.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/read_surface.h"
#include "io/tet_mesh_io.h"
#include "io/validate_surface.h"
#include "tetfront/tetfront.h"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using tetfront::InputError;
using tetfront::Point3;
using tetfront::SurfaceMesh;
using tetfront::Triangle;
using Faces = std::vector<std::vector<long long>>;

// A directory of its own for each test case, removed at its end.
class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() / ("tetfront_read_surface_" + std::to_string(::getpid()) +
                                         "_" + std::to_string(std::random_device()()));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string path = (path_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

 private:
  fs::path path_;
};

// The unit cube's 12 outward triangles, as in the shared corpus.
const std::vector<Triangle> kCubeTriangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7},
                                              {0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                                              {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};

// The cube [lo, hi]^3 with the vertex numbering of kCubeTriangles.
std::vector<Point3> cube_points(double lo, double hi, Point3 offset = {0, 0, 0}) {
  std::vector<Point3> p;
  for (double z : {lo, hi})
    for (auto [x, y] : {std::pair{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}})
      p.push_back({x + offset[0], y + offset[1], z + offset[2]});
  return p;
}

Faces cube_faces(long long first = 0) {
  Faces faces;
  for (const Triangle& t : kCubeTriangles) faces.push_back({t[0] + first, t[1] + first, t[2] + first});
  return faces;
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string off_text(const std::vector<Point3>& points, const Faces& faces) {
  std::string s = "OFF\n" + std::to_string(points.size()) + " " + std::to_string(faces.size()) + " 0\n";
  for (const Point3& p : points) s += number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + "\n";
  for (const auto& f : faces) {
    s += std::to_string(f.size());
    for (long long v : f) s += " " + std::to_string(v);
    s += "\n";
  }
  return s;
}

std::string obj_text(const std::vector<Point3>& points, const Faces& faces) {
  std::string s = "# cube\no cube\n";
  for (const Point3& p : points) s += "v " + number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + "\n";
  for (const auto& f : faces) {
    s += "f";
    for (long long v : f) s += " " + std::to_string(v + 1);
    s += "\n";
  }
  return s;
}

std::string ascii_stl(const std::vector<Point3>& points, const Faces& faces) {
  std::string s = "solid cube\n";
  for (const auto& f : faces) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (long long v : f)
      s += "      vertex " + number(points[v][0]) + " " + number(points[v][1]) + " " + number(points[v][2]) + "\n";
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid cube\n";
}

void append_bytes(std::string& s, const void* data, std::size_t n, bool big_endian = false) {
  const auto* bytes = static_cast<const char*>(data);
  for (std::size_t i = 0; i < n; ++i) s += bytes[big_endian ? n - 1 - i : i];
}

template <class T>
void append(std::string& s, T value, bool big_endian = false) {
  append_bytes(s, &value, sizeof value, big_endian);
}

std::string binary_stl(const std::vector<Point3>& points, const Faces& faces, const std::string& header) {
  std::string s = header;
  s.resize(80, ' ');
  append(s, static_cast<std::uint32_t>(faces.size()));
  for (const auto& f : faces) {
    for (int k = 0; k < 3; ++k) append(s, 0.0f);
    for (long long v : f)
      for (double x : points[v]) append(s, static_cast<float>(x));
    append(s, std::uint16_t{0});
  }
  return s;
}

std::string ply_header(const char* format, const char* coordinate_type, std::size_t nv, std::size_t nf) {
  return std::string("ply\nformat ") + format + " 1.0\ncomment a cube\nelement vertex " +
         std::to_string(nv) + "\nproperty " + coordinate_type + " x\nproperty " + coordinate_type +
         " y\nproperty " + coordinate_type + " z\nproperty uchar red\nelement face " +
         std::to_string(nf) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string ascii_ply(const std::vector<Point3>& points, const Faces& faces) {
  std::string s = ply_header("ascii", "float", points.size(), faces.size());
  for (const Point3& p : points) s += number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + " 255\n";
  for (const auto& f : faces) s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  return s;
}

std::string binary_ply(const std::vector<Point3>& points, const Faces& faces, bool big, bool doubles) {
  std::string s = ply_header(big ? "binary_big_endian" : "binary_little_endian",
                             doubles ? "double" : "float", points.size(), faces.size());
  for (const Point3& p : points) {
    for (double x : p) {
      if (doubles) append(s, x, big);
      else append(s, static_cast<float>(x), big);
    }
    append(s, std::uint8_t{255});
  }
  for (const auto& f : faces) {
    append(s, std::uint8_t{3});
    for (long long v : f) append(s, static_cast<std::int32_t>(v), big);
  }
  return s;
}

// The message of the InputError that reading `path` throws; "" if none.
std::string error_of(const std::string& path, bool orient = false) {
  try {
    tetfront::read_surface(path, orient);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Writes `bytes` and checks that reading them fails with `words` in a
// one-line message that starts with the file name.
void check_rejected(const std::string& bytes, const std::string& words, const char* ext = "off") {
  TempDir dir;
  const std::string path = dir.write(std::string("input.") + ext, bytes);
  const std::string message = error_of(path);
  INFO(message);
  CHECK_THAT(message, StartsWith(path));
  CHECK_THAT(message, Contains(words));
  CHECK(message.find('\n') == std::string::npos);
}

const double kLo = 0.1, kHi = 1.0 / 3.0;

// Each triangle of `s` has, corner by corner, the expected cube's points.
void check_same_cube(const SurfaceMesh& s, const std::vector<Point3>& expected) {
  REQUIRE(s.points.size() == 8);
  REQUIRE(s.triangles.size() == 12);
  for (std::size_t f = 0; f < 12; ++f)
    for (int k = 0; k < 3; ++k) CHECK(s.points[s.triangles[f][k]] == expected[kCubeTriangles[f][k]]);
}

std::vector<Point3> as_floats(std::vector<Point3> points) {
  for (Point3& p : points)
    for (double& x : p) x = static_cast<float>(x);
  return points;
}

tetfront::io::Soup parse(const std::string& bytes, const char* format) {
  return tetfront::io::parse_soup(bytes, format, "mem");
}

SurfaceMesh read_bytes(const std::string& bytes, const char* format, bool orient = false) {
  return tetfront::io::validate_soup(parse(bytes, format), "mem", orient);
}

}  // namespace

// ------------------------------------------------------------- formats --

TEST_CASE("every format reads the cube bit-exact", "[io][read]") {
  TempDir dir;
  const auto points = cube_points(kLo, kHi);
  const auto faces = cube_faces();
  const auto floats = as_floats(points);

  SECTION("OFF keeps the vertex and face order") {
    const SurfaceMesh s = tetfront::read_surface(dir.write("cube.off", off_text(points, faces)));
    CHECK(s.points == points);
    CHECK(s.triangles == kCubeTriangles);
    CHECK(s.points[0][0] == 0.1);
    CHECK(s.points[6][0] == 1.0 / 3.0);
  }
  SECTION("OBJ") {
    const SurfaceMesh s = tetfront::read_surface(dir.write("cube.obj", obj_text(points, faces)));
    CHECK(s.points == points);
    CHECK(s.triangles == kCubeTriangles);
  }
  SECTION("ASCII STL merges equal corners") {
    check_same_cube(tetfront::read_surface(dir.write("cube.stl", ascii_stl(points, faces))), points);
  }
  SECTION("binary STL widens float32 exactly, even with a 'solid' header") {
    check_same_cube(tetfront::read_surface(dir.write("cube.stl", binary_stl(points, faces, "binary"))), floats);
    check_same_cube(tetfront::read_surface(dir.write("solid.stl", binary_stl(points, faces, "solid cube"))), floats);
  }
  SECTION("ASCII PLY parses the text as written") {
    const SurfaceMesh s = tetfront::read_surface(dir.write("cube.ply", ascii_ply(points, faces)));
    CHECK(s.points == points);
    CHECK(s.triangles == kCubeTriangles);
  }
  SECTION("binary PLY, both byte orders, float and double") {
    for (bool big : {false, true}) {
      CHECK(tetfront::read_surface(dir.write("d.ply", binary_ply(points, faces, big, true))).points == points);
      const SurfaceMesh s = tetfront::read_surface(dir.write("f.ply", binary_ply(points, faces, big, false)));
      CHECK(s.points == floats);
      CHECK(s.triangles == kCubeTriangles);
    }
  }
  SECTION("the extension is case-insensitive") {
    CHECK(tetfront::read_surface(dir.write("CUBE.OFF", off_text(points, faces))).points == points);
    CHECK(tetfront::read_surface(dir.write("cube.Obj", obj_text(points, faces))).points == points);
  }
}

TEST_CASE("the triangles of a mesh file are a surface", "[io][read]") {
  TempDir dir;
  tetfront::TetMesh mesh;
  mesh.points = cube_points(kLo, kHi);
  mesh.boundary = kCubeTriangles;
  for (const char* name : {"cube.mesh", "cube.msh", "cube.vtk", "CUBE.MSH"}) {
    INFO(name);
    const std::string path = dir.write(name, "");
    tetfront::io::write_tet_mesh(mesh, path);
    const SurfaceMesh s = tetfront::read_surface(path);
    CHECK(s.points == mesh.points);  // bit-exact: the writers print 17 digits
    CHECK(s.triangles == kCubeTriangles);
  }
  SECTION("VTU triangle cells (our VTU writer writes tets only)") {
    std::ostringstream o;
    o.precision(17);
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"8\" "
         "NumberOfCells=\"12\">\n<Points>\n<DataArray type=\"Float64\" "
         "NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Point3& p : mesh.points) o << p[0] << " " << p[1] << " " << p[2] << "\n";
    o << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
         "format=\"ascii\">\n";
    for (const Triangle& t : kCubeTriangles) o << t[0] << " " << t[1] << " " << t[2] << "\n";
    o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (int i = 1; i <= 12; ++i) o << 3 * i << "\n";
    o << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (int i = 0; i < 12; ++i) o << "5\n";
    o << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    const SurfaceMesh s = tetfront::read_surface(dir.write("cube.vtu", o.str()));
    CHECK(s.points == mesh.points);
    CHECK(s.triangles == kCubeTriangles);
  }
  SECTION(".inp triangle elements (S3, CPS3), their sets the markers, *INCLUDE beside the file") {
    std::ostringstream nodes, o;
    nodes.precision(17);
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
      nodes << i + 1 << ", " << mesh.points[i][0] << ", " << mesh.points[i][1] << ", "
            << mesh.points[i][2] << "\n";
    dir.write("nodes.inp", nodes.str());
    o << "*HEADING\n*NODE\n*INCLUDE, INPUT=nodes.inp\n*ELEMENT, TYPE=T3D2, ELSET=Line1\n1, 1, 2\n";
    for (std::size_t i = 0; i < kCubeTriangles.size(); ++i) {
      if (i == 0 || i == 6) o << "*ELEMENT, TYPE=" << (i == 0 ? "S3, ELSET=Surface2" : "CPS3, ELSET=Surface5") << "\n";
      const Triangle& t = kCubeTriangles[i];
      o << 10 + i << ", " << t[0] + 1 << ", " << t[1] + 1 << ", " << t[2] + 1 << "\n";
    }
    const std::string path = dir.write("cube.inp", o.str());
    const SurfaceMesh s = tetfront::read_surface(path);
    CHECK(s.points == mesh.points);
    CHECK(s.triangles == kCubeTriangles);
    std::vector<int> markers(12, 2);
    std::fill(markers.begin() + 6, markers.end(), 5);
    CHECK(s.triangle_markers == markers);
    // In memory there is no folder to look in.
    CHECK_THROWS_WITH(tetfront::io::parse_soup(o.str(), "inp", "mem.inp"),
                      "mem.inp:3: error: *INCLUDE is not read from text in memory: read the .inp "
                      "from its file");
  }
  SECTION("a volume mesh is refused, not reduced to its triangles") {
    mesh.tets = {{0, 1, 3, 4}};
    const std::string path = dir.write("volume.mesh", "");
    tetfront::io::write_tet_mesh(mesh, path);
    CHECK_THROWS_WITH(tetfront::read_surface(path), Contains("a volume mesh (1 tets)"));
  }
  SECTION("its reader's errors are located") {
    const std::string path =
        dir.write("bad.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\n"
                              "Triangles\n1\n1 2 3 0\nEnd\n");
    CHECK_THROWS_WITH(tetfront::read_surface(path), StartsWith(path + ":"));
  }
}

TEST_CASE("format quirks parse", "[io][read]") {
  const auto points = cube_points(0, 1);
  SECTION("a UTF-8 byte order mark before any text format is skipped") {
    const std::string bom = "\xEF\xBB\xBF";
    const auto faces = cube_faces();
    // Read as OBJ with the mark taken for text, the first vertex was dropped.
    CHECK(read_bytes(bom + off_text(points, faces), "off").points == points);
    CHECK(read_bytes(bom + obj_text(points, faces), "obj").points == points);
    CHECK(read_bytes(bom + ascii_ply(points, faces), "ply").points == points);
    const SurfaceMesh stl = read_bytes(bom + ascii_stl(points, faces), "stl");
    check_same_cube(stl, points);
    // A binary STL is told by its size, whatever its header starts with.
    check_same_cube(read_bytes(binary_stl(points, faces, bom + "solid"), "stl"), as_floats(points));
    // Elsewhere the mark is an error, at its line.
    check_rejected("OFF\n" + bom + "8 12 0\n", ":2: error", "off");
  }
  SECTION("OFF comments, blank lines, CRLF, tabs, exponents, signs") {
    std::string text = "OFF   # header comment\r\n# comment line\r\n\r\n8\t12\t0  # counts\r\n";
    for (const Point3& p : points)
      text += "  " + std::string(p[0] == 0 ? "0.000000e+00" : "+1.0E0") + "\t" + number(p[1]) +
              "  " + number(p[2]) + "   # vertex\r\n";
    text += "\r\n";
    for (const Triangle& t : kCubeTriangles)
      text += "3  " + std::to_string(t[0]) + " " + std::to_string(t[1]) + "\t" + std::to_string(t[2]) + "\r\n";
    const SurfaceMesh s = read_bytes(text, "off");
    CHECK(s.points == points);
    CHECK(s.triangles == kCubeTriangles);
  }
  SECTION("OFF counts on the keyword line, no final newline") {
    std::string text = off_text(points, cube_faces());
    text.replace(0, 4, "OFF ");
    text.pop_back();
    CHECK(read_bytes(text, "off").triangles == kCubeTriangles);
  }
  SECTION("COFF with RGBA colours, NOFF with normals, face colours") {
    std::string coff = "COFF\n8 12 0\n", noff = "NOFF\n8 12 0\n";
    for (const Point3& p : points) {
      const std::string xyz = number(p[0]) + " " + number(p[1]) + " " + number(p[2]);
      coff += xyz + " 255 0 0 255\n";
      noff += xyz + " 0 0 1\n";
    }
    for (const Triangle& t : kCubeTriangles) {
      const std::string face = "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]);
      coff += face + " 0.5 0.5 0.5\n";
      noff += face + "\n";
    }
    CHECK(read_bytes(coff, "off").points == points);
    CHECK(read_bytes(noff, "off").points == points);
  }
  SECTION("OBJ with v/t/n indices, negative indices and other records") {
    std::string text = "mtllib cube.mtl\n";
    for (const Point3& p : points) text += "v " + number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + " 1.0\n";
    text += "vt 0 0\nvn 0 0 1\ng cube\nusemtl red\ns off\n";
    for (std::size_t f = 0; f < kCubeTriangles.size(); ++f) {
      const Triangle& t = kCubeTriangles[f];
      text += f % 2 ? "f " + std::to_string(t[0] - 8) + " " + std::to_string(t[1] - 8) + " " + std::to_string(t[2] - 8)
                    : "f " + std::to_string(t[0] + 1) + "/1/1 " + std::to_string(t[1] + 1) + "//1 " + std::to_string(t[2] + 1) + "/1";
      text += "  # face\n";
    }
    const SurfaceMesh s = read_bytes(text, "obj");
    CHECK(s.points == points);
    CHECK(s.triangles == kCubeTriangles);
  }
  SECTION("ASCII STL in upper case, as two solids") {
    Faces first = cube_faces(), second;
    second.assign(first.begin() + 6, first.end());
    first.resize(6);
    std::string text = ascii_stl(points, first) + ascii_stl(points, second);
    for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    check_same_cube(read_bytes(text, "stl"), points);
  }
  SECTION("PLY with other elements and a face element first") {
    std::string text =
        "ply\nformat ascii 1.0\nobj_info x\nelement face 12\nproperty list uchar uint vertex_index\n"
        "property uchar flags\nelement material 1\nproperty float shininess\n"
        "element vertex 8\nproperty double x\nproperty double y\nproperty double z\n"
        "property list int float uv\nend_header\n";
    for (const Triangle& t : kCubeTriangles)
      text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + " 7\n";
    text += "0.5\n";
    for (const Point3& p : points) text += number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + " 2 0 1\n";
    const SurfaceMesh s = read_bytes(text, "ply");
    CHECK(s.points == points);
    CHECK(s.triangles == kCubeTriangles);
  }
}

// -------------------------------------------------------- file errors --

TEST_CASE("broken files are rejected naming the defect", "[io][read]") {
  const auto points = cube_points(0, 1);
  const std::string cube = off_text(points, cube_faces());
  SECTION("empty") {
    check_rejected("", "empty file");
    check_rejected("# nothing\n\n", "empty file");
  }
  SECTION("missing keyword") { check_rejected(cube.substr(4), "missing OFF header keyword"); }
  SECTION("cut in a face") { check_rejected(cube.substr(0, cube.size() - 4), "unexpected end of file (truncated)"); }
  SECTION("too few faces") { check_rejected(cube.substr(0, cube.rfind("3 3 0 4")), "truncated"); }
  SECTION("header counts") {
    check_rejected("OFF\n100 12 0\n" + cube.substr(cube.find('\n', 4) + 1), "header count mismatch");
    check_rejected("OFF\n6 12 0\n" + cube.substr(cube.find('\n', 4) + 1), "header count mismatch");
    check_rejected(cube + "3 0 1 2\n", "header count mismatch");
  }
  SECTION("syntax") {
    check_rejected("OFF\n8 12\n0 0 zero\n", "bad number 'zero'");
    check_rejected("OFF\n1 1 0\n0 0 1e999\n3 0 0 0\n", "outside the range of double");
    check_rejected("OFF\nx 12 0\n", "bad OFF header");
    check_rejected("4OFF\n", "unsupported OFF variant");
    check_rejected("OFF\n8 12 0\n0 0 0 0\n", "vertex 0 has 4 values");
  }
  SECTION("binary data") { check_rejected("OFF\n8 12 0\n0 0\x01 0\n", "binary byte 0x01"); }
  SECTION("other formats") {
    check_rejected("f 1 2 0\n", "vertex index 0 is invalid", "obj");
    check_rejected("v 0 0\n", "expected 'v x y z'", "obj");
    check_rejected("solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\n", "truncated", "stl");
    check_rejected("solid x\nfacet normal 0 0 0\nouter lop\n", "expected 'loop'", "stl");
    std::string short_binary(100, '\0');
    short_binary[80] = 2;  // 2 triangles need 184 bytes
    check_rejected(short_binary, "truncated", "stl");
    // A header that starts with "solid" does not make a cut binary STL text.
    std::string solid_binary = short_binary;
    solid_binary.replace(0, 6, "solid ");
    check_rejected(solid_binary,
                   "unexpected end of file (truncated): binary STL header declares 2 triangles "
                   "(184 bytes) but the file has 100 bytes",
                   "stl");
    check_rejected("hello\n", "not an STL file", "stl");
    check_rejected("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n", "no scalar property 'y'", "ply");
    check_rejected("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                   "property float z\nend_header\n0 0 0\n", "truncated", "ply");
    check_rejected("ply\nformat ascii 1.0\n", "no end_header", "ply");
    check_rejected("PLY\n", "not a PLY file", "ply");
  }
  SECTION("unknown extension or missing file") {
    check_rejected(cube, "unsupported file format '.xyz'", "xyz");
    CHECK_THAT(error_of("/nonexistent/cube.off"),
               Contains("/nonexistent/cube.off: error: cannot open: No such file or directory"));
  }
}

TEST_CASE("garbage never crashes, hangs or allocates from a header count", "[io][read]") {
  std::mt19937 random(12345);
  const std::string printable = "0123456789 .-+eE#\n\t\rOFfv/";
  for (const char* format : {"off", "obj", "stl", "ply"})
    for (std::size_t size : {1, 83, 84, 134, 4096}) {
      std::string bytes(size, '\0'), text(size, ' ');
      for (char& c : bytes) c = static_cast<char>(random());
      for (char& c : text) c = printable[random() % printable.size()];
      CHECK_THROWS_AS(read_bytes(bytes, format), InputError);
      CHECK_THROWS_AS(read_bytes("OFF\n" + text, format), InputError);
      CHECK_THROWS_AS(read_bytes("ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                                 "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                                 "property list uchar int vertex_indices\nend_header\n" + bytes, format),
                      InputError);
    }
  std::string stl(84, '\0');
  stl[80] = stl[81] = stl[82] = stl[83] = '\xff';
  CHECK_THROWS_WITH(read_bytes(stl, "stl"), Contains("truncated"));
  CHECK_THROWS_WITH(read_bytes("OFF\n2000000000 2000000000 0\n0 0 0\n", "off"), Contains("truncated"));
  CHECK_THROWS_WITH(read_bytes("OFF\n99999999999 1 0\n", "off"), Contains("too large"));
  CHECK_THROWS_WITH(read_bytes("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n", "off"), Contains("lists 3"));
  CHECK_THROWS_WITH(read_bytes(ply_header("ascii", "float", 2000000000, 1) + "0 0 0 1\n", "ply"), Contains("truncated"));
  CHECK_THROWS_WITH(read_bytes(ply_header("binary_little_endian", "float", 1, 1) + std::string(13, '\0') + "\xff", "ply"),
                    Contains("truncated"));
}

TEST_CASE("every cut of a valid file is rejected", "[io][read]") {
  const auto points = cube_points(kLo, kHi);
  const auto faces = cube_faces();
  const std::vector<std::pair<std::string, const char*>> files = {
      {off_text(points, faces), "off"},          {obj_text(points, faces), "obj"},
      {ascii_stl(points, faces), "stl"},         {binary_stl(points, faces, "solid"), "stl"},
      {ascii_ply(points, faces), "ply"},         {binary_ply(points, faces, false, false), "ply"}};
  for (const auto& [bytes, format] : files)
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      const std::string cut = bytes.substr(0, n);
      // Only the final newline (or the name after "endsolid") may go missing.
      const std::string rest = bytes.substr(n), name = " cube\n";
      const bool whole = rest.find_first_not_of(" \r\n") == std::string::npos ||
                         (rest.size() <= name.size() && name.compare(name.size() - rest.size(), rest.size(), rest) == 0);
      if (whole) CHECK_NOTHROW(read_bytes(cut, format));
      else CHECK_THROWS_AS(read_bytes(cut, format), InputError);
    }
}

// ----------------------------------------------------- surface defects --

TEST_CASE("each surface defect is named with its element", "[io][validate]") {
  const auto points = cube_points(0, 1);
  auto faces = cube_faces();
  auto with_point = [&](Point3 p) { auto q = points; q.push_back(p); return q; };
  SECTION("no faces") { check_rejected(off_text(points, {}), "no faces"); }
  SECTION("NaN and inf, with the vertex line") {
    auto bad = points;
    bad[3][1] = std::nan("");
    check_rejected(off_text(bad, faces), ":6: error: NaN coordinate at vertex 3");
    bad[3][1] = -HUGE_VAL;
    check_rejected(off_text(bad, faces), "infinite coordinate (inf) at vertex 3");
  }
  SECTION("not a triangle") {
    faces[4].push_back(7);
    check_rejected(off_text(points, faces), ":15: error: non-triangular face (4 vertices) at face 4");
  }
  SECTION("index range") {
    faces[5][1] = 8;
    check_rejected(off_text(points, faces), "vertex index 8 out of range [0, 8) at face 5");
    faces[5][1] = -1;
    check_rejected(off_text(points, faces), "negative vertex index -1 at face 5");
  }
  SECTION("degenerate: repeated index, exactly collinear") {
    faces.push_back({3, 3, 7});
    check_rejected(off_text(points, faces), "degenerate triangle (repeated vertex 3) at face 12");
    faces = cube_faces();
    faces[0] = {0, 8, 1};
    faces.push_back({8, 2, 1});
    faces.push_back({0, 2, 8});
    check_rejected(off_text(with_point({0.5, 0.5, 0}), faces), "degenerate triangle (zero area: collinear vertices) at face 13");
  }
  SECTION("non-manifold edge, named at its third face") {
    faces.push_back({1, 0, 8});
    check_rejected(off_text(with_point({0.5, -1, -1}), faces), "non-manifold edge (3 faces) at face 12 (vertices 0, 1)");
  }
  SECTION("non-manifold edges of a duplicated triangle say which face it repeats") {
    faces.push_back(faces[4]);  // face 12 again as face 4, in either turn
    check_rejected(off_text(points, faces), "3 non-manifold edges in all; face 12 has the vertices of face 4");
    faces.back() = {faces[4][0], faces[4][2], faces[4][1]};
    check_rejected(off_text(points, faces), "; face 12 has the vertices of face 4");
  }
  SECTION("open boundary") {
    faces.resize(10);
    check_rejected(off_text(points, faces), "open boundary (4 boundary edges) at face 1 (vertices 0, 3)");
  }
  SECTION("non-manifold vertex: two cubes sharing a corner") {
    auto two = points;
    for (const Point3& p : cube_points(1, 2)) two.push_back(p);
    auto both = faces;
    for (auto f : cube_faces(8)) {
      for (long long& v : f) v = v == 8 ? 6 : v;  // weld the shared corner
      both.push_back(f);
    }
    check_rejected(off_text(two, both), "non-manifold vertex 6 (its faces form 2 fans");
  }
  SECTION("inconsistent orientation") {
    std::swap(faces[2][0], faces[2][1]);
    check_rejected(off_text(points, faces), "inconsistent orientation at face 3");
  }
  SECTION("duplicate faces back to back") {
    check_rejected(off_text({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}}), "duplicate faces 0 and 1");
  }
  SECTION("unused vertex") {
    check_rejected(off_text(with_point({5, 5, 5}), faces), ":11: error: unused vertex 8");
  }
  SECTION("duplicated vertices: an unwelded soup, and an unwelded touching corner") {
    std::vector<Point3> soup;
    Faces soup_faces;
    for (const auto& f : faces) {
      soup_faces.push_back({});
      for (long long v : f) {
        soup_faces.back().push_back(static_cast<long long>(soup.size()));
        soup.push_back(points[v]);
      }
    }
    check_rejected(off_text(soup, soup_faces), "open boundary (36 boundary edges) at face 0 (vertices 0, 1) due to duplicated vertices");
    auto two = points;
    for (const Point3& p : cube_points(1, 2)) two.push_back(p);
    for (const auto& f : cube_faces(8)) faces.push_back(f);
    check_rejected(off_text(two, faces), "duplicated vertices 6 and 8 (identical coordinates (1, 1, 1))");
  }
  SECTION("self-intersection, exact: overlapping and touching cubes") {
    auto two = points;
    for (const Point3& p : cube_points(0.5, 1.5)) two.push_back(p);
    for (const auto& f : cube_faces(8)) faces.push_back(f);
    check_rejected(off_text(two, faces), "self-intersection between faces");
    two.resize(8);
    for (const Point3& p : cube_points(0, 1, {1, 0.25, 0.5})) two.push_back(p);
    check_rejected(off_text(two, faces), "self-intersection between faces");
  }
  SECTION("inward orientation") {
    for (auto& f : faces) std::swap(f[1], f[2]);
    check_rejected(off_text(points, faces),
                   "inward orientation at face 0: its shell (12 of 12 faces, 1 shell in all)");
  }
}

TEST_CASE("several shells, orientation and --orient", "[io][validate]") {
  const auto outer = cube_points(0, 3);
  const auto inner = cube_points(1, 2);
  auto points = outer;
  points.insert(points.end(), inner.begin(), inner.end());
  Faces faces = cube_faces();
  for (auto f : cube_faces(8)) {
    std::swap(f[1], f[2]);  // the cavity's shell faces into the cavity
    faces.push_back(f);
  }
  SECTION("a solid with a cavity is valid") { CHECK(read_bytes(off_text(points, faces), "off").triangles.size() == 24); }
  SECTION("two disjoint solids are valid") {
    auto apart = outer;
    for (const Point3& p : cube_points(4, 5)) apart.push_back(p);
    Faces both = cube_faces();
    for (const auto& f : cube_faces(8)) both.push_back(f);
    CHECK(read_bytes(off_text(apart, both), "off").triangles.size() == 24);
  }
  SECTION("a cavity facing outward is rejected, and reoriented with orient") {
    Faces wrong = cube_faces();
    for (const auto& f : cube_faces(8)) wrong.push_back(f);
    CHECK_THROWS_WITH(read_bytes(off_text(points, wrong), "off"), Contains("inward orientation") && Contains("--orient"));
    // Named by its first face and line (OFF, counts, 16 vertices: face 12 on line 31).
    check_rejected(off_text(points, wrong),
                   ":31: error: inward orientation at face 12: its shell (12 of 24 faces, 2 "
                   "shells in all) faces the wrong way");
    const SurfaceMesh s = read_bytes(off_text(points, wrong), "off", true);
    for (std::size_t f = 0; f < faces.size(); ++f)
      CHECK(s.triangles[f] == Triangle{int(faces[f][0]), int(faces[f][1]), int(faces[f][2])});
    CHECK(s.points == points);
  }
  SECTION("two cavities facing outward are named together") {
    auto three = outer;  // cavities [0.5, 1] and [2, 2.5] in the cube [0, 3]
    for (const Point3& p : cube_points(0.5, 1)) three.push_back(p);
    for (const Point3& p : cube_points(2, 2.5)) three.push_back(p);
    Faces wrong = cube_faces();
    for (const auto& f : cube_faces(8)) wrong.push_back(f);
    for (const auto& f : cube_faces(16)) wrong.push_back(f);
    check_rejected(off_text(three, wrong),
                   "inward orientation at face 12: 2 shells (24 of 36 faces, 3 shells in all) "
                   "face the wrong way, their normals into the volume");
  }
  SECTION("an inward cube is reversed triangle by triangle with orient") {
    Faces inward = cube_faces();
    for (auto& f : inward) std::swap(f[1], f[2]);
    const SurfaceMesh s = read_bytes(off_text(outer, inward), "off", true);
    CHECK(s.triangles == kCubeTriangles);
  }
  SECTION("inconsistent triangles are made consistent, then outward, with orient") {
    // As a CAD exporter writes each patch its own way: here the outer cube's
    // triangles 0, 5 and 6 and all but the first of the cavity's are reversed.
    Faces mixed = faces;
    for (std::size_t f : {0, 5, 6, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23})
      std::swap(mixed[f][1], mixed[f][2]);
    check_rejected(off_text(points, mixed), "inconsistent orientation at face");
    CHECK_THROWS_WITH(read_bytes(off_text(points, mixed), "off"), Contains("use --orient"));
    const SurfaceMesh s = read_bytes(off_text(points, mixed), "off", true);
    for (std::size_t f = 0; f < faces.size(); ++f)
      CHECK(s.triangles[f] == Triangle{int(faces[f][0]), int(faces[f][1]), int(faces[f][2])});
    CHECK(s.points == points);
  }
}

TEST_CASE("a non-orientable surface is rejected, with orient too", "[io][validate]") {
  // The projective plane's 6-vertex triangulation: closed, edge- and
  // vertex-manifold, and no choice of orientations is consistent.
  const std::vector<Point3> points = {{0, 0, 1}, {1, 0, 0}, {0.3, 0.95, 0},
                                      {-0.8, 0.6, 0}, {-0.8, -0.6, 0}, {0.3, -0.95, 0}};
  const Faces faces = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1},
                       {1, 2, 4}, {2, 3, 5}, {3, 4, 1}, {4, 5, 2}, {5, 1, 3}};
  check_rejected(off_text(points, faces), "inconsistent orientation");
  CHECK_THROWS_WITH(read_bytes(off_text(points, faces), "off", true),
                    Contains("non-orientable surface"));
}

TEST_CASE("geometric decisions are exact", "[io][validate]") {
  // A tetrahedron 1e-300 high: no face is collinear, however flat.
  const Faces tet = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  const std::vector<Point3> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1e-300}};
  CHECK(read_bytes(off_text(flat, tet), "off").triangles.size() == 4);
  std::vector<Point3> zero = flat;
  zero[3] = {0.5, 0.5, 0};  // on the hypotenuse: faces 2 is collinear
  CHECK_THROWS_WITH(read_bytes(off_text(zero, tet), "off"), Contains("zero area") && Contains("face 2"));
}

TEST_CASE("validate_surface checks an in-memory surface", "[io][validate]") {
  SurfaceMesh cube{cube_points(kLo, kHi), kCubeTriangles};
  CHECK(tetfront::validate_surface(cube, "memory").triangles == kCubeTriangles);
  cube.triangles.pop_back();
  CHECK_THROWS_WITH(tetfront::validate_surface(cube, "memory"), StartsWith("memory: error: open boundary"));
  for (Triangle& t : cube.triangles) std::swap(t[1], t[2]);
  cube.triangles.push_back({3, 7, 4});
  CHECK_THROWS_WITH(tetfront::validate_surface(cube, "memory"), Contains("inward orientation"));
  const SurfaceMesh fixed = tetfront::validate_surface(cube, "memory", true);
  CHECK(fixed.triangles == kCubeTriangles);
}

// ----- Markers: a surface id per triangle, carried to the mesh's boundary.

namespace {

// The cube's triangles in kCubeTriangles order lie on z = lo (0-1), z = hi
// (2-3), y = lo (4-5), x = hi (6-7), y = hi (8-9) and x = lo (10-11).
std::string cube_obj_with_groups(const std::vector<std::string>& group_of_side) {
  std::string s;
  for (const Point3& p : cube_points(0, 1))
    s += "v " + number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + "\n";
  for (std::size_t f = 0; f < kCubeTriangles.size(); ++f) {
    if (f % 2 == 0 && !group_of_side[f / 2].empty()) s += group_of_side[f / 2] + "\n";
    const Triangle& t = kCubeTriangles[f];
    s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
         std::to_string(t[2] + 1) + "\n";
  }
  return s;
}

std::string seed_path(const std::string& name) {
  return std::string(TETFRONT_DATA_DIR) + "/../tests/fuzz/seeds/surface_msh/" + name;
}

// The coordinate axis (0-2) and value on which all of t's vertices lie, as
// a marker's Gmsh box face should; {-1, 0} when none.
std::pair<int, double> common_plane(const SurfaceMesh& s, const Triangle& t) {
  for (int axis = 0; axis < 3; ++axis) {
    const double x = s.points[t[0]][axis];
    if (s.points[t[1]][axis] == x && s.points[t[2]][axis] == x) return {axis, x};
  }
  return {-1, 0.0};
}

}  // namespace

// TetGen's node list: "count 3 0 1", then "number x y z marker" from `first`.
std::string tetgen_nodes(const std::vector<Point3>& points, int first) {
  std::ostringstream o;
  o.precision(17);
  o << points.size() << " 3 0 1  # nodes\n";
  for (std::size_t i = 0; i < points.size(); ++i)
    o << first + int(i) << " " << points[i][0] << " " << points[i][1] << " " << points[i][2] << " 1\n";
  return o.str();
}

// A .poly of the cube, one facet of one triangle per triangle, facet
// marker 1 + i / 2, nodes numbered from 1; then `tail` (holes, regions).
std::string cube_poly(const std::vector<Point3>& points, const std::string& tail) {
  std::ostringstream o;
  o << tetgen_nodes(points, 1) << kCubeTriangles.size() << " 1\n";
  for (std::size_t i = 0; i < kCubeTriangles.size(); ++i) {
    const Triangle& t = kCubeTriangles[i];
    o << "1 0 " << 1 + i / 2 << "\n3 " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  return o.str() + tail;
}

TEST_CASE("TetGen .poly and .smesh: triangular facets, their markers, a .node beside",
          "[io][read][tetgen]") {
  TempDir dir;
  const auto points = cube_points(kLo, kHi);
  std::vector<int> markers;
  for (int i = 0; i < 12; ++i) markers.push_back(1 + i / 2);

  SECTION(".poly with its nodes, numbered from 1, and a hole outside") {
    const SurfaceMesh s = tetfront::read_surface(dir.write("c.poly", cube_poly(points, "1\n1 2 2 2\n0\n")));
    CHECK(s.points == points);  // bit-exact
    CHECK(s.triangles == kCubeTriangles);
    CHECK(s.triangle_markers == markers);
  }
  SECTION(".smesh with its nodes in the .node beside, numbered from 0") {
    std::ostringstream o;
    o << "0 3 0 0\n12 1\n";
    for (std::size_t i = 0; i < 12; ++i)
      o << "3 " << kCubeTriangles[i][0] << " " << kCubeTriangles[i][1] << " " << kCubeTriangles[i][2]
        << " " << markers[i] << "  # facet\n";
    o << "0\n0\n";
    const std::string smesh = dir.write("c.smesh", o.str());
    const std::string node = dir.write("c.node", tetgen_nodes(points, 0));
    const SurfaceMesh s = tetfront::read_surface(smesh);
    CHECK(s.points == points);
    CHECK(s.triangles == kCubeTriangles);
    CHECK(s.triangle_markers == markers);
    // A vertex's defect names the .node and its line.
    std::string nodes = tetgen_nodes(points, 0);
    nodes.replace(nodes.find("\n3 ") + 3, 19, "nan");
    dir.write("c.node", nodes);
    CHECK_THROWS_WITH(tetfront::read_surface(smesh), node + ":5: error: NaN coordinate at vertex 3");
    fs::remove(node);
    CHECK_THROWS_WITH(tetfront::read_surface(smesh),
                      smesh + ":1: error: the nodes are in a .node file: " + node +
                          ": cannot open: No such file or directory");
    CHECK_THROWS_WITH(tetfront::io::parse_soup(o.str(), "smesh", "mem.smesh"),
                      "mem.smesh:1: error: the nodes are in a .node file: read the file itself");
  }
  SECTION("a hole point must lie outside the volume, exactly") {
    const std::string inside = dir.write("in.poly", cube_poly(points, "1\n7 0.2 0.2 0.2\n"));
    CHECK_THROWS_WITH(tetfront::read_surface(inside),
                      inside + ":36: error: hole 7 at (0.20000000000000001, 0.20000000000000001, "
                               "0.20000000000000001) lies inside the volume: tetfront meshes all "
                               "that the surface bounds (a cavity is a closed inner surface)");
    // On a face: x = kLo exactly.
    const std::string on = dir.write("on.poly", cube_poly(points, "1\n1 0.1 0.2 0.2\n"));
    CHECK_THROWS_WITH(tetfront::read_surface(on), Contains("lies on the surface"));
    // Just outside that face, by one ulp.
    std::ostringstream o;
    o.precision(17);
    o << "1\n1 " << std::nextafter(kLo, 0.0) << " 0.2 0.2\n";
    CHECK(tetfront::read_surface(dir.write("off.poly", cube_poly(points, o.str()))).triangles.size() == 12);
  }
  SECTION("an inward surface is named first; oriented, its hole on the surface then") {
    // fuzz_poly's first finding (a false one of its oracle, which expected
    // that an oriented surface always passes): the faces all reversed, hole 0
    // at a corner.
    std::ostringstream o;
    o << tetgen_nodes(points, 0) << "12 0\n";
    for (const Triangle& t : kCubeTriangles) o << "1\n3 " << t[0] << " " << t[2] << " " << t[1] << "\n";
    o << "1\n0 0.1 0.1 0.1\n";
    const std::string inward = dir.write("inward.poly", o.str());
    CHECK_THROWS_WITH(tetfront::read_surface(inward), Contains("error: inward orientation"));
    CHECK_THROWS_WITH(tetfront::read_surface(inward, true),
                      inward + ":36: error: hole 0 at (0.10000000000000001, 0.10000000000000001, "
                               "0.10000000000000001) lies on the surface: tetfront meshes all that "
                               "the surface bounds (a cavity is a closed inner surface)");
  }
  SECTION("a hole in a cavity, the facets' orientation repaired by --orient") {
    std::vector<Point3> both = points;
    for (const Point3& p : cube_points(0.2, 0.3)) both.push_back(p);
    std::ostringstream o;
    o << tetgen_nodes(both, 0) << "24 0\n";
    for (int shell = 0; shell < 2; ++shell)
      for (const Triangle& t : kCubeTriangles)  // both shells facing out: the inner one is wrong
        o << "1\n3 " << t[0] + 8 * shell << " " << t[1] + 8 * shell << " " << t[2] + 8 * shell << "\n";
    const std::string cavity = o.str();
    const std::string in_cavity = dir.write("cav.poly", cavity + "1\n1 0.25 0.25 0.25\n");
    CHECK_THROWS_WITH(tetfront::read_surface(in_cavity), Contains("inward orientation"));
    CHECK(tetfront::read_surface(in_cavity, true).triangles.size() == 24);
    const std::string in_solid = dir.write("sol.poly", cavity + "1\n1 0.15 0.15 0.15\n");
    CHECK_THROWS_WITH(tetfront::read_surface(in_solid, true), Contains("hole 1 at (0.14999999999999999"));
  }
  SECTION("a region list: each point inside the volume, one label per solid") {
    // The cube is [0.1, 1/3]^3; its centre is about 0.2167.
    const tetfront::io::Soup soup = tetfront::io::parse_soup(cube_poly(points, "0\n2\n3 0.2 0.2 0.2 7 0.001\n4 0.21 0.2 0.2 7.0\n"),
                                         "poly", "r.poly");
    REQUIRE(soup.regions.size() == 2);
    CHECK(soup.regions[0].point == Point3{0.2, 0.2, 0.2});
    CHECK(soup.regions[0].number == 3);
    CHECK(soup.regions[0].label == 7);
    CHECK(soup.regions[0].line == 37);
    CHECK(soup.regions[1].label == 7);
    const SurfaceMesh s = tetfront::read_surface(
        dir.write("r.poly", cube_poly(points, "0\n1\n3 0.2 0.2 0.2 -4\n")));
    REQUIRE(s.region_seeds.size() == 1);
    CHECK(s.region_seeds[0].point == Point3{0.2, 0.2, 0.2});
    CHECK(s.region_seeds[0].label == -4);
    CHECK_THROWS_WITH(tetfront::read_surface(dir.write("out.poly", cube_poly(points, "0\n1\n3 0.5 0.2 0.2 1\n"))),
                      Contains("out.poly:37: error: region 3 at (0.5, 0.20000000000000001, "
                               "0.20000000000000001) lies outside the volume: a region point "
                               "names the solid it lies in"));
    CHECK_THROWS_WITH(tetfront::read_surface(dir.write("on.poly", cube_poly(points, "0\n1\n3 0.1 0.2 0.2 1\n"))),
                      Contains("lies on the surface"));
    CHECK_THROWS_WITH(
        tetfront::read_surface(dir.write("two.poly", cube_poly(points, "0\n2\n3 0.2 0.2 0.2 7\n4 0.21 0.2 0.2 8\n"))),
        Contains("two.poly:38: error: region 4 (attribute 8) lies in the solid of region 3 (line "
                 "37, attribute 7): a solid has one label"));
    // In memory: the seeds checked alike, numbered by index.
    SurfaceMesh seeded = s;
    seeded.region_seeds.push_back({{0.5, 0.2, 0.2}, 1});
    CHECK_THROWS_WITH(tetfront::validate_surface(seeded, "mem"),
                      "mem: error: region 1 at (0.5, 0.20000000000000001, 0.20000000000000001) "
                      "lies outside the volume: a region point names the solid it lies in");
    seeded.region_seeds.pop_back();
    CHECK(tetfront::validate_surface(seeded, "mem").region_seeds.size() == 1);
  }
  SECTION("what a surface cannot hold is refused, naming the line") {
    const std::string nodes = "4 3\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n";
    auto error = [&](const std::string& text) {
      try {
        tetfront::io::parse_soup(text, "poly", "e.poly");
      } catch (const InputError& e) {
        return std::string(e.what());
      }
      return std::string();
    };
    CHECK(error(nodes + "1 0\n1 1\n3 1 2 3\n1 0.5 0.5 0\n") ==
          "e.poly:7: error: facet 0 has 1 facet holes: only facets of triangles are supported");
    CHECK(error(nodes + "1 0\n2\n3 1 2 3\n2 1 4\n") ==
          "e.poly:9: error: facet 0 has a polygon of 2 corners: embedded segments and points are "
          "not supported");
    CHECK(error(nodes + "1 0\n1\n3 1 2 3\n0\n1\n1 0.5 0.5 0.5\n") ==
          "e.poly:11: error: a region line is 'number x y z attribute [max volume]'");
    CHECK(error(nodes + "1 0\n1\n3 1 2 3\n0\n1\n1 0.5 0.5 0.5 2.5 0.1\n") ==
          "e.poly:11: error: region 1 has the attribute '2.5': tetfront's region labels are "
          "integers");
    CHECK(error(nodes + "1 0\n1\n3 1 2 3\n0\n2\n1 0.5 0.5 0.5 2\n") ==
          "e.poly:11: error: unexpected end of file (truncated): expected region 1 of 2");
    CHECK(error("2 3\n0 0 0 0\n5 1 0 0\n") == "e.poly:3: error: node number 5, expected 1");
    CHECK(error("2 3\n2 0 0 0\n3 1 0 0\n") ==
          "e.poly:2: error: the first node is numbered 2 (TetGen numbers from 0 or 1)");
    CHECK(error(nodes + "2 0\n1\n3 1 2 3\n") ==
          "e.poly:8: error: unexpected end of file (truncated): expected facet 1 of 2");
    CHECK(error(nodes + "1 0\n1\n3 1 2 3\n0\n0\n9\n") == "e.poly:11: error: data after the region list");
    // A polygon of four corners is read, and refused as any quad is (or split, see
    // tests/io/triangulate_polygons_test.cpp).
    CHECK_THROWS_WITH(tetfront::io::validate_soup(
                          tetfront::io::parse_soup(nodes + "1 0\n1\n4 1 2 3 4\n", "poly", "q.poly"),
                          "q.poly", false),
                      "q.poly:8: error: non-triangular face (4 vertices) at face 0: only "
                      "triangles are supported (tetfront mesh --triangulate splits polygons)");
  }
}

TEST_CASE("OBJ groups and STL solids number the triangles' markers", "[io][markers]") {
  TempDir dir;
  SECTION("one group, or none: no markers") {
    const std::string none = cube_obj_with_groups({"", "", "", "", "", ""});
    const std::string one = cube_obj_with_groups({"g all", "", "", "", "", ""});
    CHECK(tetfront::read_surface(dir.write("none.obj", none)).triangle_markers.empty());
    CHECK(tetfront::read_surface(dir.write("one.obj", one)).triangle_markers.empty());
  }
  SECTION("groups numbered in the order of their first faces; `o` counts as a group") {
    // Faces before any group are OBJ's default group; a group named again
    // keeps its number; a group without faces takes none.
    const std::string text =
        cube_obj_with_groups({"", "g top", "g empty\ng side", "o lid", "g top", "g side"});
    const SurfaceMesh s = tetfront::read_surface(dir.write("g.obj", text));
    CHECK(s.triangle_markers == std::vector<int>{1, 1, 2, 2, 3, 3, 4, 4, 2, 2, 3, 3});
  }
  SECTION("STL: the solids 1, 2, ... in file order; one solid gives none") {
    const auto points = cube_points(0, 1);
    const std::string whole = ascii_stl(points, cube_faces());
    CHECK(tetfront::read_surface(dir.write("one.stl", whole)).triangle_markers.empty());
    const Faces faces = cube_faces();
    const std::string first = ascii_stl(points, Faces(faces.begin(), faces.begin() + 4));
    const std::string second = ascii_stl(points, Faces(faces.begin() + 4, faces.end()));
    const SurfaceMesh s = tetfront::read_surface(dir.write("two.stl", first + second));
    CHECK(s.triangle_markers == std::vector<int>{1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2});
  }
  SECTION("OFF has none") {
    CHECK(tetfront::read_surface(dir.write("c.off", off_text(cube_points(0, 1), cube_faces())))
              .triangle_markers.empty());
  }
}

TEST_CASE("Medit references and Gmsh tags are the markers of a mesh file's triangles",
          "[io][markers]") {
  TempDir dir;
  SECTION("Medit: each triangle's reference") {
    tetfront::TetMesh m;
    m.points = cube_points(0, 1);
    m.boundary = kCubeTriangles;
    m.boundary_markers = {5, 5, 0, 0, -3, -3, 8, 8, 5, 5, 2, 2};
    const std::string path = dir.write("c.mesh", "");
    tetfront::io::write_medit(m, path);
    const SurfaceMesh s = tetfront::read_surface(path);
    CHECK(s.triangles == kCubeTriangles);
    CHECK(s.triangle_markers == m.boundary_markers);
  }
  SECTION("Gmsh 2.2 and 4.1, ASCII and binary: the physical groups") {
    // Gmsh's box: surfaces 1-2 (x = 0, x = 1) in group 7, 3-6 in group 9.
    for (const char* name : {"box_physicals_22.msh", "box_physicals_22_binary.msh",
                             "box_physicals_41.msh", "box_physicals_41_binary.msh"}) {
      CAPTURE(name);
      const SurfaceMesh s = tetfront::read_surface(seed_path(name));
      REQUIRE(s.triangle_markers.size() == s.triangles.size());
      int sevens = 0, nines = 0;
      for (std::size_t i = 0; i < s.triangles.size(); ++i) {
        const auto [axis, at] = common_plane(s, s.triangles[i]);
        CAPTURE(i, axis, at);
        if (s.triangle_markers[i] == 7) {
          ++sevens;
          CHECK(axis == 0);
        } else {
          ++nines;
          CHECK(s.triangle_markers[i] == 9);
          CHECK((axis == 1 || axis == 2));
        }
      }
      CHECK(sevens == 28);
      CHECK(nines == 56);
    }
  }
  SECTION("Gmsh 4.1 without groups: the surface entity tags") {
    const SurfaceMesh s = tetfront::read_surface(seed_path("box_entities_41_binary.msh"));
    REQUIRE(s.triangle_markers.size() == s.triangles.size());
    // OpenCASCADE's box: x = 0, x = 1, y = 0, y = 1, z = 0, z = 1.
    for (std::size_t i = 0; i < s.triangles.size(); ++i) {
      const auto [axis, at] = common_plane(s, s.triangles[i]);
      CAPTURE(i, s.triangle_markers[i]);
      CHECK(axis == (s.triangle_markers[i] - 1) / 2);
      CHECK(at == (s.triangle_markers[i] - 1) % 2);
    }
  }
  SECTION("Gmsh 2.2 ASCII: the physical tag, else the elementary one") {
    const std::string text =
        "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
        "$EndNodes\n$Elements\n4\n1 2 2 4 11 1 3 2\n2 2 2 0 12 1 2 4\n3 2 0 2 3 4\n"
        "4 2 3 6 13 99 1 4 3\n$EndElements\n";
    const SurfaceMesh s = tetfront::read_surface(dir.write("tags.msh", text));
    CHECK(s.triangle_markers == std::vector<int>{4, 12, 1, 6});
  }
}

TEST_CASE("a marker list of the wrong length is refused", "[io][markers][errors]") {
  SurfaceMesh s;
  s.points = cube_points(0, 1);
  s.triangles = kCubeTriangles;
  s.triangle_markers = {1, 2};
  CHECK_THROWS_WITH(tetfront::validate_surface(s, "s"),
                    StartsWith("s: error: 2 triangle markers for 12 triangles"));
  s.triangle_markers.assign(12, 3);
  CHECK(tetfront::validate_surface(s, "s").triangle_markers == s.triangle_markers);
}
