# Types of robosandbox._robosandbox, the compiled module (python/src/*.cpp). Units are SI; quaternions (w, x, y, z).
# Vectors and matrices come back as float64 numpy arrays; they go in as numpy arrays or sequences of numbers
# (_Vector, _Matrix, as so3.pyi defines them). A Pose default (`pose: Pose = ...`) is the identity, Pose(). A class
# whose __init__ takes only Never has no constructor: calling it raises TypeError; functions of the module make it.
from collections.abc import Sequence
from typing import Any, Literal, SupportsIndex, TypedDict, overload

import numpy as np
import numpy.typing as npt
from typing_extensions import Never, NotRequired, TypeAlias

from . import so3 as so3
from .so3 import _Array, _Matrix, _Vector

_Link: TypeAlias = str | SupportsIndex  # a link (or joint) by name or index
_Ground: TypeAlias = bool | float | None  # True: at z = 0; a height in m; False or None: none
_BodyShape: TypeAlias = Literal["box", "sphere", "cylinder", "capsule"]

# pybind11_builtins.pybind11_type and pybind11_object, the metaclass and base of the module's classes
class _Pybind11Type(type): ...
class _Pybind11Object(metaclass=_Pybind11Type): ...

# not a class at runtime: what RobotFileError and SceneError share, where in the file (None when not known)
class _LocatedError(ValueError):
    path: str | None
    line: int | None
    column: int | None
    element: str | None  # the key or XML element at fault, where the loader names one

class RobotFileError(_LocatedError): ...
class SceneError(_LocatedError): ...

class SimulationError(RuntimeError): ...
class RobotFileWarning(UserWarning): ...

class Pose(_Pybind11Object):
    def __init__(self, p: _Vector = [0.0, 0.0, 0.0], q: _Vector = [1.0, 0.0, 0.0, 0.0]) -> None: ...
    @staticmethod
    def from_matrix(T: _Matrix) -> Pose: ...
    @staticmethod
    def from_rpy(rpy: _Vector, p: _Vector = [0.0, 0.0, 0.0]) -> Pose: ...
    @property
    def p(self) -> _Array: ...
    @property
    def q(self) -> _Array: ...
    @property
    def R(self) -> _Array: ...
    def to_matrix(self) -> _Array: ...
    to_transformation_matrix = to_matrix  # SAPIEN's name
    def is_close(self, other: Pose, tol: float = 1e-9) -> bool: ...
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...
    def inv(self) -> Pose: ...
    inverse = inv
    @overload
    def __mul__(self, other: Pose, /) -> Pose: ...
    @overload
    def __mul__(self, other: _Vector, /) -> _Array: ...

class _MimicJoint(TypedDict):
    name: str
    leader: str
    multiplier: float
    offset: float

class _ClosedFormWorkspace(TypedDict):
    radius_min: float
    radius_max: float
    height_min: float
    height_max: float
    volume: float

class _Workspace(_ClosedFormWorkspace):
    points: _Array
    box_min: _Array
    box_max: _Array
    axis_point: _Array
    axis_direction: _Array
    volume_std: float
    probes: int
    hits: int
    closed_form: _ClosedFormWorkspace | None

class IkResult(_Pybind11Object):
    def __init__(self, *args: Never, **kwargs: Never) -> None: ...
    @property
    def qpos(self) -> _Array: ...
    @property
    def q(self) -> _Array: ...
    @property
    def converged(self) -> bool: ...
    @property
    def position_error(self) -> float: ...
    @property
    def rotation_error(self) -> float: ...
    @property
    def iterations(self) -> int: ...
    @property
    def attempts(self) -> int: ...
    def __bool__(self) -> bool: ...

class IkBatchResult(_Pybind11Object):
    def __init__(self, *args: Never, **kwargs: Never) -> None: ...
    @property
    def q(self) -> _Array: ...
    @property
    def converged(self) -> _Array: ...
    @property
    def position_error(self) -> _Array: ...
    @property
    def rotation_error(self) -> _Array: ...
    @property
    def iterations(self) -> _Array: ...

