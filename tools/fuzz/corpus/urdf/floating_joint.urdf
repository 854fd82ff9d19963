<?xml version="1.0"?>
<robot name="carrier">
  <link name="base"><visual><geometry><box size="0.4 0.4 0.1"/></geometry></visual>
    <inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="arm"><visual><geometry><cylinder radius="0.03" length="0.3"/></geometry></visual>
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="object"><visual><geometry><sphere radius="0.05"/></geometry></visual>
    <inertial><mass value="0.2"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tip"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
  <joint name="free" type="floating"><parent link="arm"/><child link="object"/><origin xyz="0 0 0.3" rpy="0 0 0.5"/></joint>
  <joint name="tip_joint" type="fixed"><parent link="object"/><child link="tip"/><origin xyz="0.05 0 0"/></joint>
</robot>
