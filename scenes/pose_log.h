// The pose logs of a scene run: link poses (CSV and JSON Lines) and joint states (CSV), formatted into memory
// buffers with the shortest exact text of every number, kept whole or handed to a sink in chunks.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "robot/math/pose.h"

namespace scenes {

/// The CSV header of the link pose log.
extern const char* const kPoseLogCsvHeader;
/// The CSV header of the joint state log.
extern const char* const kJointLogCsvHeader;
/// The CSV header of the contact log.
extern const char* const kContactLogCsvHeader;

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

/// A number's log text, formatted once for both logs: what appendNumber writes.
struct NumberText {
  char text[32];           ///< the characters, not NUL-terminated (the longest double takes 24)
  unsigned char size = 0;  ///< how many of them
  /// Formats `v`.
  void set(double v);
};

/// The three texts of a pose log.
enum class LogStream { PosesCsv, PosesJsonl, JointsCsv, ContactsCsv };
/// How many LogStreams there are.
constexpr int kLogStreams = 4;

/// Receives a PoseLog's text in chunks, in order within each stream, as its buffers fill. Called from the step
/// loop, so it must not throw: a sink keeps its first error for its owner to report after the run.
class LogSink {
 public:
  virtual ~LogSink() = default;
  /// Takes the next chunk of `stream`.
  virtual void write(LogStream stream, std::string_view text) noexcept = 0;
  /// Whether a write has failed (the logs can no longer be complete): a run stops at its next logged step.
  virtual bool failed() const noexcept { return false; }
};

/// Text buffers of one scene's logs: kept whole in memory, or, with a sink, handed to it whenever a buffer
/// passes its chunk size and reused, so memory stays flat however long the run. Appending allocates only when
/// a buffer grows.
class PoseLog {
 public:
  /// Keeps all text in memory (the accessors below return it whole).
  PoseLog();
  /// Hands the text to `sink` (which must outlive the log) in chunks of about `chunk_bytes`; call flush() at
  /// the end. The accessors then return only the text not yet handed over.
  /// The buffers come from the last streaming log this thread finished, if any, so that a worker running scene
  /// after scene reuses the same memory instead of faulting in fresh pages for every scene.
  explicit PoseLog(LogSink& sink, std::size_t chunk_bytes = std::size_t{1} << 18);
  /// A streaming log leaves its buffers to the thread's next one.
  ~PoseLog();
  /// Takes over `o`'s text and sink; `o` is left without a sink.
  PoseLog(PoseLog&& o) noexcept;
  /// Not assignable: assigning over a streaming log would drop the text it has not handed over.
  PoseLog& operator=(PoseLog&&) = delete;
  /// Hands every buffered text to the sink, if there is one.
  void flush();
  /// Whether the sink has failed to take some text (never without a sink).
  bool failed() const noexcept { return sink_ != nullptr && sink_->failed(); }
  /// Appends one link pose to the CSV and JSON Lines buffers.
  void addPose(const PoseRecord& r);
  /// Appends one joint's state: position (rad or m), velocity (rad/s or m/s), the motor target (NaN: none) and
  /// the effort applied in the step before (N m or N: motor and feed-forward; NaN: none).
  void addJoint(const std::string& scene, const std::string& case_name, long step, double time,
                const std::string& joint, double position, double velocity, double target, double effort);
  /// Appends one contact point: the two sides as poses.csv names them (a link, `body/NAME` or `ground`), the
  /// point and the unit normal from b towards a in the world frame (m), the normal and friction forces (N).
  void addContact(const std::string& scene, const std::string& case_name, long step, double time,
                  const std::string& a, const std::string& b, const Eigen::Vector3d& p_W, const Eigen::Vector3d& n_W,
                  double normal_force, double friction_force);
  /// The link pose log as CSV, header included.
  const std::string& posesCsv() const { return poses_csv_; }
  /// The link pose log as JSON Lines.
  const std::string& posesJsonl() const { return poses_jsonl_; }
  /// The joint state log as CSV, header included.
  const std::string& jointsCsv() const { return joints_csv_; }
  /// The contact log as CSV, header included.
  const std::string& contactsCsv() const { return contacts_csv_; }

 private:
  // hands every buffer holding at least `threshold` bytes to the sink
  void spill(std::size_t threshold);
  // the texts of the step and time of the rows to come
  void setStepText(long step, double time);
  // writes a CSV row's first fields, "SCENE,CASE,STEP,TIME,", the step and time those of setStepText
  char* putCsvKey(char* p, const std::string& scene, const std::string& case_name) const;
  // room for one row whose names have `name_chars` characters in all
  char* rowSpace(std::size_t name_chars);
  std::string poses_csv_, poses_jsonl_, joints_csv_, contacts_csv_;
  std::vector<char> row_;  // a row as it is put together
  // the time and step of the last row, which the other links of its step share
  double last_time_ = -1.0;
  long last_step_ = -1;
  NumberText last_time_text_, last_step_text_;
  LogSink* sink_ = nullptr;
  std::size_t chunk_bytes_ = 0;
};

/// Appends the shortest text that reads back as exactly `v` ("0" for both zeros, "nan", "inf", "-inf").
void appendNumber(std::string& out, double v);
/// Appends `text` as a CSV field, quoted if it holds a comma, quote or line break.
void appendCsvField(std::string& out, const std::string& text);

}  // namespace scenes