class Model(_Pybind11Object):
    def __init__(self, *args: Never, **kwargs: Never) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def nv(self) -> int: ...
    @property
    def link_names(self) -> list[str]: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def joint_types(self) -> list[str]: ...
    @property
    def neutral_qpos(self) -> _Array: ...
    @property
    def joint_limits(self) -> _Array: ...
    @property
    def mimic_joints(self) -> list[_MimicJoint]: ...
    @property
    def total_mass(self) -> float: ...
    @property
    def root_link(self) -> str: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def source(self) -> str: ...
    def to_urdf(self) -> str: ...
    def __copy__(self) -> Model: ...
    def __deepcopy__(self, memo: Any) -> Model: ...
    def check_qpos(self, q: _Vector) -> None: ...
    def fk(self, q: _Vector, base: Pose | None = None) -> dict[str, Pose]: ...
    def fk_matrices(self, q: _Vector, base: Pose | None = None) -> _Array: ...
    def fk_batch(self, Q: _Matrix, base: Pose | None = None) -> _Array: ...
    def jacobian(self, link: _Link, q: _Vector, frame: Literal["space", "body"] = "space") -> _Array: ...
    def point_jacobian(self, link: _Link, point: _Vector, q: _Vector) -> _Array: ...
    def point_velocity(self, link: _Link, point: _Vector, q: _Vector, qdot: _Vector) -> _Array: ...
    def symbolic_fk(self, link: _Link) -> SymbolicPose: ...
    def ik(
        self,
        link: _Link,
        pose: Pose | _Vector,
        q0: _Vector | None = None,
        position_only: bool = False,
        tolerance: float = 1e-6,
        restarts: int = 50,
        max_iterations: int = 100,
        seed: int = 0,
    ) -> IkResult: ...
    def ik_batch(
        self,
        link: _Link,
        poses: _Matrix,
        q0: _Vector | None = None,
        position_only: bool = False,
        tolerance: float = 1e-6,
        restarts: int = 50,
        max_iterations: int = 100,
        seed: int = 0,
        threads: int = 0,
    ) -> IkBatchResult: ...
    def workspace(
        self,
        link: _Link,
        point: _Vector = [0.0, 0.0, 0.0],
        samples: int = 100000,
        volume_probes: int = 20000,
        seed: int = 1,
    ) -> _Workspace: ...
    def inverse_dynamics(
        self, q: _Vector, qd: _Vector, qdd: _Vector, base: Pose | None = None, gravity: _Vector | None = None
    ) -> _Array: ...
    def mass_matrix(self, q: _Vector) -> _Array: ...
    def gravity_torques(self, q: _Vector, base: Pose | None = None, gravity: _Vector | None = None) -> _Array: ...
    def coriolis_torques(self, q: _Vector, qd: _Vector) -> _Array: ...
    def forward_dynamics(
        self, q: _Vector, qd: _Vector, tau: _Vector, base: Pose | None = None, gravity: _Vector | None = None
    ) -> _Array: ...
    def kinetic_energy(self, q: _Vector, qd: _Vector) -> float: ...
    def potential_energy(self, q: _Vector, base: Pose | None = None, gravity: _Vector | None = None) -> float: ...
    def center_of_mass(self, q: _Vector, base: Pose | None = None) -> _Array: ...
    def floating_mass_matrix(self, q: _Vector) -> _Array: ...
    def floating_forward_dynamics(
        self,
        q: _Vector,
        V_R: _Vector,
        qd: _Vector,
        tau: _Vector,
        base: Pose | None = None,
        gravity: _Vector | None = None,
    ) -> _Array: ...
    def floating_inverse_dynamics(
        self,
        q: _Vector,
        V_R: _Vector,
        qd: _Vector,
        A_R: _Vector,
        qdd: _Vector,
        base: Pose | None = None,
        gravity: _Vector | None = None,
    ) -> _Array: ...

