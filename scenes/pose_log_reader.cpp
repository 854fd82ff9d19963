#include "scenes/pose_log_reader.h"

#include <algorithm>
#include <climits>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <filesystem>
#include <map>
#include <tuple>

#include "robot/math/rotation.h"
#include "scenes/pose_log.h"
#include "scenes/yaml_fields.h"

namespace scenes {
namespace {

// the fields of one CSV row: quoted fields may hold commas and doubled quotes (appendCsvField writes them)
bool splitRow(const std::string& line, std::vector<std::string>& out) {
  out.clear();
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(std::move(field));
      field.clear();
    } else {
      field += c;
    }
  }
  out.push_back(std::move(field));
  return !quoted;
}

double number(const std::string& text, const io::Location& where) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    throw PoseLogError(where, "expected a number, got '" + text + "'");
  if (!std::isfinite(v)) throw PoseLogError(where, "expected a finite number, got '" + text + "'");
  return v;
}

// a number of a log that may be empty (none: NaN)
double optionalNumber(const std::string& text, const io::Location& where) {
  return text.empty() ? std::numeric_limits<double>::quiet_NaN() : number(text, where);
}

// calls row(fields, where) for every row after the header (`header`, with its line break) of a log, until it
// returns false
template <class Row>
void readRows(const std::string& path, Row row, const char* header_text = kPoseLogCsvHeader) {
  // a FIFO or device planted where a log goes is refused, never opened (a read of /dev/zero would not end)
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw PoseLogError(io::Location{path, 0, 0, ""}, "is not a regular file (a scene's log is one)");
  std::ifstream in(path);
  if (!in)
    throw PoseLogError(io::Location{path, 0, 0, ""}, "cannot be read (is it a scene's output folder with its logs?)");
  std::string line;
  const std::string header(header_text);
  const std::size_t columns = static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
  if (!std::getline(in, line) || line + "\n" != header)
    throw PoseLogError(io::Location{path, 1, 0, ""}, std::string("not a ") + (columns == 21 ? "pose" : "joint") +
                                                          " log (expected the header " +
                                                          header.substr(0, header.size() - 1) + ")");
  std::vector<std::string> fields;
  // the names last checked, so that each is checked once per run of rows ("\n" is no field's: the first is checked)
  std::string checked_scene = "\n", checked_case = "\n";
  for (long n = 2; std::getline(in, line); ++n) {
    const io::Location where{path, static_cast<int>(std::min<long>(n, INT_MAX)), 0, ""};
    if (!splitRow(line, fields) || fields.size() != columns)
      throw PoseLogError(where, "expected " + std::to_string(columns) + " fields, got " +
                         std::to_string(fields.size()));
    // scene and case names become file names (CASE.html, CASE_deviation.png): the scene file's rules hold here too
    for (auto [field, last, what] : {std::tuple{0, &checked_scene, "scene"}, std::tuple{1, &checked_case, "case"}}) {
      if (fields[static_cast<std::size_t>(field)] == *last) continue;
      const std::string problem = yaml_fields::nameProblem(fields[static_cast<std::size_t>(field)]);
      if (!problem.empty()) throw PoseLogError(where, std::string(what) + " name: " + problem);
      *last = fields[static_cast<std::size_t>(field)];
    }
    if (!row(fields, where)) return;
  }
}

// the error of a case the log does not hold, listing those it holds
[[noreturn]] void throwNoCase(const std::string& path, const std::string& case_name,
                              const std::vector<std::string>& cases) {
  std::string names;
  for (const std::string& c : cases) names += (names.empty() ? "" : ", ") + c;
  throw PoseLogError(io::Location{path, 0, 0, ""}, "no case '" + case_name + "' in the log" +
                     (names.empty() ? std::string(" (it logs no case)") : " (it logs " + names + ")"));
}

}  // namespace

