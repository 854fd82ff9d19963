<?xml version="1.0"?>
<!-- a package:// name that climbs out of its package -->
<robot name="climb">
  <link name="a">
    <visual><geometry><mesh filename="package://pkg/../../../../../etc/passwd"/></geometry></visual>
    <collision><geometry><mesh filename="package:///pkg/../../x.stl"/></geometry></collision>
  </link>
</robot>
