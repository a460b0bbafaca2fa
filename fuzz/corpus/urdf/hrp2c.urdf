<?xml version="1.0"?>
<!--
  hrp2c: an HRP-2-class humanoid written by the stance project from published figures
  (HRP-2's own model files are not public). See SOURCES.md next to this file for the
  origin of every figure and robots/README.md for the conventions.

  30 DoF: legs 6 each (RLEG/LLEG_JOINT0..5: hip yaw, hip roll, hip pitch, knee, ankle
  pitch, ankle roll), chest 2 (yaw, pitch), head 2 (yaw, pitch), arms 6 each
  (R/LARM_JOINT0..5: shoulder pitch, roll, yaw, elbow, wrist yaw, wrist pitch) and a
  1-DoF gripper each (R/LHAND_JOINT0, positive closes). Root link BODY (the waist) is
  meant to carry a free-flyer. Axes: x forward, y left, z up; every joint axis is a
  coordinate axis. Total mass 58 kg. Massless links attached by fixed joints are frames
  (soles, palms, knees, thighs, forearms, buttocks, glass, gaze); a contact frame's +z
  is the outward normal of its surface. Collision capsules and contact polygons are in
  hrp2c.stance.yaml (urdfdom 3.0.1 rejects <capsule>), so there are no <collision> or
  <visual> elements here.
  Half-sitting: BODY at z = 0.6487 m, legs (0, 0, -0.4538, 0.8727, -0.4189, 0),
  arms (0.2618, -/+0.1745, 0, -0.5236, 0, 0), grippers 0.1: soles flat at z = 0.
-->
<robot name="hrp2c">
  <!-- Read by MuJoCo's URDF importer only (urdfdom and kdl_parser ignore it): keep every
       link as a body so frames stay addressable by name, drop visuals. -->
  <mujoco><compiler discardvisual="true" fusestatic="false"/></mujoco>
  <link name="BODY">
    <inertial>
      <origin xyz="-0.01 0 0.01" rpy="0 0 0"/>
      <mass value="11"/>
      <inertia ixx="0.10156666666666668" ixy="0" ixz="0" iyy="0.07406666666666666" iyz="0" izz="0.11623333333333336"/>
    </inertial>
  </link>
  <link name="RLEG_LINK0">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00128" ixy="0" ixz="0" iyy="0.00164" iyz="0" izz="0.00164"/>
    </inertial>
  </link>
  <joint name="RLEG_JOINT0" type="revolute">
    <parent link="BODY"/>
    <child link="RLEG_LINK0"/>
    <origin xyz="0 -0.06 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="0.5235987755982988" velocity="4" effort="150"/>
  </joint>
  <link name="RLEG_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0010666666666666667" ixy="0" ixz="0" iyy="0.0010666666666666667" iyz="0" izz="0.0010666666666666667"/>
    </inertial>
  </link>
  <joint name="RLEG_JOINT1" type="revolute">
    <parent link="RLEG_LINK0"/>
    <child link="RLEG_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6108652381980153" upper="0.3490658503988659" velocity="4" effort="250"/>
  </joint>
  <link name="RLEG_LINK2">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.028896875" ixy="0" ixz="0" iyy="0.028896875" iyz="0" izz="0.00529375"/>
    </inertial>
  </link>
  <joint name="RLEG_JOINT2" type="revolute">
    <parent link="RLEG_LINK1"/>
    <child link="RLEG_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.1816615649929116" upper="0.7330382858376184" velocity="4" effort="300"/>
  </joint>
  <link name="RLEG_LINK3">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.017875" ixy="0" ixz="0" iyy="0.017875" iyz="0" izz="0.00275"/>
    </inertial>
  </link>
  <joint name="RLEG_JOINT3" type="revolute">
    <parent link="RLEG_LINK2"/>
    <child link="RLEG_LINK3"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.03490658503988659" upper="2.6179938779914944" velocity="5" effort="300"/>
  </joint>
  <link name="RLEG_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036" iyz="0" izz="0.00036"/>
    </inertial>
  </link>
  <joint name="RLEG_JOINT4" type="revolute">
    <parent link="RLEG_LINK3"/>
    <child link="RLEG_LINK4"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3089969389957472" upper="0.7330382858376184" velocity="4" effort="200"/>
  </joint>
  <link name="RLEG_LINK5">
    <inertial>
      <origin xyz="0.02 -0.01 -0.07" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.0024645833333333334" ixy="0" ixz="0" iyy="0.006664583333333334" iyz="0" izz="0.008143333333333334"/>
    </inertial>
  </link>
  <joint name="RLEG_JOINT5" type="revolute">
    <parent link="RLEG_LINK4"/>
    <child link="RLEG_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3490658503988659" upper="0.6108652381980153" velocity="4" effort="150"/>
  </joint>
  <link name="LLEG_LINK0">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00128" ixy="0" ixz="0" iyy="0.00164" iyz="0" izz="0.00164"/>
    </inertial>
  </link>
  <joint name="LLEG_JOINT0" type="revolute">
    <parent link="BODY"/>
    <child link="LLEG_LINK0"/>
    <origin xyz="0 0.06 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5235987755982988" upper="0.7853981633974483" velocity="4" effort="150"/>
  </joint>
  <link name="LLEG_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0010666666666666667" ixy="0" ixz="0" iyy="0.0010666666666666667" iyz="0" izz="0.0010666666666666667"/>
    </inertial>
  </link>
  <joint name="LLEG_JOINT1" type="revolute">
    <parent link="LLEG_LINK0"/>
    <child link="LLEG_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3490658503988659" upper="0.6108652381980153" velocity="4" effort="250"/>
  </joint>
  <link name="LLEG_LINK2">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.028896875" ixy="0" ixz="0" iyy="0.028896875" iyz="0" izz="0.00529375"/>
    </inertial>
  </link>
  <joint name="LLEG_JOINT2" type="revolute">
    <parent link="LLEG_LINK1"/>
    <child link="LLEG_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.1816615649929116" upper="0.7330382858376184" velocity="4" effort="300"/>
  </joint>
  <link name="LLEG_LINK3">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.017875" ixy="0" ixz="0" iyy="0.017875" iyz="0" izz="0.00275"/>
    </inertial>
  </link>
  <joint name="LLEG_JOINT3" type="revolute">
    <parent link="LLEG_LINK2"/>
    <child link="LLEG_LINK3"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.03490658503988659" upper="2.6179938779914944" velocity="5" effort="300"/>
  </joint>
  <link name="LLEG_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036" iyz="0" izz="0.00036"/>
    </inertial>
  </link>
  <joint name="LLEG_JOINT4" type="revolute">
    <parent link="LLEG_LINK3"/>
    <child link="LLEG_LINK4"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3089969389957472" upper="0.7330382858376184" velocity="4" effort="200"/>
  </joint>
  <link name="LLEG_LINK5">
    <inertial>
      <origin xyz="0.02 0.01 -0.07" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.0024645833333333334" ixy="0" ixz="0" iyy="0.006664583333333334" iyz="0" izz="0.008143333333333334"/>
    </inertial>
  </link>
  <joint name="LLEG_JOINT5" type="revolute">
    <parent link="LLEG_LINK4"/>
    <child link="LLEG_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6108652381980153" upper="0.3490658503988659" velocity="4" effort="150"/>
  </joint>
  <link name="CHEST_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0011333333333333334" ixy="0" ixz="0" iyy="0.0011333333333333334" iyz="0" izz="0.001666666666666667"/>
    </inertial>
  </link>
  <joint name="CHEST_JOINT0" type="revolute">
    <parent link="BODY"/>
    <child link="CHEST_LINK0"/>
    <origin xyz="0.032 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" velocity="4" effort="200"/>
  </joint>
  <link name="CHEST_LINK1">
    <inertial>
      <origin xyz="-0.03 0 0.17" rpy="0 0 0"/>
      <mass value="14"/>
      <inertia ixx="0.2860666666666667" ixy="0" ixz="0" iyy="0.2263333333333334" iyz="0" izz="0.2426666666666667"/>
    </inertial>
  </link>
  <joint name="CHEST_JOINT1" type="revolute">
    <parent link="CHEST_LINK0"/>
    <child link="CHEST_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.08726646259971647" upper="1.0471975511965976" velocity="4" effort="200"/>
  </joint>
  <link name="HEAD_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000125" ixy="0" ixz="0" iyy="0.000125" iyz="0" izz="0.000125"/>
    </inertial>
  </link>
  <joint name="HEAD_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="HEAD_LINK0"/>
    <origin xyz="0 0 0.41" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" velocity="4" effort="20"/>
  </joint>
  <link name="HEAD_LINK1">
    <inertial>
      <origin xyz="0.02 0 0.11" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.011446666666666666" ixy="0" ixz="0" iyy="0.012523333333333332" iyz="0" izz="0.010256666666666667"/>
    </inertial>
  </link>
  <joint name="HEAD_JOINT1" type="revolute">
    <parent link="HEAD_LINK0"/>
    <child link="HEAD_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5235987755982988" upper="0.7853981633974483" velocity="4" effort="20"/>
  </joint>
  <link name="RARM_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0008533333333333334" ixy="0" ixz="0" iyy="0.0008533333333333334" iyz="0" izz="0.0008533333333333334"/>
    </inertial>
  </link>
  <joint name="RARM_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="RARM_LINK0"/>
    <origin xyz="0 -0.25 0.315" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="1.0471975511965976" velocity="4" effort="100"/>
  </joint>
  <link name="RARM_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00049" ixy="0" ixz="0" iyy="0.00049" iyz="0" izz="0.00049"/>
    </inertial>
  </link>
  <joint name="RARM_JOINT1" type="revolute">
    <parent link="RARM_LINK0"/>
    <child link="RARM_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.6580627893946132" upper="0.17453292519943295" velocity="4" effort="100"/>
  </joint>
  <link name="RARM_LINK2">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.00875" ixy="0" ixz="0" iyy="0.00875" iyz="0" izz="0.001875"/>
    </inertial>
  </link>
  <joint name="RARM_JOINT2" type="revolute">
    <parent link="RARM_LINK1"/>
    <child link="RARM_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" velocity="4" effort="60"/>
  </joint>
  <link name="RARM_LINK3">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.005714583333333333" ixy="0" ixz="0" iyy="0.005714583333333333" iyz="0" izz="0.0010125"/>
    </inertial>
  </link>
  <joint name="RARM_JOINT3" type="revolute">
    <parent link="RARM_LINK2"/>
    <child link="RARM_LINK3"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.356194490192345" upper="0" velocity="4" effort="60"/>
  </joint>
  <link name="RARM_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00016666666666666672" ixy="0" ixz="0" iyy="0.00016666666666666672" iyz="0" izz="0.00016666666666666672"/>
    </inertial>
  </link>
  <joint name="RARM_JOINT4" type="revolute">
    <parent link="RARM_LINK3"/>
    <child link="RARM_LINK4"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" velocity="4" effort="30"/>
  </joint>
  <link name="RARM_LINK5">
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.0013533333333333333" ixy="0" ixz="0" iyy="0.001429166666666667" iyz="0" izz="0.0004958333333333334"/>
    </inertial>
  </link>
  <joint name="RARM_JOINT5" type="revolute">
    <parent link="RARM_LINK4"/>
    <child link="RARM_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" velocity="4" effort="30"/>
  </joint>
  <link name="RHAND_LINK0">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="5.666666666666667e-05" ixy="0" ixz="0" iyy="5.666666666666667e-05" iyz="0" izz="6.6666666666666675e-06"/>
    </inertial>
  </link>
  <joint name="RHAND_JOINT0" type="revolute">
    <parent link="RARM_LINK5"/>
    <child link="RHAND_LINK0"/>
    <origin xyz="0 -0.02 -0.15" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2792526803190927" upper="1.0471975511965976" velocity="4" effort="10"/>
  </joint>
  <link name="LARM_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0008533333333333334" ixy="0" ixz="0" iyy="0.0008533333333333334" iyz="0" izz="0.0008533333333333334"/>
    </inertial>
  </link>
  <joint name="LARM_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="LARM_LINK0"/>
    <origin xyz="0 0.25 0.315" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="1.0471975511965976" velocity="4" effort="100"/>
  </joint>
  <link name="LARM_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00049" ixy="0" ixz="0" iyy="0.00049" iyz="0" izz="0.00049"/>
    </inertial>
  </link>
  <joint name="LARM_JOINT1" type="revolute">
    <parent link="LARM_LINK0"/>
    <child link="LARM_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.17453292519943295" upper="1.6580627893946132" velocity="4" effort="100"/>
  </joint>
  <link name="LARM_LINK2">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.00875" ixy="0" ixz="0" iyy="0.00875" iyz="0" izz="0.001875"/>
    </inertial>
  </link>
  <joint name="LARM_JOINT2" type="revolute">
    <parent link="LARM_LINK1"/>
    <child link="LARM_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" velocity="4" effort="60"/>
  </joint>
  <link name="LARM_LINK3">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.005714583333333333" ixy="0" ixz="0" iyy="0.005714583333333333" iyz="0" izz="0.0010125"/>
    </inertial>
  </link>
  <joint name="LARM_JOINT3" type="revolute">
    <parent link="LARM_LINK2"/>
    <child link="LARM_LINK3"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.356194490192345" upper="0" velocity="4" effort="60"/>
  </joint>
  <link name="LARM_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00016666666666666672" ixy="0" ixz="0" iyy="0.00016666666666666672" iyz="0" izz="0.00016666666666666672"/>
    </inertial>
  </link>
  <joint name="LARM_JOINT4" type="revolute">
    <parent link="LARM_LINK3"/>
    <child link="LARM_LINK4"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" velocity="4" effort="30"/>
  </joint>
  <link name="LARM_LINK5">
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.0013533333333333333" ixy="0" ixz="0" iyy="0.001429166666666667" iyz="0" izz="0.0004958333333333334"/>
    </inertial>
  </link>
  <joint name="LARM_JOINT5" type="revolute">
    <parent link="LARM_LINK4"/>
    <child link="LARM_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" velocity="4" effort="30"/>
  </joint>
  <link name="LHAND_LINK0">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="5.666666666666667e-05" ixy="0" ixz="0" iyy="5.666666666666667e-05" iyz="0" izz="6.6666666666666675e-06"/>
    </inertial>
  </link>
  <joint name="LHAND_JOINT0" type="revolute">
    <parent link="LARM_LINK5"/>
    <child link="LHAND_LINK0"/>
    <origin xyz="0 0.02 -0.15" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.2792526803190927" upper="1.0471975511965976" velocity="4" effort="10"/>
  </joint>
  <link name="r_sole"/>
  <joint name="RLEG_LINK5_to_r_sole" type="fixed">
    <parent link="RLEG_LINK5"/>
    <child link="r_sole"/>
    <origin xyz="0 0 -0.105" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="l_sole"/>
  <joint name="LLEG_LINK5_to_l_sole" type="fixed">
    <parent link="LLEG_LINK5"/>
    <child link="l_sole"/>
    <origin xyz="0 0 -0.105" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="r_palm"/>
  <joint name="RARM_LINK5_to_r_palm" type="fixed">
    <parent link="RARM_LINK5"/>
    <child link="r_palm"/>
    <origin xyz="-0.035 0 -0.09" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="l_palm"/>
  <joint name="LARM_LINK5_to_l_palm" type="fixed">
    <parent link="LARM_LINK5"/>
    <child link="l_palm"/>
    <origin xyz="-0.035 0 -0.09" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="r_knee"/>
  <joint name="RLEG_LINK3_to_r_knee" type="fixed">
    <parent link="RLEG_LINK3"/>
    <child link="r_knee"/>
    <origin xyz="0.12 0 -0.02" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="l_knee"/>
  <joint name="LLEG_LINK3_to_l_knee" type="fixed">
    <parent link="LLEG_LINK3"/>
    <child link="l_knee"/>
    <origin xyz="0.12 0 -0.02" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="r_thigh"/>
  <joint name="RLEG_LINK2_to_r_thigh" type="fixed">
    <parent link="RLEG_LINK2"/>
    <child link="r_thigh"/>
    <origin xyz="-0.055 0 -0.15" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="l_thigh"/>
  <joint name="LLEG_LINK2_to_l_thigh" type="fixed">
    <parent link="LLEG_LINK2"/>
    <child link="l_thigh"/>
    <origin xyz="-0.055 0 -0.15" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="r_forearm"/>
  <joint name="RARM_LINK3_to_r_forearm" type="fixed">
    <parent link="RARM_LINK3"/>
    <child link="r_forearm"/>
    <origin xyz="-0.045 0 -0.13" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="l_forearm"/>
  <joint name="LARM_LINK3_to_l_forearm" type="fixed">
    <parent link="LARM_LINK3"/>
    <child link="l_forearm"/>
    <origin xyz="-0.045 0 -0.13" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="buttocks"/>
  <joint name="BODY_to_buttocks" type="fixed">
    <parent link="BODY"/>
    <child link="buttocks"/>
    <origin xyz="-0.04 0 -0.08" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="r_glass"/>
  <joint name="RARM_LINK5_to_r_glass" type="fixed">
    <parent link="RARM_LINK5"/>
    <child link="r_glass"/>
    <origin xyz="0 0.065 -0.1" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="gaze"/>
  <joint name="HEAD_LINK1_to_gaze" type="fixed">
    <parent link="HEAD_LINK1"/>
    <child link="gaze"/>
    <origin xyz="0.1 0 0.11" rpy="0 0 0"/>
  </joint>
</robot>
