// The homework's Fig. 1 for the default job: the toy arm rendered at each test configuration from one camera that
// frames its whole reachable workspace, one PNG per configuration plus a captioned contact sheet.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/model/model.h"

namespace drawing {

/// Renders `model` at every configuration of `qs` and writes, each atomically, into `out_dir`:
/// fig1_1.png ... fig1_N.png (one per configuration, 480x400), fig1.png (the contact sheet, captioned
/// "qpos [a, b, c]") and fig1.json (the shared camera, see render::cameraJson). Returns the paths written,
/// in that order. @throws robot::ModelError for a bad configuration, render::RenderError on a rendering
/// failure, io::OutputError when a file cannot be written.
std::vector<std::string> writeFig1(const robot::Model& model, const std::vector<Eigen::VectorXd>& qs,
                                   const std::string& out_dir);

}  // namespace drawing