class SymbolicPose(_Pybind11Object):
    def __init__(self, *args: Never, **kwargs: Never) -> None: ...
    def text(self) -> str: ...
    def latex(self) -> str: ...
    def entry(self, row: int, col: int) -> str: ...
    def evaluate(self, q: _Vector) -> Pose: ...
    def _repr_latex_(self) -> str: ...

def load_urdf(path: str, package_paths: Sequence[str] = [], strict: bool = False) -> Model: ...
def builtin(name: str) -> Model: ...
def builtin_names() -> list[str]: ...
def toy_arm() -> Model: ...

class LinkBuilder(_Pybind11Object):
    def __init__(self, *args: Never, **kwargs: Never) -> None: ...
    @property
    def name(self) -> str: ...
    def set_name(self, name: str) -> None: ...
    def get_name(self) -> str: ...
    def set_joint_name(self, name: str) -> None: ...
    def set_joint_properties(
        self,
        joint_type: Literal["fixed", "revolute", "continuous", "prismatic"],
        limits: _Matrix,
        pose_in_parent: Pose = ...,
        pose_in_child: Pose = ...,
        friction: float = 0.0,
        damping: float = 0.0,
    ) -> None: ...
    def set_joint_limits(self, effort: float, velocity: float) -> None: ...
    def set_mass_and_inertia(self, mass: float, cmass_local_pose: Pose, inertia: _Vector) -> None: ...
    def add_box_visual(
        self, pose: Pose = ..., half_size: _Vector = [1.0, 1.0, 1.0], color: _Vector = [0.8, 0.8, 0.8]
    ) -> None: ...
    def add_box_collision(
        self, pose: Pose = ..., half_size: _Vector = [1.0, 1.0, 1.0], density: float = 1000.0
    ) -> None: ...
    def add_capsule_visual(
        self, pose: Pose = ..., radius: float = 1.0, half_length: float = 1.0, color: _Vector = [0.8, 0.8, 0.8]
    ) -> None: ...
    def add_capsule_collision(
        self, pose: Pose = ..., radius: float = 1.0, half_length: float = 1.0, density: float = 1000.0
    ) -> None: ...
    def add_cylinder_visual(
        self, pose: Pose = ..., radius: float = 1.0, half_length: float = 1.0, color: _Vector = [0.8, 0.8, 0.8]
    ) -> None: ...
    def add_cylinder_collision(
        self, pose: Pose = ..., radius: float = 1.0, half_length: float = 1.0, density: float = 1000.0
    ) -> None: ...
    def add_sphere_visual(self, pose: Pose = ..., radius: float = 1.0, color: _Vector = [0.8, 0.8, 0.8]) -> None: ...
    def add_sphere_collision(self, pose: Pose = ..., radius: float = 1.0, density: float = 1000.0) -> None: ...

class ArticulationBuilder(_Pybind11Object):
    def __init__(self, name: str = "robot") -> None: ...
    def create_link_builder(self, parent: LinkBuilder | None = None) -> LinkBuilder: ...
    def build(self) -> Model: ...

class _CollisionShapes(TypedDict):
    primitives: int
    mesh_hulls: int
    hull_points: int
    left_out: int

class _DriveResult(TypedDict):
    settled: bool
    steps: int
    settle_time: float
    max_error: float

class _BodyDefinition(TypedDict):
    name: str
    shape: _BodyShape | Literal["mesh"]
    size: NotRequired[_Array]  # boxes only
    radius: float
    length: float
    mass: float
    color: _Array

class _Contact(TypedDict):
    a: str
    b: str
    position: _Array
    normal: _Array
    normal_force: float
    friction_force: float
    distance: float

class _CollisionBody(TypedDict, total=False):
    name: str
    shape: _BodyShape
    size: _Vector
    radius: float
    length: float
    pose: Pose

class _CollisionPair(TypedDict):
    a: str
    b: str
    distance: float
    point: _Array
    normal: _Array

