// The robosandbox subcommands. Each adds itself to the app and, when chosen, runs and returns its exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace tools {

/// What a chosen subcommand runs; returns the process exit code.
using CommandAction = std::function<int()>;

/// `robosandbox urdf ROBOT [-o FILE]`: writes a built-in robot's generated URDF.
CommandAction addUrdfCommand(CLI::App& app);
/// `robosandbox check FILE.urdf`: loads a URDF with every check and prints a summary.
CommandAction addCheckCommand(CLI::App& app);
/// `robosandbox fk [--robot R] --qpos Q [--json]`: analytic poses of every link.
CommandAction addFkCommand(CLI::App& app);
/// `robosandbox ik [--robot R] [--link L] --pose X,Y,Z,QW,QX,QY,QZ | --targets FILE.csv [...]`: inverse kinematics.
CommandAction addIkCommand(CLI::App& app);
/// `robosandbox collide [--robot R] --qpos Q [--scene S.yaml] [--json]`: collisions of a configuration.
CommandAction addCollideCommand(CLI::App& app);
/// `robosandbox plan [--robot R] [--scene S.yaml] --goal-qpos Q | --goal-pose P [-o PLAN.yaml]`: motion planning.
CommandAction addPlanCommand(CLI::App& app);
/// robosandbox task: a manipulation task's scripted solution over many seeds, and its success report.
CommandAction addTaskCommand(CLI::App& app);
/// `robosandbox sim [--robot R] --qpos Q [--steps N] [--json]`: poses read back from Bullet after driving to Q.
CommandAction addSimCommand(CLI::App& app);
/// `robosandbox run`: the built-in default job (the homework's Fig. 2, simulated and checked).
CommandAction addRunCommand(CLI::App& app);
/// `robosandbox render [--robot R] --qpos Q [--out F] [--depth F] [--segmentation F] [...]`: off-screen PNGs.
CommandAction addRenderCommand(CLI::App& app);
/// `robosandbox so3 (--quat Q | --exp W | --compose A B | --mid P Q) [--json]`: rotation arithmetic.
CommandAction addSo3Command(CLI::App& app);
/// `robosandbox jacobian --link NAME --qpos Q [--frame space|body] [--json]`: a link's twist Jacobian.
CommandAction addJacobianCommand(CLI::App& app);
/// `robosandbox velocity --link NAME [--point X,Y,Z] --qpos Q --qvel V [--json]`: a point's velocity.
CommandAction addVelocityCommand(CLI::App& app);
/// robosandbox dynamics: inverse or forward dynamics, mass matrix, gravity and Coriolis torques, energies.
CommandAction addDynamicsCommand(CLI::App& app);
/// `robosandbox workspace [--robot R] [--link NAME] [--samples N] [--out DIR] [--json]`: the reachable workspace.
CommandAction addWorkspaceCommand(CLI::App& app);

/// `robosandbox replay OUT/SCENE [--case C] [--camera NAME] --video FILE.mp4`: a logged case drawn again.
CommandAction addReplayCommand(CLI::App& app);
/// `robosandbox gltf [--robot R] [--qpos Q] -o FILE.glb` or `robosandbox gltf OUT/SCENE [--case C] -o FILE.glb`: the
/// robot's visuals as binary glTF 2.0, at q or with a logged case as an animation.
CommandAction addGltfCommand(CLI::App& app);
/// `robosandbox view OUT/SCENE [--case C] [-o FILE.html]`: one self-contained HTML file that plays a logged case
/// (its glTF, its deviation plot and a three.js player, all embedded).
CommandAction addViewCommand(CLI::App& app);

}  // namespace tools
