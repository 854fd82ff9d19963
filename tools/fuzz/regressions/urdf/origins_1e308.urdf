<?xml version="1.0"?>
<!-- two joint origins of 1e308 m: forward kinematics overflows to inf - inf -->
<robot name="overflow">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="j1" type="revolute">
    <parent link="a"/><child link="b"/><origin xyz="1e308 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="b"/><child link="c"/><origin xyz="1e308 0 0" rpy="1e308 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="j1" multiplier="1e308" offset="-1e308"/>
  </joint>
</robot>
