"""Rendering into numpy arrays: images, depth in metres, labels, cameras and their matrices."""

import json
import math
import os

import numpy as np
import pytest

import robosandbox as rs


@pytest.fixture(scope="module")
def arm_image():
    arm = rs.toy_arm()
    camera = rs.Camera(position=[7, -6, 4.5], look_at=[0, 0, 1.2], fov=45, width=160, height=120)
    return arm, camera, rs.Renderer(arm, samples=1).render(camera, q=[0.5, 0.3, 0.2])


def test_a_render_gives_rgb_depth_in_metres_and_link_labels(arm_image):
    arm, camera, image = arm_image
    assert image.rgb.shape == (120, 160, 3) and image.rgb.dtype == np.uint8
    assert image.depth.shape == (120, 160) and image.depth.dtype == np.float32
    assert image.labels.shape == (120, 160) and image.labels.dtype == np.uint16
    labels = set(np.unique(image.labels).tolist())
    base = arm.link_names.index("base") + 1
    assert base in labels
    # the base link's frame projects onto a pixel of the base, at its depth along the optical axis
    X_WB = arm.fk([0.5, 0.3, 0.2])["base"]
    u, v, z = camera.project(X_WB.p)
    assert image.labels[int(round(v)), int(round(u))] == base
    # the pixel shows the base's surface, nearer than its frame's origin by less than the base's width
    assert 0 < z - image.depth[int(round(v)), int(round(u))] < 0.8
    assert image.rgb.std() > 10  # not a blank frame


def test_the_intrinsic_and_extrinsic_matrices_project_like_the_camera(arm_image):
    _, camera, image = arm_image
    K, X_CW = camera.intrinsic_matrix, camera.extrinsic_matrix
    assert np.abs(K - image.intrinsic_matrix).max() == 0
    p_W = np.array([0.3, -0.2, 1.0, 1.0])
    p_C = X_CW @ p_W
    uv = K @ p_C[:3]
    u, v, z = camera.project(p_W[:3])
    assert uv[0] / uv[2] == pytest.approx(u) and uv[1] / uv[2] == pytest.approx(v) and p_C[2] == pytest.approx(z)
    assert K[0, 2] == pytest.approx((160 - 1) / 2)


def test_a_camera_from_intrinsics_and_an_opencv_pose_is_the_same_camera(arm_image):
    _, camera, _ = arm_image
    again = rs.Camera.from_intrinsics(camera.intrinsic_matrix, 160, 120, camera.pose)
    assert np.abs(again.extrinsic_matrix - camera.extrinsic_matrix).max() < 1e-12
    assert np.abs(again.intrinsic_matrix - camera.intrinsic_matrix).max() < 1e-9
    K = camera.intrinsic_matrix.copy()
    K[0, 2] += 5
    with pytest.raises(ValueError, match="principal point"):
        rs.Camera.from_intrinsics(K, 160, 120, camera.pose)


def test_an_image_shows_itself_as_png_and_saves(arm_image, tmp_path):
    _, _, image = arm_image
    png = image._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    path = tmp_path / "arm.png"
    image.save(str(path))
    assert path.read_bytes() == png


def test_the_python_render_equals_the_clis_render(cli, tmp_path):
    out = tmp_path / "cli.png"
    r = cli("render", "--robot", "toy_arm", "--qpos", "0.5,0.3,0.2", "--width", "160", "--height", "120",
            "--camera-position", "7,-6,4.5", "--look-at", "0,0,1.2", "--fov", "45", "--out", str(out))
    assert r.returncode == 0, r.stderr
    camera = rs.Camera(position=[7, -6, 4.5], look_at=[0, 0, 1.2], fov=45, width=160, height=120)
    image = rs.Renderer(rs.toy_arm()).render(camera, q=[0.5, 0.3, 0.2], depth=False, labels=False)
    assert image.to_png() == out.read_bytes()


def test_a_world_renders_with_its_bodies_at_their_poses():
    arm = rs.toy_arm()
    world = rs.World(arm, ground=0.0)
    world.add_body("ball", shape="sphere", radius=0.5, pose=rs.Pose([2, -2, 0.5]), color=[1, 0, 0])
    world.step(10)
    renderer = rs.Renderer(arm, samples=1, bodies=world.body_definitions())
    image = renderer.render(link_poses=world.get_link_poses(), body_poses=world.get_body_poses())
    ball_label = len(arm.link_names) + 1
    assert (image.labels == ball_label).sum() > 0
    with pytest.raises(ValueError, match="body_poses"):
        renderer.render(q=[0, 0, 0])


def test_render_draws_a_model_at_q_into_an_image_of_the_size_asked_for():
    arm = rs.toy_arm()
    image = rs.render(arm, [0.3, 0.2, 0.1], width=160, height=120, samples=1)
    assert image.rgb.shape == (120, 160, 3) and image.rgb.dtype == np.uint8
    assert image.depth.shape == (120, 160) and image.labels.shape == (120, 160)
    assert image.labels.max() >= 1  # the arm is in view
    camera = image.camera
    assert camera["width"] == 160 and camera["height"] == 120 and camera["depth_unit_m"] == 0.001
    assert np.allclose(np.array(camera["world_to_camera"]), image.extrinsic_matrix)
    assert camera["fx"] == image.intrinsic_matrix[0, 0] and camera["cx"] == image.intrinsic_matrix[0, 2]
    assert camera["labels"]["1"] == arm.link_names[0]


def test_the_camera_of_an_image_is_the_json_the_cli_writes_beside_its_images(cli, tmp_path):
    arm = rs.toy_arm()
    cam = rs.Camera(position=[7, -6, 4.5], look_at=[0, 0, 1.2], width=96, height=64)
    image = rs.Renderer(arm, samples=1).render(cam, q=[0, 0, 0])
    r = cli("render", "--qpos", "0,0,0", "--width", "96", "--height", "64", "--camera-position", "7,-6,4.5", "--look-at", "0,0,1.2",
            "--fov", "45", "--out", str(tmp_path / "r.png"))
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "r.json") as f:
        written = json.load(f)
    assert image.camera == written


def test_saving_an_image_into_a_missing_folder_raises_and_creates_nothing(tmp_path):
    image = rs.render(rs.toy_arm(), width=32, height=24, samples=1)
    with pytest.raises(FileNotFoundError):
        image.save(str(tmp_path / "missing" / "x.png"))
    assert not (tmp_path / "missing").exists()
    image.save(str(tmp_path / "x.png"))
    assert (tmp_path / "x.png").read_bytes()[:4] == b"\x89PNG"
