<!-- Assets of panda_hand9.xml, pulled in by <include>: mesh files that are not shipped here
     (as after a download without the assets folder). -->
<mujoco>
  <asset>
    <material name="white" rgba="1 1 1 1"/>
    <mesh name="link0_c" file="link0.stl"/>
    <mesh name="link1_c" file="link1.stl"/>
    <mesh name="hand_c" file="hand.stl"/>
    <mesh name="finger_0" file="finger_0.obj"/>
  </asset>
</mujoco>
