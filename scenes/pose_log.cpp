#include "scenes/pose_log.h"

#include <charconv>
#include <cmath>
#include <cstdio>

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

namespace {

// a pose's numbers in log order: x, y, z, qw, qx, qy, qz (w-first, canonical hemisphere)
void poseNumbers(const robot::Pose& X, double (&v)[7]) {
  const Eigen::Quaterniond r = X.quaternion();
  v[0] = X.p.x();
  v[1] = X.p.y();
  v[2] = X.p.z();
  v[3] = r.w();
  v[4] = r.x();
  v[5] = r.y();
  v[6] = r.z();
}

void appendJsonTriple(std::string& out, const double* v, int n) {
  out += '[';
  for (int i = 0; i < n; ++i) {
    if (i) out += ", ";
    appendNumber(out, v[i]);
  }
  out += ']';
}

}  // namespace

PoseLog::PoseLog() : poses_csv_(kPoseLogCsvHeader), joints_csv_(kJointLogCsvHeader) {}

void PoseLog::addPose(const PoseRecord& r) {
  double sim[7], fk[7];
  poseNumbers(*r.simulated, sim);
  const bool has_fk = r.analytic != nullptr;
  if (has_fk) poseNumbers(*r.analytic, fk);

  std::string& c = poses_csv_;
  appendCsvField(c, *r.scene);
  c += ',';
  appendCsvField(c, *r.case_name);
  c += ',';
  appendNumber(c, static_cast<double>(r.step));
  c += ',';
  appendNumber(c, r.time);
  c += ',';
  appendCsvField(c, *r.link);
  for (double v : sim) {
    c += ',';
    appendNumber(c, v);
  }
  for (double v : fk) {
    c += ',';
    if (has_fk) appendNumber(c, v);
  }
  c += ',';
  if (has_fk) appendNumber(c, r.position_error);
  c += ',';
  if (has_fk) appendNumber(c, r.rotation_error);
  c += '\n';

  std::string& j = poses_jsonl_;
  j += "{\"scene\": ";
  appendJsonString(j, *r.scene);
  j += ", \"case\": ";
  appendJsonString(j, *r.case_name);
  j += ", \"step\": ";
  appendNumber(j, static_cast<double>(r.step));
  j += ", \"time\": ";
  appendNumber(j, r.time);
  j += ", \"link\": ";
  appendJsonString(j, *r.link);
  j += ", \"position\": ";
  appendJsonTriple(j, sim, 3);
  j += ", \"quaternion\": ";
  appendJsonTriple(j, sim + 3, 4);
  if (has_fk) {
    j += ", \"fk_position\": ";
    appendJsonTriple(j, fk, 3);
    j += ", \"fk_quaternion\": ";
    appendJsonTriple(j, fk + 3, 4);
    j += ", \"position_error_m\": ";
    appendNumber(j, r.position_error);
    j += ", \"rotation_error_rad\": ";
    appendNumber(j, r.rotation_error);
  }
  j += "}\n";
}

void PoseLog::addJoint(const std::string& scene, const std::string& case_name, long step, double time,
                       const std::string& joint, double position, double velocity, double target) {
  std::string& c = joints_csv_;
  appendCsvField(c, scene);
  c += ',';
  appendCsvField(c, case_name);
  c += ',';
  appendNumber(c, static_cast<double>(step));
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
}

}  // namespace scenes
