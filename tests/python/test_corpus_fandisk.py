"""The shared corpus' fandisk, from numpy arrays, checked (by numpy and by
tetfront.check) and round-tripped through meshio. Skips when ../shared is absent."""
import meshio
import numpy as np
import pytest

import tetfront
from conftest import check_mesh_of, read_off

pytestmark = pytest.mark.corpus


def test_fandisk_from_numpy_arrays(shared_data_dir, tmp_path):
    surface = read_off(shared_data_dir / "surfaces" / "fandisk.off")
    points, tets, report = tetfront.mesh(*surface)
    assert report["converged"] and report["certified"]
    check_mesh_of(*surface, points, tets)
    checked = tetfront.check(points, tets, surface=surface)
    assert checked["valid"], checked
    path = tmp_path / "fandisk.vtu"
    meshio.write(path, meshio.Mesh(points, [("tetra", tets)]))
    back = meshio.read(path)
    assert np.array_equal(back.points, points)
    assert np.array_equal(back.cells_dict["tetra"], tets)
