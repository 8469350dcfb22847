# sdm.load, sdm.save, sdm.Mesh and sdm.primitive: arrays, attributes and the source document kept.
import numpy as np
import pytest

import sdm
from conftest import cli_error, run_cli


def quad_with_uvs():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float32)
    faces = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.uint32)
    uvs = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float32)
    return sdm.Mesh(vertices, faces, {"TEXCOORD_0": uvs, "_HEIGHT": np.arange(4, dtype=np.float32)})


def test_primitive_arrays():
    mesh = sdm.primitive("sphere", level=2)
    assert mesh.vertices.shape == (162, 3) and mesh.vertices.dtype == np.float32
    assert mesh.faces.shape == (320, 3) and mesh.faces.dtype == np.uint32
    assert mesh.attributes["NORMAL"].shape == (162, 3)
    np.testing.assert_allclose(np.linalg.norm(mesh.vertices, axis=1), 1.0, rtol=1e-6)
    box = sdm.primitive("box", size=(1, 2, 3), resolution=4)
    np.testing.assert_allclose(np.ptp(box.vertices, axis=0), [1, 2, 3], rtol=1e-6)
    assert sdm.primitive("sphere:L1").vertices.shape == (42, 3)


def test_primitive_matches_cli(tmp_path):
    run_cli("primitive", "cylinder", "--radius", "0.5", "--segments", "12", "-o", tmp_path / "cli.ply")
    sdm.save(sdm.primitive("cylinder", radius=0.5, segments=12), tmp_path / "py.ply")
    assert (tmp_path / "py.ply").read_bytes() == (tmp_path / "cli.ply").read_bytes()


def test_primitive_refusals():
    with pytest.raises(TypeError, match="'colour'"):
        sdm.primitive("sphere", colour=2)
    with pytest.raises(ValueError) as error:
        sdm.primitive("sphere", level=99)
    assert str(error.value) == cli_error("primitive", "sphere:level=99", "-o", "/tmp/never.off")


def test_gltf_round_trip_keeps_uvs_and_scalars(tmp_path):
    sdm.save(quad_with_uvs(), tmp_path / "quad.gltf")
    loaded = sdm.load(tmp_path / "quad.gltf")
    assert loaded.has_source
    np.testing.assert_array_equal(loaded.attributes["TEXCOORD_0"], quad_with_uvs().attributes["TEXCOORD_0"])
    np.testing.assert_array_equal(loaded.attributes["_HEIGHT"], np.arange(4))
    # Written back from its own document, as `sdm convert` writes it.
    sdm.save(loaded, tmp_path / "again.gltf")
    run_cli("convert", tmp_path / "quad.gltf", tmp_path / "cli.gltf")
    assert (tmp_path / "again.gltf").read_bytes() == (tmp_path / "cli.gltf").read_bytes()
    # New positions go into the document; everything else stays.
    loaded.vertices = loaded.vertices * 2
    sdm.save(loaded, tmp_path / "moved.glb")
    moved = sdm.load(tmp_path / "moved.glb")
    np.testing.assert_array_equal(moved.vertices, quad_with_uvs().vertices * 2)
    np.testing.assert_array_equal(moved.attributes["TEXCOORD_0"], quad_with_uvs().attributes["TEXCOORD_0"])
    # Changed UVs go into the document too, and colours added to it.
    moved.attributes["TEXCOORD_0"] = moved.attributes["TEXCOORD_0"] * 0.5
    moved.attributes["COLOR_0"] = np.tile(np.array([[1.0, 0.5, 0.25, 1.0]], dtype=np.float32), (4, 1))
    sdm.save(moved, tmp_path / "painted.glb")
    painted = sdm.load(tmp_path / "painted.glb")
    np.testing.assert_array_equal(painted.attributes["TEXCOORD_0"], quad_with_uvs().attributes["TEXCOORD_0"] * 0.5)
    np.testing.assert_array_equal(painted.attributes["COLOR_0"], moved.attributes["COLOR_0"])


def test_obj_round_trip(tmp_path):
    sdm.save(quad_with_uvs(), tmp_path / "quad.obj")
    loaded = sdm.load(tmp_path / "quad.obj")
    np.testing.assert_array_equal(loaded.vertices, quad_with_uvs().vertices)
    np.testing.assert_array_equal(loaded.faces, quad_with_uvs().faces)
    np.testing.assert_array_equal(loaded.attributes["TEXCOORD_0"], quad_with_uvs().attributes["TEXCOORD_0"])
    assert loaded.has_source
    sdm.save(loaded, tmp_path / "again.obj")
    run_cli("convert", tmp_path / "quad.obj", tmp_path / "cli.obj")
    assert (tmp_path / "again.obj").read_bytes() == (tmp_path / "cli.obj").read_bytes()


