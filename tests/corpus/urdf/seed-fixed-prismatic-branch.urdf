<?xml version="1.0"?>
<robot name="branchy">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="world"/>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="base"/>
    <origin xyz="0 0 1" rpy="0 0.5 0"/>
  </joint>
  <link name="base">
    <inertial><origin xyz="0 0 0.1" rpy="0.1 0.2 0.3"/><mass value="5"/>
      <inertia ixx="1" ixy="0.1" ixz="0" iyy="1" iyz="0" izz="1.5"/></inertial>
    <visual><geometry><cylinder radius="0.2" length="0.5"/></geometry><material name="red"/></visual>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="carriage"/>
    <axis xyz="1 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="100" velocity="0.2"/>
  </joint>
  <link name="carriage">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <visual><origin xyz="0 0 0.1"/><geometry><sphere radius="0.05"/></geometry>
      <material name="blue"><color rgba="0 0 1 0.5"/></material></visual>
  </link>
  <joint name="side" type="continuous">
    <parent link="base"/><child link="antenna"/>
    <origin xyz="0 0.3 0"/><axis xyz="0 0 1"/>
  </joint>
  <link name="antenna">
    <inertial><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="package://x/antenna.stl" scale="1 1 2"/></geometry></visual>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="carriage"/><child link="tool"/><origin xyz="0 0 0.2"/>
  </joint>
  <link name="tool"/>
</robot>
