"""A batch of scenes run from Python, its reports as dicts and its logs read back into numpy arrays.

    PYTHONPATH=build/python python3 examples/batch_logs.py [OUT_DIR]
"""

import os
import sys

import numpy as np

import robosandbox as rs

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = [os.path.join(HERE, "..", "scenes", "examples", name) for name in ("toy_arm_fig2.yaml", "toy_arm_sweep.yaml")]


def main(out_dir: str) -> None:
    for path in SCENES:
        scene = rs.load_scene(path)
        print(f"{scene.name}: {len(scene.cases)} cases on {scene.robot}")
    reports = rs.run_scenes(SCENES, out=out_dir, jobs=2)
    for r in reports:
        print(f"{r['name']}: {r['status']}, {r['steps']} steps, largest deviation {r['position_error']:.3g} m")
        if r["folder"] is None:  # the scene did not load: its error says why
            print(f"  {r['error']}")
            continue
        log = rs.read_pose_log(r["folder"])
        for case in log.cases:
            tracks = log.links[case]
            worst = max(float(np.nanmax(t.position_error)) for t in tracks.values())
            ee = tracks.get("end_effector")
            where = f", end effector ends at {np.round(ee.position[-1], 4).tolist()}" if ee is not None else ""
            print(f"  {case}: {len(tracks)} links logged, worst |sim - fk| {worst:.3g} m{where}")
    if any(r["status"] != "PASS" for r in reports):
        sys.exit(1)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out")
