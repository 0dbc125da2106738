<?xml version="1.0" encoding="utf-8"?>
<!-- A 7-joint arm with a two-finger hand written for snarc's import tests in the structure of
     franka_description's panda URDF (not a copy): a "world" link and fixed joints, package://
     meshes (not shipped), <limit effort velocity>, <safety_controller>, <dynamics>, a hand whose
     second finger <mimic>s the first, ros_control <transmission> tags. Numbers from
     models/panda7.xml (Franka's DH and limits, Gaz et al. 2019 inertias). -->
<robot name="franka_style">
  <link name="world"/>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="link0"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>
  <link name="link0">
    <visual><geometry><mesh filename="package://franka_style_description/meshes/visual/link0.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_style_description/meshes/collision/link0.stl"/></geometry></collision>
    <inertial><origin xyz="-0.041 0 0.049" rpy="0 0 0"/><mass value="0.63"/>
      <inertia ixx="0.0031" ixy="0" ixz="0" iyy="0.0045" iyz="0" izz="0.0043"/></inertial>
  </link>
  <link name="link1">
    <visual><geometry><mesh filename="package://franka_style_description/meshes/visual/link1.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_style_description/meshes/collision/link1.stl"/></geometry></collision>
    <inertial><origin xyz="0.003875 0.002081 -0.04762" rpy="0 0 0"/><mass value="4.970684"/>
      <inertia ixx="0.70337" ixy="-0.000139" ixz="0.006772" iyy="0.70661" iyz="0.019169" izz="0.0117"/></inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="link0"/><child link="link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="link2">
    <visual><geometry><mesh filename="package://franka_style_description/meshes/visual/link2.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_style_description/meshes/collision/link2.stl"/></geometry></collision>
    <inertial><origin xyz="-0.003141 -0.02872 0.003495" rpy="0 0 0"/><mass value="0.646926"/>
      <inertia ixx="0.007962" ixy="-0.003925" ixz="0.010254" iyy="0.02811" iyz="0.000704" izz="0.025995"/></inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-1.7628" soft_upper_limit="1.7628"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="link3">
    <visual><geometry><mesh filename="package://franka_style_description/meshes/visual/link3.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_style_description/meshes/collision/link3.stl"/></geometry></collision>
    <inertial><origin xyz="0.027518 0.039252 -0.066502" rpy="0 0 0"/><mass value="3.228604"/>
      <inertia ixx="0.037242" ixy="-0.004761" ixz="-0.011396" iyy="0.036155" iyz="-0.012805" izz="0.01083"/></inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="link4">
    <visual><geometry><mesh filename="package://franka_style_description/meshes/visual/link4.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_style_description/meshes/collision/link4.stl"/></geometry></collision>
    <inertial><origin xyz="-0.05317 0.104419 0.027454" rpy="0 0 0"/><mass value="3.587895"/>
      <inertia ixx="0.025853" ixy="0.007796" ixz="-0.001332" iyy="0.019552" iyz="0.008641" izz="0.028323"/></inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-3.0718" soft_upper_limit="-0.0698"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="link5">
    <visual><geometry><mesh filename="package://franka_style_description/meshes/visual/link5.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_style_description/meshes/collision/link5.stl"/></geometry></collision>
    <inertial><origin xyz="-0.011953 0.041065 -0.038437" rpy="0 0 0"/><mass value="1.225946"/>
      <inertia ixx="0.035549" ixy="-0.002117" ixz="-0.004037" iyy="0.029474" iyz="0.000229" izz="0.008627"/></inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="link6">
    <visual><geometry><mesh filename="package://franka_style_description/meshes/visual/link6.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_style_description/meshes/collision/link6.stl"/></geometry></collision>
    <inertial><origin xyz="0.060149 -0.014117 -0.010517" rpy="0 0 0"/><mass value="1.666555"/>
      <inertia ixx="0.001964" ixy="0.000109" ixz="-0.001158" iyy="0.004354" iyz="0.000341" izz="0.005433"/></inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-0.0175" soft_upper_limit="3.7525"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="link7">
    <visual><geometry><mesh filename="package://franka_style_description/meshes/visual/link7.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_style_description/meshes/collision/link7.stl"/></geometry></collision>
    <inertial><origin xyz="0.010517 -0.004252 0.061597" rpy="0 0 0"/><mass value="0.735522"/>
      <inertia ixx="0.012516" ixy="-0.000428" ixz="-0.001196" iyy="0.010027" iyz="-0.000741" izz="0.004815"/></inertial>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link6"/><child link="link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="link8"/>
  <joint name="joint8" type="fixed"><parent link="link7"/><child link="link8"/><origin xyz="0 0 0.107" rpy="0 0 0"/></joint>
  <link name="hand">
    <visual><geometry><mesh filename="package://franka_style_description/meshes/visual/hand.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_style_description/meshes/collision/hand.stl"/></geometry></collision>
    <inertial><origin xyz="-0.01 0 0.03" rpy="0 0 0"/><mass value="0.73"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0017"/></inertial>
  </link>
  <joint name="hand_joint" type="fixed"><parent link="link8"/><child link="hand"/><origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/></joint>
  <link name="leftfinger">
    <visual><geometry><mesh filename="package://franka_style_description/meshes/visual/leftfinger.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_style_description/meshes/collision/leftfinger.stl"/></geometry></collision>
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.015"/>
      <inertia ixx="2.375e-06" ixy="0" ixz="0" iyy="2.375e-06" iyz="0" izz="7.5e-07"/></inertial>
  </link>
  <link name="rightfinger">
    <visual><geometry><mesh filename="package://franka_style_description/meshes/visual/rightfinger.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_style_description/meshes/collision/rightfinger.stl"/></geometry></collision>
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.015"/>
      <inertia ixx="2.375e-06" ixy="0" ixz="0" iyy="2.375e-06" iyz="0" izz="7.5e-07"/></inertial>
  </link>
  <joint name="finger_joint1" type="prismatic">
    <parent link="hand"/><child link="leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit effort="100" lower="0.0" upper="0.04" velocity="0.2"/>
  </joint>
  <joint name="finger_joint2" type="prismatic">
    <parent link="hand"/><child link="rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit effort="100" lower="0.0" upper="0.04" velocity="0.2"/>
    <mimic joint="finger_joint1"/>
  </joint>
  <transmission name="joint1_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="joint1_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="joint2_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint2"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="joint2_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="joint3_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint3"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="joint3_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="joint4_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint4"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="joint4_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="joint5_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint5"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="joint5_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="joint6_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint6"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="joint6_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="joint7_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint7"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="joint7_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
</robot>
