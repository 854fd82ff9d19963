// Checking a loaded scene against its robot: joint-value counts, finite values within the limits, link names.
#include <cmath>

#include "io/text_format.h"
#include "scenes/scene_loader.h"
#include "scenes/yaml_fields.h"

namespace scenes {
namespace {


struct Checker {
  const SceneDef& scene;
  const robot::Model& model;

  [[noreturn]] void fail(SourceMark at, const std::string& message) const {
    throw SceneError(scene.source, at, message);
  }

  std::string jointNames() const {
    std::vector<std::string> names;
    for (const int j : model.movableJoints()) names.push_back(model.joints()[static_cast<std::size_t>(j)].name);
    return yaml_fields::joinNames(names);
  }

  // one value per degree of freedom, each finite and (if `limits`) within its joint's limits
  void jointValues(const Eigen::VectorXd& q, SourceMark whole, const std::vector<SourceMark>& each,
                   const std::string& what, bool limits) const {
    if (q.size() != model.dof())
      fail(whole, what + ": expected " + std::to_string(model.dof()) + " joint values, got " +
                      std::to_string(q.size()) + " (" + model.name() + "'s joints in q order: " + jointNames() + ")");
    for (int i = 0; i < model.dof(); ++i) {
      const robot::Joint& joint =
          model.joints()[static_cast<std::size_t>(model.movableJoints()[static_cast<std::size_t>(i)])];
      const SourceMark at = static_cast<std::size_t>(i) < each.size() ? each[static_cast<std::size_t>(i)] : whole;
      const double v = q[i];
      if (!std::isfinite(v))
        fail(at, what + ": joint '" + joint.name + "' value " + io::formatShortest(v) + " is not a finite number");
      if (limits && joint.limited() && (v < joint.lower || v > joint.upper))
        fail(at, what + ": joint '" + joint.name + "' value " + io::formatShortest(v) + " is outside its limits [" +
                     io::formatShortest(joint.lower) + ", " + io::formatShortest(joint.upper) + "]");
    }
  }

  // the joints a velocity case names: movable joints of the robot, each named once, values finite, held
  // positions within the limits
  void commands(const CaseDef& c, const std::string& prefix) const {
    std::vector<std::string> movable;
    for (const int j : model.movableJoints()) movable.push_back(model.joints()[static_cast<std::size_t>(j)].name);
    std::vector<const JointCommand*> seen;
    const auto check = [&](const std::vector<JointCommand>& list, const char* key, bool positions) {
      for (const JointCommand& cmd : list) {
        const std::string where = prefix + ": velocity." + key;
        const int ji = model.findJoint(cmd.joint);
        if (ji < 0 || model.joints()[static_cast<std::size_t>(ji)].q_index < 0) {
          const std::string hint = yaml_fields::didYouMean(cmd.joint, movable);
          fail(cmd.mark, where + ": no movable joint " + yaml_fields::quoted(cmd.joint) + " in " + model.name() +
                             (hint.empty() ? " (movable joints: " + jointNames() + ")" : hint));
        }
        if (model.joints()[static_cast<std::size_t>(ji)].mimics())
          fail(cmd.mark, where + ": joint " + yaml_fields::quoted(cmd.joint) + " mimics joint " +
                             yaml_fields::quoted(model.joints()[static_cast<std::size_t>(ji)].mimic->joint) +
                             "; give its leader the command");
        for (const JointCommand* other : seen)
          if (other->joint == cmd.joint)
            fail(cmd.mark, where + ": joint '" + cmd.joint + "' is already given a command at line " +
                               std::to_string(other->mark.line) + "; give each joint one of qvel, q or free");
        seen.push_back(&cmd);
        const robot::Joint& joint = model.joints()[static_cast<std::size_t>(ji)];
        if (!std::isfinite(cmd.value))
          fail(cmd.value_mark, where + ": joint '" + joint.name + "' value " + io::formatShortest(cmd.value) +
                                   " is not a finite number");
        if (positions && joint.limited() && (cmd.value < joint.lower || cmd.value > joint.upper))
          fail(cmd.value_mark, where + ": joint '" + joint.name + "' value " + io::formatShortest(cmd.value) +
                                   " is outside its limits [" + io::formatShortest(joint.lower) + ", " +
                                   io::formatShortest(joint.upper) + "]");
      }
    };
    check(c.velocities, "qvel", false);
    check(c.holds, "q", true);
    check(c.free, "free", false);
  }

  void oneCase(const CaseDef& c) const {
    const std::string prefix = "case '" + c.name + "'";
    switch (c.mode) {
      case CaseMode::Set:
      case CaseMode::Drive:
        jointValues(c.q, c.q_mark, c.q_value_marks, prefix + ": " + caseModeName(c.mode), true);
        break;
      case CaseMode::Trajectory:
        if (c.waypoints.empty()) fail(c.q_mark, prefix + ": a trajectory needs at least one waypoint");
        for (std::size_t k = 0; k < c.waypoints.size(); ++k) {
          const Waypoint& w = c.waypoints[k];
          jointValues(w.q, w.mark, w.q_value_marks, prefix + ": waypoint " + std::to_string(k + 1), true);
        }
        break;
      case CaseMode::Passive:
        jointValues(c.q, c.q_mark, c.q_value_marks, prefix + ": passive q", true);
        if (c.qvel.size() > 0) jointValues(c.qvel, c.qvel_mark, c.qvel_value_marks, prefix + ": passive qvel", false);
        break;
      case CaseMode::Velocity: commands(c, prefix); break;
    }
    if (c.start.size() > 0) jointValues(c.start, c.start_mark, c.start_value_marks, prefix + ": start", true);
  }

  void links() const {
    std::vector<std::string> known;
    for (const robot::Link& link : model.links()) known.push_back(link.name);
    const std::vector<std::string>& wanted = scene.output.links;
    for (std::size_t i = 0; i < wanted.size(); ++i) {
      if (model.findLink(wanted[i]) >= 0) continue;
      const SourceMark at = i < scene.output.link_marks.size() ? scene.output.link_marks[i] : SourceMark{};
      const std::string hint = yaml_fields::didYouMean(wanted[i], known);
      fail(at, "output.links: no link " + yaml_fields::quoted(wanted[i]) + " in " + model.name() +
                   (hint.empty() ? " (links: " + yaml_fields::joinNames(known) + ")" : hint));
    }
  }
};

}  // namespace

int driveIndex(const robot::Model& model, const std::string& joint) {
  for (int qi = 0; qi < model.dof(); ++qi)
    if (model.joints()[static_cast<std::size_t>(model.movableJoints()[static_cast<std::size_t>(qi)])].name == joint)
      return qi;
  return -1;
}

void checkSceneAgainstModel(const SceneDef& scene, const robot::Model& model) {
  const Checker checker{scene, model};
  try {
    model.requireOneValuePerJoint("a scene");
  } catch (const robot::ModelError& e) {
    checker.fail(scene.robot_mark, e.what());
  }
  if (!scene.world.fixed_base && !(model.rootBodyMass() > 0.0))
    checker.fail(scene.fixed_base_mark, "fixed_base: false needs a root with mass, and " + model.name() +
                                            "'s root link '" + model.links()[model.rootLink()].name +
                                            "' and the links fixed to it have none");
  for (const CaseDef& c : scene.cases) checker.oneCase(c);
  checker.links();
  for (const SceneDrive& d : scene.drives)
    if (driveIndex(model, d.joint) < 0)
      checker.fail(d.mark, "drives: '" + d.joint + "' is not a joint of q (" + checker.jointNames() + ")");
}

}  // namespace scenes
