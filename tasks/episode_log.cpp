#include "tasks/episode_log.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>

#include "io/atomic_file.h"
#include "scenes/log_files.h"
#include "scenes/summary_fields.h"
#include "tasks/task_report.h"

namespace tasks {

world::CameraDef episodeCamera() {
  world::CameraDef c;
  c.name = "front";
  c.position = Eigen::Vector3d(1.4, -1.0, 0.8);
  c.look_at = Eigen::Vector3d(0.45, 0.0, 0.12);
  return c;
}

EpisodeLog::EpisodeLog(const std::string& folder, const std::string& task, unsigned seed, const std::string& robot,
                       int every)
    : folder_(folder), task_(task), robot_(robot), seed_(seed), every_(std::max(1, every)),
      files_(std::make_unique<scenes::LogFiles>(folder, true, true)),
      log_(std::make_unique<scenes::PoseLog>(*files_)) {}

EpisodeLog::~EpisodeLog() = default;

void EpisodeLog::record(sim::World& world, long step, const Eigen::VectorXd& targets) {
  if (step % every_ == 0) log(world, step, targets);
}

void EpisodeLog::log(sim::World& world, long step, const Eigen::VectorXd& targets) {
  const robot::Model& model = world.model();
  const std::string& scene = task_;
  static const std::string kCase = kEpisodeCase, kGround = "ground";
  const double time = world.time();
  const std::vector<robot::Pose>& X_WL = world.readLinkPoses();
  for (std::size_t li = 0; li < X_WL.size(); ++li)
    log_->addPose({&scene, &kCase, step, time, &model.links()[li].name, &X_WL[li], nullptr, 0, 0});
  const std::vector<robot::Pose>& X_WB = world.readBodyPoses();
  body_names_.resize(X_WB.size());
  for (std::size_t bi = 0; bi < X_WB.size(); ++bi) {
    if (body_names_[bi].empty()) body_names_[bi] = "body/" + world.rigidBodies()[bi].name;
    log_->addPose({&scene, &kCase, step, time, &body_names_[bi], &X_WB[bi], nullptr, 0, 0});
  }
  const Eigen::VectorXd q = world.jointPositions(), qdot = world.jointVelocities();
  for (int qi = 0; qi < model.dof(); ++qi) {
    const auto ji = static_cast<std::size_t>(model.movableJoints()[static_cast<std::size_t>(qi)]);
    const robot::Joint& joint = model.joints()[ji];
    // the effort of the step that led here (none at step 0)
    log_->addJoint(scene, kCase, step, time, joint.name, q[qi], qdot[qi], targets[qi],
                   step > 0 ? world.jointEffort(qi) : std::numeric_limits<double>::quiet_NaN());
  }
  world.readContacts(contacts_);
  const auto name = [&](const sim::ContactSide& s) -> const std::string& {
    if (s.kind == sim::ContactSide::Kind::Link) return model.links()[static_cast<std::size_t>(s.index)].name;
    if (s.kind == sim::ContactSide::Kind::Body) return body_names_[static_cast<std::size_t>(s.index)];
    return kGround;
  };
  for (const sim::ContactPoint& c : contacts_)
    log_->addContact(scene, kCase, step, time, name(c.a), name(c.b), c.p_W, c.n_W, c.normal_force, c.friction_force);
  last_ = step;
}

void EpisodeLog::end(sim::World& world, long steps, const Eigen::VectorXd& targets) {
  if (last_ != steps) log(world, steps, targets);
  steps_ = steps;
  bodies_ = world.rigidBodies();
  ground_ = world.config().ground;
}

void EpisodeLog::finish(const EpisodeOutcome& outcome) {
  log_->flush();
  files_->commit();
  using Json = nlohmann::ordered_json;
  Json j;
  j["scene"] = task_;
  j["robot"] = robot_;
  j["task"] = task_;
  j["seed"] = seed_;
  j["steps"] = steps_;
  j["log_every"] = every_;
  j["outcome"] = Json::parse(outcomeJson(outcome));
  scenes::putDrawnWorld(j, {episodeCamera()}, bodies_, ground_);
  io::writeFileAtomically(folder_ + "/summary.json", j.dump(2) + "\n", io::ExistingPath::Replace);
}

}  // namespace tasks
