# Types of the robosandbox package: the compiled module's classes and functions (robosandbox._robosandbox,
# so3 among them) and the pose-log reader (robosandbox.poselog), re-exported.
from ._robosandbox import (
    ArticulationBuilder as ArticulationBuilder,
    Camera as Camera,
    Image as Image,
    LinkBuilder as LinkBuilder,
    Model as Model,
    Pose as Pose,
    Renderer as Renderer,
    RobotFileError as RobotFileError,
    RobotFileWarning as RobotFileWarning,
    Scene as Scene,
    SceneError as SceneError,
    SimulationError as SimulationError,
    SymbolicPose as SymbolicPose,
    World as World,
    builtin as builtin,
    builtin_names as builtin_names,
    load_scene as load_scene,
    load_urdf as load_urdf,
    render as render,
    run_scenes as run_scenes,
    so3 as so3,
    toy_arm as toy_arm,
)
from .poselog import (
    JointTrack as JointTrack,
    LinkTrack as LinkTrack,
    PoseLog as PoseLog,
    read_pose_log as read_pose_log,
)

__version__: str

__all__ = [
    "ArticulationBuilder", "Camera", "Image", "JointTrack", "LinkBuilder", "LinkTrack", "Model", "Pose", "PoseLog",
    "Renderer", "RobotFileError", "RobotFileWarning", "Scene", "SceneError", "SimulationError", "SymbolicPose",
    "World", "builtin", "builtin_names", "load_scene", "load_urdf", "read_pose_log", "render", "run_scenes", "so3",
    "toy_arm",
]
