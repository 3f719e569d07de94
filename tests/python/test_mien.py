"""`import mien` as a script uses it: the default face, poses as NumPy arrays (views, no copies),
the library and clips, saving and loading, errors with the command line's messages, and offscreen
renders. Run by ctest (python.module) with PYTHONPATH at the built module."""

import os
import subprocess

import numpy as np
import pytest

import mien


@pytest.fixture(scope="module")
def face():
    return mien.default_face(triangles=4000)


def test_the_default_face_has_its_rig_library_and_clips(face):
    assert face.vertex_count > 1000 and face.triangle_count > 3000
    assert face.triangles.shape == (face.triangle_count, 3) and face.triangles.dtype == np.int32
    assert face.triangles.max() < face.vertex_count
    assert "jaw" in face.primitives and "Left_Zygomatic_Major" in face.primitives
    assert face.primitives.index("jaw") > face.primitives.index("Left_Zygomatic_Major")  # muscles first
    assert "Happiness" in face.library and "Talk" in face.clips
    jaw = face.primitive("jaw")
    assert jaw["unit"] == "degrees" and jaw["usual_max"] > jaw["usual_min"]
    assert face.defaults()["jaw"] == jaw["default"]


def test_the_rest_pose_is_the_rest_mesh_and_the_jaw_opens_the_mouth(face):
    rest = face.evaluate()
    assert rest.positions.shape == (face.vertex_count, 3) and rest.positions.dtype == np.float32
    np.testing.assert_array_equal(rest.positions, face.rest_positions)
    norms = np.linalg.norm(rest.normals, axis=1)
    np.testing.assert_allclose(norms[norms > 0], 1.0, atol=1e-5)
    opened = face.evaluate({"jaw": 15.0})
    moved = np.linalg.norm(opened.positions - rest.positions, axis=1)
    assert moved.max() > 0.01 * np.ptp(rest.positions[:, 1])
    # The chin goes down: the lowest moved vertices move in -y.
    assert (opened.positions - rest.positions)[moved > 0.5 * moved.max(), 1].mean() < 0


def test_arrays_are_views_and_into_overwrites_them_in_place(face):
    pose = face.evaluate()
    positions = pose.positions
    assert not positions.flags["OWNDATA"]  # a view of the pose's own storage
    assert np.shares_memory(positions, pose.positions)
    same = face.evaluate({"jaw": 15.0}, into=pose)
    assert same is pose
    np.testing.assert_array_equal(positions, face.evaluate({"jaw": 15.0}).positions)  # the old view sees it
    del pose, same
    assert np.isfinite(positions).all()  # the view keeps its pose alive


def test_an_expression_is_its_values_and_poses_as_the_command_line_does(face, tmp_path):
    happy = face.expression("Happiness")
    assert set(happy) == set(face.primitives)
    assert happy["Left_Zygomatic_Major"] > 0 and happy["Right_Zygomatic_Major"] > 0
    posed = face.evaluate(happy).positions
    # The command line's export of the same pose, written with exact floats, reads back the same.
    project = tmp_path / "face.mien"
    face.save(project)
    obj = tmp_path / "happy.obj"
    subprocess.run([os.environ["MIEN_EXECUTABLE"], "export", str(project), "--expression", "Happiness",
                    "--face-only", "-o", str(obj)], check=True, capture_output=True)
    vertices = [line.split()[1:4] for line in obj.read_text().splitlines() if line.startswith("v ")]
    np.testing.assert_array_equal(np.array(vertices, dtype=np.float32)[: face.vertex_count], posed)


def test_clips_give_values_over_time(face):
    start, end, fps = face.clip_range("Talk")
    assert end > start and fps > 0
    jaws = {face.clip("Talk", start + k * (end - start) / 8)["jaw"] for k in range(9)}
    assert len(jaws) > 2  # the jaw moves while talking


def test_save_and_load_round_trip(face, tmp_path):
    path = tmp_path / "again.mien"
    face.save(path)
    loaded = mien.load(path)
    assert loaded.vertex_count == face.vertex_count and loaded.library == face.library
    np.testing.assert_array_equal(loaded.evaluate({"jaw": 9.0}).positions, face.evaluate({"jaw": 9.0}).positions)


def test_errors_name_the_file_and_what_was_expected(face, tmp_path):
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 x\n")
    with pytest.raises(mien.FileFormatError) as error:
        mien.load(bad)
    assert str(error.value) == f"{bad}:2: expected 3 finite numbers after 'v', got \"x\""
    assert isinstance(error.value, ValueError)
    with pytest.raises(KeyError, match="no primitive \"smile\""):
        face.evaluate({"smile": 1.0})
    with pytest.raises(KeyError):
        face.expression("Glee")
    with pytest.raises(ValueError, match="camera: expected front"):
        face.render(camera="behind")


def test_an_imported_mesh_loads_with_the_importers_warnings(tmp_path):
    stl = tmp_path / "two.stl"
    stl.write_text("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                   "endloop\nendfacet\nendsolid a\n")
    mesh = mien.load(stl)
    assert mesh.vertex_count == 3 and mesh.triangle_count == 1
    assert any("a mesh only" in w for w in mesh.warnings)


def test_renders_are_images_of_the_face(face):
    neutral = face.render(size=(96, 96))
    assert neutral.shape == (96, 96, 3) and neutral.dtype == np.uint8
    assert not np.array_equal(neutral[48, 48], neutral[2, 2])  # the face, not just background
    open_mouth = face.render({"jaw": 20.0}, size=(96, 96))
    assert np.abs(open_mouth.astype(int) - neutral.astype(int)).sum() > 0
    np.testing.assert_array_equal(face.render(size=(96, 96)), neutral)  # the same pose, the same image
