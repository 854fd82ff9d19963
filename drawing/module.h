// The interface of the drawing part of the command line (the render command's images, Fig. 1, scene snapshots, workspace plots),
// built as a module of its own, librobosandbox_render_module.so beside the executable, and loaded the first time
// a command draws something: the commands that draw nothing then start without OSMesa, LLVM and cairo
// (about 0.01 s instead of 0.1 s). Mesh files are read without it (mesh/).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "robot/analysis/workspace.h"
#include "robot/analysis/workspace_closed_form.h"
#include "drawing/gltf_export.h"
#include "scenes/snapshots.h"
#include "drawing/replay_video.h"

namespace drawing {

/// One `robosandbox render` job with its arguments checked: what to draw, from where, and which files to write.
struct RenderJob {
  const robot::Model* model = nullptr;
  Eigen::VectorXd q;                              ///< joint values, rad or m, movable joints in file order
  std::string robot_folder;                       ///< the URDF's folder, against which meshes resolve; "" for built-ins
  int width = 640, height = 480;                  ///< pixels
  double fov_y_deg = 40.0;                        ///< vertical field of view, degrees
  std::optional<Eigen::Vector3d> position;        ///< camera centre in W, metres; framed around the robot if not set
  std::optional<Eigen::Vector3d> look_at;         ///< point looked at in W, metres; the robot's centre if not set
  bool shadows = true;
  int samples = 4;                                ///< multisampling of the RGB image: 1 or 4
  std::string out, json;                          ///< the RGB PNG and the camera JSON
  std::string depth, segmentation, preview;       ///< the other images, each "" when not asked for
  robot::Pose X_WR;                               ///< the root link in the world
  bool base_auto = false;  ///< lift X_WR onto the ground by robot::liftOntoGround at q (the ground at z = 0 if none)
  bool ground = true;                             ///< draw the ground plane
  double ground_height = 0.0;                     ///< its z in the world, metres
};

/// The module's entry points.
struct RenderModule {
  /// Renders a job and writes its files atomically (a failed write takes back the ones before it); returns the
  /// paths written, the camera JSON last. @throws render::RenderError, io::OutputError.
  std::vector<std::string> (*render)(const RenderJob& job);
  /// drawing::writeFig1 (fig1.h).
  std::vector<std::string> (*write_fig1)(const robot::Model& model, const std::vector<Eigen::VectorXd>& qs,
                                         const std::string& out_dir);
  /// drawing::makeSnapshotWriter (drawing/scene_snapshots.h).
  scenes::SnapshotFn (*snapshot_writer)(const scenes::SceneDef& scene, const robot::Model& model,
                                        const std::string& folder);
  /// drawing::writeTopView (workspace_plots.h).
  std::string (*top_view)(const std::string& dir, const std::string& title, const robot::WorkspaceSamples& s,
                          const std::optional<robot::AnnularWorkspace>& closed);
  /// drawing::writeSideView (workspace_plots.h).
  std::string (*side_view)(const std::string& dir, const std::string& title, const robot::WorkspaceSamples& s,
                           const std::optional<robot::AnnularWorkspace>& closed);
  /// drawing::writePerspectiveView (workspace_plots.h).
  std::string (*perspective_view)(const std::string& dir, const std::string& title, const robot::Model& model,
                                  const Eigen::VectorXd& q, const robot::WorkspaceSamples& s);
  /// drawing::makeVideoWriter (drawing/scene_video.h).
  scenes::VideoFn (*video_writer)(const scenes::SceneDef& scene, const robot::Model& model, const std::string& folder);
  /// drawing::replayVideo (replay_video.h).
  long (*replay_video)(const ReplayJob& job);
  /// drawing::writeScenePlots (drawing/scene_plots.h).
  std::vector<std::string> (*scene_plots)(const scenes::SceneDef& scene, const std::string& folder);
  /// drawing::writeGltf (drawing/gltf_export.h).
  std::size_t (*write_gltf)(const drawing::GltfJob& job, const std::string& path);
  /// drawing::gltfBytes (drawing/gltf_export.h).
  std::string (*gltf_bytes)(const drawing::GltfJob& job);
};

}  // namespace drawing

/// The module's one exported symbol: its entry points.
extern "C" const drawing::RenderModule* robosandbox_render_module();
