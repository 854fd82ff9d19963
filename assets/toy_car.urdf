<?xml version="1.0"?>
<!-- A toy car after the articulation of SAPIEN's tutorial: a box body, a front steering link and four wheels.
     The steering joint turns about a kingpin tilted 10 degrees back from vertical (axis (-sin 10deg, 0,
     cos 10deg), not along a frame axis); the front wheels hang from the steering link, the rear ones from the
     body. Each wheel joint is continuous, its frame turned by rpy (-pi/2, 0, 0) so that its z axis, the spin
     axis, points along the body's y axis; the wheels are cylinders along their z axis. Metres and kilograms. -->
<robot name="toy_car">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.520833333333" ixy="0" ixz="0" iyy="1.770833333333" iyz="0" izz="2.083333333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="2 1 0.5"/></geometry>
      <material name="body_color"><color rgba="0.8 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="2 1 0.5"/></geometry>
    </collision>
  </link>
  <link name="front_steering">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.042083333333" ixy="0" ixz="0" iyy="0.002083333333" iyz="0" izz="0.043333333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 1 0.1"/></geometry>
      <material name="steering_color"><color rgba="0.3 0.3 0.3 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 1 0.1"/></geometry>
    </collision>
  </link>
  <link name="front_left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.002583333333" ixy="0" ixz="0" iyy="0.002583333333" iyz="0" izz="0.0045"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.1"/></geometry>
      <material name="wheel_color"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="front_right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.002583333333" ixy="0" ixz="0" iyy="0.002583333333" iyz="0" izz="0.0045"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.1"/></geometry>
      <material name="wheel_color"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="rear_left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.002583333333" ixy="0" ixz="0" iyy="0.002583333333" iyz="0" izz="0.0045"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.1"/></geometry>
      <material name="wheel_color"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="rear_right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.002583333333" ixy="0" ixz="0" iyy="0.002583333333" iyz="0" izz="0.0045"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.1"/></geometry>
      <material name="wheel_color"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="front_steering_joint" type="revolute">
    <parent link="body"/>
    <child link="front_steering"/>
    <origin xyz="0.8 0 -0.15" rpy="0 0 0"/>
    <axis xyz="-0.17364817766693033 0 0.984807753012208"/>
    <limit lower="-0.6" upper="0.6" effort="50" velocity="2"/>
  </joint>
  <joint name="front_left_wheel_joint" type="continuous">
    <parent link="front_steering"/>
    <child link="front_left_wheel"/>
    <origin xyz="0 0.6 -0.1" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="30"/>
  </joint>
  <joint name="front_right_wheel_joint" type="continuous">
    <parent link="front_steering"/>
    <child link="front_right_wheel"/>
    <origin xyz="0 -0.6 -0.1" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="30"/>
  </joint>
  <joint name="rear_left_wheel_joint" type="continuous">
    <parent link="body"/>
    <child link="rear_left_wheel"/>
    <origin xyz="-0.8 0.6 -0.25" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="30"/>
  </joint>
  <joint name="rear_right_wheel_joint" type="continuous">
    <parent link="body"/>
    <child link="rear_right_wheel"/>
    <origin xyz="-0.8 -0.6 -0.25" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="30"/>
  </joint>
</robot>
