"""Malformed arrays raise ValueError, invalid surfaces InputError with the
CLI's message, bad options TypeError or ValueError; none crashes."""
import numpy as np
import pytest

import tetfront
from conftest import read_off


@pytest.fixture(scope="module")
def cube(data_dir):
    return read_off(data_dir / "cube_h5.off")


def with_value(array, index, value):
    changed = array.copy()
    changed[index] = value
    return changed


BAD_POINTS = {
    "two columns": (lambda p: p[:, :2], "shape (N, 3), got shape (218, 2)"),
    "one dimension": (lambda p: p.ravel(), "got shape (654,)"),
    "three dimensions": (lambda p: p.reshape(218, 3, 1), "got shape (218, 3, 1)"),
    "integers": (lambda p: p.astype(np.int64), "dtype int64"),
    "complex": (lambda p: p.astype(complex), "dtype complex128"),
    "strings": (lambda p: p.astype(str), "expected a float array"),
    "NaN": (lambda p: with_value(p, (6, 1), np.nan), "points: error: NaN coordinate at vertex 6"),
    "inf": (lambda p: with_value(p, (7, 0), -np.inf), "infinite coordinate (inf) at vertex 7"),
}

BAD_TRIANGLES = {
    "four columns": (lambda t: np.hstack([t, t[:, :1]]), "shape (N, 3), got shape (432, 4)"),
    "floats": (lambda t: t.astype(np.float64), "expected an integer array"),
    "bools": (lambda t: t > 3, "dtype bool"),
    "out of range": (lambda t: with_value(t, (5, 2), 218),
                     "triangles: error: vertex index 218 out of range [0, 218) at face 5"),
    "negative": (lambda t: with_value(t, (3, 0), -1), "negative vertex index -1 at face 3"),
    "beyond int32": (lambda t: with_value(t, (0, 0), 2**40), "vertex index 1099511627776 out of range"),
}


@pytest.mark.parametrize("case", BAD_POINTS)
def test_bad_points_raise_value_error(cube, case):
    change, message = BAD_POINTS[case]
    with pytest.raises(ValueError, match=_literal(message)):
        tetfront.mesh(change(cube[0]), cube[1])


@pytest.mark.parametrize("case", BAD_TRIANGLES)
def test_bad_triangles_raise_value_error(cube, case):
    change, message = BAD_TRIANGLES[case]
    with pytest.raises(ValueError, match=_literal(message)):
        tetfront.mesh(cube[0], change(cube[1]))


def test_ragged_and_odd_objects_raise_value_error(cube):
    with pytest.raises(ValueError):
        tetfront.mesh([[0.0, 0.0, 0.0], [1.0, 0.0]], cube[1])
    with pytest.raises(ValueError):
        tetfront.mesh("not an array", cube[1])
    with pytest.raises(ValueError):
        tetfront.mesh(cube[0], None)


def test_non_contiguous_arrays_are_accepted(cube):
    points = np.asfortranarray(cube[0])
    triangles = np.ascontiguousarray(cube[1][:, ::-1])[:, ::-1]  # a reversed view
    assert not triangles.flags.c_contiguous
    _, tets, report = tetfront.mesh(points, triangles.astype(np.int32), certify=False)
    assert report["converged"] and len(tets) > 0


def test_quality_rejects_bad_tets(cube):
    points = cube[0]
    tets = np.array([[0, 1, 2, 3]])
    with pytest.raises(ValueError, match=_literal("tets: error: vertex index 218 out of range [0, 218) at tet 1")):
        tetfront.quality(points, np.vstack([tets, [[0, 1, 2, 218]]]))
    with pytest.raises(ValueError, match="shape \\(N, 4\\)"):
        tetfront.quality(points, cube[1])


@pytest.mark.parametrize("defect, expected", [
    ("open", "open boundary"),
    ("inward", "inward orientation"),
    ("degenerate", "degenerate triangle (repeated vertex"),
])
def test_invalid_surface_gives_the_cli_message(cube, cli, tmp_path, defect, expected):
    points, triangles = cube
    if defect == "open":
        triangles = triangles[1:]
    elif defect == "inward":
        triangles = triangles[:, ::-1]
    else:
        triangles = with_value(triangles, (4, 1), triangles[4, 0])
    with pytest.raises(tetfront.InputError) as caught:
        tetfront.mesh(points, triangles)
    assert isinstance(caught.value, ValueError)
    assert expected in str(caught.value)
    # The CLI's message for the same surface as a file: the same text after
    # "error: " (the CLI's location also names the file line).
    off = tmp_path / f"{defect}.off"
    lines = ["OFF", f"{len(points)} {len(triangles)} 0"]
    lines += [" ".join(repr(float(x)) for x in p) for p in points]
    lines += ["3 " + " ".join(str(int(i)) for i in t) for t in triangles]
    off.write_text("\n".join(lines) + "\n")
    run = cli("mesh", off, "-o", tmp_path / "x.mesh")
    assert run.returncode == 3
    assert str(caught.value).split("error: ", 1)[1] == run.stderr.strip().split("error: ", 1)[1]
    with pytest.raises(tetfront.InputError) as from_file:
        tetfront.mesh_file(str(off))
    assert str(from_file.value) == run.stderr.strip().removeprefix("tetfront: ")


def test_bad_options(cube):
    with pytest.raises(TypeError, match="unexpected keyword argument 'sizes'"):
        tetfront.mesh(*cube, sizes=0.1)
    with pytest.raises(TypeError, match="orient must be a bool"):
        tetfront.mesh(*cube, orient=1)
    with pytest.raises(TypeError, match="restart_deltas must be a sequence of 6 numbers"):
        tetfront.mesh(*cube, restart_deltas=[0.1])
    for size in (0, -1.0, float("nan"), float("inf"), "big", True):
        with pytest.raises(ValueError, match="size needs a positive number"):
            tetfront.mesh(*cube, size=size)
    _, _, report = tetfront.mesh(*cube, size=np.float64(0.4), certify=False)
    assert report["size"] == 0.4
    with pytest.raises(ValueError, match="max_restarts must be in"):
        tetfront.mesh(*cube, max_restarts=-1)
    with pytest.raises(ValueError, match="size_mode must be 'automatic', 'uniform' or 'graded', not 'fine'"):
        tetfront.mesh(*cube, size_mode="fine")
    with pytest.raises(ValueError, match="gradation must be >= 1"):
        tetfront.mesh(*cube, gradation=0.5)
    for gain in (-0.1, 1.5):  # the CLI's --optimize-min-gain range
        with pytest.raises(ValueError, match=_literal("optimize_min_gain must be in [0, 1]")):
            tetfront.mesh(*cube, optimize_min_gain=gain)
    _, _, graded = tetfront.mesh(*cube, size_mode="graded", gradation=1.2, certify=False)
    assert graded["size_field"]["mode"] == "graded"
    assert graded["size_field"]["gradation"] == 1.2


def _literal(text):
    import re
    return re.escape(text)
