// libFuzzer target: URDF text into the loader. The loader's contract is that any text either becomes a model or
// is refused with robot::ModelError; any other exception, a crash or a sanitizer report is a finding. A model
// that loads must also survive the writer and load again from what the writer wrote (the round trip), with the
// same number of links, joints and degrees of freedom.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "robot/model/model.h"
#include "robot/urdf/urdf_loader.h"
#include "robot/urdf/urdf_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  robot::UrdfLoadOptions options;
  options.folder = "/nonexistent";  // mesh names resolve nowhere: the fuzzer never reads the machine's files
  std::vector<robot::UrdfWarning> warnings;
  robot::Model model;
  try {
    model = robot::loadUrdfString(xml, "fuzz.urdf", options, &warnings);
  } catch (const robot::ModelError&) {
    return 0;  // refused with a message: the contract
  }
  for (const robot::UrdfWarning& w : warnings) (void)robot::formatWarning("fuzz.urdf", w);
  const robot::Model again = robot::loadUrdfString(robot::writeUrdf(model), "written.urdf", options);
  if (again.links().size() != model.links().size() || again.joints().size() != model.joints().size() ||
      again.dof() != model.dof())
    std::abort();  // the writer lost or invented a part of the robot
  return 0;
}
