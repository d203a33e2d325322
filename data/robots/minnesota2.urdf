<?xml version="1.0"?>
<!-- STAND-IN for the University of Minnesota direct-drive robot of Waibel & Kazerooni (1991),
     section VII, with motor 2 locked: a planar 2-DOF arm moving in the horizontal plane (joint
     axes along z, so gravity exerts no torque: statically balanced as the paper's robot). Its
     real parameters are in the paper's reference [10] (Kazerooni, Robotica 1989), which cstab
     does not have. The numbers below were CHOSEN so that a dense evaluation over the contact
     region of data/problems/minnesota2.yaml gives values near the paper's alpha_M = 2.86 kg m^2
     and alpha_JI = 13.82 rad/m (see data/robots/README.md). This is not the real robot.
     l1 = 0.5 m, l2 = 0.45 m; link 1: 10 kg, COM 0.1 m out, Izz 1.066 kg m^2 (direct-drive motor);
     link 2: 5 kg, COM 0.02 m out (counterweighted), Izz 0.3 kg m^2. -->
<robot name="minnesota2_standin">
  <link name="base_link"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="10.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="1.0" iyz="0" izz="1.066"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.28" iyz="0" izz="0.3"/>
    </inertial>
  </link>
  <link name="tool"/>
  <joint name="motor1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="200" velocity="5"/>
  </joint>
  <joint name="motor3" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.05" upper="3.0" effort="200" velocity="5"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link2"/>
    <child link="tool"/>
    <origin xyz="0.45 0 0" rpy="0 0 0"/>
  </joint>
</robot>
