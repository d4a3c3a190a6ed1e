// The mesh command's report: the paper's Table 1 plus what the run did, as
// text and as the --report JSON.
#pragma once
#include <string>

#include "quality/quality_report.h"
#include "tetfront/mesh.h"
#include "tetfront/result.h"

namespace tetfront::cli {

std::string format_mesh_report(const std::string& input, const SurfaceMesh& surface,
                               const MeshResult& result, const quality::QualityReport& quality);

// Where a run that did not converge got stuck, for its one-line messages:
// "C components; the largest, N faces, in x [a, b] y [c, d] z [e, f]", or
// "1 component, N faces, in ..." (empty when the front is empty).
std::string describe_front_left(const MeshResult& result);

// Keys: converged, certified, status, vertices, tets, stage1_tets,
// stage2_tets, restarts, size, star_fills, retreats, steiner_fills, front_faces_left,
// front_components_left, front_regions [{faces, min, max}],
// seconds {stage1, stage2, certify, total}, and the quality report's keys
// (edge_length, volume, sigma_min, rho, eta, dihedral, ...).
std::string mesh_report_json(const MeshResult& result, const quality::QualityReport& quality);

// The optimize command's report on `input` (as read): its size, what the
// optimisation did, the quality table of the result and the certificate.
std::string format_optimize_report(const std::string& input, const TetMesh& given,
                                   const MeshResult& result,
                                   const quality::QualityReport& quality);

// Keys: certified, status, time_limit_reached, certificate_failures,
// seconds {optimize, certify, total}, the quality report's keys and
// optimization (as in mesh_report_json).
std::string optimize_report_json(const MeshResult& result, const quality::QualityReport& quality);

}  // namespace tetfront::cli
