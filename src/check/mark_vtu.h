// The --mark file of tetfront check: a VTK .vtu for ParaView.
#pragma once
#include <string>

#include "tetfront/check.h"
#include "tetfront/mesh.h"

namespace tetfront::check {

// Writes every tet of `mesh` whose indices are in range, then the faces of
// report.marked_faces as triangles, with cell data "defect" (1 for the tets
// and faces named by a defect, else 0) and "cell_kind" (0 tet, 1 face).
// Non-finite coordinates are written as 0 (VTK cannot read them). The file
// appears complete or not at all; throws std::runtime_error on failure.
void write_mark_vtu(const TetMesh& mesh, const CheckReport& report, const std::string& path);

}  // namespace tetfront::check
