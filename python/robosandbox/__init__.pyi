# Types of the robosandbox package: every name of the compiled module (robosandbox._robosandbox, so3 among them),
# as __init__.py re-exports them, and the pose-log reader's classes and function (robosandbox.poselog).
from ._robosandbox import *
from .poselog import JointTrack, LinkTrack, PoseLog, read_pose_log

__version__: str

__all__ = [
    "ArticulationBuilder", "Camera", "CollisionChecker", "Controller", "IkBatchResult", "IkResult", "Image", "JointTrack", "LinkBuilder", "LinkTrack",
    "Model", "Pose", "PoseLog",
    "Renderer", "RobotFileError", "RobotFileWarning", "Scene", "SceneError", "SimulationError", "SymbolicPose",
    "World", "builtin", "builtin_names", "control_modes", "load_scene", "load_urdf", "plan", "read_pose_log", "render", "run_scenes", "run_task",
    "so3", "task_names", "task_params", "toy_arm",
]
