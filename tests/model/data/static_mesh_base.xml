<!-- Menagerie's pattern (e.g. franka_fr3): a base body welded to the world takes its inertia from
     a mesh, a moving body has an <inertial>, and a moving body without one has a massless mesh
     (class "collision": mass 0) beside a capsule. With every mesh file missing the import must
     accept it: none of the dropped meshes carries mass that enters the joint-space dynamics. -->
<mujoco model="static_mesh_base">
  <compiler angle="radian" meshdir="assets"/>
  <default>
    <default class="arm">
      <default class="visual"><geom type="mesh" contype="0" conaffinity="0" group="2"/></default>
      <default class="collision"><geom type="mesh" group="3" mass="0" density="0"/></default>
    </default>
  </default>
  <asset>
    <mesh file="base.obj"/>
    <mesh file="link1.obj"/>
    <mesh name="link2_coll" file="link2.stl"/>
  </asset>
  <worldbody>
    <body name="base" childclass="arm">
      <geom mesh="base" class="visual"/>
      <body name="link1" pos="0 0 0.3">
        <inertial pos="0 0 0.1" mass="2" diaginertia="0.02 0.02 0.01"/>
        <joint name="j1" axis="0 0 1" range="-2 2"/>
        <geom mesh="link1" class="visual"/>
        <body name="link2" pos="0 0 0.2">
          <joint name="j2" axis="0 1 0" range="-2 2"/>
          <geom type="capsule" size="0.03" fromto="0 0 0 0.3 0 0" mass="1"/>
          <geom mesh="link2_coll" class="collision"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
