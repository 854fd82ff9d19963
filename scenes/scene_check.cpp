// Checking a loaded scene against its robot: joint-value counts, finite values within the limits, link names.
#include <cmath>

#include "scenes/scene_loader.h"
#include "scenes/yaml_fields.h"

namespace scenes {
namespace {

using yaml_fields::formatShortest;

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
        fail(at, what + ": joint '" + joint.name + "' value " + formatShortest(v) + " is not a finite number");
      if (limits && joint.limited() && (v < joint.lower || v > joint.upper))
        fail(at, what + ": joint '" + joint.name + "' value " + formatShortest(v) + " is outside its limits [" +
                     formatShortest(joint.lower) + ", " + formatShortest(joint.upper) + "]");
    }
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

void checkSceneAgainstModel(const SceneDef& scene, const robot::Model& model) {
  const Checker checker{scene, model};
  for (const CaseDef& c : scene.cases) checker.oneCase(c);
  checker.links();
}

}  // namespace scenes
