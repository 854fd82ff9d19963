"""A drive loop with rendering into numpy: the toy arm follows a sine on joint 1 while a crate falls beside it;
every 0.25 s the scene is rendered (RGB, depth in metres, link labels) and the frames are summarised.

    PYTHONPATH=build/python python3 examples/drive_and_render.py [OUT_DIR]
"""

import math
import os
import sys

import numpy as np

import robosandbox as rs


def main(out_dir: str) -> None:
    arm = rs.toy_arm()
    world = rs.World(arm, ground=0.0)
    world.add_body("crate", shape="box", size=[0.5, 0.5, 0.5], mass=3.0, pose=rs.Pose([2.5, -1.5, 2.0]),
                   color=[0.8, 0.3, 0.2])
    renderer = rs.Renderer(arm, samples=1, bodies=world.body_definitions())
    camera = rs.Camera(position=[8, -7, 5], look_at=[0, 0, 1.2], fov=45, width=320, height=240)

    steps_per_frame = round(0.25 / world.timestep)
    frames = []
    for k in range(12):
        t = world.time
        world.set_drive_target([1.0 + 0.8 * math.sin(2 * t), 0.4, 0.3])
        world.step(steps_per_frame)
        image = renderer.render(camera, link_poses=world.get_link_poses(), body_poses=world.get_body_poses())
        frames.append(image)
        seen = np.unique(image.labels)
        print(f"t = {world.time:.2f} s  q = {np.round(world.get_qpos(), 3).tolist()}  "
              f"nearest surface {image.depth[image.depth > 0].min():.2f} m  labels seen {seen.tolist()}")

    rgb = np.stack([f.rgb for f in frames])  # (frames, H, W, 3)
    moving = (rgb.std(axis=0).sum(axis=2) > 0).mean()
    crate = world.get_body_poses()["crate"]
    print(f"{len(frames)} frames of {rgb.shape[2]}x{rgb.shape[1]}; {100 * moving:.1f}% of the pixels change; "
          f"the crate rests at z = {crate.p[2]:.3f} m")
    os.makedirs(out_dir, exist_ok=True)
    frames[-1].save(os.path.join(out_dir, "last_frame.png"))
    np.save(os.path.join(out_dir, "depth.npy"), frames[-1].depth)
    print(f"wrote {out_dir}/last_frame.png and depth.npy")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/drive_and_render")
