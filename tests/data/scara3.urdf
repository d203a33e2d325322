<?xml version="1.0"?>
<!-- Test-only SCARA-like arm: two revolute joints about z and a prismatic joint along -z, with
     a continuous joint-free tool on a fixed joint. Exercises prismatic joints and a fixed link
     between moving ones. Not a real robot. -->
<robot name="scara3">
  <link name="base_link"/>
  <link name="arm1">
    <inertial><origin xyz="0.15 0 0.02" rpy="0 0 0"/><mass value="3.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial>
  </link>
  <link name="arm2">
    <inertial><origin xyz="0.12 0.01 0" rpy="0 0 0.2"/><mass value="2.0"/>
      <inertia ixx="0.001" ixy="0.0001" ixz="0" iyy="0.012" iyz="0" izz="0.012"/></inertial>
  </link>
  <link name="bracket">
    <inertial><origin xyz="0 0 -0.01" rpy="0 0 0"/><mass value="0.4"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/></inertial>
  </link>
  <link name="quill">
    <inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.0001"/></inertial>
  </link>
  <link name="tool"/>
  <joint name="j1" type="continuous">
    <parent link="base_link"/><child link="arm1"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="arm1"/><child link="arm2"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
  </joint>
  <joint name="mount" type="fixed">
    <parent link="arm2"/><child link="bracket"/>
    <origin xyz="0.25 0 0" rpy="0 0 0.3"/>
  </joint>
  <joint name="j3" type="prismatic">
    <parent link="bracket"/><child link="quill"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.2" effort="50" velocity="0.5"/>
  </joint>
  <joint name="tip" type="fixed">
    <parent link="quill"/><child link="tool"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
</robot>
