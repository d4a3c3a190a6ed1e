// What the surface validation must say of each file of ../shared/data/bad and
// ../shared/data/dirty: words its error message must contain, by file stem.
#pragma once
#include <map>
#include <string>

namespace tetfront_test {

inline const std::map<std::string, std::string> kExpectedDefect = {
    {"binary_garbage", "binary"},
    {"degenerate_repeated_index", "degenerate triangle (repeated vertex"},
    {"degenerate_zero_area_triangle", "degenerate triangle (zero area"},
    {"duplicated_vertices_soup", "due to duplicated vertices"},
    {"empty", "empty file"},
    {"header_too_many_faces", "unexpected end of file (truncated)"},
    {"header_too_many_vertices", "header count mismatch"},
    {"inconsistent_orientation", "inconsistent orientation"},
    {"index_negative", "negative vertex index -1 at face 3"},
    {"index_out_of_range", "vertex index 8 out of range [0, 8) at face 5"},
    {"inf_coordinate", "inf"},
    {"inward_cube", "inward orientation"},
    {"missing_header_keyword", "missing OFF header keyword"},
    {"nan_coordinate", "NaN coordinate at vertex 6"},
    {"nonmanifold_edge_three_triangles", "non-manifold edge (3 faces)"},
    {"nonmanifold_edge_two_cubes", "non-manifold edge (4 faces)"},
    {"nonmanifold_vertex_two_cubes", "non-manifold vertex"},
    {"open_cube_missing_face", "open boundary (4 boundary edges)"},
    {"quad_faces_cube", "non-triangular face (4 vertices)"},
    {"self_intersecting_two_cubes", "self-intersection between faces"},
    {"truncated", "unexpected end of file (truncated)"},
    {"two_cubes_touching_face", "self-intersection between faces"},
    {"zero_volume_double_triangle", "duplicate faces"},
    // dirty/ (and the OBJ originals in dirty/orig/)
    {"abc_00000002_nonmanifold", "non-manifold edge"},
    {"casting_inward", "inward orientation"},
    {"cow_nonmanifold_vertex", "non-manifold vertex"},
    {"lion_open", "open boundary (36 boundary edges)"},
    {"pinion_self_intersecting", "self-intersection between faces"},
    {"squirrel_nonmanifold_edges", "non-manifold edge"},
    {"truck_multi_defect", "non-manifold edge"},
    {"wingnut_self_intersecting", "self-intersection between faces"},
};

}  // namespace tetfront_test
