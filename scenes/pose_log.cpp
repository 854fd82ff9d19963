#include "scenes/pose_log.h"


#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include "io/text_format.h"

namespace scenes {

const char* const kPoseLogCsvHeader =
    "scene,case,step,time,link,x,y,z,qw,qx,qy,qz,fk_x,fk_y,fk_z,fk_qw,fk_qx,fk_qy,fk_qz,position_error_m,"
    "rotation_error_rad\n";
const char* const kJointLogCsvHeader = "scene,case,step,time,joint,position,velocity,target,effort\n";
const char* const kContactLogCsvHeader =
    "scene,case,step,time,a,b,x,y,z,nx,ny,nz,normal_force,friction_force\n";

void appendNumber(std::string& out, double v) {
  NumberText t;
  t.set(v);
  out.append(t.text, t.size);
}

void appendCsvField(std::string& out, const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) {
    out += text;
    return;
  }
  out += '"';
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

void NumberText::set(double v) {
  static_assert(sizeof text >= io::kMaxShortestChars);
  size = static_cast<unsigned char>(io::writeShortest(text, v) - text);
}

namespace {

// a pose's numbers in log order: x, y, z, qw, qx, qy, qz (w-first, canonical hemisphere)
void poseNumbers(const robot::Pose& X, double* v) {
  const Eigen::Quaterniond r = X.quaternion();
  v[0] = X.p.x();
  v[1] = X.p.y();
  v[2] = X.p.z();
  v[3] = r.w();
  v[4] = r.x();
  v[5] = r.y();
  v[6] = r.z();
}

// Row writers: each puts its text at p, which has room for it (see rowBound), and returns the end. Numbers are
// copied in blocks of fixed size, which may write scratch past their end but within the row's room.
template <std::size_t N>
char* put(char* p, const char (&literal)[N]) {
  std::memcpy(p, literal, N - 1);
  return p + N - 1;
}

char* put(char* p, const NumberText& t) {
  static_assert(sizeof t.text >= 32);
  std::memcpy(p, t.text, 32);
  return p + t.size;
}

char* putCsvField(char* p, const std::string& text) {
  bool plain = true;
  for (const char c : text) plain = plain && c != ',' && c != '"' && c != '\r' && c != '\n';
  if (plain) {
    std::memcpy(p, text.data(), text.size());
    return p + text.size();
  }
  *p++ = '"';
  for (const char c : text) {
    if (c == '"') *p++ = '"';
    *p++ = c;
  }
  *p++ = '"';
  return p;
}

char* putList(char* p, const NumberText* v, int n) {
  *p++ = '[';
  for (int i = 0; i < n; ++i) {
    if (i) p = put(p, ", ");
    p = put(p, v[i]);
  }
  *p++ = ']';
  return p;
}

// the room a row needs: its names escaped at worst (6 characters each), its numbers and their blocks, the keys
std::size_t rowBound(std::size_t name_chars) { return 6 * name_chars + 24 * sizeof(NumberText::text) + 512; }

}  // namespace

PoseLog::PoseLog()
    : poses_csv_(kPoseLogCsvHeader),
      joints_csv_(kJointLogCsvHeader),
      contacts_csv_(kContactLogCsvHeader),
      row_(rowBound(64)) {}

namespace {

// The buffers of the last streaming log the thread finished, taken by its next one. Its state is a plain flag,
// readable to the thread's end, so that a log destroyed after the spares (a static one, say) leaves them be.
enum class SpareState : unsigned char { NotMade, Alive, Gone };
thread_local SpareState t_spare_state = SpareState::NotMade;
struct SpareBuffers {
  std::string text[kLogStreams];
  SpareBuffers() { t_spare_state = SpareState::Alive; }
  ~SpareBuffers() { t_spare_state = SpareState::Gone; }
  SpareBuffers(const SpareBuffers&) = delete;
  SpareBuffers& operator=(const SpareBuffers&) = delete;
};
thread_local SpareBuffers t_spares;

}  // namespace

PoseLog::PoseLog(LogSink& sink, std::size_t chunk_bytes) : PoseLog() {
  sink_ = &sink;
  chunk_bytes_ = chunk_bytes;
  // room for a chunk and the row that passes it, so the buffers never grow
  std::string* buffers[kLogStreams] = {&poses_csv_, &poses_jsonl_, &joints_csv_, &contacts_csv_};
  for (int i = 0; i < kLogStreams; ++i) {
    std::string& spare = t_spares.text[i];
    if (spare.capacity() >= chunk_bytes + 4096) {
      spare.assign(*buffers[i]);  // the header, if any
      buffers[i]->swap(spare);
      spare = std::string();
    }
    buffers[i]->reserve(chunk_bytes + 4096);
  }
}

PoseLog::~PoseLog() {
  // an in-memory log's buffers are as large as the whole log: not kept
  if (!sink_ || t_spare_state != SpareState::Alive) return;
  std::string* buffers[kLogStreams] = {&poses_csv_, &poses_jsonl_, &joints_csv_, &contacts_csv_};
  for (int i = 0; i < kLogStreams; ++i)
    if (buffers[i]->capacity() > t_spares.text[i].capacity()) t_spares.text[i].swap(*buffers[i]);
}

PoseLog::PoseLog(PoseLog&& o) noexcept
    : poses_csv_(std::move(o.poses_csv_)),
      poses_jsonl_(std::move(o.poses_jsonl_)),
      joints_csv_(std::move(o.joints_csv_)),
      contacts_csv_(std::move(o.contacts_csv_)),
      row_(std::move(o.row_)),
      last_time_(o.last_time_),
      last_step_(o.last_step_),
      last_time_text_(o.last_time_text_),
      last_step_text_(o.last_step_text_),
      sink_(std::exchange(o.sink_, nullptr)),
      chunk_bytes_(o.chunk_bytes_) {}

void PoseLog::spill(std::size_t threshold) {
  for (auto [stream, text] : {std::pair{LogStream::PosesCsv, &poses_csv_}, std::pair{LogStream::PosesJsonl, &poses_jsonl_},
                              std::pair{LogStream::JointsCsv, &joints_csv_},
                              std::pair{LogStream::ContactsCsv, &contacts_csv_}})
    if (text->size() >= threshold) {
      sink_->write(stream, *text);
      text->clear();
    }
}

void PoseLog::flush() {
  if (!sink_) return;
  spill(0);
}

void PoseLog::setStepText(long step, double time) {
  if (step == last_step_ && time == last_time_) return;
  last_step_ = step;
  last_time_ = time;
  char* const t = last_step_text_.text;
  last_step_text_.size = static_cast<unsigned char>(std::to_chars(t, t + sizeof last_step_text_.text, step).ptr - t);
  last_time_text_.set(time);
}

char* PoseLog::putCsvKey(char* p, const std::string& scene, const std::string& case_name) const {
  p = putCsvField(p, scene);
  *p++ = ',';
  p = putCsvField(p, case_name);
  *p++ = ',';
  p = put(p, last_step_text_);
  *p++ = ',';
  p = put(p, last_time_text_);
  *p++ = ',';
  return p;
}

char* PoseLog::rowSpace(std::size_t name_chars) {
  const std::size_t need = rowBound(name_chars);
  if (row_.size() < need) row_.resize(need);  // only for names longer than any before
  return row_.data();
}

void PoseLog::addPose(const PoseRecord& r) {
  // the numbers of the row, each formatted once: the simulated pose, the analytic pose, the errors; the time
  // and step once per step
  double values[16];
  poseNumbers(*r.simulated, values);
  const bool has_fk = r.analytic != nullptr;
  if (has_fk) {
    poseNumbers(*r.analytic, values + 7);
    values[14] = r.position_error;
    values[15] = r.rotation_error;
  }
  const int n = has_fk ? 16 : 7;
  NumberText num[16];
  for (int i = 0; i < n; ++i) num[i].set(values[i]);
  setStepText(r.step, r.time);
  const NumberText& time = last_time_text_;
  const NumberText& step = last_step_text_;
  const NumberText* sim = num;
  const NumberText* fk = num + 7;
  char* const row = rowSpace(r.scene->size() + r.case_name->size() + r.link->size());

  char* p = putCsvKey(row, *r.scene, *r.case_name);
  p = putCsvField(p, *r.link);
  for (int i = 0; i < 7; ++i) {
    *p++ = ',';
    p = put(p, sim[i]);
  }
  for (int i = 0; i < 9; ++i) {  // the analytic pose and the two errors, empty without an analytic pose
    *p++ = ',';
    if (has_fk) p = put(p, fk[i]);
  }
  *p++ = '\n';
  poses_csv_.append(row, p);

  p = put(row, "{\"scene\": ");
  p = io::writeJsonString(p, *r.scene);
  p = put(p, ", \"case\": ");
  p = io::writeJsonString(p, *r.case_name);
  p = put(p, ", \"step\": ");
  p = put(p, step);
  p = put(p, ", \"time\": ");
  p = put(p, time);
  p = put(p, ", \"link\": ");
  p = io::writeJsonString(p, *r.link);
  p = put(p, ", \"position\": ");
  p = putList(p, sim, 3);
  p = put(p, ", \"quaternion\": ");
  p = putList(p, sim + 3, 4);
  if (has_fk) {
    p = put(p, ", \"fk_position\": ");
    p = putList(p, fk, 3);
    p = put(p, ", \"fk_quaternion\": ");
    p = putList(p, fk + 3, 4);
    p = put(p, ", \"position_error_m\": ");
    p = put(p, fk[7]);
    p = put(p, ", \"rotation_error_rad\": ");
    p = put(p, fk[8]);
  }
  p = put(p, "}\n");
  poses_jsonl_.append(row, p);
  if (sink_) spill(chunk_bytes_);
}

void PoseLog::addJoint(const std::string& scene, const std::string& case_name, long step, double time,
                       const std::string& joint, double position, double velocity, double target, double effort) {
  setStepText(step, time);
  NumberText num[4];
  num[0].set(position);
  num[1].set(velocity);
  if (!std::isnan(target)) num[2].set(target);
  if (!std::isnan(effort)) num[3].set(effort);
  char* p = rowSpace(scene.size() + case_name.size() + joint.size());
  char* const row = p;
  p = putCsvKey(p, scene, case_name);
  p = putCsvField(p, joint);
  for (const NumberText& t : num) {
    *p++ = ',';
    p = put(p, t);
  }
  *p++ = '\n';
  joints_csv_.append(row, p);
  if (sink_) spill(chunk_bytes_);
}

void PoseLog::addContact(const std::string& scene, const std::string& case_name, long step, double time,
                         const std::string& a, const std::string& b, const Eigen::Vector3d& p_W,
                         const Eigen::Vector3d& n_W, double normal_force, double friction_force) {
  setStepText(step, time);
  const double values[8] = {p_W.x(), p_W.y(), p_W.z(), n_W.x(), n_W.y(), n_W.z(), normal_force, friction_force};
  char* p = rowSpace(scene.size() + case_name.size() + a.size() + b.size());
  char* const row = p;
  p = putCsvKey(p, scene, case_name);
  p = putCsvField(p, a);
  *p++ = ',';
  p = putCsvField(p, b);
  for (const double v : values) {
    NumberText t;
    t.set(v);
    *p++ = ',';
    p = put(p, t);
  }
  *p++ = '\n';
  contacts_csv_.append(row, p);
  if (sink_) spill(chunk_bytes_);
}

}  // namespace scenes
