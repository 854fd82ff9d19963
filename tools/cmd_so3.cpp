// robosandbox so3 (--quat W,X,Y,Z | --exp WX,WY,WZ | --compose A B | --mid P Q) [--json]
// Rotation arithmetic for the homework's Problem 2: quaternion, matrix, axis-angle, exponential coordinates and
// the double cover; exp of a sum against the product of exps; the normalised midpoint of two quaternions.
#include <iostream>
#include <memory>
#include <stdexcept>

#include "robot/math/pose.h"
#include "robot/math/rotation.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/number_text.h"

namespace tools {
namespace {

using nlohmann::json;

// two rotations are reported equal, or two matrices commuting, to this Frobenius norm
constexpr double kEqualTolerance = 1e-12;

// a quaternion as given, w first, and its unit form
struct QuaternionInput {
  Eigen::Quaterniond raw, unit;
};

QuaternionInput parseQuaternion(const std::string& text, const std::string& what) {
  const Eigen::VectorXd v = parseValueList(text, what);
  if (v.size() != 4) throw UsageError(what + ": expected 4 values (w, x, y, z), got " + std::to_string(v.size()));
  const Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
  if (!(q.coeffs().stableNorm() > 0.0)) throw UsageError(what + ": the zero quaternion is no rotation");
  return {q, robot::normalizedQuaternion(q)};
}

Eigen::Vector4d wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// everything about one unit quaternion r: matrix, axis-angle, exponential coordinates of r and -r
json describeRotation(const Eigen::Quaterniond& r, std::string& text) {
  const Eigen::Matrix3d M = robot::matrixOf(r);
  const robot::AxisAngle aa = robot::axisAngleOf(r);
  const Eigen::Vector3d w = robot::expCoordsOf(r);
  const Eigen::Quaterniond minus_r(-r.coeffs());
  // -r has the angle 2 pi - theta about the opposite axis: w(-r) = w(r) - 2 pi axis, also for the identity, whose
  // -r = [-1, 0, 0, 0] turns by 2 pi about any axis (the one shown)
  Eigen::Vector3d w_minus = robot::expCoordsOf(minus_r);
  if (w_minus.norm() < 1e-9) w_minus = w - 2.0 * M_PI * aa.axis;
  const Eigen::Vector3d w_canonical = robot::canonicalExpCoords(w);
  text += "rotation matrix M(r):\n" + formatMatrix(M);
  text += "axis: " + formatVector(aa.axis) + "\n";
  text += "angle: " + formatAngle(aa.angle) + "\n";
  text += "exponential coordinates of r:  " + formatVector(w) + "  (angle " + formatAngle(w.norm()) + ")\n";
  text += "exponential coordinates of -r: " + formatVector(w_minus) + "  (angle " + formatAngle(w_minus.norm()) +
          ", about the opposite axis)\n";
  text += "  they differ by 2 pi along the axis: w(r) - w(-r) = " + formatVector(w - w_minus) +
          "; both give M(r) (|exp - M| = " + robot::formatNumber((robot::expSO3(w_minus) - M).norm()) + ")\n";
  text += "canonical exponential coordinates (angle in [0, pi]): " + formatVector(w_canonical) + "\n";
  return {{"matrix", jsonMatrix(M)},
          {"axis", jsonVector(aa.axis)},
          {"angle_rad", aa.angle},
          {"angle_deg", aa.angle * 180.0 / M_PI},
          {"exp_coords", jsonVector(w)},
          {"exp_coords_of_negated", jsonVector(w_minus)},
          {"exp_coords_canonical", jsonVector(w_canonical)}};
}

json runQuat(const std::string& arg, std::string& text) {
  const QuaternionInput q = parseQuaternion(arg, "--quat");
  text += "q = " + formatVector(wxyz(q.raw)) + "  (w, x, y, z)\n";
  text += "|q| = " + robot::formatNumber(q.raw.norm()) + "\n";
  text += "unit quaternion r = q / |q| = " + formatVector(wxyz(q.unit)) + "\n";
  json j = {{"quaternion", jsonVector(wxyz(q.raw))}, {"norm", q.raw.norm()}, {"unit", jsonVector(wxyz(q.unit))}};
  j.update(describeRotation(q.unit, text));
  return j;
}

json runExp(const std::string& arg, std::string& text) {
  const Eigen::Vector3d w = parseVector3(arg, "--exp");
  const Eigen::Matrix3d K = robot::skew(w), R = robot::expSO3(w);
  const Eigen::Quaterniond r = robot::quaternionFromExpCoords(w);
  const robot::AxisAngle aa = robot::axisAngleOf(w);
  // beyond about 1e15 rad the angle modulo 2 pi is lost to rounding, and sin and cos of it mean nothing
  if (!(w.stableNorm() < 1e15) || !R.allFinite())
    throw UsageError("--exp: expected an angle |w| below 1e15 rad, whose turn modulo 2 pi is still known, got " +
                     robot::formatNumber(w.stableNorm()));
  text += "w = " + formatVector(w) + "\n";
  text += "[w]:\n" + formatMatrix(K);
  text += "exp([w]):\n" + formatMatrix(R);
  text += "quaternion (w, x, y, z): " + formatVector(wxyz(r)) + "\n";
  text += "axis: " + formatVector(aa.axis) + "\n";
  text += "angle: " + formatAngle(aa.angle) + "\n";
  return {{"exp_coords", jsonVector(w)},         {"skew", jsonMatrix(K)},       {"matrix", jsonMatrix(R)},
          {"quaternion", jsonVector(wxyz(r))},   {"axis", jsonVector(aa.axis)}, {"angle_rad", aa.angle},
          {"angle_deg", aa.angle * 180.0 / M_PI}};
}

json runCompose(const std::vector<std::string>& args, std::string& text) {
  const Eigen::Vector3d a = parseVector3(args.at(0), "--compose A");
  const Eigen::Vector3d b = parseVector3(args.at(1), "--compose B");
  for (const auto& [v, name] : {std::pair{a, "--compose A"}, std::pair{b, "--compose B"}})
    if (!(v.stableNorm() < 1e15))
      throw UsageError(std::string(name) + ": expected an angle below 1e15 rad, got " +
                       robot::formatNumber(v.stableNorm()));
  const Eigen::Matrix3d Ka = robot::skew(a), Kb = robot::skew(b);
  const Eigen::Matrix3d sum = robot::expSO3(a + b), product = robot::expSO3(a) * robot::expSO3(b);
  const Eigen::Matrix3d commutator = Ka * Kb - Kb * Ka;
  const double difference = (sum - product).norm();
  const bool commute = commutator.norm() <= kEqualTolerance, equal = difference <= kEqualTolerance;
  text += "wa = " + formatVector(a) + ", wb = " + formatVector(b) + "\n";
  text += "[wa]:\n" + formatMatrix(Ka) + "[wb]:\n" + formatMatrix(Kb);
  text += "exp([wa] + [wb]):\n" + formatMatrix(sum);
  text += "exp([wa]) exp([wb]):\n" + formatMatrix(product);
  text += "exp([wa] + [wb]) - exp([wa]) exp([wb]):\n" + formatMatrix(sum - product);
  text += "difference (Frobenius norm): " + robot::formatNumber(difference) + " -> " + (equal ? "equal" : "not equal") +
          "\n";
  text += "[wa][wb] - [wb][wa]:\n" + formatMatrix(commutator);
  text += std::string("[wa][wb] = [wb][wa]: ") + (commute ? "yes" : "no") + " (norm of the difference " +
          robot::formatNumber(commutator.norm()) + ")\n";
  return {{"wa", jsonVector(a)},
          {"wb", jsonVector(b)},
          {"exp_of_sum", jsonMatrix(sum)},
          {"product_of_exps", jsonMatrix(product)},
          {"difference_norm", difference},
          {"equal", equal},
          {"commutator", jsonMatrix(commutator)},
          {"commute", commute}};
}

json runMid(const std::vector<std::string>& args, std::string& text) {
  const QuaternionInput p = parseQuaternion(args.at(0), "--mid P");
  const QuaternionInput q = parseQuaternion(args.at(1), "--mid Q");
  const Eigen::Vector4d half = 0.5 * (wxyz(p.unit) + wxyz(q.unit));
  if (!(half.norm() > 1e-12))
    throw UsageError("--mid: Q = -P (the same rotation), so (P + Q) / 2 = 0 has no direction to normalise");
  const Eigen::Quaterniond r = robot::normalizedQuaternion(Eigen::Quaterniond(half[0], half[1], half[2], half[3]));
  const Eigen::Quaterniond s = robot::slerp(p.unit, q.unit, 0.5);
  const double geodesic = robot::geodesicAngle(p.unit, q.unit);
  const double l2 = robot::quaternionL2Distance(p.unit, q.unit);
  const double l2_negated = robot::quaternionL2Distance(p.unit, Eigen::Quaterniond(-q.unit.coeffs()));
  const double antipodal = robot::antipodalDistance(p.unit, q.unit);
  text += "p = " + formatVector(wxyz(p.unit)) + ", q = " + formatVector(wxyz(q.unit)) + "  (unit, w, x, y, z)\n";
  text += "(p + q) / 2 = " + formatVector(half) + "\n";
  text += "|(p + q) / 2| = " + robot::formatNumber(half.norm()) + "\n";
  text +=
      "normalised midpoint r = " + formatVector(wxyz(r)) + "  (= slerp(p, q, 1/2) = " + formatVector(wxyz(s)) + ")\n";
  json j = {{"p", jsonVector(wxyz(p.unit))}, {"q", jsonVector(wxyz(q.unit))},   {"half_sum", jsonVector(half)},
            {"half_sum_norm", half.norm()},  {"midpoint", jsonVector(wxyz(r))}, {"slerp_half", jsonVector(wxyz(s))}};
  j.update(describeRotation(r, text));
  if (wxyz(p.unit).dot(wxyz(q.unit)) < 0) {
    // the double cover: p and q are more than 90 degrees apart on the 3-sphere, so r halves the long way between
    // the two rotations; -q, the same rotation as q, gives the midpoint of the short way
    const Eigen::Quaterniond near =
        robot::normalizedQuaternion(Eigen::Quaterniond(p.unit.coeffs() - q.unit.coeffs()));
    text += "p . q < 0: r halves the long way between the rotations (" +
            formatAngle(robot::geodesicAngle(p.unit, r)) + " from p); with -q, the same rotation as q, the midpoint " +
            "of the short way is " + formatVector(wxyz(near)) + " (" + formatAngle(robot::geodesicAngle(p.unit, near)) +
            " from p)\n";
    j["midpoint_with_negated_q"] = jsonVector(wxyz(near));
  }
  text += "distances of p and q: geodesic angle " + formatAngle(geodesic) + "; |p - q| = " + robot::formatNumber(l2) +
          ", |p - (-q)| = " + robot::formatNumber(l2_negated) +
          " (-q is the same rotation as q); min(|p - q|, |p + q|) = " + robot::formatNumber(antipodal) + "\n";
  j["distances"] = {
      {"geodesic_angle_rad", geodesic}, {"l2", l2}, {"l2_to_negated_q", l2_negated}, {"antipodal_min_l2", antipodal}};
  return j;
}

}  // namespace

CommandAction addSo3Command(CLI::App& app) {
  struct Options {
    std::string quat, exp;
    std::vector<std::string> compose, mid;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("so3", "Rotations: quaternions, matrices, axis-angle, exponential coordinates");
  auto* quat = cmd->add_option("--quat", o->quat,
                               "A quaternion W,X,Y,Z (any norm): norm, unit form, matrix, axis, angle, "
                               "exponential coordinates of it and of its negative");
  auto* exp = cmd->add_option("--exp", o->exp, "Exponential coordinates WX,WY,WZ: [w], exp([w]) and its quaternion");
  auto* compose = cmd->add_option("--compose", o->compose,
                                  "Two exponential-coordinate vectors A B: exp([a] + [b]) beside exp([a]) exp([b])")
                      ->expected(2);
  auto* mid =
      cmd->add_option("--mid", o->mid, "Two quaternions P Q: the normalised midpoint, its axis and angle")->expected(2);
  quat->excludes(exp)->excludes(compose)->excludes(mid);
  exp->excludes(compose)->excludes(mid);
  compose->excludes(mid);
  cmd->add_flag("--json", o->json, "Print JSON");
  cmd->footer("Values accept numbers, pi, sqrtN, sqrt(...) and fractions: --quat 1/sqrt2,1/sqrt2,0,0");
  return [o] {
    std::string text;
    json j;
    if (!o->quat.empty()) {
      j = runQuat(o->quat, text);
    } else if (!o->exp.empty()) {
      j = runExp(o->exp, text);
    } else if (!o->compose.empty()) {
      j = runCompose(o->compose, text);
    } else if (!o->mid.empty()) {
      j = runMid(o->mid, text);
    } else {
      throw UsageError("so3: give one of --quat, --exp, --compose, --mid");
    }
    if (o->json)
      std::cout << j.dump(2) << "\n";
    else
      std::cout << text;
    return 0;
  };
}

}  // namespace tools
