// Geometry of the toy arm (metres), at q = 0 with the arm along +y:
//   base          box 0.8 x 0.8 x 1.5 standing on the ground, frame at the world origin
//   joint1        vertical axis through x = y = 0, rotating about -z
//   link1         capsule along the arm, frame at its centre (0, 0.8, 1.7)
//   joint2        on the arm 1.6 from joint1's axis, rotating about -z
//   link2         capsule along the arm, frame 0.8 beyond joint2 at z = 2.1
//   joint3        on the arm 2.0 beyond joint2, sliding along -z
//   link3         vertical capsule, frame on joint3's axis at z = 2.1 - q3
//   end_effector  bar across the arm, 1.25 below link3's frame
//   left_pad      (0, -0.55, -0.35) in the end effector frame; right_pad at (0, +0.55, -0.35)
#include "robot/builtin/toy_arm.h"

#include <cmath>

#include "robot/math/sin_cos.h"

namespace robot {
namespace {

const Eigen::Vector3d kDown(0, 0, -1);
const Eigen::Vector3d kBaseSize(0.8, 0.8, 1.5);
constexpr double kJoint1Height = 1.7;     // link1's frame height
constexpr double kLink1Half = 0.8;        // joint1 axis to link1's frame
constexpr double kJoint2Rise = 0.4;       // link2 sits this much above link1
constexpr double kLink2Half = 0.8;        // joint2 axis to link2's frame
constexpr double kJoint3Reach = 1.2;      // link2's frame to joint3's axis
constexpr double kEndEffectorDrop = 1.25;
constexpr double kPadSide = 0.55;
constexpr double kPadDrop = 0.35;

Eigen::Vector4d rgb(double r, double g, double b) { return {r, g, b, 1.0}; }

// a capsule lying along the link's y axis
// A capsule's frame turned so that its z axis lies along the link's y axis: exactly Rx(pi/2), written out
// so that no rounding noise reaches the generated URDF.
Pose alongY(const Eigen::Vector3d& p) {
  Pose X;
  X.R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  X.p = p;
  return X;
}

}  // namespace

ArticulationBuilder toyArmBuilder() {
  ArticulationBuilder b("toy_arm");
  b.addLink("base")
      .addShape(Geometry::box(kBaseSize), Pose::translation({0, 0, kBaseSize.z() / 2}), rgb(0.45, 0.47, 0.50))
      .setSolidMass(20.0);
  b.addLink("link1")
      .addShape(Geometry::capsule(0.2, 2 * kLink1Half), alongY(Eigen::Vector3d::Zero()), rgb(0.90, 0.45, 0.20))
      .setSolidMass(2.0);
  b.addLink("link2")
      .addShape(Geometry::capsule(0.2, 2 * kLink2Half), alongY(Eigen::Vector3d::Zero()), rgb(0.20, 0.55, 0.85))
      .setSolidMass(2.0);
  b.addLink("link3")
      .addShape(Geometry::capsule(0.1, 2.0), Pose::translation({0, 0, -0.15}), rgb(0.30, 0.70, 0.35))
      .setSolidMass(1.0);
  b.addLink("end_effector")
      .addShape(Geometry::box({0.2, 1.3, 0.1}), Pose::identity(), rgb(0.55, 0.35, 0.75))
      .setSolidMass(0.5);
  b.addLink("left_pad")
      .addShape(Geometry::box({0.2, 0.1, 0.6}), Pose::identity(), rgb(0.85, 0.75, 0.25))
      .setSolidMass(0.2);
  b.addLink("right_pad")
      .addShape(Geometry::box({0.2, 0.1, 0.6}), Pose::identity(), rgb(0.85, 0.75, 0.25))
      .setSolidMass(0.2);

  BuilderJoint j1{"joint1", JointType::Revolute, "base", "link1",
                  Pose::translation({0, 0, kJoint1Height}), Pose::translation({0, -kLink1Half, 0}),
                  kDown, 0.0, 2 * M_PI, 1000.0, 10.0};
  BuilderJoint j2{"joint2", JointType::Revolute, "link1", "link2",
                  Pose::translation({0, kLink1Half, kJoint2Rise}), Pose::translation({0, -kLink2Half, 0}),
                  kDown, -M_PI / 2, M_PI / 2, 1000.0, 10.0};
  BuilderJoint j3{"joint3", JointType::Prismatic, "link2", "link3", Pose::translation({0, kJoint3Reach, 0}),
                  Pose::identity(), kDown, -1.0, 1.0, 1000.0, 2.0};
  BuilderJoint ee{"end_effector_joint", JointType::Fixed, "link3", "end_effector",
                  Pose::translation({0, 0, -kEndEffectorDrop}), Pose::identity()};
  BuilderJoint lp{"left_pad_joint", JointType::Fixed, "end_effector", "left_pad",
                  Pose::translation({0, -kPadSide, -kPadDrop}), Pose::identity()};
  BuilderJoint rp{"right_pad_joint", JointType::Fixed, "end_effector", "right_pad",
                  Pose::translation({0, kPadSide, -kPadDrop}), Pose::identity()};
  b.addJoint(j1).addJoint(j2).addJoint(j3).addJoint(ee).addJoint(lp).addJoint(rp);
  return b;
}

Model toyArmModel() { return toyArmBuilder().build(); }

Pose toyArmEndEffectorPose(const Eigen::Vector3d& q) {
  // both revolute axes are -z, so the arm's heading is the angle sum q1 + q2, measured from +y towards +x
  double s1, c1, s12, c12;
  sinCos(q[0], s1, c1);
  sinCos(q[0] + q[1], s12, c12);
  Pose T;
  T.R << c12, s12, 0, -s12, c12, 0, 0, 0, 1;
  T.p << 1.6 * s1 + 2.0 * s12, 1.6 * c1 + 2.0 * c12, 0.85 - q[2];
  return T;
}

std::array<Pose, 7> toyArmClosedFormPoses(const Eigen::Vector3d& q) {
  double s1, c1, s12, c12;
  sinCos(q[0], s1, c1);
  sinCos(q[0] + q[1], s12, c12);
  Pose base, link1, link2, link3, ee, left, right;
  link1.R << c1, s1, 0, -s1, c1, 0, 0, 0, 1;
  link1.p << 0.8 * s1, 0.8 * c1, 1.7;
  link2.R << c12, s12, 0, -s12, c12, 0, 0, 0, 1;
  link2.p << 1.6 * s1 + 0.8 * s12, 1.6 * c1 + 0.8 * c12, 2.1;
  link3.R = link2.R;
  link3.p << 1.6 * s1 + 2.0 * s12, 1.6 * c1 + 2.0 * c12, 2.1 - q[2];
  ee = toyArmEndEffectorPose(q);
  // the pads sit 0.55 to either side along the arm's heading (s12, c12) and 0.35 below the bar
  left.R = right.R = ee.R;
  left.p << ee.p.x() - 0.55 * s12, ee.p.y() - 0.55 * c12, ee.p.z() - 0.35;
  right.p << ee.p.x() + 0.55 * s12, ee.p.y() + 0.55 * c12, ee.p.z() - 0.35;
  return {base, link1, link2, link3, ee, left, right};
}

}  // namespace robot
