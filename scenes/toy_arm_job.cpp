#include "scenes/toy_arm_job.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "robot/kinematics.h"
#include "robot/toy_arm.h"

namespace scenes {
namespace {

// the shortest text that reads back as the same double
std::string num(double v) {
  if (v == 0.0) return "0";
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return std::string(buf, end);
}

}  // namespace

std::vector<JobCase> toyArmJobCases() {
  return {{{0, 0, 0}},
          {{0, 0, 0.7}},
          {{0, M_PI / 4, 0.7}},
          {{0.1 * M_PI, 0.2 * M_PI, -0.3}},
          {{1.25 * M_PI, -M_PI / 3, -0.6}}};
}

JobResult runToyArmJob(const robot::Model& model, const std::vector<JobCase>& cases, double tolerance,
                       double settle_time, const sim::WorldConfig& config) {
  JobResult result;
  result.tolerance = tolerance;
  robot::KinematicsData fk(model);
  int index[robot::kToyArmFigureLinks.size()];
  for (size_t k = 0; k < robot::kToyArmFigureLinks.size(); ++k) {
    index[k] = model.findLink(robot::kToyArmFigureLinks[k]);
    if (index[k] < 0)
      throw robot::ModelError(std::string("robot has no link '") + robot::kToyArmFigureLinks[k] + "'");
  }
  for (const JobCase& jc : cases) {
    CaseResult cr;
    cr.q = jc.q;
    // a fresh world per case: start at q = 0 and let the motors carry the arm to q under gravity
    sim::World world(model, config);
    cr.drive = world.driveTo(jc.q, settle_time);
    const std::vector<robot::Pose>& X_sim = world.readLinkPoses();
    robot::forwardKinematics(model, jc.q, fk);
    const std::array<robot::Pose, 7> X_cf = robot::toyArmClosedFormPoses(jc.q);
    for (size_t k = 0; k < robot::kToyArmFigureLinks.size(); ++k) {
      LinkCheck lc{robot::kToyArmFigureLinks[k], X_sim[index[k]], fk.X_WL[index[k]], X_cf[k], 0, 0};
      lc.position_error = std::max({robot::translationDistance(lc.simulated, lc.analytic),
                                    robot::translationDistance(lc.simulated, lc.closed_form),
                                    robot::translationDistance(lc.analytic, lc.closed_form)});
      lc.rotation_error = std::max({robot::rotationDistance(lc.simulated, lc.analytic),
                                    robot::rotationDistance(lc.simulated, lc.closed_form),
                                    robot::rotationDistance(lc.analytic, lc.closed_form)});
      result.max_position_error = std::max(result.max_position_error, lc.position_error);
      result.max_rotation_error = std::max(result.max_rotation_error, lc.rotation_error);
      cr.links.push_back(lc);
    }
    result.cases.push_back(std::move(cr));
  }
  return result;
}

std::string formatFigureBlock(const CaseResult& c) {
  std::string s = "Test with qpos: " + formatQpos(c.q) + ".\n";
  for (const LinkCheck& l : c.links) s += "Link " + l.link + "'s pose is: " + robot::formatPose(l.simulated) + ".\n";
  return s;
}

std::string poseLogCsv(const JobResult& r) {
  std::string s =
      "case,q1,q2,q3,link,x,y,z,qw,qx,qy,qz,fk_x,fk_y,fk_z,fk_qw,fk_qx,fk_qy,fk_qz,position_error_m,"
      "rotation_error_rad\n";
  for (size_t ci = 0; ci < r.cases.size(); ++ci) {
    const CaseResult& c = r.cases[ci];
    for (const LinkCheck& l : c.links) {
      const Eigen::Quaterniond qs = l.simulated.quaternion(), qa = l.analytic.quaternion();
      s += std::to_string(ci) + "," + num(c.q[0]) + "," + num(c.q[1]) + "," + num(c.q[2]) + "," + l.link;
      for (double v : {l.simulated.p.x(), l.simulated.p.y(), l.simulated.p.z(), qs.w(), qs.x(), qs.y(), qs.z(),
                       l.analytic.p.x(), l.analytic.p.y(), l.analytic.p.z(), qa.w(), qa.x(), qa.y(), qa.z(),
                       l.position_error, l.rotation_error})
        s += "," + num(v);
      s += "\n";
    }
  }
  return s;
}

std::string poseLogJsonl(const JobResult& r) {
  std::string s;
  auto vec = [](std::initializer_list<double> v) {
    std::string t = "[";
    bool first = true;
    for (double x : v) {
      t += (first ? "" : ", ") + num(x);
      first = false;
    }
    return t + "]";
  };
  for (size_t ci = 0; ci < r.cases.size(); ++ci) {
    const CaseResult& c = r.cases[ci];
    for (const LinkCheck& l : c.links) {
      const Eigen::Quaterniond qs = l.simulated.quaternion(), qa = l.analytic.quaternion();
      s += "{\"case\": " + std::to_string(ci) + ", \"qpos\": " + vec({c.q[0], c.q[1], c.q[2]}) + ", \"link\": \"" +
           l.link + "\", \"position\": " + vec({l.simulated.p.x(), l.simulated.p.y(), l.simulated.p.z()}) +
           ", \"quaternion\": " + vec({qs.w(), qs.x(), qs.y(), qs.z()}) +
           ", \"fk_position\": " + vec({l.analytic.p.x(), l.analytic.p.y(), l.analytic.p.z()}) +
           ", \"fk_quaternion\": " + vec({qa.w(), qa.x(), qa.y(), qa.z()}) +
           ", \"position_error_m\": " + num(l.position_error) + ", \"rotation_error_rad\": " + num(l.rotation_error) +
           "}\n";
    }
  }
  return s;
}

}  // namespace scenes
