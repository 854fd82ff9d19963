#include "robot/analysis/symbolic_fk.h"

#include <algorithm>
#include <cmath>

#include "robot/kinematics/kinematic_chain.h"

namespace robot {
namespace {

using Poly = TrigPolynomial;
using Mat3 = std::array<std::array<Poly, 3>, 3>;

Mat3 identity() {
  Mat3 M;
  for (int i = 0; i < 3; ++i) M[i][i] = Poly::constant(1.0);
  return M;
}

Mat3 timesConstant(const Mat3& A, const Eigen::Matrix3d& B) {
  Mat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k)
        if (B(k, c) != 0.0) out[r][c] = out[r][c] + A[r][k].scaled(B(k, c));
  return out;
}

Mat3 times(const Mat3& A, const Mat3& B) {
  Mat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k)
        if (!A[r][k].isZero() && !B[k][c].isZero()) out[r][c] = out[r][c] + A[r][k] * B[k][c];
  return out;
}

// Rot(a, q) = I + sin(q) [a] + (1 - cos(q)) [a]^2 = (I + [a]^2) + sin(q) [a] - cos(q) [a]^2
Mat3 rotationAbout(const Eigen::Vector3d& a, int q_index, int dof) {
  Eigen::Matrix3d K;
  K << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  const Eigen::Matrix3d K2 = K * K, C = Eigen::Matrix3d::Identity() + K2;
  const Poly s = Poly::sinOf(q_index, dof), c = Poly::cosOf(q_index, dof);
  Mat3 M;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) {
      // the exact zeros of a frame-aligned axis stay exact: 1 - 1 cancels, and no 1e-17 terms appear
      M[r][k] = Poly::constant(C(r, k)) + s.scaled(K(r, k)) + c.scaled(-K2(r, k));
      M[r][k].simplify();
    }
  return M;
}

// the fewest decimals (0 to 6) that write x exactly, to 1e-12
int decimalsOf(double x) {
  for (int d = 0; d <= 6; ++d) {
    const double scale = std::pow(10.0, d);
    if (std::abs(std::round(x * scale) / scale - x) <= 1e-12 * std::max(1.0, std::abs(x))) return d;
  }
  return 6;
}

}  // namespace

SymbolicPose symbolicForwardKinematics(const Model& model, int link) {
  model.requireOneValuePerJoint("symbolic forward kinematics");
  const std::vector<int> chain = chainToLink(model, link);
  const int dof = model.dof();
  SymbolicPose X;
  X.link = link;
  X.decimals = 1;
  Mat3 R = identity();
  std::array<Poly, 3>& p = X.p;
  for (int ji : chain) {
    const Joint& j = model.joints()[ji];
    for (int k = 0; k < 3; ++k) {
      X.decimals = std::max(X.decimals, decimalsOf(j.X_PJ.p[k]));
      if (j.movable()) X.decimals = std::max(X.decimals, decimalsOf(j.axis[k]));
    }
    // p_WC = p_WP + R_WP p_PJ (+ R_WP R_PJ axis q for a prismatic joint); R_WC = R_WP R_PJ (Rot(axis, q))
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k)
        if (j.X_PJ.p[k] != 0.0) p[r] = p[r] + R[r][k].scaled(j.X_PJ.p[k]);
    R = timesConstant(R, j.X_PJ.R);
    if (j.mimics() && (j.q_scale != 1.0 || j.q_offset != 0.0))
      throw ModelError("joint '" + j.name + "' mimics another with a multiplier or offset, which the closed form "
                       "does not write");
    switch (j.type) {
      case JointType::Revolute:
      case JointType::Continuous:
        R = times(R, rotationAbout(j.axis, j.q_index, dof));
        X.joints.push_back(ji);
        break;
      case JointType::Prismatic: {
        const Poly qv = Poly::valueOf(j.q_index, dof);
        for (int r = 0; r < 3; ++r)
          for (int k = 0; k < 3; ++k)
            if (j.axis[k] != 0.0) p[r] = p[r] + (R[r][k] * qv).scaled(j.axis[k]);
        X.joints.push_back(ji);
        break;
      }
      case JointType::Fixed: break;
      case JointType::Floating: break;  // refused above (requireOneValuePerJoint)
    }
    for (auto& row : R)
      for (Poly& e : row) e.simplify();
    for (Poly& e : p) e.simplify();
  }
  X.R = R;
  return X;
}

Pose SymbolicPose::evaluate(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  Pose X;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.R(r, c) = R[r][c].evaluate(q);
    X.p[r] = p[r].evaluate(q);
  }
  return X;
}

std::string SymbolicPose::entryText(int r, int c) const {
  if (r == 3) return c == 3 ? "1" : "0";
  return c == 3 ? p[r].text(decimals) : R[r][c].text(decimals);
}

std::string SymbolicPose::text() const {
  std::array<size_t, 4> width{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) width[c] = std::max(width[c], entryText(r, c).size());
  std::string s;
  for (int r = 0; r < 4; ++r) {
    s += "[ ";
    for (int c = 0; c < 4; ++c) {
      const std::string e = entryText(r, c);
      s += e + std::string(width[c] - e.size() + (c < 3 ? 2 : 1), ' ');
    }
    s += "]\n";
  }
  return s;
}

std::string SymbolicPose::latex() const {
  std::string s = "\\begin{bmatrix}\n";
  for (int r = 0; r < 4; ++r) {
    s += "  ";
    for (int c = 0; c < 4; ++c) {
      if (c) s += " & ";
      if (r == 3)
        s += c == 3 ? "1" : "0";
      else
        s += c == 3 ? p[r].latex(decimals) : R[r][c].latex(decimals);
    }
    s += r < 3 ? " \\\\\n" : "\n";
  }
  return s + "\\end{bmatrix}";
}

}  // namespace robot
