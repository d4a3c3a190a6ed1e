// Abaqus's numbering of a C3D4 (or C3D10) tet's faces, shared by the .inp
// writer and reader: face S1 is opposite node 4, S2 node 3, S3 node 1 and
// S4 node 2.
#pragma once

namespace tetfront::io {

// The face number (1-4) opposite corner k (0-based) ...
inline constexpr int kAbaqusFaceOpposite[4] = {3, 4, 2, 1};
// ... and the corner (0-based) opposite face S1-S4 (index 0-3).
inline constexpr int kAbaqusCornerOpposite[4] = {3, 2, 0, 1};

}  // namespace tetfront::io
