// Reading a scene run's pose log back: one case's logged link and body poses from poses.csv, with the poses at any
// time in between (for replays that draw a case again without simulating it).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "io/located_error.h"
#include "robot/math/pose.h"

namespace scenes {

/// A pose log that cannot be read: "PATH:LINE: what" (or "PATH: what").
class PoseLogError : public io::LocatedError {
 public:
  using io::LocatedError::LocatedError;
};

/// One case's logged poses: every name the log gives (links, then `body/NAME`), and at each logged step the time
/// and the simulated pose of each name (X_WL or X_WB, metres, world frame).
struct CaseTrack {
  std::vector<std::string> names;                ///< in the order of the case's first logged step
  std::vector<long> steps;                       ///< the logged steps, ascending
  std::vector<double> times;                     ///< s, per logged step
  std::vector<std::vector<robot::Pose>> poses;   ///< [logged step][name]
  /// per logged step, the largest deviation from the analytic model over its rows, m and rad (0 where none
  /// was compared)
  std::vector<double> max_position_error, max_rotation_error;

  /// The index of `name` in names, or -1.
  int find(const std::string& name) const;
  /// The poses at time t (s), one per name: between two logged times the positions interpolated linearly and the
  /// rotations by slerp, exact at a logged time, the first or last logged poses outside the logged span.
  /// `out` is resized to names.size().
  void posesAt(double t, std::vector<robot::Pose>& out) const;
};

/// One case's logged joint states (joints.csv): every joint named, and at each logged step their values.
struct JointTrack {
  std::vector<std::string> joints;              ///< in the order of the case's first logged step
  std::vector<long> steps;                      ///< the logged steps, ascending
  std::vector<double> times;                    ///< s, per logged step
  /// [logged step][joint]: position (rad or m), velocity (rad/s or m/s), the motor's target (NaN: none) and the
  /// effort applied in the step before (N m or N; NaN: none)
  std::vector<std::vector<double>> position, velocity, target, effort;
};

/// Reads case `case_name` of a joints.csv. @throws PoseLogError as readCaseTrack.
JointTrack readJointTrack(const std::string& csv_path, const std::string& case_name);
/// Every case of a joints.csv, in one pass, in the order they first appear. @throws PoseLogError as readCaseTrack.
std::vector<std::pair<std::string, JointTrack>> readJointTracks(const std::string& csv_path);

/// The cases of a poses.csv, in the order they first appear. @throws PoseLogError naming the file and line.
std::vector<std::string> loggedCases(const std::string& csv_path);

/// Reads case `case_name` of a poses.csv (the file `robosandbox run` writes). @throws PoseLogError naming the file
/// and line for a missing file, a wrong header, a malformed row, a step logged with other names than the first,
/// or a case it does not hold (listing those it holds).
CaseTrack readCaseTrack(const std::string& csv_path, const std::string& case_name);
/// Every case of a poses.csv, in one pass, in the order they first appear. @throws PoseLogError as readCaseTrack.
std::vector<std::pair<std::string, CaseTrack>> readCaseTracks(const std::string& csv_path);

}  // namespace scenes
