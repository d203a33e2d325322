<?xml version="1.0"?>
<!-- Spatial 3-DOF elbow arm (anthropomorphic: base yaw about z, shoulder and elbow pitch
     about y), with a tool link on a fixed joint, rpy origins and off-diagonal inertias so
     that every code path is exercised. Made up for cstab's tests; not a real robot. -->
<robot name="elbow3">
  <link name="base_link"/>
  <link name="turret">
    <inertial>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.03" ixy="0.001" ixz="0" iyy="0.03" iyz="0.002" izz="0.02"/>
    </inertial>
  </link>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.2 0 0.02" rpy="0.1 0.2 0.3"/>
      <mass value="3.0"/>
      <inertia ixx="0.004" ixy="0" ixz="0.0005" iyy="0.045" iyz="0" izz="0.045"/>
    </inertial>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0.15 0.01 0" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.002" ixy="0.0002" ixz="0" iyy="0.015" iyz="0" izz="0.015"/>
    </inertial>
  </link>
  <link name="tool">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="3"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="upper_arm"/>
    <origin xyz="0 0.05 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9" upper="1.9" effort="100" velocity="3"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.4 0 0" rpy="0 0 0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="100" velocity="3"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="forearm"/>
    <child link="tool"/>
    <origin xyz="0.35 0 0" rpy="0 0.1 0"/>
  </joint>
</robot>
