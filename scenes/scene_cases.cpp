// Reading the cases of a scene: the mode and its configurations, the duration, logging, snapshots and checks.
#include <algorithm>
#include <cmath>
#include <map>

#include "io/text_format.h"
#include "scenes/scene_sections.h"

namespace scenes::sections {
namespace {

using yaml_fields::Field;
using yaml_fields::Mapping;

const std::vector<std::string> kCaseKeys = {"name",     "set",       "drive",     "trajectory", "passive",
                                            "velocity", "start",     "steps",     "duration",   "log_every",
                                            "snapshots", "check",    "tolerance", "dynamics_tolerance",
                                            "target_tolerance", "video"};
const std::vector<std::string> kModes = {"set", "drive", "trajectory", "passive", "velocity"};

bool before(SourceMark a, SourceMark b) { return a.line != b.line ? a.line < b.line : a.column < b.column; }

// the mode key written in the case; fails for none, or at the second of two in file order
std::string readModeKey(const Mapping& m, const std::string& name) {
  std::vector<std::string> found;
  for (const std::string& mode : kModes)
    if (m.has(mode)) found.push_back(mode);
  if (found.empty())
    m.self().failPlain("case '" + name + "' has no mode: give one of set, drive, trajectory, passive or velocity");
  if (found.size() > 1) {
    std::sort(found.begin(), found.end(),
              [&](const std::string& a, const std::string& b) { return before(m.keyMark(a), m.keyMark(b)); });
    m.self().reader->fail(m.keyMark(found[1]),
                          "case '" + name + "' has two modes, '" + found[0] + "' and '" + found[1] + "': give one");
  }
  return found[0];
}

void readTrajectory(const Field& f, CaseDef& c) {
  const Mapping m(f, "a trajectory", {"interpolation", "waypoints"});
  if (const auto interpolation = m.get("interpolation"))
    c.interpolation = yaml_fields::readChoice(*interpolation, {"linear", "cubic"}) == 0 ? Interpolation::Linear
                                                                                        : Interpolation::Cubic;
  const Field waypoints = m.require("waypoints");
  c.q_mark = waypoints.mark;
  for (const Field& item : yaml_fields::readSequence(waypoints)) {
    const Mapping w(item, "a waypoint", {"time", "q"});
    Waypoint wp;
    const Field time = w.require("time");
    wp.time = yaml_fields::readNonNegative(time);
    wp.time_mark = time.mark;
    if (!c.waypoints.empty() && !(wp.time > c.waypoints.back().time))
      time.fail("waypoint times must increase strictly: " + io::formatShortest(wp.time) + " s comes after " +
                io::formatShortest(c.waypoints.back().time) + " s");
    wp.q = yaml_fields::readNumbers(w.require("q"), &wp.q_value_marks);
    wp.mark = item.mark;
    c.waypoints.push_back(std::move(wp));
  }
  if (c.waypoints.empty()) waypoints.fail("expected at least one waypoint");
}

void readPassive(const Field& f, CaseDef& c) {
  const Mapping m(f, "passive", {"q", "qvel"});
  const Field q = m.require("q");
  c.q = yaml_fields::readNumbers(q, &c.q_value_marks);
  c.q_mark = q.mark;
  if (const auto qvel = m.get("qvel")) {
    c.qvel = yaml_fields::readNumbers(*qvel, &c.qvel_value_marks);
    c.qvel_mark = qvel->mark;
  }
}

// joint name -> number entries of a velocity case
std::vector<JointCommand> readCommands(const Field& f) {
  std::vector<JointCommand> out;
  for (const yaml_fields::NamedField& e : yaml_fields::readNamedEntries(f))
    out.push_back(JointCommand{e.name, yaml_fields::readNumber(e.value), e.name_mark, e.value.mark});
  return out;
}

void readVelocity(const Field& f, CaseDef& c) {
  const Mapping m(f, "velocity", {"qvel", "q", "free"});
  const Field qvel = m.require("qvel");
  c.q_mark = qvel.mark;
  c.velocities = readCommands(qvel);
  if (c.velocities.empty()) qvel.fail("expected at least one joint and its velocity");
  if (const auto q = m.get("q")) c.holds = readCommands(*q);
  if (const auto free = m.get("free"))
    for (const Field& item : yaml_fields::readSequence(*free))
      c.free.push_back(JointCommand{yaml_fields::readText(item), 0.0, item.mark, item.mark});
}

// steps from `steps` or `duration` (s); by default a trajectory lasts until its last waypoint, others 2 s
void readLength(const Mapping& m, CaseDef& c, double timestep) {
  const std::optional<Field> steps = m.get("steps");
  const std::optional<Field> duration = m.get("duration");
  if (steps && duration) duration->fail("give steps or duration, not both");
  c.length_given = steps || duration;
  if (steps) {
    c.steps = static_cast<int>(yaml_fields::readInteger(*steps, 1, kMaxSteps));
    return;
  }
  double seconds = CaseDef::kDefaultDuration;
  if (c.mode == CaseMode::Trajectory && c.waypoints.back().time > 0.0) seconds = c.waypoints.back().time;
  if (duration) seconds = yaml_fields::readPositive(*duration);
  const double n = std::round(seconds / timestep);
  const SourceMark at = duration ? duration->mark : c.q_mark;
  if (n < 1.0)
    m.self().reader->fail(at, "duration: " + io::formatShortest(seconds) + " s is shorter than one timestep (" +
                                  io::formatShortest(timestep) + " s)");
  if (n > static_cast<double>(kMaxSteps))
    m.self().reader->fail(
        at, "duration: " + io::formatShortest(seconds) + " s is more than " + std::to_string(kMaxSteps) + " steps");
  c.steps = static_cast<int>(n);
}

// a trajectory reaches every waypoint before its case ends: the first waypoint after the end is refused at its time
// (a time within half a step of the end counts as reached, as the nearest step is the last one)
void checkWaypointsWithin(const Mapping& m, const CaseDef& c, double timestep) {
  const double end = c.steps * timestep;
  for (const Waypoint& wp : c.waypoints) {
    if (wp.time <= end + 0.5 * timestep) continue;
    const std::string steps = m.has("steps") ? " (" + std::to_string(c.steps) + " steps)" : "";
    m.self().reader->fail(wp.time_mark, "time: waypoint time " + io::formatShortest(wp.time) +
                                            " s is later than the case's duration of " + robot::formatNumber(end) +
                                            " s" + steps + ", so the case would end before reaching it");
  }
}

void readSnapshots(const Field& f, CaseDef& c, double timestep) {
  const Mapping m(f, "snapshots", {"times", "every", "at_end"});
  if (const auto times = m.get("times")) {
    std::vector<SourceMark> marks;
    const Eigen::VectorXd t = yaml_fields::readNumbers(*times, &marks);
    const double end = c.steps * timestep;
    for (Eigen::Index i = 0; i < t.size(); ++i) {
      const SourceMark at = marks[static_cast<std::size_t>(i)];
      if (t[i] < 0.0 || t[i] > end + 0.5 * timestep)
        times->reader->fail(at, "times: snapshot time " + io::formatShortest(t[i]) + " s is outside the case (0 to " +
                                    robot::formatNumber(end) + " s)");
      if (i > 0 && !(t[i] > t[i - 1]))
        times->reader->fail(at, "times: snapshot times must increase strictly: " + io::formatShortest(t[i]) +
                                    " s comes after " + io::formatShortest(t[i - 1]) + " s");
      c.snapshot_times.push_back(t[i]);
    }
  }
  if (const auto every = m.get("every"))
    c.snapshot_every = static_cast<int>(yaml_fields::readInteger(*every, 0, kMaxSteps));
  if (const auto at_end = m.get("at_end")) c.snapshot_at_end = yaml_fields::readBool(*at_end);
}

// `video: true`, `video: false` or `video: {camera: NAME, fps: N}` (the camera is checked once the cameras are read)
void readVideo(const Field& f, CaseDef& c, double timestep) {
  if (f.node.IsScalar()) {
    if (yaml_fields::readBool(f)) c.video = VideoRequest{"", 30, f.mark};
    return;
  }
  const Mapping m(f, "video", {"camera", "fps"});
  VideoRequest v;
  v.mark = f.mark;
  if (const auto camera = m.get("camera")) v.camera = yaml_fields::readName(*camera);
  if (const auto fps = m.get("fps")) {
    v.fps = static_cast<int>(yaml_fields::readInteger(*fps, 1, 240));
    if (v.fps * timestep > 1.0 + 1e-9)
      fps->fail("fps: " + std::to_string(v.fps) + " frames per second is more than the " +
                robot::formatNumber(1.0 / timestep) + " steps per second of the timestep: at most one frame a step");
  }
  c.video = v;
}

// `first_lines`: the line of each case name read so far
CaseDef readCase(const Field& item, const SceneDef& scene, std::map<std::string, int>& first_lines) {
  const Mapping m(item, "a case", kCaseKeys);
  CaseDef c;
  c.mark = item.mark;
  const Field name = m.require("name");
  c.name = yaml_fields::readName(name);
  const auto [first, fresh] = first_lines.emplace(c.name, name.mark.line);
  if (!fresh)
    name.failPlain("duplicate case name '" + c.name + "' (first at line " + std::to_string(first->second) + ")");

  const std::string mode = readModeKey(m, c.name);
  const Field body = m.require(mode);
  if (mode == "set" || mode == "drive") {
    c.mode = mode == "set" ? CaseMode::Set : CaseMode::Drive;
    c.q = yaml_fields::readNumbers(body, &c.q_value_marks);
    c.q_mark = body.mark;
  } else if (mode == "trajectory") {
    c.mode = CaseMode::Trajectory;
    readTrajectory(body, c);
  } else if (mode == "velocity") {
    c.mode = CaseMode::Velocity;
    readVelocity(body, c);
  } else {
    c.mode = CaseMode::Passive;
    readPassive(body, c);
  }
  if (const auto start = m.get("start")) {
    if (c.mode == CaseMode::Set || c.mode == CaseMode::Passive)
      start->fail("applies to drive, trajectory and velocity cases only (a " + mode + " case starts at its own q)");
    c.start = yaml_fields::readNumbers(*start, &c.start_value_marks);
    c.start_mark = start->mark;
  }

  const double timestep = scene.world.timestep;
  readLength(m, c, timestep);
  if (c.mode == CaseMode::Trajectory) checkWaypointsWithin(m, c, timestep);
  if (const auto f = m.get("log_every")) c.log_every = static_cast<int>(yaml_fields::readInteger(*f, 0, kMaxSteps));
  if (const auto f = m.get("snapshots")) readSnapshots(*f, c, timestep);
  if (const auto f = m.get("video")) readVideo(*f, c, timestep);
  c.check = c.mode != CaseMode::Passive;
  if (const auto f = m.get("check")) c.check = yaml_fields::readBool(*f);
  if (const auto f = m.get("tolerance")) c.tolerance = yaml_fields::readPositive(*f);
  if (const auto f = m.get("target_tolerance")) c.target_tolerance = yaml_fields::readPositive(*f);
  if (const auto f = m.get("dynamics_tolerance")) {
    if (c.mode != CaseMode::Passive) f->fail("applies to passive cases only");
    c.dynamics_tolerance = yaml_fields::readPositive(*f);
  }
  return c;
}

}  // namespace

void readCases(const Mapping& top, SceneDef& scene) {
  const Field cases = top.require("cases");
  std::map<std::string, int> first_lines;
  for (const Field& item : yaml_fields::readSequence(cases)) scene.cases.push_back(readCase(item, scene, first_lines));
  if (scene.cases.empty()) cases.fail("expected at least one case");
}

}  // namespace scenes::sections
