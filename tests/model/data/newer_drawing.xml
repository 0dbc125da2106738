<!-- Drawing-only MJCF newer than MuJoCo 2.2.2 (current Menagerie files: texture colorspace, a
     material's <layer>, a light's intensity): the import drops them and loads the model. -->
<mujoco model="newer_drawing">
  <compiler angle="radian" autolimits="true"/>
  <asset>
    <texture name="t" type="2d" builtin="checker" width="8" height="8" colorspace="sRGB"/>
    <material name="m" texture="t">
      <layer role="rgb" texture="t"/>
    </material>
  </asset>
  <worldbody>
    <light pos="0 0 2" intensity="3"/>
    <body name="link">
      <joint name="j" axis="0 0 1"/>
      <geom type="capsule" size="0.03" fromto="0 0 0 0.3 0 0" material="m"/>
    </body>
  </worldbody>
</mujoco>
