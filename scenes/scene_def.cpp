#include "scenes/scene_def.h"

namespace scenes {

const char* caseModeName(CaseMode mode) {
  switch (mode) {
    case CaseMode::Set:
      return "set";
    case CaseMode::Drive:
      return "drive";
    case CaseMode::Trajectory:
      return "trajectory";
    case CaseMode::Passive:
      return "passive";
    case CaseMode::Velocity:
      return "velocity";
  }
  return "?";
}

const char* interpolationName(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::Linear:
      return "linear";
    case Interpolation::Cubic:
      return "cubic";
  }
  return "?";
}

}  // namespace scenes
