"""robosandbox: robots described, simulated, rendered and checked, from Python.

The same libraries as the `robosandbox` command line: URDF loading (load_urdf, builtin, toy_arm), an articulation
builder in SAPIEN's style, poses and rotations (Pose, so3), kinematics and dynamics on Model, the Bullet
simulation (World), off-screen rendering into numpy arrays (Camera, Renderer, Image) and scene batches
(load_scene, run_scenes, read_pose_log). Units are SI (m, rad, s, kg, N); quaternions are (w, x, y, z); poses
X_AB give frame B in frame A.
"""

try:
    import numpy as _numpy  # noqa: F401 - the compiled module needs the numpy of the Python it was built for

    from . import _robosandbox as _compiled
except ImportError as _error:
    from ._build import explain_import_error as _explain

    _message = _explain(_error)
    if _message is None:
        raise
    raise ImportError(_message) from None

from ._arguments import wrap_module as _wrap_module

# one-line TypeErrors naming the argument, for every function, method and constructor (robosandbox._arguments)
_wrap_module(_compiled)
_wrap_module(_compiled.so3)

from ._robosandbox import (  # noqa: F401
    ArticulationBuilder,
    Camera,
    CollisionChecker,
    Controller,
    IkBatchResult,
    IkResult,
    Image,
    LinkBuilder,
    Model,
    Pose,
    Renderer,
    RobotFileError,
    RobotFileWarning,
    Scene,
    SceneError,
    SimulationError,
    SymbolicPose,
    World,
    builtin,
    builtin_names,
    control_modes,
    load_scene,
    load_urdf,
    plan,
    render,
    run_scenes,
    run_task,
    so3,
    task_names,
    task_params,
    toy_arm,
)
from .poselog import JointTrack, LinkTrack, PoseLog, read_pose_log  # noqa: F401

__version__ = "0.1.0"

__all__ = [
    "ArticulationBuilder", "Camera", "CollisionChecker", "Controller", "IkBatchResult", "IkResult", "Image", "JointTrack", "LinkBuilder", "LinkTrack",
    "Model", "Pose", "PoseLog",
    "Renderer", "RobotFileError", "RobotFileWarning", "Scene", "SceneError", "SimulationError", "SymbolicPose",
    "World", "builtin", "builtin_names", "control_modes", "load_scene", "load_urdf", "plan", "read_pose_log", "render", "run_scenes", "run_task",
    "so3", "task_names", "task_params", "toy_arm",
]
