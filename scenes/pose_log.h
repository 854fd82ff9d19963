// The pose logs of a scene run: link poses (CSV and JSON Lines) and joint states (CSV), formatted into memory
// buffers with the shortest exact text of every number, then written out whole.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/pose.h"

namespace scenes {

/// The CSV header of the link pose log.
extern const char* const kPoseLogCsvHeader;
/// The CSV header of the joint state log.
extern const char* const kJointLogCsvHeader;

/// One logged link pose: where the simulation has it and where the analytic model puts it.
struct PoseRecord {
  const std::string* scene;   ///< scene name
  const std::string* case_name;
  long step;                  ///< steps taken in the case when logged
  double time;                ///< s of simulated time in the case
  const std::string* link;
  const robot::Pose* simulated;  ///< X_WL read back from Bullet
  const robot::Pose* analytic;   ///< X_WL of the analytic model, or null if not compared
  double position_error;         ///< m (0 if not compared)
  double rotation_error;         ///< rad (0 if not compared)
};

/// Growing text buffers of one scene's logs. Appending allocates only when a buffer grows.
class PoseLog {
 public:
  PoseLog();
  /// Appends one link pose to the CSV and JSON Lines buffers.
  void addPose(const PoseRecord& r);
  /// Appends one joint's state: position (rad or m), velocity (rad/s or m/s) and the motor target (NaN: none).
  void addJoint(const std::string& scene, const std::string& case_name, long step, double time,
                const std::string& joint, double position, double velocity, double target);
  /// The link pose log as CSV, header included.
  const std::string& posesCsv() const { return poses_csv_; }
  /// The link pose log as JSON Lines.
  const std::string& posesJsonl() const { return poses_jsonl_; }
  /// The joint state log as CSV, header included.
  const std::string& jointsCsv() const { return joints_csv_; }

 private:
  std::string poses_csv_, poses_jsonl_, joints_csv_;
};

/// Appends the shortest text that reads back as exactly `v` ("0" for both zeros, "nan", "inf", "-inf").
void appendNumber(std::string& out, double v);
/// Appends `text` as a JSON string literal, with quotes and escapes.
void appendJsonString(std::string& out, const std::string& text);
/// Appends `text` as a CSV field, quoted if it holds a comma, quote or line break.
void appendCsvField(std::string& out, const std::string& text);

}  // namespace scenes
