<?xml version="1.0"?>
<!-- A 7-DoF arm with the kinematics of the modified Denavit-Hartenberg table published for the Franka Emika
     Panda (a, d, alpha per joint: 0 0.333 0 | 0 0 -pi/2 | 0 0.316 pi/2 | 0.0825 0 pi/2 | -0.0825 0.384 -pi/2 |
     0 0 pi/2 | 0.088 0 pi/2 | flange d 0.107) and its joint limits. Each joint origin is
     Rx(alpha) Tx(a) Tz(d): xyz = (a, -d sin alpha, d cos alpha), rpy = (alpha, 0, 0), axis z. Geometry is
     primitive (a sphere per joint housing, a cylinder per segment); masses are rough, inertias of spheres. -->
<robot name="seven_dof_arm">
  <link name="link0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.01024" ixy="0" ixz="0" iyy="0.01024" iyz="0" izz="0.01024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1665" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.333"/></geometry>
      <material name="link0_color"><color rgba="0.9 0.9 0.92 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.1665" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.333"/></geometry>
    </collision>
  </link>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.00768" ixy="0" ixz="0" iyy="0.00768" iyz="0" izz="0.00768"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
      <material name="link1_color"><color rgba="0.9 0.9 0.92 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.00768" ixy="0" ixz="0" iyy="0.00768" iyz="0" izz="0.00768"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
      <material name="link2_color"><color rgba="0.25 0.25 0.28 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.158 0" rpy="0 1.5707963267948966 -1.5707963267948966"/>
      <geometry><cylinder radius="0.06" length="0.316"/></geometry>
      <material name="link2_color"><color rgba="0.25 0.25 0.28 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.158 0" rpy="0 1.5707963267948966 -1.5707963267948966"/>
      <geometry><cylinder radius="0.06" length="0.316"/></geometry>
    </collision>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0064" ixy="0" ixz="0" iyy="0.0064" iyz="0" izz="0.0064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
      <material name="link3_color"><color rgba="0.9 0.9 0.92 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.04125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.0825"/></geometry>
      <material name="link3_color"><color rgba="0.9 0.9 0.92 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.04125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.0825"/></geometry>
    </collision>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0064" ixy="0" ixz="0" iyy="0.0064" iyz="0" izz="0.0064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
      <material name="link4_color"><color rgba="0.25 0.25 0.28 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.04125 0.192 0" rpy="0 1.5707963267948966 1.7824231355605265"/>
      <geometry><cylinder radius="0.06" length="0.392762332715"/></geometry>
      <material name="link4_color"><color rgba="0.25 0.25 0.28 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.04125 0.192 0" rpy="0 1.5707963267948966 1.7824231355605265"/>
      <geometry><cylinder radius="0.06" length="0.392762332715"/></geometry>
    </collision>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0064" ixy="0" ixz="0" iyy="0.0064" iyz="0" izz="0.0064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
      <material name="link5_color"><color rgba="0.9 0.9 0.92 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.00384" ixy="0" ixz="0" iyy="0.00384" iyz="0" izz="0.00384"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
      <material name="link6_color"><color rgba="0.25 0.25 0.28 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.044 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.088"/></geometry>
      <material name="link6_color"><color rgba="0.25 0.25 0.28 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.044 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.088"/></geometry>
    </collision>
  </link>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00128" ixy="0" ixz="0" iyy="0.00128" iyz="0" izz="0.00128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
      <material name="link7_color"><color rgba="0.9 0.9 0.92 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.0535" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.107"/></geometry>
      <material name="link7_color"><color rgba="0.9 0.9 0.92 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0535" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.107"/></geometry>
    </collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="link0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <joint name="joint7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="flange"/>
  <joint name="flange_joint" type="fixed">
    <parent link="link7"/>
    <child link="flange"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.001008" ixy="0" ixz="0" iyy="0.001008" iyz="0" izz="0.001008"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.06 0.2 0.06"/></geometry>
      <material name="hand_color"><color rgba="0.25 0.25 0.28 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.06 0.2 0.06"/></geometry>
    </collision>
  </link>
  <joint name="hand_joint" type="fixed">
    <parent link="flange"/>
    <child link="hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="end_effector"/>
  <joint name="end_effector_joint" type="fixed">
    <parent link="hand"/>
    <child link="end_effector"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
</robot>
