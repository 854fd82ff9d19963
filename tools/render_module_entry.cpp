// The render module's entry points (see render_module.h): the drawing the command-line front end loads on demand.
#include "scenes/drawing/gltf_export.h"
#include "scenes/drawing/scene_plots.h"
#include "scenes/drawing/scene_snapshots.h"
#include "scenes/drawing/scene_video.h"
#include "tools/fig1.h"
#include "tools/render_job.h"
#include "tools/render_module.h"
#include "tools/replay_video.h"
#include "tools/workspace_plots.h"

extern "C" __attribute__((visibility("default"))) const tools::RenderModule* robosandbox_render_module() {
  static const tools::RenderModule module{&tools::renderJob,      &tools::writeFig1,     &drawing::makeSnapshotWriter,
                                          &tools::writeTopView,   &tools::writeSideView, &tools::writePerspectiveView,
                                          &drawing::makeVideoWriter,
                                          &tools::replayVideo, &drawing::writeScenePlots,
                                          &drawing::writeGltf, &drawing::gltfBytes};
  return &module;
}
