// The scenes built into the executable: the default job, run by `robosandbox run` without arguments.
#pragma once

#include <string>

namespace scenes {

/// The text of scenes/examples/toy_arm_fig2.yaml, compiled in: the homework's Fig. 2 configurations of the toy arm.
const std::string& builtinFig2Scene();

}  // namespace scenes
