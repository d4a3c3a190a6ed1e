// The 2-3 flip: two tets sharing an interior face (p, q, r) with apexes d
// and e become three tets around the new edge (d, e).
#pragma once
#include <optional>

#include "optimize/tet_complex.h"

namespace tetfront::optimize {

// Flips the face of tet t opposite its vertex `corner` (0..3) when that face
// is interior, the three new tets are positively oriented (exact), and
// either their worst objective beats the two old tets', or, keeping it above
// min(old worst, kComfortableObjective), the flip raises the mean η of a mesh
// whose mean is `mean_eta`. Returns true when flipped.
bool flip_face_2_3(TetComplex& mesh, int t, int corner, double mean_eta);

// The same test, the mesh left as it is: the flip when it would be made.
std::optional<Replacement> plan_face_flip_2_3(const TetComplex& mesh, int t, int corner,
                                              double mean_eta);

}  // namespace tetfront::optimize