def test_changed_vertex_count_drops_the_source(tmp_path):
    sdm.save(quad_with_uvs(), tmp_path / "quad.gltf")
    loaded = sdm.load(tmp_path / "quad.gltf")
    loaded.vertices = np.vstack([loaded.vertices, [[5, 5, 5]]])
    loaded.attributes = {"TEXCOORD_0": np.vstack([loaded.attributes["TEXCOORD_0"], [[0.5, 0.5]]])}
    assert not loaded.has_source
    sdm.save(loaded, tmp_path / "grown.gltf")
    grown = sdm.load(tmp_path / "grown.gltf")
    assert grown.vertices.shape == (5, 3) and "_HEIGHT" not in grown.attributes


def test_conversions_and_no_copies():
    vertices = np.zeros((3, 3), dtype=np.float32)
    vertices[1, 0] = vertices[2, 1] = 1
    faces = np.array([[0, 1, 2]], dtype=np.uint32)
    mesh = sdm.Mesh(vertices, faces)
    assert np.shares_memory(mesh.vertices, vertices) and np.shares_memory(mesh.faces, faces)
    wide = sdm.Mesh(vertices.astype(np.float64), faces.astype(np.int64))
    assert wide.vertices.dtype == np.float32 and wide.faces.dtype == np.uint32
    np.testing.assert_array_equal(wide.faces, faces)
    lists = sdm.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])
    np.testing.assert_array_equal(lists.vertices, vertices)


@pytest.mark.parametrize(
    "vertices, faces, attributes, message",
    [
        (np.zeros((3, 2)), [[0, 1, 2]], None, r"vertices: shape \(3, 2\) is not \(n, 3\)"),
        ([[0, 0, 0], [1, 0, 0], [0, np.nan, 0]], [[0, 1, 2]], None, "vertices: row 2 is not finite"),
        ([[0, 0, 0], [1, 0, 0], [0, 1e39, 0]], [[0, 1, 2]], None, "vertices: row 2 is not finite"),
        (np.array([["a", "b", "c"]] * 3), [[0, 1, 2]], None, "vertices: dtype <U1 is not a real number type"),
        (np.eye(3), [[0, 1, 3]], None, "faces: face 0 names vertex 3 but there are 3 vertices"),
        (np.eye(3), [[0, -1, 2]], None, "faces: face 0 names vertex -1"),
        (np.eye(3), np.array([[0, 1, 5]], dtype=np.uint32), None, "faces: face 0 names vertex 5"),
        (np.eye(3), [[0.0, 1.0, 2.0]], None, "faces: dtype float64 is not an integer type"),
        (np.eye(3), [[0, 1]], None, r"faces: shape \(1, 2\) is not \(n, 3\)"),
        (np.eye(3), [[0, 1, 2]], {"TEXCOORD_0": np.zeros((2, 2))}, r"attributes\['TEXCOORD_0'\]: 2 rows for 3 vertices"),
        (np.eye(3), [[0, 1, 2]], {"COLOR_1": np.zeros((3, 4))}, "COLOR_0 is missing"),
        (np.eye(3), [[0, 1, 2]], {"NORMAL": np.zeros((3, 2))}, r"attributes\['NORMAL'\]: shape \(3, 2\)"),
    ],
)
@pytest.mark.filterwarnings("ignore:overflow encountered in cast")  # NumPy's, casting 1e39 to float32
def test_bad_arrays_are_refused(vertices, faces, attributes, message):
    with pytest.raises(ValueError, match=message):
        sdm.Mesh(vertices, faces, attributes)


def test_bad_files_give_the_cli_message(tmp_path):
    missing = tmp_path / "missing.off"
    with pytest.raises(ValueError) as error:
        sdm.load(missing)
    assert str(error.value) == cli_error("convert", missing, tmp_path / "out.off")
    broken = tmp_path / "broken.off"
    broken.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    with pytest.raises(ValueError) as error:
        sdm.load(str(broken))
    assert str(error.value) == cli_error("convert", broken, tmp_path / "out.off")
    with pytest.raises(ValueError, match="does not write it"):
        sdm.save(quad_with_uvs(), tmp_path / "quad.stl")
