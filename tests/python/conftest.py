"""Shared helpers of the Python tests. ctest sets PYTHONPATH to the build
tree's python/ directory and TETFRONT_DATA_DIR, TETFRONT_SHARED_DIR and
TETFRONT_CLI (tests/python/CMakeLists.txt)."""
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest


def _env_path(name):
    value = os.environ.get(name)
    if not value:
        raise RuntimeError(f"{name} is not set; run these tests through ctest")
    return Path(value)


@pytest.fixture(scope="session")
def data_dir():
    return _env_path("TETFRONT_DATA_DIR")


@pytest.fixture(scope="session")
def shared_data_dir():
    path = _env_path("TETFRONT_SHARED_DIR") / "data"
    if not path.is_dir():
        pytest.skip(f"{path} is absent: the shared corpus is not beside this clone")
    return path


@pytest.fixture(scope="session")
def cli():
    """Runs the tetfront CLI; returns the CompletedProcess (text mode)."""
    executable = str(_env_path("TETFRONT_CLI"))

    def run(*args):
        return subprocess.run([executable, *map(str, args)], capture_output=True, text=True)

    return run


def read_off(path):
    """An ASCII OFF triangle surface as (float64 (N, 3), int64 (M, 3)) arrays."""
    words = []
    for line in Path(path).read_text().splitlines():
        words += line.split("#", 1)[0].split()
    assert words[0] == "OFF", f"{path}: not an OFF file"
    n_points, n_faces = int(words[1]), int(words[2])
    at = 4
    points = np.array(words[at:at + 3 * n_points], dtype=np.float64).reshape(n_points, 3)
    at += 3 * n_points
    faces = []
    for _ in range(n_faces):
        assert words[at] == "3", f"{path}: a face that is not a triangle"
        faces.append([int(w) for w in words[at + 1:at + 4]])
        at += 4
    return points, np.array(faces, dtype=np.int64)


def signed_volumes(points, tets):
    """The signed volume of every tet (positive when positively oriented)."""
    a, b, c, d = (points[tets[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6.0


def enclosed_volume(points, triangles):
    """The volume a closed outward surface bounds (divergence theorem)."""
    a, b, c = (points[triangles[:, k]] for k in range(3))
    return np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0


def boundary_faces(tets):
    """The tet faces used once, as sorted vertex triples (a set)."""
    faces = np.sort(tets[:, [[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]]].reshape(-1, 3), axis=1)
    unique, counts = np.unique(faces, axis=0, return_counts=True)
    assert counts.max() <= 2, "a face shared by more than two tets"
    return {tuple(f) for f in unique[counts == 1]}


def check_mesh_of(surface_points, surface_triangles, points, tets):
    """What tetfront promises of a mesh of a surface, checked independently in
    numpy: the input points first and bit-exact, every tet positively
    oriented, each face shared by at most two tets, the boundary faces
    exactly the input triangles, and the tets' volume the enclosed volume."""
    n = len(surface_points)
    assert points.dtype == np.float64 and points.shape[1] == 3
    assert tets.shape[1] == 4 and tets.min() >= 0 and tets.max() < len(points)
    assert np.array_equal(points[:n].view(np.uint64), surface_points.view(np.uint64))
    volumes = signed_volumes(points, tets)
    assert (volumes > 0).all(), f"{(volumes <= 0).sum()} tets not positively oriented"
    assert boundary_faces(tets) == {tuple(t) for t in np.sort(surface_triangles, axis=1)}
    expected = enclosed_volume(surface_points, surface_triangles)
    assert volumes.sum() == pytest.approx(expected, rel=1e-9)


def cli_json(completed):
    assert completed.returncode == 0, completed.stderr
    return json.loads(completed.stdout)
