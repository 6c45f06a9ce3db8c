<mujoco model="kickplan_ball">
  <compiler angle="radian"/>

  <asset>
    <texture type="cube" colorspace="auto" name="ball" builtin="checker" rgb1="0.95 0.95 0.95" rgb2="0.08 0.08 0.08" width="64" height="384"/>
    <material name="ball" texture="ball" specular="0.3"/>
  </asset>

  <worldbody>
    <body name="ball" pos="0 0 0.1">
      <inertial pos="0 0 0" mass="0.37" diaginertia="0.00246667 0.00246667 0.00246667"/>
      <joint name="ball" type="free"/>
      <geom name="ball" size="0.1" priority="2" friction="0.5" solref="-100000 -100" material="ball"/>
    </body>
  </worldbody>
</mujoco>