class CollisionChecker(_Pybind11Object):
    def __init__(
        self,
        model: Model,
        bodies: Sequence[_CollisionBody] | None = None,
        scene: str | None = None,
        base: Pose | None = None,
        self_collision: bool = True,
        margin: float = 0.0,
        srdf: str | None = None,
        sample_pairs: int = 10000,
        seed: int = 0,
    ) -> None: ...
    def check(self, q: _Vector) -> list[_CollisionPair]: ...
    def in_collision(self, q: _Vector) -> bool: ...
    @property
    def disabled_pairs(self) -> list[tuple[str, str, str]]: ...
    @property
    def warnings(self) -> list[str]: ...

class _Plan(TypedDict):
    solved: bool
    message: str
    goal: _Array
    waypoints: _Array
    times: _Array
    trajectory: _Array
    duration: float
    path_length: float
    planning_time: float
    checked_states: int
    smooth: bool

def plan(
    model: Model,
    start: _Vector,
    goal: _Vector | None = None,
    goal_pose: Pose | None = None,
    link: _Link | None = None,
    checker: CollisionChecker | None = None,
    planner: str = "RRTConnect",
    time_limit: float = 1.0,
    seed: int = 0,
    resolution: float = 0.01,
    velocity_scale: float = 1.0,
    bodies: Sequence[_CollisionBody] | None = None,
    scene: str | None = None,
    base: Pose | None = None,
) -> _Plan: ...

class World(_Pybind11Object):
    def __init__(
        self,
        model: Model,
        timestep: float = 1 / 240,
        gravity: _Vector = [0.0, 0.0, -9.81],
        fixed_base: bool = True,
        ground: _Ground = None,
        solver_iterations: int = 0,
        base: Pose | None = None,
        feed_forward: bool = True,
        drive: Literal["motors", "computed_torque"] = "motors",
        mesh_collisions: bool = True,
    ) -> None: ...
    @property
    def model(self) -> Model: ...
    @property
    def time(self) -> float: ...
    @property
    def timestep(self) -> float: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def collision_shapes(self) -> _CollisionShapes: ...
    def set_qpos(self, q: _Vector) -> None: ...
    def get_qpos(self) -> _Array: ...
    def get_qvel(self) -> _Array: ...
    def set_qvel(self, qvel: _Vector) -> None: ...
    def set_drive_target(self, q: _Vector) -> None: ...
    def set_drive_velocity(self, joint: _Link, velocity: float) -> None: ...
    def set_drive_property(
        self,
        joint: _Link,
        stiffness: float,
        damping: float,
        force_limit: float = ...,
        gravity_compensation: bool = False,
    ) -> None: ...
    def get_drive_property(self, joint: _Link) -> dict[str, float | bool]: ...
    def set_link_material(
        self,
        link: _Link,
        friction: float = 0.5,
        rolling_friction: float = 0.0,
        spinning_friction: float = 0.0,
        restitution: float = 0.0,
    ) -> None: ...
    def get_link_material(self, link: _Link) -> dict[str, float]: ...
    def set_qf(self, qf: _Vector) -> None: ...
    def get_qf(self) -> _Array: ...
    def release(self, joint: _Link) -> None: ...
    def get_joint_efforts(self) -> _Array: ...
    def step(self, n: int = 1) -> None: ...
    def drive_to(self, q: _Vector, max_time: float = 2.0, tolerance: float = 1e-9) -> _DriveResult: ...
    def link_poses(self) -> dict[str, Pose]: ...
    get_link_poses = link_poses  # SAPIEN's name
    @property
    def base_pose(self) -> Pose: ...
    @property
    def base_twist(self) -> _Array: ...
    def add_body(
        self,
        name: str,
        shape: _BodyShape = "box",
        size: _Vector = [0.2, 0.2, 0.2],
        radius: float = 0.1,
        length: float = 0.2,
        mass: float = 1.0,
        pose: Pose = ...,
        velocity: _Vector = [0.0, 0.0, 0.0],
        angular_velocity: _Vector = [0.0, 0.0, 0.0],
        friction: float = 0.5,
        restitution: float = 0.0,
        color: _Vector = [0.8, 0.8, 0.8],
        static: bool = False,
        rolling_friction: float = 0.0,
        spinning_friction: float = 0.0,
    ) -> int: ...
    def set_body_pose(self, body: str | int, pose: Pose) -> None: ...
    def get_body_velocity(self, body: str | int) -> tuple[_Array, _Array]: ...
    def set_body_velocity(self, body: str | int, velocity: _Vector, angular_velocity: _Vector = [0.0, 0.0, 0.0]) -> None: ...
    def apply_body_force(
        self, body: str | int, force: _Vector, torque: _Vector = [0.0, 0.0, 0.0], point: _Vector | None = None
    ) -> None: ...
    def body_definitions(self) -> list[_BodyDefinition]: ...
    def get_body_poses(self) -> dict[str, Pose]: ...
    def get_contacts(self) -> list[_Contact]: ...

