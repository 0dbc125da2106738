<!-- snarc: 2-link horizontal SCARA (joints 1-2 of an IBM 7547-like arm).
     The numbers are exactly the defaults of snarc::plant::Arm2Params
     (include/snarc/plant/arm2.hpp): l1 = 0.50, l2 = 0.45, m1 = 6.0, m2 = 4.0,
     lc1 = 0.25, lc2 = 0.20, I1 = 0.125, I2 = 0.0675 (SI units).
     The joints turn about z and gravity acts along -z, so gravity does no work on them.
     Only the z inertia enters the planar dynamics; the x inertia (1e-3) is a placeholder
     chosen so that each diagonal satisfies MuJoCo's triangle inequality.
     No armature, damping or friction here: snarc::mujoco::MujocoPlant sets dof_armature
     (n^2 Jm) and dof_damping (D + n^2 bm) from the scenario's motor and joint params.
     No actuators: the backend drives the joints through qfrc_applied. -->
<mujoco model="scara2">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <option timestep="1e-4" integrator="RK4" gravity="0 0 -9.81"/>
  <default>
    <geom contype="0" conaffinity="0" rgba="0.6 0.6 0.7 1"/>
    <joint armature="0" damping="0" frictionloss="0"/>
  </default>
  <worldbody>
    <geom name="base" type="cylinder" size="0.08 0.1" pos="0 0 -0.1"/>
    <body name="link1" pos="0 0 0">
      <joint name="joint1" type="hinge" axis="0 0 1"/>
      <inertial pos="0.25 0 0" mass="6.0" diaginertia="0.001 0.125 0.125"/>
      <geom type="capsule" fromto="0 0 0 0.50 0 0" size="0.04"/>
      <body name="link2" pos="0.50 0 0">
        <joint name="joint2" type="hinge" axis="0 0 1"/>
        <inertial pos="0.20 0 0" mass="4.0" diaginertia="0.001 0.0675 0.0675"/>
        <geom type="capsule" fromto="0 0 0 0.45 0 0" size="0.03"/>
        <site name="tool" pos="0.45 0 0" size="0.01"/>
      </body>
    </body>
  </worldbody>
</mujoco>
