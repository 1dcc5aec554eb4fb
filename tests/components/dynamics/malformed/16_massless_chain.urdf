<?xml version="1.0"?>
<!-- base -j1-> a (no inertial) -j2-> b (mass 0, inertia 0) -fixed f-> c (no inertial) -->
<robot name="malformed">
  <link name="base">
    <inertial><origin xyz="0 0 0"/><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="a"></link>
  <link name="b">
    <inertial><origin xyz="0 0 0"/><mass value="0"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="c"></link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="a"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="2" effort="3"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="a"/>
    <child link="b"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit velocity="1" effort="1"/>
  </joint>
  <joint name="f" type="fixed">
    <parent link="b"/>
    <child link="c"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
</robot>
