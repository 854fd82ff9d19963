// The robosandbox Python module (robosandbox._robosandbox): the sandbox's libraries as Python objects, with numpy
// arrays for vectors and matrices. The package's __init__.py re-exports it and adds the pose-log reader.
#include "python/src/bindings.h"

PYBIND11_MODULE(_robosandbox, m) {
  m.doc() = "robosandbox: robots described, simulated, rendered and checked (SI units; quaternions w, x, y, z).";
  pyrobosandbox::bindErrors(m);
  pyrobosandbox::bindPose(m);
  pyrobosandbox::bindModel(m);
  pyrobosandbox::bindBuilder(m);
  pyrobosandbox::bindKinematics(m);
  pyrobosandbox::bindInverseKinematics(m);
  pyrobosandbox::bindSimulation(m);
  pyrobosandbox::bindCollision(m);
  pyrobosandbox::bindPlanning(m);
  pyrobosandbox::bindRendering(m);
  pyrobosandbox::bindScenes(m);
  pyrobosandbox::bindTasks(m);
  pyrobosandbox::bindControl(m);
}
