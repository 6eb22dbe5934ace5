<?xml version="1.0"?>
<!-- The paper's planar free-floating robot (Tables 1-2, Sec. VI): a 500 kg spacecraft, free
     in the x-y plane, carrying two 2 m links of 25 kg. Equal, body by body, to
     RobotModel::FromParameters(RobotParameters::Paper()) (tests/plant/urdf/urdf_loader_test.cc).
     Planar bodies get the inertia of a flat plate, (I/2, I/2, I): only izz enters the planar
     dynamics, and it keeps the triangle inequality. Units: SI (m, kg, kg m^2, rad). -->
<robot name="paper">
  <material name="spacecraft_gold"><color rgba="0.8 0.65 0.2 1"/></material>
  <material name="arm_grey"><color rgba="0.75 0.75 0.75 1"/></material>

  <link name="world"/>

  <!-- The base moves in the world's x-y plane: q_base = (theta, x, y) of its frame, whose
       origin is the spacecraft's centre of mass. -->
  <joint name="base_joint" type="planar">
    <parent link="world"/>
    <child link="spacecraft"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="spacecraft">
    <inertial>
      <mass value="500"/>
      <inertia ixx="20.75" ixy="0" ixz="0" iyy="20.75" iyz="0" izz="41.5"/>
    </inertial>
    <visual>
      <geometry><box size="1 1 1"/></geometry>
      <material name="spacecraft_gold"/>
    </visual>
  </link>

  <!-- Joint 1 on the spacecraft's edge. The joints have no limits: continuous. -->
  <joint name="joint1" type="continuous">
    <parent link="spacecraft"/>
    <child link="link1"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="link1">
    <inertial>
      <origin xyz="1 0 0"/>
      <mass value="25"/>
      <inertia ixx="4.15" ixy="0" ixz="0" iyy="4.15" iyz="0" izz="8.3"/>
    </inertial>
    <visual>
      <origin xyz="1 0 0"/>
      <geometry><box size="2 0.1 0.1"/></geometry>
      <material name="arm_grey"/>
    </visual>
  </link>

  <joint name="joint2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="2 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="1 0 0"/>
      <mass value="25"/>
      <inertia ixx="4.15" ixy="0" ixz="0" iyy="4.15" iyz="0" izz="8.3"/>
    </inertial>
    <visual>
      <origin xyz="1 0 0"/>
      <geometry><box size="2 0.1 0.1"/></geometry>
      <material name="arm_grey"/>
    </visual>
  </link>

  <!-- The end effector: a massless frame at the tip of link 2. -->
  <joint name="tool_joint" type="fixed">
    <parent link="link2"/>
    <child link="tool"/>
    <origin xyz="2 0 0"/>
  </joint>

  <link name="tool"/>
</robot>
