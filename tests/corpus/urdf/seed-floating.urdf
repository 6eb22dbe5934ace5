<robot name="free">
  <link name="world"/>
  <joint name="float" type="floating"><parent link="world"/><child link="body"/>
    <origin xyz="1 2 3" rpy="0.1 0.2 0.3"/></joint>
  <link name="body"><inertial><mass value="100"/>
    <inertia ixx="10" ixy="0" ixz="0" iyy="20" iyz="0" izz="25"/></inertial></link>
  <joint name="elbow" type="continuous"><parent link="body"/><child link="arm"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 1 0"/>
    <limit effort="5" velocity="2"/><dynamics damping="0.1" friction="0"/></joint>
  <link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="3"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.3"/></inertial></link>
</robot>
