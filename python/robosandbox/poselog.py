"""Reading a scene run's logs (poses.csv, joints.csv) into numpy arrays.

The logs are the CSV files `robosandbox run` and `robosandbox.run_scenes` write into each scene's folder; their
columns are fixed (see scenes/README.md). Units are SI: metres, radians, seconds; quaternions are (w, x, y, z).
"""

from __future__ import annotations

import csv
import os
from dataclasses import dataclass, field
from typing import Dict, List, Tuple

import numpy as np

POSE_COLUMNS = ("scene", "case", "step", "time", "link", "x", "y", "z", "qw", "qx", "qy", "qz", "fk_x", "fk_y",
                "fk_z", "fk_qw", "fk_qx", "fk_qy", "fk_qz", "position_error_m", "rotation_error_rad")
JOINT_COLUMNS = ("scene", "case", "step", "time", "joint", "position", "velocity", "target", "effort")


@dataclass
class LinkTrack:
    """One link's logged poses in one case, row k at step[k]."""

    step: np.ndarray  #: (N,) int64, steps taken when logged
    time: np.ndarray  #: (N,) float64, s
    position: np.ndarray  #: (N, 3) simulated origin in the world, m
    quaternion: np.ndarray  #: (N, 4) simulated rotation (w, x, y, z)
    fk_position: np.ndarray  #: (N, 3) the analytic model's origin (NaN where not compared), m
    fk_quaternion: np.ndarray  #: (N, 4) the analytic model's rotation (NaN where not compared)
    position_error: np.ndarray  #: (N,) m
    rotation_error: np.ndarray  #: (N,) rad


@dataclass
class JointTrack:
    """One joint's logged state in one case."""

    step: np.ndarray  #: (N,) int64
    time: np.ndarray  #: (N,) s
    position: np.ndarray  #: (N,) rad or m
    velocity: np.ndarray  #: (N,) rad/s or m/s
    target: np.ndarray  #: (N,) the motor's target (NaN: none)
    effort: np.ndarray  #: (N,) N m or N (NaN: none)


@dataclass
class PoseLog:
    """A scene folder's logs: links[case][link] and joints[case][joint]."""

    folder: str
    links: Dict[str, Dict[str, LinkTrack]] = field(default_factory=dict)
    joints: Dict[str, Dict[str, JointTrack]] = field(default_factory=dict)

    @property
    def cases(self) -> List[str]:
        """The cases logged, in the order they first appear."""
        return list(self.links.keys() or self.joints.keys())


def _number(text: str, path: str, line: int) -> float:
    try:
        return float(text) if text != "" else float("nan")
    except ValueError:
        raise ValueError(f"{path}:{line}: expected a number, got {text!r}") from None


def _read(path: str, columns: Tuple[str, ...], key: str) -> Dict[Tuple[str, str], List[List[float]]]:
    rows: Dict[Tuple[str, str], List[List[float]]] = {}
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None or tuple(header) != columns:
            raise ValueError(f"{path}:1: expected the header {','.join(columns)}")
        k = columns.index(key)
        for line, row in enumerate(reader, start=2):
            if len(row) != len(columns):
                raise ValueError(f"{path}:{line}: expected {len(columns)} fields, got {len(row)}")
            values = [_number(row[2], path, line), _number(row[3], path, line)]
            values += [_number(v, path, line) for v in row[k + 1:]]
            rows.setdefault((row[1], row[k]), []).append(values)
    return rows


def read_pose_log(folder: str) -> PoseLog:
    """Reads a scene folder's poses.csv (and joints.csv, when written) into numpy arrays.

    `folder` is a scene's output folder (OUT/SCENE) or its poses.csv. Raises FileNotFoundError when there is no
    poses.csv, ValueError naming the file and line for a malformed row.
    """
    if os.path.basename(folder) == "poses.csv":
        folder = os.path.dirname(folder) or "."
    poses = os.path.join(folder, "poses.csv")
    if not os.path.isfile(poses):
        raise FileNotFoundError(f"{poses}: no such file (is {folder} a scene's output folder?)")
    log = PoseLog(folder=folder)
    for (case, link), rows in _read(poses, POSE_COLUMNS, "link").items():
        a = np.array(rows, dtype=np.float64)
        log.links.setdefault(case, {})[link] = LinkTrack(
            step=a[:, 0].astype(np.int64), time=a[:, 1], position=a[:, 2:5], quaternion=a[:, 5:9],
            fk_position=a[:, 9:12], fk_quaternion=a[:, 12:16], position_error=a[:, 16], rotation_error=a[:, 17])
    joints = os.path.join(folder, "joints.csv")
    if os.path.isfile(joints):
        for (case, joint), rows in _read(joints, JOINT_COLUMNS, "joint").items():
            a = np.array(rows, dtype=np.float64)
            log.joints.setdefault(case, {})[joint] = JointTrack(
                step=a[:, 0].astype(np.int64), time=a[:, 1], position=a[:, 2], velocity=a[:, 3], target=a[:, 4],
                effort=a[:, 5])
    return log
