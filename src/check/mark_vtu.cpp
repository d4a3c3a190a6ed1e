#include "check/mark_vtu.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace tetfront::check {
namespace {

void write_body(std::ostream& out, const TetMesh& mesh, const CheckReport& report) {
  const long long n = static_cast<long long>(mesh.points.size());
  std::vector<int> tets;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    if (std::all_of(mesh.tets[t].begin(), mesh.tets[t].end(), [&](int v) { return v >= 0 && v < n; }))
      tets.push_back(static_cast<int>(t));
  const auto& faces = report.marked_faces;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\""
      << tets.size() + faces.size() << "\">\n      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  char number[32];
  for (const Point3& p : mesh.points) {
    for (const double x : p) {
      std::snprintf(number, sizeof number, "%.17g ", std::isfinite(x) ? x : 0.0);
      out << number;
    }
    out << '\n';
  }
  out << "        </DataArray>\n      </Points>\n      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const int t : tets) out << mesh.tets[t][0] << ' ' << mesh.tets[t][1] << ' ' << mesh.tets[t][2] << ' ' << mesh.tets[t][3] << '\n';
  for (const Triangle& f : faces) out << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  long long offset = 0;
  for (std::size_t i = 0; i < tets.size(); ++i) out << (offset += 4) << '\n';
  for (std::size_t i = 0; i < faces.size(); ++i) out << (offset += 3) << '\n';
  out << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < tets.size(); ++i) out << "10\n";  // VTK_TETRA
  for (std::size_t i = 0; i < faces.size(); ++i) out << "5\n";  // VTK_TRIANGLE
  out << "        </DataArray>\n      </Cells>\n      <CellData Scalars=\"defect\">\n"
      << "        <DataArray type=\"UInt8\" Name=\"defect\" format=\"ascii\">\n";
  for (const int t : tets)
    out << (std::binary_search(report.marked_tets.begin(), report.marked_tets.end(), t) ? "1\n" : "0\n");
  for (std::size_t i = 0; i < faces.size(); ++i) out << "1\n";
  out << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"cell_kind\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < tets.size(); ++i) out << "0\n";
  for (std::size_t i = 0; i < faces.size(); ++i) out << "1\n";
  out << "        </DataArray>\n      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace

void write_mark_vtu(const TetMesh& mesh, const CheckReport& report, const std::string& path) {
  const std::string temporary = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(temporary, std::ios::binary);
    if (out) write_body(out, mesh, report);
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw std::runtime_error("cannot write " + path);
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write " + path);
  }
}

}  // namespace tetfront::check
