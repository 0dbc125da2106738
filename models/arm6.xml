<!-- snarc: 6-DOF PUMA 560 arm (standard DH frames), gravity along -z.

     Source of the numbers: B. Armstrong, O. Khatib, J. Burdick, "The explicit dynamic model
     and inertial parameters of the PUMA 560 arm", IEEE ICRA 1986, pp. 510-518, as tabulated
     in P. Corke's Robotics Toolbox model mdl_puma560 (standard DH; see also P. Corke,
     B. Armstrong-Helouvry, "A search for consensus among model parameters reported for the
     PUMA 560 robot", IEEE ICRA 1994). SI units, angles in rad.

       DH  i:  d        a       alpha    link mass  COM r_i (frame i)          I_i diag (frame i)
           1:  0        0       +pi/2    -          (0, 0, 0)                  (-, 0.35, -)
           2:  0        0.4318  0        17.4       (-0.3638, 0.006, 0.2275)   (0.13, 0.524, 0.539)
           3:  0.15005  0.0203  -pi/2    4.8        (-0.0203, -0.0141, 0.070)  (0.066, 0.086, 0.0125)
           4:  0.4318   0       +pi/2    0.82       (0, 0.019, 0)              (1.8e-3, 1.3e-3, 1.8e-3)
           5:  0        0       -pi/2    0.34       (0, 0, 0)                  (0.3e-3, 0.4e-3, 0.3e-3)
           6:  0        0       0        0.09       (0, 0, 0.032)              (0.15e-3, 0.15e-3, 0.04e-3)
       motors: Jm = (200, 200, 200, 33, 33, 33) e-6 kg m^2, |G| = (62.6111, 107.815, 53.7063,
               76.0364, 71.923, 76.686), motor-side viscous B = (1.48e-3, 0.817e-3, 1.38e-3,
               71.2e-6, 82.6e-6, 36.7e-6) N m s/rad.
       joint limits (deg): (-160 160) (-45 225) (-225 45) (-110 170) (-100 100) (-266 266).

     Mapping to MJCF: body "link<i>" is DH frame i-1 turned by q_i about its z axis (the joint
     axis). Its <inertial> is link i's, given in frame i = Tz(d_i) Tx(a_i) Rx(alpha_i), so
     pos = (a_i, 0, d_i) + Rx(alpha_i) r_i and the inertia frame is euler = (alpha_i, 0, 0).
     The child body sits at pos (a_i, 0, d_i), euler (alpha_i, 0, 0).

     Deviations from the table (none of them changes the joint-space dynamics except link 3):
       * link 1: the source gives no mass (m = 0) and only the inertia 0.35 about the joint-1
         axis. Its COM is on that fixed axis, so mass and the other two moments never enter the
         dynamics; placeholders mass 1 kg, Ixx = Izz = 0.175 satisfy MuJoCo's mass and
         triangle-inequality checks.
       * link 3: (0.066, 0.086, 0.0125) violates the triangle inequality (0.066 + 0.0125 <
         0.086), which MuJoCo rejects; Izz is raised to 0.020 (the smallest admissible value).
     armature = G^2 Jm (reflected rotor inertia) and damping = G^2 B (reflected motor viscous
     friction) are set here so the file is usable on its own; snarc::mujoco::MujocoPlant
     overwrites both from its motor params when a motor is configured. No actuators: the
     backend drives the joints through qfrc_applied. Geoms are visual only (no contacts). -->
<mujoco model="arm6_puma560">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <option timestep="1e-4" integrator="RK4" gravity="0 0 -9.81"/>
  <default>
    <geom contype="0" conaffinity="0" rgba="0.7 0.7 0.75 1"/>
    <joint type="hinge" axis="0 0 1" frictionloss="0"/>
  </default>
  <worldbody>
    <geom name="pedestal" type="cylinder" size="0.1 0.33" pos="0 0 -0.33"/>
    <body name="link1" pos="0 0 0">
      <joint name="joint1" range="-2.792527 2.792527" armature="0.784030" damping="5.801822"/>
      <inertial pos="0 0 0" euler="1.5707963267948966 0 0" mass="1.0"
                diaginertia="0.175 0.35 0.175"/>
      <geom type="cylinder" size="0.08 0.1" pos="0 0 -0.1"/>
      <body name="link2" pos="0 0 0" euler="1.5707963267948966 0 0">
        <joint name="joint2" range="-0.785398 3.926991" armature="2.324815" damping="9.496869"/>
        <inertial pos="0.068 0.006 0.2275" mass="17.4" diaginertia="0.13 0.524 0.539"/>
        <geom type="capsule" fromto="0 0 0 0.4318 0 0" size="0.06"/>
        <body name="link3" pos="0.4318 0 0">
          <joint name="joint3" range="-3.926991 0.785398" armature="0.576873" damping="3.980426"/>
          <inertial pos="0 0.070 0.16415" euler="-1.5707963267948966 0 0" mass="4.8"
                    diaginertia="0.066 0.086 0.020"/>
          <geom type="capsule" fromto="0 0 0 0.0203 0 0.15005" size="0.04"/>
          <body name="link4" pos="0.0203 0 0.15005" euler="-1.5707963267948966 0 0">
            <joint name="joint4" range="-1.919862 2.967060" armature="0.190791" damping="0.411645"/>
            <inertial pos="0 0 0.4508" euler="1.5707963267948966 0 0" mass="0.82"
                      diaginertia="1.8e-3 1.3e-3 1.8e-3"/>
            <geom type="capsule" fromto="0 0 0 0 0 0.4318" size="0.035"/>
            <body name="link5" pos="0 0 0.4318" euler="1.5707963267948966 0 0">
              <joint name="joint5" range="-1.745329 1.745329" armature="0.170706" damping="0.427283"/>
              <inertial pos="0 0 0" euler="-1.5707963267948966 0 0" mass="0.34"
                        diaginertia="0.3e-3 0.4e-3 0.3e-3"/>
              <geom type="sphere" size="0.03"/>
              <body name="link6" pos="0 0 0" euler="-1.5707963267948966 0 0">
                <joint name="joint6" range="-4.642576 4.642576" armature="0.194065" damping="0.215823"/>
                <inertial pos="0 0 0.032" mass="0.09" diaginertia="0.15e-3 0.15e-3 0.04e-3"/>
                <geom type="cylinder" size="0.02 0.01" pos="0 0 0.05"/>
                <site name="flange" pos="0 0 0.056" size="0.01"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
