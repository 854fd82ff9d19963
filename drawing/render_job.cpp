// The render command's drawing, in the render module: the robot at q from the job's camera (or one that frames
// it), the images it asks for, written atomically, and the camera as JSON.
#include <filesystem>
#include <memory>

#include "mesh/mesh_file.h"
#include "robot/kinematics/kinematics.h"
#include "robot/kinematics/lowest_point.h"
#include "io/atomic_file.h"
#include "render/camera_json.h"
#include "render/framing.h"
#include "render/figures/label_preview.h"
#include "image/png.h"
#include "render/process_heap.h"
#include "render/render_error.h"
#include "render/renderer.h"
#include "drawing/render_job.h"

namespace drawing {


std::vector<std::string> renderJob(const RenderJob& job) {
  const robot::Model& model = *job.model;
  const std::vector<robot::Pose> X_RL = robot::computeLinkPoses(model, job.q);
  std::vector<robot::Pose> X_WL = X_RL;
  for (robot::Pose& X : X_WL) X = job.X_WR * X;

  render::RenderOptions options;
  options.ground = job.ground;
  options.ground_height = job.ground_height;
  options.shadows = job.shadows;
  options.samples = job.samples;
  options.robot_folder = job.robot_folder;
  render::reserveRenderHeap();  // one frame, then exit: fault the memory it needs in at once
  render::Renderer renderer(model, options);
  if (job.base_auto) {  // the one base-lift rule: the lowest collision point at q onto the ground
    const robot::Pose X_WR = robot::liftOntoGround(model, job.X_WR, job.q, job.ground_height, &mesh::readMeshVertices);
    for (size_t i = 0; i < X_WL.size(); ++i) X_WL[i] = X_WR * X_RL[i];
  }

  render::CameraDef def;
  def.width = job.width;
  def.height = job.height;
  def.fov_y_deg = job.fov_y_deg;
  if (!job.position || !job.look_at) {
    render::FramingDef framing;
    framing.width = job.width;
    framing.height = job.height;
    framing.fov_y_deg = job.fov_y_deg;
    render::Aabb box = renderer.bounds(X_WL);
    if (box.empty()) box.extend(Eigen::Vector3d::Zero());
    // a link placed absurdly far (a URDF origin at 1e308 m) is the robot's problem, not the camera's
    constexpr double kFarthest = 1e12;  // m, as far as a scene camera may stand
    if (!(box.min.cwiseAbs().maxCoeff() <= kFarthest) || !(box.max.cwiseAbs().maxCoeff() <= kFarthest)) {
      std::size_t far = 0;
      for (std::size_t i = 1; i < X_WL.size(); ++i)
        if (!(X_WL[i].p.cwiseAbs().maxCoeff() <= X_WL[far].p.cwiseAbs().maxCoeff())) far = i;
      throw render::RenderError("link '" + model.links()[far].name + "' is at " +
                                robot::formatNumber(X_WL[far].p.stableNorm()) +
                                " m from the origin, beyond the 1e+12 m a camera can frame: the robot's file places it "
                                "there");
    }
    def = render::frameBox(box, framing);
    if (job.look_at) def.position = *job.look_at + (def.position - def.look_at), def.look_at = *job.look_at;
    if (job.position) def.position = *job.position;
  } else {
    def.position = *job.position;
    def.look_at = *job.look_at;
  }
  const render::Camera camera = render::Camera::create(def);

  render::RenderOutputs outputs;
  outputs.depth = !job.depth.empty();
  outputs.labels = !job.segmentation.empty();
  render::Frame frame;
  renderer.render(X_WL, camera, outputs, frame);

  // everything encoded, then written to temporary files, then renamed into place: a write that fails (a full disk,
  // /dev/full) leaves every earlier file of the set as it was
  std::vector<std::pair<std::string, std::string>> files = {{job.out, image::encodePng(frame.colour)}};
  if (outputs.depth) files.emplace_back(job.depth, image::encodePng(frame.depth));
  if (outputs.labels) {
    files.emplace_back(job.segmentation, image::encodePng(frame.labels));
    files.emplace_back(job.preview, image::encodePng(figures::colourLabels(frame.labels)));
  }
  files.emplace_back(job.json, render::cameraJson(camera, model));
  std::vector<std::unique_ptr<io::AtomicFileWriter>> writers;
  for (const auto& [path, bytes] : files) {
    writers.push_back(std::make_unique<io::AtomicFileWriter>(path));
    writers.back()->append(bytes);
  }
  std::vector<std::string> written;
  for (const auto& w : writers) {
    w->commit();
    written.push_back(w->path());
  }
  return written;
}

}  // namespace drawing
