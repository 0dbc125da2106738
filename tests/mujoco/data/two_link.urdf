<?xml version="1.0"?>
<!-- snarc test model: the scara2 arm (models/scara2.xml, snarc::plant::Arm2Params defaults)
     written as URDF. MuJoCo imports URDF with nu = 0 and ignores the effort limits, so the
     backend must drive the joints itself. Joint axes along z, gravity along -z (MuJoCo's
     default), hence no gravity torque on the joints. -->
<robot name="two_link">
  <mujoco>
    <compiler angle="radian" discardvisual="true" fusestatic="false"/>
  </mujoco>
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="6.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.125" iyz="0" izz="0.125"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.20 0 0" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0675" iyz="0" izz="0.0675"/>
    </inertial>
  </link>
  <joint name="joint1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="40" velocity="3"/>
  </joint>
  <joint name="joint2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.50 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="3"/>
  </joint>
</robot>
