"""tetfront: two-stage advancing-front tetrahedral meshing on CGAL.

    import numpy as np, tetfront
    points, tets, report = tetfront.mesh(surface_points, surface_triangles, size=0.1)
    points, tets, report = tetfront.mesh_file("data/cube_h12.off")
    points, triangles, markers = tetfront.read_surface("part.msh")
                                            # markers: each triangle's group
    points, tets, report = tetfront.optimize(other_points, other_tets)
                                            # another mesher's mesh, its boundary kept
    points, tets, regions, report = tetfront.mesh_file("parts.off", return_regions=True)
                                            # regions: each tet's solid, 1, 2, ...
    tetfront.quality(points, tets)          # dict, as `tetfront quality --json`
    tetfront.check(points, tets, surface=(surface_points, surface_triangles))
                                            # dict, as `tetfront check --json`
    svg = tetfront.plot_quality(points, tets)
    svg = tetfront.plot_slice(points, tets, "z=0.5", measure="eta")

Errors: ValueError for malformed arrays; InputError (a ValueError) for an
invalid surface or file, with the CLI's message; ConvergenceError and
CertificateError (RuntimeErrors) carry the report as `.report`.
"""
from ._tetfront import (
    CertificateError,
    ConvergenceError,
    InputError,
    check,
    mesh,
    mesh_file,
    optimize,
    plot_quality,
    plot_slice,
    quality,
    read_surface,
)

__all__ = [
    "CertificateError",
    "ConvergenceError",
    "InputError",
    "check",
    "mesh",
    "mesh_file",
    "optimize",
    "plot_quality",
    "plot_slice",
    "quality",
    "read_surface",
]
