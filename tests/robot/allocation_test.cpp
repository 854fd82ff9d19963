// Forward kinematics, Jacobians, point velocities and the position solver allocate nothing per call. This file
// replaces malloc and its family in robot_tests with counting versions that forward to glibc's own
// (__libc_malloc and friends): operator new and Eigen's dynamic matrices both allocate through malloc, so
// every heap allocation is counted.
// AddressSanitizer replaces malloc itself: a counter in its place would break it, so the sanitizer build leaves
// these tests out (the normal build runs them)
#if defined(__has_feature)
#if __has_feature(address_sanitizer)  // clang's spelling; GCC defines __SANITIZE_ADDRESS__
#define __SANITIZE_ADDRESS__ 1
#endif
#endif
#if !defined(__SANITIZE_ADDRESS__)
#include <malloc.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "robot/dynamics/dynamics.h"
#include "robot/dynamics/floating_dynamics.h"
#include "robot/kinematics/jacobian.h"
#include "robot/kinematics/inverse_kinematics.h"
#include "robot/kinematics/point_reacher.h"
#include "robot/builtin/toy_arm.h"
#include "robot/urdf/urdf_loader.h"

extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t n, size_t size);
void* __libc_realloc(void* p, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
void __libc_free(void* p);
}

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" {
void* malloc(size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(size_t n, size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
void* memalign(size_t alignment, size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(size_t alignment, size_t size) { return memalign(alignment, size); }
int posix_memalign(void** out, size_t alignment, size_t size) {
  void* p = memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}

namespace {

// the allocations `f` makes
template <class F>
long allocationsOf(F&& f) {
  const long before = g_allocations.load();
  f();
  return g_allocations.load() - before;
}

}  // namespace

// keeps the compiler from removing an allocation whose result is not used
void escape(const void* p) { asm volatile("" : : "g"(p) : "memory"); }

TEST_CASE("the allocation counter sees operator new and Eigen's dynamic vectors", "[robot][allocation]") {
  CHECK(allocationsOf([] {
          int* p = new int(3);
          escape(p);
          delete p;
        }) == 1);
  CHECK(allocationsOf([] {
          Eigen::VectorXd v = Eigen::VectorXd::Zero(7);
          escape(v.data());
        }) == 1);
}

TEST_CASE("forward kinematics, jacobians and point velocities allocate nothing per call", "[robot][allocation]") {
  // an arm carrying a free object on a floating joint, and a wrist on it
  const std::string carrier =
      "<robot name=\"carrier\"><link name=\"base\"/><link name=\"arm\"/><link name=\"object\"/><link name=\"wrist\"/>"
      "<joint name=\"shoulder\" type=\"continuous\"><parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 1 0\"/>"
      "</joint><joint name=\"free\" type=\"floating\"><parent link=\"arm\"/><child link=\"object\"/>"
      "<origin xyz=\"0 0 0.3\"/></joint><joint name=\"wrist_joint\" type=\"continuous\"><parent link=\"object\"/>"
      "<child link=\"wrist\"/><axis xyz=\"1 0 0\"/></joint></robot>";
  for (const robot::Model& model :
       {robot::toyArmModel(), robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf"),
        robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/toy_car.urdf"), robot::loadUrdfString(carrier, "carrier.urdf")}) {
    INFO(model.name());
    robot::JacobianData data(model);
    robot::Matrix6Xd J(6, model.nv());
    robot::Matrix3Xd Jv(3, model.nv());
    Eigen::VectorXd q = Eigen::VectorXd::Constant(model.dof(), 0.3);
    const Eigen::VectorXd qdot = Eigen::VectorXd::Ones(model.nv());
    for (int ji : model.movableJoints()) {
      const robot::Joint& j = model.joints()[static_cast<std::size_t>(ji)];
      if (j.type == robot::JointType::Floating) q.segment<4>(j.q_index + 3).setConstant(0.5);  // a unit quaternion
    }
    REQUIRE_NOTHROW(model.checkQuaternions(q));
    const int tip = static_cast<int>(model.links().size()) - 1;
    const Eigen::Vector3d p_LP(0.1, 0.2, 0.3);
    Eigen::Vector3d v;
    const long n = allocationsOf([&] {
      for (int k = 0; k < 10; ++k) {
        robot::updateKinematics(model, q, data);
        robot::linkJacobian(model, data, tip, robot::TwistFrame::Space, J);
        robot::linkJacobian(model, data, tip, robot::TwistFrame::Body, J);
        robot::pointJacobian(model, data, tip, p_LP, Jv);
        v = robot::pointVelocity(model, data, tip, p_LP, qdot);
      }
    });
    CHECK(n == 0);
    CHECK(v.allFinite());
  }
}

TEST_CASE("the position solver allocates nothing per solve", "[robot][allocation]") {
  const robot::Model model = robot::toyArmModel();
  robot::PointReacher reacher(model, model.findLink("end_effector"), Eigen::Vector3d::Zero(),
                              robot::jointLimitRanges(model));
  const Eigen::Vector3d target = reacher.pointAt(Eigen::Vector3d(1.3, 0.9, 0.4));
  Eigen::VectorXd q = Eigen::Vector3d(1.0, 0.5, 0.2);
  double miss = 0;
  const long n = allocationsOf([&] { miss = reacher.solve(target, q); });
  CHECK(n == 0);
  CHECK(miss < 1e-9);
}

TEST_CASE("inverse kinematics allocates nothing per solve, restarts included", "[robot][allocation][ik]") {
  const robot::Model model = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf");
  const int tip = static_cast<int>(model.links().size()) - 1;
  robot::InverseKinematics ik(model, tip);
  const Eigen::VectorXd q_goal = Eigen::VectorXd::Constant(model.dof(), 0.4);
  const robot::Pose X_goal = robot::computeLinkPoses(model, q_goal)[static_cast<std::size_t>(tip)];
  robot::Pose X_far = X_goal;
  X_far.p += Eigen::Vector3d(50, 0, 0);  // out of reach: every restart runs
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  robot::IkResult reached, missed;
  const long n = allocationsOf([&] {
    reached = ik.solve(X_goal, q);
    missed = ik.solve(X_far, q);
  });
  CHECK(n == 0);
  CHECK(reached.converged);
  CHECK_FALSE(missed.converged);
  CHECK(missed.attempts == 1 + ik.options().restarts);
}

TEST_CASE("inverse and forward dynamics, the mass matrices and the energies allocate nothing per call",
          "[robot][allocation][dynamics]") {
  for (const robot::Model& model :
       {robot::toyArmModel(), robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf"),
        robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/toy_car.urdf")}) {
    INFO(model.name());
    robot::DynamicsData data(model);
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(model.dof(), 0.3), qd = Eigen::VectorXd::Ones(model.dof());
    double energy = 0;
    const long n = allocationsOf([&] {
      for (int k = 0; k < 10; ++k) {
        robot::inverseDynamics(model, data, q, qd, qd);
        robot::massMatrix(model, data, q);
        robot::gravityTorques(model, data, q);
        robot::coriolisTorques(model, data, q, qd);
        robot::forwardDynamics(model, data, q, qd, data.tau);
        energy += robot::kineticEnergy(model, data, q, qd) + robot::potentialEnergy(model, data, q);
        energy += robot::centreOfMass(model, data, q).norm();
        const robot::Vector6d V = robot::Vector6d::Constant(0.2);
        robot::floatingInverseDynamics(model, data, q, V, qd, V, qd);
        robot::floatingMassMatrix(model, data, q);
        robot::floatingForwardDynamics(model, data, q, V, qd, data.tau);
        energy += robot::floatingKineticEnergy(model, data, q, V, qd);
      }
    });
    CHECK(n == 0);
    CHECK(std::isfinite(energy));
  }
}
#endif  // !defined(__SANITIZE_ADDRESS__)
