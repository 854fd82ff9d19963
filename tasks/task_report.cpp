#include "tasks/task_report.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

namespace tasks {
namespace {

using Json = nlohmann::ordered_json;

Json vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Eigen::Vector3d vecOf(const Json& j) { return Eigen::Vector3d(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()); }

unsigned long parseSeed(const std::string& text, const std::string& whole) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE || v > 4294967296ULL)
    throw TaskError("--seeds: expected A:B with whole numbers 0 <= A < B <= 4294967296, got '" + whole + "'");
  return static_cast<unsigned long>(v);
}

Json outcomeObject(const EpisodeOutcome& o) {
  Json j;
  j["seed"] = o.seed;
  j["success"] = o.success;
  j["time_to_success"] = std::isnan(o.time_to_success) ? Json(nullptr) : Json(o.time_to_success);
  j["failure"] = o.failure.empty() ? Json(nullptr) : Json(o.failure);
  return j;
}

}  // namespace

SeedRange parseSeedRange(const std::string& text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos)
    throw TaskError("--seeds: expected A:B with whole numbers 0 <= A < B <= 4294967296, got '" + text + "'");
  const unsigned long a = parseSeed(text.substr(0, colon), text), b = parseSeed(text.substr(colon + 1), text);
  if (a >= b) throw TaskError("--seeds: expected A < B, got '" + text + "'");
  if (b - a > 10000000UL) throw TaskError("--seeds: at most 10000000 seeds, got " + std::to_string(b - a));
  return {a, b};
}

std::pair<double, double> wilsonInterval(long k, long n) {
  const double z = 1.959963984540054, p = static_cast<double>(k) / static_cast<double>(n);
  const double nn = static_cast<double>(n), denom = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string outcomeJson(const EpisodeOutcome& o) {
  Json j = outcomeObject(o);
  j["duration"] = o.duration;
  j["object_start"] = vec(o.object_start);
  j["goal"] = vec(o.goal);
  j["object_end"] = vec(o.object_end);
  return j.dump(2) + "\n";
}

EpisodeOutcome readOutcomeJson(const std::string& text, const std::string& where) {
  try {
    const Json j = Json::parse(text);
    EpisodeOutcome o;
    o.seed = j.at("seed").get<unsigned>();
    o.success = j.at("success").get<bool>();
    if (!j.at("time_to_success").is_null()) o.time_to_success = j["time_to_success"].get<double>();
    if (!j.at("failure").is_null()) o.failure = j["failure"].get<std::string>();
    o.duration = j.at("duration").get<double>();
    o.object_start = vecOf(j.at("object_start"));
    o.goal = vecOf(j.at("goal"));
    o.object_end = vecOf(j.at("object_end"));
    return o;
  } catch (const nlohmann::json::exception& e) {
    throw TaskError(where + ": not an episode outcome (" + e.what() + ")");
  }
}

std::string reportJson(const std::string& task, const SeedRange& seeds, const TaskParams& params,
                       const std::vector<EpisodeOutcome>& outcomes) {
  long successes = 0;
  for (const EpisodeOutcome& o : outcomes) successes += o.success ? 1 : 0;
  const long n = static_cast<long>(outcomes.size());
  Json j;
  j["task"] = task;
  j["seeds"] = Json::array({seeds.begin, seeds.end});
  j["episodes"] = n;
  j["successes"] = successes;
  j["success_rate"] = n > 0 ? Json(static_cast<double>(successes) / static_cast<double>(n)) : Json(nullptr);
  if (n > 0) {
    const auto [lo, hi] = wilsonInterval(successes, n);
    j["ci95"] = Json::array({lo, hi});
  } else {
    j["ci95"] = nullptr;
  }
  Json p = Json::object();
  for (const TaskParam& t : params.all()) p[t.name] = t.value;
  j["params"] = std::move(p);
  Json all = Json::array(), failures = Json::array();
  for (const EpisodeOutcome& o : outcomes) {
    all.push_back(outcomeObject(o));
    if (!o.success) failures.push_back({{"seed", o.seed}, {"failure", o.failure}});
  }
  j["outcomes"] = std::move(all);
  j["failures"] = std::move(failures);
  return j.dump(2) + "\n";
}

}  // namespace tasks