class Camera(_Pybind11Object):
    def __init__(
        self,
        position: _Vector = [6.5, -6.5, 5.0],
        look_at: _Vector = [0.0, 1.2, 1.0],
        fov: float = 45.0,
        width: int = 640,
        height: int = 480,
        up: _Vector = [0.0, 0.0, 1.0],
        near: float = 0.05,
        far: float = 500.0,
    ) -> None: ...
    @staticmethod
    def from_intrinsics(
        K: _Matrix, width: int, height: int, pose: Pose, near: float = 0.05, far: float = 500.0
    ) -> Camera: ...
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def intrinsic_matrix(self) -> _Array: ...
    @property
    def extrinsic_matrix(self) -> _Array: ...
    @property
    def pose(self) -> Pose: ...
    def project(self, point: _Vector) -> _Array: ...

class _CameraJson(TypedDict):
    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    world_to_camera: list[list[float]]
    depth_unit_m: float
    labels: dict[str, str]

class Image(_Pybind11Object):
    def __init__(self, *args: Never, **kwargs: Never) -> None: ...
    @property
    def rgb(self) -> npt.NDArray[np.uint8]: ...
    @property
    def depth(self) -> npt.NDArray[np.float32] | None: ...
    @property
    def labels(self) -> npt.NDArray[np.uint16] | None: ...
    @property
    def intrinsic_matrix(self) -> _Array: ...
    @property
    def extrinsic_matrix(self) -> _Array: ...
    @property
    def camera(self) -> _CameraJson: ...
    def to_png(self) -> bytes: ...
    def _repr_png_(self) -> bytes: ...
    def save(self, path: str) -> None: ...

# not a class at runtime: what Renderer.render returns with depth and labels asked for (the default)
class _ImageWithDepthAndLabels(Image):
    @property
    def depth(self) -> npt.NDArray[np.float32]: ...
    @property
    def labels(self) -> npt.NDArray[np.uint16]: ...

class Renderer(_Pybind11Object):
    def __init__(
        self,
        model: Model,
        shadows: bool = True,
        samples: int = 4,
        ground: _Ground = True,
        bodies: list[_BodyDefinition] | list[dict[str, Any]] = ...,  # default: []
    ) -> None: ...
    @overload
    def render(
        self,
        camera: Camera | None = None,
        q: _Vector | None = None,
        link_poses: dict[str, Pose] | None = None,
        base: Pose | None = None,
        body_poses: dict[str, Pose] | None = None,
        depth: Literal[True] = True,
        labels: Literal[True] = True,
        width: int = 640,
        height: int = 480,
    ) -> _ImageWithDepthAndLabels: ...
    @overload
    def render(
        self,
        camera: Camera | None = None,
        q: _Vector | None = None,
        link_poses: dict[str, Pose] | None = None,
        base: Pose | None = None,
        body_poses: dict[str, Pose] | None = None,
        depth: bool = True,
        labels: bool = True,
        width: int = 640,
        height: int = 480,
    ) -> Image: ...
    @property
    def gl(self) -> str: ...

