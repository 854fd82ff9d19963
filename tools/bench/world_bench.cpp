// The simulation: a kinematic set with readback, and one motor-driven step with readback, each against the
// bare Bullet calls it is built on, on the same multibody.
#include <functional>
#include <limits>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include "alloc_counter.h"
#include "bench_common.h"
#include "robot/urdf/urdf_loader.h"
#include "sim/world.h"

namespace {

void BM_WorldSetConfigurationAndRead(benchmark::State& state) {
  sim::World world(bench::toyArm());
  const auto& qs = bench::toyArmConfigurations();
  size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    world.setConfiguration(qs[i++ & 1023]);
    const std::vector<robot::Pose>& X_WL = world.readLinkPoses();
    benchmark::DoNotOptimize(X_WL.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}
BENCHMARK(BM_WorldSetConfigurationAndRead);

// the two halves of the above, for a breakdown
void BM_WorldSetConfiguration(benchmark::State& state) {
  sim::World world(bench::toyArm());
  const auto& qs = bench::toyArmConfigurations();
  size_t i = 0;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    world.setConfiguration(qs[i++ & 1023]);
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}
BENCHMARK(BM_WorldSetConfiguration);

void BM_WorldReadLinkPoses(benchmark::State& state) {
  sim::World world(bench::toyArm());
  world.setConfiguration(bench::toyArmConfigurations()[0]);
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    const std::vector<robot::Pose>& X_WL = world.readLinkPoses();
    benchmark::DoNotOptimize(X_WL.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}
BENCHMARK(BM_WorldReadLinkPoses);

void BM_BulletSetJointPosAndForwardKinematics(benchmark::State& state) {
  sim::World world(bench::toyArm());
  btMultiBody& mb = *world.multibody();
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  const auto& qs = bench::toyArmConfigurations();
  size_t i = 0;
  mb.forwardKinematics(scratch_q, scratch_m);  // sizes the scratch arrays
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    const Eigen::Vector3d& q = qs[i++ & 1023];
    for (int l = 0; l < mb.getNumLinks(); ++l) {
      mb.setJointPos(l, q[l]);
      mb.setJointVel(l, 0.0);
    }
    mb.forwardKinematics(scratch_q, scratch_m);
    benchmark::DoNotOptimize(&mb.getLink(mb.getNumLinks() - 1).m_cachedWorldTransform);
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}
BENCHMARK(BM_BulletSetJointPosAndForwardKinematics);

// both worlds hold the arm at the same configuration with their motors
const Eigen::Vector3d kHold(0.7, -0.4, 0.3);

void heldStep(benchmark::State& state, const robot::Model& model, const Eigen::VectorXd& q,
              sim::WorldConfig::Drive drive, bool feed_forward = true);
// the motors holding with (the default) or without the model's feed-forward torques
void BM_WorldMotorStepAndRead(benchmark::State& state) {
  heldStep(state, bench::toyArm(), kHold, sim::WorldConfig::Drive::Motors);
}
BENCHMARK(BM_WorldMotorStepAndRead);

void BM_WorldMotorStepNoFeedForward(benchmark::State& state) {
  heldStep(state, bench::toyArm(), kHold, sim::WorldConfig::Drive::Motors, false);
}
BENCHMARK(BM_WorldMotorStepNoFeedForward);

// a held step + readback of `model` at q, driven by the motors (with or without feed-forward) or by computed
// torques (no motor constraints); "hold_error" is the largest |q - target| at the end, rad or m
// steps a world of `model` set to q and reads its links back, as the held steps below do
void stepAndRead(benchmark::State& state, const robot::Model& model, const Eigen::VectorXd& q,
                 const sim::WorldConfig& config, const std::function<void(sim::World&)>& setup = {}) {
  sim::World world(model, config);
  if (setup) setup(world);
  world.setConfiguration(q);
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    world.step();
    const std::vector<robot::Pose>& X_WL = world.readLinkPoses();
    benchmark::DoNotOptimize(X_WL.data());
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
  state.counters["hold_error"] = (world.jointPositions() - q).cwiseAbs().maxCoeff();
}

void heldStep(benchmark::State& state, const robot::Model& model, const Eigen::VectorXd& q,
              sim::WorldConfig::Drive drive, bool feed_forward) {
  sim::WorldConfig config;
  config.drive = drive;
  config.feed_forward = feed_forward;
  stepAndRead(state, model, q, config);
}

const robot::Model& sevenDofArm() {
  static const robot::Model m = robot::loadUrdfFile(ROBOSANDBOX_ASSETS_DIR "/seven_dof_arm.urdf");
  return m;
}
const Eigen::VectorXd& sevenDofHold() {
  static const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0.4, -0.6, 0.3, -1.2, 0.2, 0.8, -0.3).finished();
  return q;
}

void BM_WorldComputedTorqueStep(benchmark::State& state) {
  heldStep(state, bench::toyArm(), kHold, sim::WorldConfig::Drive::ComputedTorque);
}
BENCHMARK(BM_WorldComputedTorqueStep);
// the floor of the computed-torque step: Bullet's step + readback of the toy arm with no motors and no torques
// of ours (gravity off, so that it stays where it is set and its limits stay out of the solve)
void BM_WorldPassiveStep(benchmark::State& state) {
  sim::WorldConfig config;
  config.joint_motors = false;
  config.gravity = Eigen::Vector3d::Zero();
  stepAndRead(state, bench::toyArm(), kHold, config);
}
BENCHMARK(BM_WorldPassiveStep);
void BM_SevenDofMotorStep(benchmark::State& state) {
  heldStep(state, sevenDofArm(), sevenDofHold(), sim::WorldConfig::Drive::Motors);
}
BENCHMARK(BM_SevenDofMotorStep);
void BM_SevenDofComputedTorqueStep(benchmark::State& state) {
  heldStep(state, sevenDofArm(), sevenDofHold(), sim::WorldConfig::Drive::ComputedTorque);
}
BENCHMARK(BM_SevenDofComputedTorqueStep);
// the 7-DoF arm held by SAPIEN-style spring-damper drives on every joint (stiffness 1e4, damping 1e2, gravity
// compensated; stepped together over the mass matrix, sim/joint_drives.cpp) instead of Bullet's motors
void BM_SevenDofPdDriveStep(benchmark::State& state) {
  stepAndRead(state, sevenDofArm(), sevenDofHold(), sim::WorldConfig{}, [](sim::World& world) {
    const world::DriveProperty d{1e4, 1e2, std::numeric_limits<double>::infinity(), true};
    for (int qi = 0; qi < world.model().dof(); ++qi) world.setDriveProperty(qi, d);
  });
}
BENCHMARK(BM_SevenDofPdDriveStep);

void BM_BulletBareStep(benchmark::State& state) {
  sim::World world(bench::toyArm());
  world.setConfiguration(kHold);
  world.step();  // the motors' speed clamps as the World's own step leaves them, so both solve the same rows
  btMultiBodyDynamicsWorld& dw = *world.dynamicsWorld();
  const double dt = world.config().timestep;
  const auto before = bench::allocationCount();
  for (auto _ : state) {
    dw.stepSimulation(dt, 0, dt);
    benchmark::ClobberMemory();
  }
  bench::reportAllocations(state, before);
}
BENCHMARK(BM_BulletBareStep);

}  // namespace

namespace {
// a World of the toy arm built and torn down: what every case of a scene pays once, before its steps
void BM_WorldCreateAndDestroy(benchmark::State& state) {
  const robot::Model& model = bench::toyArm();
  for (auto _ : state) {
    sim::World world(model);
    benchmark::DoNotOptimize(&world);
  }
}
BENCHMARK(BM_WorldCreateAndDestroy)->Unit(benchmark::kMicrosecond);
}  // namespace