int CaseTrack::find(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

void CaseTrack::posesAt(double t, std::vector<robot::Pose>& out) const {
  out.resize(names.size());
  if (times.empty()) return;
  const auto after = std::upper_bound(times.begin(), times.end(), t);
  if (after == times.begin() || after == times.end()) {
    out = poses[after == times.begin() ? 0 : times.size() - 1];
    return;
  }
  const std::size_t b = static_cast<std::size_t>(after - times.begin()), a = b - 1;
  const double s = (t - times[a]) / (times[b] - times[a]);
  if (s <= 0.0) {
    out = poses[a];
    return;
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    const robot::Pose &A = poses[a][i], &B = poses[b][i];
    Eigen::Quaterniond qa = A.quaternion(), qb = B.quaternion();
    if (qa.dot(qb) < 0) qb.coeffs() = -qb.coeffs();  // the shorter arc
    out[i] = robot::Pose{robot::matrixOf(robot::slerp(qa, qb, s)), (1 - s) * A.p + s * B.p};
  }
}

std::vector<std::string> loggedCases(const std::string& csv_path) {
  std::vector<std::string> cases;
  readRows(csv_path, [&](const std::vector<std::string>& f, const io::Location&) {
    if (cases.empty() || cases.back() != f[1])
      if (std::find(cases.begin(), cases.end(), f[1]) == cases.end()) cases.push_back(f[1]);
    return true;
  });
  return cases;
}

namespace {

// the tracks of a log's cases, read in one pass (only `only`'s when given), in the order they first appear; `cases`
// receives every case the log holds
template <class Track, class AddRow>
std::vector<std::pair<std::string, Track>> readTracks(const std::string& path, const char* header,
                                                      const std::string* only, std::vector<std::string>& cases,
                                                      AddRow add_row) {
  std::vector<std::pair<std::string, Track>> tracks;
  std::vector<std::size_t> at;  // per track: the next name expected in its current step
  std::map<std::string, std::size_t> index;
  readRows(
      path,
      [&](const std::vector<std::string>& f, const io::Location& where) {
        const auto [it, fresh] = index.emplace(f[1], tracks.size());
        if (fresh) cases.push_back(f[1]);
        if (only && f[1] != *only) return true;
        if (fresh) tracks.emplace_back(f[1], Track{}), at.push_back(0);
        add_row(tracks[it->second].second, at[it->second], f, where);
        return true;
      },
      header);
  return tracks;
}

// one row of poses.csv into its case's track
void addPoseRow(CaseTrack& track, std::size_t& at, const std::vector<std::string>& f, const io::Location& where) {
  const long step = std::strtol(f[2].c_str(), nullptr, 10);
  if (track.steps.empty() || step != track.steps.back()) {
    if (!track.steps.empty() && at != track.names.size())
      throw PoseLogError(where, "step " + std::to_string(track.steps.back()) + " logs " + std::to_string(at) +
                         " poses where the first step logged " + std::to_string(track.names.size()));
    if (!track.steps.empty() && step < track.steps.back())
      throw PoseLogError(where, "step " + std::to_string(step) + " comes after step " +
                         std::to_string(track.steps.back()));
    track.steps.push_back(step);
    track.times.push_back(number(f[3], where));
    track.poses.emplace_back();
    track.poses.back().reserve(track.names.size());
    track.max_position_error.push_back(0.0);
    track.max_rotation_error.push_back(0.0);
    at = 0;
  }
  if (track.steps.size() == 1) {
    track.names.push_back(f[4]);
  } else if (at >= track.names.size() || track.names[at] != f[4]) {
    throw PoseLogError(where, "step " + std::to_string(step) + " logs '" + f[4] + "' where the first step logged " +
                       (at < track.names.size() ? "'" + track.names[at] + "'" : "nothing more"));
  }
  const Eigen::Quaterniond q(number(f[8], where), number(f[9], where), number(f[10], where), number(f[11], where));
  if (!(q.norm() > 0.5)) throw PoseLogError(where, "the quaternion of '" + f[4] + "' is not a rotation");
  track.poses.back().push_back(robot::Pose::fromQuaternion(
      q.normalized(), Eigen::Vector3d(number(f[5], where), number(f[6], where), number(f[7], where))));
  const double dp = optionalNumber(f[19], where), dr = optionalNumber(f[20], where);
  if (dp > track.max_position_error.back()) track.max_position_error.back() = dp;
  if (dr > track.max_rotation_error.back()) track.max_rotation_error.back() = dr;
  ++at;
}

// one row of joints.csv into its case's track
void addJointRow(JointTrack& track, std::size_t& at, const std::vector<std::string>& f, const io::Location& where) {
  const long step = std::strtol(f[2].c_str(), nullptr, 10);
  if (track.steps.empty() || step != track.steps.back()) {
    if (!track.steps.empty() && (at != track.joints.size() || step < track.steps.back()))
      throw PoseLogError(where, "step " + std::to_string(step) + " does not follow step " +
                         std::to_string(track.steps.back()) + " with every joint of the first step");
    track.steps.push_back(step);
    track.times.push_back(number(f[3], where));
    for (auto* v : {&track.position, &track.velocity, &track.target, &track.effort}) v->emplace_back();
    at = 0;
  }
  if (track.steps.size() == 1)
    track.joints.push_back(f[4]);
  else if (at >= track.joints.size() || track.joints[at] != f[4])
    throw PoseLogError(where, "step " + std::to_string(step) + " logs joint '" + f[4] +
                       "' out of the first step's order");
  track.position.back().push_back(number(f[5], where));
  track.velocity.back().push_back(number(f[6], where));
  track.target.back().push_back(optionalNumber(f[7], where));
  track.effort.back().push_back(optionalNumber(f[8], where));
  ++at;
}

// every case's poses, each case's last step checked complete
std::vector<std::pair<std::string, CaseTrack>> poseTracks(const std::string& path, const std::string* only,
                                                          std::vector<std::string>& cases) {
  auto tracks = readTracks<CaseTrack>(path, kPoseLogCsvHeader, only, cases, addPoseRow);
  for (const auto& [name, track] : tracks)
    if (track.poses.back().size() != track.names.size())
      throw PoseLogError(io::Location{path, 0, 0, ""}, "the last step of case '" + name + "' logs " +
                         std::to_string(track.poses.back().size()) + " poses where the first logged " +
                         std::to_string(track.names.size()));
  return tracks;
}

}  // namespace

CaseTrack readCaseTrack(const std::string& csv_path, const std::string& case_name) {
  std::vector<std::string> cases;
  auto tracks = poseTracks(csv_path, &case_name, cases);
  if (tracks.empty()) throwNoCase(csv_path, case_name, cases);
  return std::move(tracks.front().second);
}

std::vector<std::pair<std::string, CaseTrack>> readCaseTracks(const std::string& csv_path) {
  std::vector<std::string> cases;
  return poseTracks(csv_path, nullptr, cases);
}

JointTrack readJointTrack(const std::string& csv_path, const std::string& case_name) {
  std::vector<std::string> cases;
  auto tracks = readTracks<JointTrack>(csv_path, kJointLogCsvHeader, &case_name, cases, addJointRow);
  if (tracks.empty()) throwNoCase(csv_path, case_name, cases);
  return std::move(tracks.front().second);
}

std::vector<std::pair<std::string, JointTrack>> readJointTracks(const std::string& csv_path) {
  std::vector<std::string> cases;
  return readTracks<JointTrack>(csv_path, kJointLogCsvHeader, nullptr, cases, addJointRow);
}

}  // namespace scenes
