#include "scenes/pose_log.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

namespace scenes {

const char* const kPoseLogCsvHeader =
    "scene,case,step,time,link,x,y,z,qw,qx,qy,qz,fk_x,fk_y,fk_z,fk_qw,fk_qx,fk_qy,fk_qz,position_error_m,"
    "rotation_error_rad\n";
const char* const kJointLogCsvHeader = "scene,case,step,time,joint,position,velocity,target\n";

void appendNumber(std::string& out, double v) {
  if (v == 0.0) {
    out += '0';
    return;
  }
  if (!std::isfinite(v)) {
    out += std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    return;
  }
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  out.append(buf, end);
}

void appendJsonString(std::string& out, const std::string& text) {
  out += '"';
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned char>(c));
          out += esc;
        } else {
          out += c;
        }
    }
  }
  out += '"';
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
  const char* special = v == 0.0 ? "0" : std::isnan(v) ? "nan" : std::isinf(v) ? (v > 0 ? "inf" : "-inf") : nullptr;
  if (special != nullptr) {
    size = static_cast<unsigned char>(std::strlen(special));
    std::memcpy(text, special, size);
    return;
  }
  size = static_cast<unsigned char>(std::to_chars(text, text + sizeof text, v).ptr - text);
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

void appendJsonList(std::string& out, const NumberText* v, int n) {
  out += '[';
  for (int i = 0; i < n; ++i) {
    if (i) out += ", ";
    v[i].appendTo(out);
  }
  out += ']';
}

}  // namespace

PoseLog::PoseLog() : poses_csv_(kPoseLogCsvHeader), joints_csv_(kJointLogCsvHeader) {}

PoseLog::PoseLog(LogSink& sink, std::size_t chunk_bytes) : PoseLog() {
  sink_ = &sink;
  chunk_bytes_ = chunk_bytes;
  // room for a chunk and the row that passes it, so the buffers never grow
  for (std::string* b : {&poses_csv_, &poses_jsonl_, &joints_csv_}) b->reserve(chunk_bytes + 4096);
}

void PoseLog::spill(std::size_t threshold) {
  for (auto [stream, text] : {std::pair{LogStream::PosesCsv, &poses_csv_}, std::pair{LogStream::PosesJsonl, &poses_jsonl_},
                              std::pair{LogStream::JointsCsv, &joints_csv_}})
    if (text->size() >= threshold) {
      sink_->write(stream, *text);
      text->clear();
    }
}

void PoseLog::flush() {
  if (!sink_) return;
  spill(0);
}

void PoseLog::addPose(const PoseRecord& r) {
  // the numbers of the row, each formatted once: the simulated pose, the analytic pose, the errors; the time
  // once per step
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
  if (r.time != last_time_) {
    last_time_ = r.time;
    last_time_text_.set(r.time);
  }
  char step_text[24];
  const auto step_size =
      static_cast<std::size_t>(std::to_chars(step_text, step_text + sizeof step_text, r.step).ptr - step_text);
  const NumberText& time = last_time_text_;
  const NumberText* sim = num;
  const NumberText* fk = num + 7;

  std::string& c = poses_csv_;
  appendCsvField(c, *r.scene);
  c += ',';
  appendCsvField(c, *r.case_name);
  c += ',';
  c.append(step_text, step_size);
  c += ',';
  time.appendTo(c);
  c += ',';
  appendCsvField(c, *r.link);
  for (int i = 0; i < 7; ++i) {
    c += ',';
    sim[i].appendTo(c);
  }
  for (int i = 0; i < 9; ++i) {  // the analytic pose and the two errors, empty without an analytic pose
    c += ',';
    if (has_fk) fk[i].appendTo(c);
  }
  c += '\n';

  std::string& j = poses_jsonl_;
  j += "{\"scene\": ";
  appendJsonString(j, *r.scene);
  j += ", \"case\": ";
  appendJsonString(j, *r.case_name);
  j += ", \"step\": ";
  j.append(step_text, step_size);
  j += ", \"time\": ";
  time.appendTo(j);
  j += ", \"link\": ";
  appendJsonString(j, *r.link);
  j += ", \"position\": ";
  appendJsonList(j, sim, 3);
  j += ", \"quaternion\": ";
  appendJsonList(j, sim + 3, 4);
  if (has_fk) {
    j += ", \"fk_position\": ";
    appendJsonList(j, fk, 3);
    j += ", \"fk_quaternion\": ";
    appendJsonList(j, fk + 3, 4);
    j += ", \"position_error_m\": ";
    fk[7].appendTo(j);
    j += ", \"rotation_error_rad\": ";
    fk[8].appendTo(j);
  }
  j += "}\n";
  if (sink_) spill(chunk_bytes_);
}

void PoseLog::addJoint(const std::string& scene, const std::string& case_name, long step, double time,
                       const std::string& joint, double position, double velocity, double target) {
  std::string& c = joints_csv_;
  appendCsvField(c, scene);
  c += ',';
  appendCsvField(c, case_name);
  c += ',';
  char step_text[24];
  c.append(step_text, std::to_chars(step_text, step_text + sizeof step_text, step).ptr);
  c += ',';
  appendNumber(c, time);
  c += ',';
  appendCsvField(c, joint);
  c += ',';
  appendNumber(c, position);
  c += ',';
  appendNumber(c, velocity);
  c += ',';
  if (!std::isnan(target)) appendNumber(c, target);
  c += '\n';
  if (sink_) spill(chunk_bytes_);
}

}  // namespace scenes
