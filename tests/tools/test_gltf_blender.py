"""`robosandbox gltf` files open in Blender: its own glTF importer (Debian's blender) takes a robot at a
configuration and a scene's animated case, with an object per link, the meshes and, for the case, an action per
animated node. Skipped where Blender is not installed."""
import json
import os
import shutil
import subprocess

import pytest

CLI = os.environ.get("ROBOSANDBOX_CLI", "")
ROOT = os.environ.get("ROBOSANDBOX_SOURCE_DIR", "")
BLENDER = shutil.which("blender")
TOY_ARM_LINKS = ["base", "link1", "link2", "link3", "end_effector"]

SCENE = """name: exported
robot: {urdf: toy_arm}
bodies:
  - {name: crate, shape: box, size: [0.5, 0.5, 0.5], mass: 2, position: [2.5, -1.5, 0.25], color: [0.2, 0.6, 0.3, 1]}
world: {ground: {height: 0}}
cases:
  - {name: reach, drive: [1.2, 0.5, 0.4], duration: 1.0, log_every: 24}
"""

pytestmark = pytest.mark.skipif(BLENDER is None, reason="blender is not installed (bash tools/install_deps.sh --tests)")


def blender_import(glb, *args):
    r = subprocess.run([BLENDER, "-b", "--factory-startup", "--python",
                        os.path.join(ROOT, "tests", "render", "blender_import.py"), "--", str(glb), *args],
                       capture_output=True, text=True, timeout=300)
    lines = [l for l in r.stdout.splitlines() if l.startswith("blender_import: ")]
    assert lines, f"Blender printed no report (exit {r.returncode}):\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"
    return r.returncode, json.loads(lines[-1][len("blender_import: "):])


def test_blender_imports_a_robot_at_a_configuration_with_an_object_per_link(tmp_path):
    glb = tmp_path / "arm.glb"
    subprocess.run([CLI, "gltf", "--qpos", "0.3,0.4,0.1", "-o", str(glb)], check=True, stdout=subprocess.DEVNULL)
    code, report = blender_import(glb, *TOY_ARM_LINKS)
    assert code == 0, report
    assert report["missing"] == []
    assert report["meshes"] >= 5


def test_blender_imports_a_scene_case_with_its_animation_and_free_bodies(tmp_path):
    (tmp_path / "exported.yaml").write_text(SCENE)
    subprocess.run([CLI, "run", str(tmp_path / "exported.yaml"), "--out", str(tmp_path / "out")], check=True,
                   stdout=subprocess.DEVNULL, cwd=tmp_path)
    glb = tmp_path / "reach.glb"
    subprocess.run([CLI, "gltf", str(tmp_path / "out" / "exported"), "--case", "reach", "-o", str(glb)], check=True,
                   stdout=subprocess.DEVNULL)
    code, report = blender_import(glb, "--animated", *TOY_ARM_LINKS, "body/crate")
    assert code == 0, report
    assert report["actions"] >= len(TOY_ARM_LINKS)


def test_the_check_fails_on_a_link_the_file_does_not_hold(tmp_path):
    glb = tmp_path / "arm.glb"
    subprocess.run([CLI, "gltf", "-o", str(glb)], check=True, stdout=subprocess.DEVNULL)
    code, report = blender_import(glb, "no_such_link")
    assert code == 1
    assert report["missing"] == ["no_such_link"]
