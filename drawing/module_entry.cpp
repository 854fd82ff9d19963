// The render module's entry points (see render_module.h): the drawing the command-line front end loads on demand.
#include "drawing/gltf_export.h"
#include "drawing/scene_plots.h"
#include "drawing/scene_snapshots.h"
#include "drawing/scene_video.h"
#include "drawing/fig1.h"
#include "drawing/render_job.h"
#include "drawing/module.h"
#include "drawing/replay_video.h"
#include "drawing/workspace_plots.h"

extern "C" __attribute__((visibility("default"))) const drawing::RenderModule* robosandbox_render_module() {
  static const drawing::RenderModule module{&drawing::renderJob,      &drawing::writeFig1,     &drawing::makeSnapshotWriter,
                                          &drawing::writeTopView,   &drawing::writeSideView, &drawing::writePerspectiveView,
                                          &drawing::makeVideoWriter,
                                          &drawing::replayVideo, &drawing::writeScenePlots,
                                          &drawing::writeGltf, &drawing::gltfBytes};
  return &module;
}
