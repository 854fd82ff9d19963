// A two-finger gripper on a wrist with masses, for the KDL comparisons: the right finger mimics the left (-1,
// +0.01), a tip mimics the right (2, 0.1).
#pragma once

namespace test_models {

inline constexpr const char* kMimicGripperUrdf = R"(<robot name="mimic_gripper">
  <link name="base"/>
  <link name="arm"><inertial><origin xyz="0.1 0 0.02" rpy="0.1 0 0.3"/><mass value="2"/>
    <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0.002" izz="0.025"/></inertial></link>
  <link name="left"><inertial><origin xyz="0 0.01 0"/><mass value="0.2"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial></link>
  <link name="right"><inertial><origin xyz="0 -0.01 0.01"/><mass value="0.3"/>
    <inertia ixx="0.001" ixy="0" ixz="0.0001" iyy="0.002" iyz="0" izz="0.0015"/></inertial></link>
  <link name="tip"><inertial><origin xyz="0.02 0 0"/><mass value="0.1"/>
    <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.5" rpy="0.1 0.2 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
  <joint name="left_slide" type="prismatic"><parent link="arm"/><child link="left"/><origin xyz="0.3 0.05 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="10" velocity="0.2"/></joint>
  <joint name="right_slide" type="prismatic"><parent link="arm"/><child link="right"/><origin xyz="0.3 -0.05 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.04" upper="0.01" effort="10" velocity="0.2"/>
    <mimic joint="left_slide" multiplier="-1" offset="0.01"/></joint>
  <joint name="tip_turn" type="revolute"><parent link="right"/><child link="tip"/><origin xyz="0.05 0 0" rpy="0 0.3 0"/>
    <axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="10" velocity="2"/>
    <mimic joint="right_slide" multiplier="2" offset="0.1"/></joint>
</robot>
)";

}  // namespace test_models