class _Case(TypedDict):
    name: str
    mode: Literal["set", "drive", "trajectory", "passive", "velocity"]
    steps: int
    q: _Array
    log_every: int
    tolerance: float

class Scene(_Pybind11Object):
    def __init__(self, *args: Never, **kwargs: Never) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def robot(self) -> str: ...
    @property
    def model(self) -> Model: ...
    @property
    def timestep(self) -> float: ...
    @property
    def cases(self) -> list[_Case]: ...
    @property
    def cameras(self) -> list[str]: ...
    @property
    def warnings(self) -> list[str]: ...

class _SceneReport(TypedDict, total=False):
    # summary.json's contents at the top level (the keys every summary has; scenes/README.md lists the rest)
    passed: bool  # False for a scene that wrote no summary
    scene: str
    robot: str
    # the report's own keys
    source: str
    name: str
    status: Literal["PASS", "FAIL", "ERROR", "SKIPPED", "STOPPED"]
    error: str
    note: str
    cases: list[dict[str, Any]] | int  # summary.json's cases; the number of cases for a scene without a summary
    steps: int
    links_checked: int
    position_error: float
    rotation_error: float
    dynamics_error: float
    wall_time: float
    files: list[str]
    case_lines: list[str]
    warnings: list[str]
    folder: str | None  # None for a scene that did not load
    summary: dict[str, Any] | None  # summary.json parsed; None when the scene wrote none

@overload
def render(
    model: Model,
    q: _Vector | None = None,
    width: int = 640,
    height: int = 480,
    camera: Camera | None = None,
    link_poses: dict[str, Pose] | None = None,
    base: Pose | None = None,
    depth: Literal[True] = True,
    labels: Literal[True] = True,
    shadows: bool = True,
    samples: int = 4,
    ground: _Ground = True,
) -> _ImageWithDepthAndLabels: ...
@overload
def render(
    model: Model,
    q: _Vector | None = None,
    width: int = 640,
    height: int = 480,
    camera: Camera | None = None,
    link_poses: dict[str, Pose] | None = None,
    base: Pose | None = None,
    depth: bool = True,
    labels: bool = True,
    shadows: bool = True,
    samples: int = 4,
    ground: _Ground = True,
) -> Image: ...
def load_scene(path: str) -> Scene: ...
def task_names() -> list[str]: ...
def control_modes() -> list[str]: ...

class Controller(_Pybind11Object):
    def __init__(
        self,
        world: World,
        mode: str = "pd_joint_delta_pos",
        tool_link: _Link | None = None,
        finger_joint: _Link | None = None,
        control_rate: float = 20.0,
    ) -> None: ...
    @property
    def action_size(self) -> int: ...
    @property
    def action_low(self) -> _Array: ...
    @property
    def action_high(self) -> _Array: ...
    @property
    def steps_per_action(self) -> int: ...
    @property
    def targets(self) -> _Array: ...
    def step(self, action: _Vector) -> None: ...

def task_params(name: str) -> dict[str, dict[str, Any]]: ...
def run_task(
    name: str,
    model: Model,
    tool_link: str = "panda_hand_tcp",
    finger_joint: str = "panda_finger_joint1",
    seed_begin: int = 0,
    seed_end: int = 100,
    params: dict[str, float] = {},
    out: str = "out",
    jobs: int = 1,
    shard: str = "1/1",
    resume: bool = False,
    log: bool = False,
    fps: int = 30,
) -> dict[str, Any]: ...
def run_scenes(
    paths: Sequence[str],
    out: str = "out",
    jobs: int = 0,
    resume: bool = False,
    tolerance: float | None = None,
    allow_large: bool = False,
    video: bool = False,
) -> list[_SceneReport]: ...
