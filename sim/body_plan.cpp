#include "sim/body_plan.h"

#include <Eigen/Eigenvalues>
#include <vector>

namespace sim {
namespace {

// the inertia of a body's welded links (`body_links`), about its centre of mass, in frame B; and that centre
void combineMass(const robot::Model& model, const MultibodyPlan& plan, const std::vector<int>& body_links,
                 double& mass, Eigen::Vector3d& com_B, Eigen::Matrix3d& I_B, int override_link,
                 const robot::Inertial* override_inertial) {
  // the link's inertial, or the override in its place; null for a massless link
  const auto inertialOf = [&](std::size_t li) -> const robot::Inertial* {
    if (override_inertial && static_cast<int>(li) == override_link) return override_inertial;
    const auto& in = model.links()[li].inertial;
    return in ? &*in : nullptr;
  };
  mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const int l : body_links) {
    const auto li = static_cast<std::size_t>(l);
    const auto& in = inertialOf(li);
    if (!in) continue;
    mass += in->mass;
    moment += in->mass * (plan.links[li].X_BL * in->X_LI.p);
  }
  com_B = mass > 0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero();
  I_B.setZero();
  for (const int l : body_links) {
    const auto li = static_cast<std::size_t>(l);
    const auto& in = inertialOf(li);
    if (!in) continue;
    // rotate the link's tensor into B, then move it from the link's COM to the body's COM
    const robot::Pose X_BI = plan.links[li].X_BL * in->X_LI;
    const Eigen::Vector3d d = X_BI.p - com_B;
    I_B += X_BI.R * in->I_I * X_BI.R.transpose() +
           in->mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  I_B = 0.5 * (I_B + I_B.transpose());
}

}  // namespace

MultibodyPlan planMultibody(const robot::Model& model, int override_link, const robot::Inertial* override_inertial) {
  MultibodyPlan plan;
  plan.links.resize(model.links().size());
  plan.body_of_q.assign(model.dof(), -1);

  // bodies: the base, then one per movable joint, parents first; fixed joints weld links to their parent's body
  BodyPlan base;
  base.lead_link = model.rootLink();
  plan.bodies.push_back(base);
  plan.links[model.rootLink()] = LinkPlacement{0, robot::Pose::identity(), {}};
  for (int ji : model.traversal()) {
    const robot::Joint& j = model.joints()[ji];
    const LinkPlacement& parent = plan.links[j.parent_link];
    if (!j.movable()) {
      plan.links[j.child_link] = LinkPlacement{parent.body, parent.X_BL * j.X_PJ, {}};
      continue;
    }
    BodyPlan b;
    b.joint = ji;
    b.parent_body = parent.body;
    b.lead_link = j.child_link;
    b.X_PJ = parent.X_BL * j.X_PJ;
    (j.mimics() ? plan.mimic_bodies.emplace_back() : plan.body_of_q[j.q_index]) = static_cast<int>(plan.bodies.size());
    plan.links[j.child_link] = LinkPlacement{static_cast<int>(plan.bodies.size()), robot::Pose::identity(), {}};
    plan.bodies.push_back(b);
  }

  // each body's welded mass, and the mass it carries: its own and its descendants' (bodies are parent-first)
  const int n_bodies = static_cast<int>(plan.bodies.size());
  std::vector<Eigen::Vector3d> coms(n_bodies);
  std::vector<Eigen::Matrix3d> inertias(n_bodies);
  std::vector<double> carried(n_bodies, 0.0);
  std::vector<std::vector<int>> links_of_body(static_cast<std::size_t>(n_bodies));  // grouped once: linear in size
  for (std::size_t li = 0; li < plan.links.size(); ++li)
    links_of_body[static_cast<std::size_t>(plan.links[li].body)].push_back(static_cast<int>(li));
  for (int bi = 0; bi < n_bodies; ++bi) {
    combineMass(model, plan, links_of_body[static_cast<std::size_t>(bi)], plan.bodies[bi].mass, coms[bi], inertias[bi], override_link, override_inertial);
    carried[bi] = plan.bodies[bi].mass;
  }
  for (int bi = n_bodies - 1; bi > 0; --bi) carried[plan.bodies[bi].parent_body] += carried[bi];

  // mass properties at the centre of mass, along principal axes
  for (int bi = 0; bi < n_bodies; ++bi) {
    BodyPlan& b = plan.bodies[bi];
    Eigen::Vector3d& com = coms[bi];
    Eigen::Matrix3d& I = inertias[bi];
    if (b.joint >= 0 && !(b.mass > 0.0)) {
      const std::string name = model.links()[b.lead_link].name;
      if (!(carried[bi] > 0.0))
        throw robot::ModelError("link '" + name + "', the links fixed to it and everything it carries have no mass; " +
                                "a moving part needs mass to be simulated");
      b.mass = 1e-6 * carried[bi];
      com.setZero();
      I = Eigen::Matrix3d::Identity() * (1e-12 * b.mass);  // raised below to the floor of the moments
      plan.warnings.push_back("link '" + name + "' moves but has no mass; given " + robot::formatShort(b.mass) +
                              " kg (1e-6 of the mass it carries) so that it can be simulated");
    }
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    Eigen::Vector3d moments = I.diagonal();
    const bool diagonal = (I - Eigen::Matrix3d(I.diagonal().asDiagonal())).isZero(0.0);
    if (!diagonal) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
      axes = eig.eigenvectors();
      moments = eig.eigenvalues();
      if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    }
    const double floor = std::max(1e-12, 1e-9 * moments.cwiseAbs().maxCoeff());
    b.principal_inertia = moments.cwiseMax(floor);
    b.X_BC = robot::Pose{axes, com};
  }
  for (LinkPlacement& l : plan.links) {
    l.X_CL = plan.bodies[l.body].X_BC.inverse() * l.X_BL;
    l.unrotated = l.X_CL.R.isIdentity(0.0);
  }
  return plan;
}

}  // namespace sim
