<mujoco model="kickplan_field">
  <compiler angle="radian"/>

  <option cone="elliptic"/>

  <statistic extent="13.6015" center="0 0 0"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
    <map zfar="200"/>
  </visual>

  <default>
    <default class="field_line">
      <geom type="box" contype="0" conaffinity="0" group="2" rgba="0.95 0.95 0.95 1"/>
    </default>
    <default class="goal_frame">
      <geom type="cylinder" rgba="0.95 0.95 0.95 1"/>
    </default>
    <default class="goal_net">
      <geom type="box" priority="3" friction="0.8" solref="-20000 -300" rgba="0.9 0.9 0.9 0.35"/>
    </default>
  </default>

  <asset>
    <texture type="skybox" colorspace="auto" name="sky" builtin="gradient" rgb1="0.55 0.7 0.9" rgb2="0.1 0.12 0.16" width="256" height="1536"/>
    <material name="turf" rgba="0.2 0.52 0.2 1"/>
    <material name="surround" rgba="0.35 0.38 0.4 1"/>
  </asset>

  <worldbody>
    <camera name="broadcast" quat="0.887011 0.461749 0 0" pos="0 -8.56551 5.99764"/>
    <camera name="top" pos="0 0 10.4566"/>
    <light name="sun" pos="0 0 12" dir="0.268328 0.357771 -0.894427" diffuse="0.75 0.75 0.75" specular="0.1 0.1 0.1" type="directional"/>
    <body name="turf">
      <geom name="turf" size="5.5 4 0.05" type="plane" priority="1" material="turf"/>
    </body>
    <body name="markings">
      <geom name="surround" size="11.5 10 0.05" pos="0 0 -0.002" type="plane" contype="0" conaffinity="0" group="2" material="surround"/>
      <geom name="stripe_0" size="0.25 3 0.0005" pos="-4.25 0 0.0005" type="box" contype="0" conaffinity="0" group="2" rgba="0.17 0.45 0.17 1"/>
      <geom name="stripe_2" size="0.25 3 0.0005" pos="-3.25 0 0.0005" type="box" contype="0" conaffinity="0" group="2" rgba="0.17 0.45 0.17 1"/>
      <geom name="stripe_4" size="0.25 3 0.0005" pos="-2.25 0 0.0005" type="box" contype="0" conaffinity="0" group="2" rgba="0.17 0.45 0.17 1"/>
      <geom name="stripe_6" size="0.25 3 0.0005" pos="-1.25 0 0.0005" type="box" contype="0" conaffinity="0" group="2" rgba="0.17 0.45 0.17 1"/>
      <geom name="stripe_8" size="0.25 3 0.0005" pos="-0.25 0 0.0005" type="box" contype="0" conaffinity="0" group="2" rgba="0.17 0.45 0.17 1"/>
      <geom name="stripe_10" size="0.25 3 0.0005" pos="0.75 0 0.0005" type="box" contype="0" conaffinity="0" group="2" rgba="0.17 0.45 0.17 1"/>
      <geom name="stripe_12" size="0.25 3 0.0005" pos="1.75 0 0.0005" type="box" contype="0" conaffinity="0" group="2" rgba="0.17 0.45 0.17 1"/>
      <geom name="stripe_14" size="0.25 3 0.0005" pos="2.75 0 0.0005" type="box" contype="0" conaffinity="0" group="2" rgba="0.17 0.45 0.17 1"/>
      <geom name="stripe_16" size="0.25 3 0.0005" pos="3.75 0 0.0005" type="box" contype="0" conaffinity="0" group="2" rgba="0.17 0.45 0.17 1"/>
      <geom name="line_touch_left" class="field_line" size="4.525 0.025 0.001" pos="0 3 0.002"/>
      <geom name="line_touch_right" class="field_line" size="4.525 0.025 0.001" pos="0 -3 0.002"/>
      <geom name="line_goal_own" class="field_line" size="3.025 0.025 0.001" pos="-4.5 0 0.002" quat="0.707107 0 0 0.707107"/>
      <geom name="line_goal_opponent" class="field_line" size="3.025 0.025 0.001" pos="4.5 0 0.002" quat="0.707107 0 0 0.707107"/>
      <geom name="line_halfway" class="field_line" size="3.025 0.025 0.001" pos="0 0 0.002" quat="0.707107 0 0 0.707107"/>
      <geom name="line_goal_area_own_front" class="field_line" size="1.525 0.025 0.001" pos="-3.5 0 0.002" quat="0.707107 0 0 0.707107"/>
      <geom name="line_goal_area_own_left" class="field_line" size="0.525 0.025 0.001" pos="-4 1.5 0.002"/>
      <geom name="line_goal_area_own_right" class="field_line" size="0.525 0.025 0.001" pos="-4 -1.5 0.002"/>
      <geom name="line_penalty_area_own_front" class="field_line" size="2.525 0.025 0.001" pos="-2.5 0 0.002" quat="0.707107 0 0 0.707107"/>
      <geom name="line_penalty_area_own_left" class="field_line" size="1.025 0.025 0.001" pos="-3.5 2.5 0.002"/>
      <geom name="line_penalty_area_own_right" class="field_line" size="1.025 0.025 0.001" pos="-3.5 -2.5 0.002"/>
      <geom name="mark_penalty_own_x" class="field_line" size="0.075 0.025 0.001" pos="-3 0 0.002"/>
      <geom name="mark_penalty_own_y" class="field_line" size="0.075 0.025 0.001" pos="-3 0 0.002" quat="0.707107 0 0 0.707107"/>
      <geom name="line_goal_area_opponent_front" class="field_line" size="1.525 0.025 0.001" pos="3.5 0 0.002" quat="0.707107 0 0 0.707107"/>
      <geom name="line_goal_area_opponent_left" class="field_line" size="0.525 0.025 0.001" pos="4 1.5 0.002" quat="0 0 0 1"/>
      <geom name="line_goal_area_opponent_right" class="field_line" size="0.525 0.025 0.001" pos="4 -1.5 0.002" quat="0 0 0 1"/>
      <geom name="line_penalty_area_opponent_front" class="field_line" size="2.525 0.025 0.001" pos="2.5 0 0.002" quat="0.707107 0 0 0.707107"/>
      <geom name="line_penalty_area_opponent_left" class="field_line" size="1.025 0.025 0.001" pos="3.5 2.5 0.002" quat="0 0 0 1"/>
      <geom name="line_penalty_area_opponent_right" class="field_line" size="1.025 0.025 0.001" pos="3.5 -2.5 0.002" quat="0 0 0 1"/>
      <geom name="mark_penalty_opponent_x" class="field_line" size="0.075 0.025 0.001" pos="3 0 0.002"/>
      <geom name="mark_penalty_opponent_y" class="field_line" size="0.075 0.025 0.001" pos="3 0 0.002" quat="0.707107 0 0 0.707107"/>
      <geom name="mark_centre" class="field_line" size="0.075 0.025 0.001" pos="0 0 0.002"/>
      <geom name="line_centre_circle_0" class="field_line" size="0.0740523 0.025 0.001" pos="0.746792 0.0489473 0.002" quat="0.683592 0 0 0.729864"/>
      <geom name="line_centre_circle_1" class="field_line" size="0.0740523 0.025 0.001" pos="0.734014 0.146004 0.002" quat="0.634393 0 0 0.77301"/>
      <geom name="line_centre_circle_2" class="field_line" size="0.0740523 0.025 0.001" pos="0.708677 0.240563 0.002" quat="0.582478 0 0 0.812847"/>
      <geom name="line_centre_circle_3" class="field_line" size="0.0740523 0.025 0.001" pos="0.671214 0.331006 0.002" quat="0.528068 0 0 0.849202"/>
      <geom name="line_centre_circle_4" class="field_line" size="0.0740523 0.025 0.001" pos="0.622267 0.415786 0.002" quat="0.471397 0 0 0.881921"/>
      <geom name="line_centre_circle_5" class="field_line" size="0.0740523 0.025 0.001" pos="0.562673 0.493451 0.002" quat="0.412707 0 0 0.910864"/>
      <geom name="line_centre_circle_6" class="field_line" size="0.0740523 0.025 0.001" pos="0.493451 0.562673 0.002" quat="0.35225 0 0 0.935906"/>
      <geom name="line_centre_circle_7" class="field_line" size="0.0740523 0.025 0.001" pos="0.415786 0.622267 0.002" quat="0.290285 0 0 0.95694"/>
      <geom name="line_centre_circle_8" class="field_line" size="0.0740523 0.025 0.001" pos="0.331006 0.671214 0.002" quat="0.227076 0 0 0.973877"/>
      <geom name="line_centre_circle_9" class="field_line" size="0.0740523 0.025 0.001" pos="0.240563 0.708677 0.002" quat="0.162895 0 0 0.986643"/>
      <geom name="line_centre_circle_10" class="field_line" size="0.0740523 0.025 0.001" pos="0.146004 0.734014 0.002" quat="0.0980171 0 0 0.995185"/>
      <geom name="line_centre_circle_11" class="field_line" size="0.0740523 0.025 0.001" pos="0.0489473 0.746792 0.002" quat="0.0327191 0 0 0.999465"/>
      <geom name="line_centre_circle_12" class="field_line" size="0.0740523 0.025 0.001" pos="-0.0489473 0.746792 0.002" quat="0.0327191 0 0 -0.999465"/>
      <geom name="line_centre_circle_13" class="field_line" size="0.0740523 0.025 0.001" pos="-0.146004 0.734014 0.002" quat="0.0980171 0 0 -0.995185"/>
      <geom name="line_centre_circle_14" class="field_line" size="0.0740523 0.025 0.001" pos="-0.240563 0.708677 0.002" quat="0.162895 0 0 -0.986643"/>
      <geom name="line_centre_circle_15" class="field_line" size="0.0740523 0.025 0.001" pos="-0.331006 0.671214 0.002" quat="0.227076 0 0 -0.973877"/>
      <geom name="line_centre_circle_16" class="field_line" size="0.0740523 0.025 0.001" pos="-0.415786 0.622267 0.002" quat="0.290285 0 0 -0.95694"/>
      <geom name="line_centre_circle_17" class="field_line" size="0.0740523 0.025 0.001" pos="-0.493451 0.562673 0.002" quat="0.35225 0 0 -0.935906"/>
      <geom name="line_centre_circle_18" class="field_line" size="0.0740523 0.025 0.001" pos="-0.562673 0.493451 0.002" quat="0.412707 0 0 -0.910864"/>
      <geom name="line_centre_circle_19" class="field_line" size="0.0740523 0.025 0.001" pos="-0.622267 0.415786 0.002" quat="0.471397 0 0 -0.881921"/>
      <geom name="line_centre_circle_20" class="field_line" size="0.0740523 0.025 0.001" pos="-0.671214 0.331006 0.002" quat="0.528068 0 0 -0.849202"/>
      <geom name="line_centre_circle_21" class="field_line" size="0.0740523 0.025 0.001" pos="-0.708677 0.240563 0.002" quat="0.582478 0 0 -0.812847"/>
      <geom name="line_centre_circle_22" class="field_line" size="0.0740523 0.025 0.001" pos="-0.734014 0.146004 0.002" quat="0.634393 0 0 -0.77301"/>
      <geom name="line_centre_circle_23" class="field_line" size="0.0740523 0.025 0.001" pos="-0.746792 0.0489473 0.002" quat="0.683592 0 0 -0.729864"/>
      <geom name="line_centre_circle_24" class="field_line" size="0.0740523 0.025 0.001" pos="-0.746792 -0.0489473 0.002" quat="0.729864 0 0 -0.683592"/>
      <geom name="line_centre_circle_25" class="field_line" size="0.0740523 0.025 0.001" pos="-0.734014 -0.146004 0.002" quat="0.77301 0 0 -0.634393"/>
      <geom name="line_centre_circle_26" class="field_line" size="0.0740523 0.025 0.001" pos="-0.708677 -0.240563 0.002" quat="0.812847 0 0 -0.582478"/>
      <geom name="line_centre_circle_27" class="field_line" size="0.0740523 0.025 0.001" pos="-0.671214 -0.331006 0.002" quat="0.849202 0 0 -0.528068"/>
      <geom name="line_centre_circle_28" class="field_line" size="0.0740523 0.025 0.001" pos="-0.622267 -0.415786 0.002" quat="0.881921 0 0 -0.471397"/>
      <geom name="line_centre_circle_29" class="field_line" size="0.0740523 0.025 0.001" pos="-0.562673 -0.493451 0.002" quat="0.910864 0 0 -0.412707"/>
      <geom name="line_centre_circle_30" class="field_line" size="0.0740523 0.025 0.001" pos="-0.493451 -0.562673 0.002" quat="0.935906 0 0 -0.35225"/>
      <geom name="line_centre_circle_31" class="field_line" size="0.0740523 0.025 0.001" pos="-0.415786 -0.622267 0.002" quat="0.95694 0 0 -0.290285"/>
      <geom name="line_centre_circle_32" class="field_line" size="0.0740523 0.025 0.001" pos="-0.331006 -0.671214 0.002" quat="0.973877 0 0 -0.227076"/>
      <geom name="line_centre_circle_33" class="field_line" size="0.0740523 0.025 0.001" pos="-0.240563 -0.708677 0.002" quat="0.986643 0 0 -0.162895"/>
      <geom name="line_centre_circle_34" class="field_line" size="0.0740523 0.025 0.001" pos="-0.146004 -0.734014 0.002" quat="0.995185 0 0 -0.0980171"/>
      <geom name="line_centre_circle_35" class="field_line" size="0.0740523 0.025 0.001" pos="-0.0489473 -0.746792 0.002" quat="0.999465 0 0 -0.0327191"/>
      <geom name="line_centre_circle_36" class="field_line" size="0.0740523 0.025 0.001" pos="0.0489473 -0.746792 0.002" quat="0.999465 0 0 0.0327191"/>
      <geom name="line_centre_circle_37" class="field_line" size="0.0740523 0.025 0.001" pos="0.146004 -0.734014 0.002" quat="0.995185 0 0 0.0980171"/>
      <geom name="line_centre_circle_38" class="field_line" size="0.0740523 0.025 0.001" pos="0.240563 -0.708677 0.002" quat="0.986643 0 0 0.162895"/>
      <geom name="line_centre_circle_39" class="field_line" size="0.0740523 0.025 0.001" pos="0.331006 -0.671214 0.002" quat="0.973877 0 0 0.227076"/>
      <geom name="line_centre_circle_40" class="field_line" size="0.0740523 0.025 0.001" pos="0.415786 -0.622267 0.002" quat="0.95694 0 0 0.290285"/>
      <geom name="line_centre_circle_41" class="field_line" size="0.0740523 0.025 0.001" pos="0.493451 -0.562673 0.002" quat="0.935906 0 0 0.35225"/>
      <geom name="line_centre_circle_42" class="field_line" size="0.0740523 0.025 0.001" pos="0.562673 -0.493451 0.002" quat="0.910864 0 0 0.412707"/>
      <geom name="line_centre_circle_43" class="field_line" size="0.0740523 0.025 0.001" pos="0.622267 -0.415786 0.002" quat="0.881921 0 0 0.471397"/>
      <geom name="line_centre_circle_44" class="field_line" size="0.0740523 0.025 0.001" pos="0.671214 -0.331006 0.002" quat="0.849202 0 0 0.528068"/>
      <geom name="line_centre_circle_45" class="field_line" size="0.0740523 0.025 0.001" pos="0.708677 -0.240563 0.002" quat="0.812847 0 0 0.582478"/>
      <geom name="line_centre_circle_46" class="field_line" size="0.0740523 0.025 0.001" pos="0.734014 -0.146004 0.002" quat="0.77301 0 0 0.634393"/>
      <geom name="line_centre_circle_47" class="field_line" size="0.0740523 0.025 0.001" pos="0.746792 -0.0489473 0.002" quat="0.729864 0 0 0.683592"/>
    </body>
    <body name="goal_opponent">
      <geom name="goal_opponent_post_left" class="goal_frame" size="0.05 0.625" pos="4.55 1.35 0.625"/>
      <geom name="goal_opponent_post_right" class="goal_frame" size="0.05 0.625" pos="4.55 -1.35 0.625"/>
      <geom name="goal_opponent_crossbar" class="goal_frame" size="0.05 1.35" pos="4.55 0 1.225" quat="0.707107 0.707107 0 0"/>
      <geom name="goal_opponent_net_back" class="goal_net" size="0.02 1.4 0.6" pos="5.12 0 0.6"/>
      <geom name="goal_opponent_net_left" class="goal_net" size="0.3 0.02 0.6" pos="4.85 1.42 0.6"/>
      <geom name="goal_opponent_net_right" class="goal_net" size="0.3 0.02 0.6" pos="4.85 -1.42 0.6"/>
      <geom name="goal_opponent_net_roof" class="goal_net" size="0.3 1.4 0.02" pos="4.85 0 1.22"/>
    </body>
    <body name="goal_own">
      <geom name="goal_own_post_left" class="goal_frame" size="0.05 0.625" pos="-4.55 1.35 0.625"/>
      <geom name="goal_own_post_right" class="goal_frame" size="0.05 0.625" pos="-4.55 -1.35 0.625"/>
      <geom name="goal_own_crossbar" class="goal_frame" size="0.05 1.35" pos="-4.55 0 1.225" quat="0.707107 0.707107 0 0"/>
      <geom name="goal_own_net_back" class="goal_net" size="0.02 1.4 0.6" pos="-5.12 0 0.6"/>
      <geom name="goal_own_net_left" class="goal_net" size="0.3 0.02 0.6" pos="-4.85 1.42 0.6"/>
      <geom name="goal_own_net_right" class="goal_net" size="0.3 0.02 0.6" pos="-4.85 -1.42 0.6"/>
      <geom name="goal_own_net_roof" class="goal_net" size="0.3 1.4 0.02" pos="-4.85 0 1.22"/>
    </body>
  </worldbody>
</mujoco>
