# Types of robosandbox.poselog: a scene run's logs (poses.csv, joints.csv) as numpy arrays, row k at step[k].
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

POSE_COLUMNS: tuple[str, ...]
JOINT_COLUMNS: tuple[str, ...]

@dataclass
class LinkTrack:
    step: npt.NDArray[np.int64]
    time: npt.NDArray[np.float64]
    position: npt.NDArray[np.float64]
    quaternion: npt.NDArray[np.float64]
    fk_position: npt.NDArray[np.float64]
    fk_quaternion: npt.NDArray[np.float64]
    position_error: npt.NDArray[np.float64]
    rotation_error: npt.NDArray[np.float64]

@dataclass
class JointTrack:
    step: npt.NDArray[np.int64]
    time: npt.NDArray[np.float64]
    position: npt.NDArray[np.float64]
    velocity: npt.NDArray[np.float64]
    target: npt.NDArray[np.float64]
    effort: npt.NDArray[np.float64]

@dataclass
class PoseLog:
    folder: str
    links: dict[str, dict[str, LinkTrack]] = field(default_factory=dict)
    joints: dict[str, dict[str, JointTrack]] = field(default_factory=dict)
    @property
    def cases(self) -> list[str]: ...

def read_pose_log(folder: str) -> PoseLog: ...
