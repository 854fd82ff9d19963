<?xml version="1.0"?>
<robot name="fuzz_seed">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base">
    <inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><box size="0.2 0.2 0.2"/></geometry><material name="grey"/></visual>
    <collision><geometry><cylinder radius="0.1" length="0.2"/></geometry></collision>
  </link>
  <link name="slider"><visual><geometry><sphere radius="0.05"/></geometry></visual></link>
  <link name="finger_a"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4"/></inertial>
    <collision><geometry><capsule radius="0.01" length="0.05"/></geometry></collision></link>
  <link name="finger_b"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4"/></inertial>
    <visual><geometry><mesh filename="package://fuzz_pkg/meshes/finger.stl" scale="1 1 1"/></geometry></visual></link>
  <link name="wheel"/>
  <joint name="plane" type="planar"><parent link="base"/><child link="slider"/><axis xyz="0 0 1"/></joint>
  <joint name="a" type="prismatic"><parent link="slider"/><child link="finger_a"/><origin xyz="0 0.02 0" rpy="0 0 1.57"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="20" velocity="0.2"/><dynamics damping="0.1"/></joint>
  <joint name="b" type="prismatic"><parent link="slider"/><child link="finger_b"/><origin xyz="0 -0.02 0"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="20" velocity="0.2"/><mimic joint="a" multiplier="1" offset="0"/></joint>
  <joint name="spin" type="continuous"><parent link="base"/><child link="wheel"/><axis xyz="1 0 0"/></joint>
</robot>
