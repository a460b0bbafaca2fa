<?xml version="1.0"?>
<!--
  wide3: a second humanoid of the stance project's own writing (not a real robot). It
  exists to exercise the URDF loader on structure that hrp2c does not have: a 3-DoF
  waist (WAIST_Y/P/R) and neck (NECK_Y/R/P), 7-DoF arms, a skew hip-yaw axis
  (0, +/-0.28, 0.96) and a skew continuous wrist axis (0, 0.6, 0.8), joint placements
  with non-zero rpy (shoulders, thighs, knees, ankles, fixed frames), fixed links with
  mass (battery, merged into TORSO), chains of two fixed links (ankle force sensor ->
  sole, camera mount -> optical frame), continuous joints (R/L_WRIST_Y) and prismatic
  fingers (R/L_GRIPPER). Root link PELVIS is meant to carry a free-flyer. About 1.74 m,
  65 kg. Axes: x forward, y left, z up. Contact frames' +z is the outward normal.
  Collision capsules and contact polygons are in wide3.stance.yaml.
  Half-sitting (see the sidecar): PELVIS at z = 0.851859445 m puts both soles flat at z = 0.
-->
<robot name="wide3">
  <!-- Read by MuJoCo's URDF importer only (urdfdom and kdl_parser ignore it): keep every
       link as a body so frames stay addressable by name, drop visuals. -->
  <mujoco><compiler discardvisual="true" fusestatic="false"/></mujoco>
  <link name="PELVIS">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.07706666666666666" ixy="0" ixz="0" iyy="0.04373333333333334" iyz="0" izz="0.08666666666666667"/>
    </inertial>
  </link>
  <link name="R_HIP_Y_LINK">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00128" ixy="0" ixz="0" iyy="0.00164" iyz="0" izz="0.00164"/>
    </inertial>
  </link>
  <joint name="R_HIP_Y" type="revolute">
    <parent link="PELVIS"/>
    <child link="R_HIP_Y_LINK"/>
    <origin xyz="0 -0.09 -0.08" rpy="0 0 0"/>
    <axis xyz="0 -0.28 0.96"/>
    <limit lower="-0.6981317007977318" upper="0.6981317007977318" velocity="5" effort="150"/>
  </joint>
  <link name="R_HIP_R_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00128" ixy="0" ixz="0" iyy="0.00128" iyz="0" izz="0.00128"/>
    </inertial>
  </link>
  <joint name="R_HIP_R" type="revolute">
    <parent link="R_HIP_Y_LINK"/>
    <child link="R_HIP_R_LINK"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7853981633974483" upper="0.4363323129985824" velocity="5" effort="250"/>
  </joint>
  <link name="R_HIP_P_LINK">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.053353125" ixy="0" ixz="0" iyy="0.053353125" iyz="0" izz="0.00950625"/>
    </inertial>
  </link>
  <joint name="R_HIP_P" type="revolute">
    <parent link="R_HIP_R_LINK"/>
    <child link="R_HIP_P_LINK"/>
    <origin xyz="0 0 0" rpy="0 -0.2 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="0.7853981633974483" velocity="5" effort="300"/>
  </joint>
  <link name="R_KNEE_LINK">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.03466875" ixy="0" ixz="0" iyy="0.03466875" iyz="0" izz="0.0045375"/>
    </inertial>
  </link>
  <joint name="R_KNEE" type="revolute">
    <parent link="R_HIP_P_LINK"/>
    <child link="R_KNEE_LINK"/>
    <origin xyz="0 0 -0.36" rpy="0 0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3490658503988659" upper="2.443460952792061" velocity="6" effort="300"/>
  </joint>
  <link name="R_ANKLE_P_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00048" ixy="0" ixz="0" iyy="0.00048" iyz="0" izz="0.00048"/>
    </inertial>
  </link>
  <joint name="R_ANKLE_P" type="revolute">
    <parent link="R_KNEE_LINK"/>
    <child link="R_ANKLE_P_LINK"/>
    <origin xyz="0 0 -0.36" rpy="0 -0.2 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2217304763960306" upper="0.8726646259971648" velocity="5" effort="200"/>
  </joint>
  <link name="R_ANKLE_R_LINK">
    <inertial>
      <origin xyz="0.03 0 -0.06" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.002946666666666667" ixy="0" ixz="0" iyy="0.008666666666666668" iyz="0" izz="0.010946666666666667"/>
    </inertial>
  </link>
  <joint name="R_ANKLE_R" type="revolute">
    <parent link="R_ANKLE_P_LINK"/>
    <child link="R_ANKLE_R_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4363323129985824" upper="0.6108652381980153" velocity="5" effort="150"/>
  </joint>
  <link name="r_ankle_fsensor"/>
  <joint name="R_ANKLE_FSENSOR" type="fixed">
    <parent link="R_ANKLE_R_LINK"/>
    <child link="r_ankle_fsensor"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
  </joint>
  <link name="r_sole"/>
  <joint name="R_SOLE" type="fixed">
    <parent link="r_ankle_fsensor"/>
    <child link="r_sole"/>
    <origin xyz="0 0 -0.05" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="r_knee"/>
  <joint name="R_KNEE_FRONT" type="fixed">
    <parent link="R_KNEE_LINK"/>
    <child link="r_knee"/>
    <origin xyz="0.055 0 -0.03" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="r_thigh"/>
  <joint name="R_THIGH_BACK" type="fixed">
    <parent link="R_HIP_P_LINK"/>
    <child link="r_thigh"/>
    <origin xyz="-0.065 0 -0.18" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="L_HIP_Y_LINK">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00128" ixy="0" ixz="0" iyy="0.00164" iyz="0" izz="0.00164"/>
    </inertial>
  </link>
  <joint name="L_HIP_Y" type="revolute">
    <parent link="PELVIS"/>
    <child link="L_HIP_Y_LINK"/>
    <origin xyz="0 0.09 -0.08" rpy="0 0 0"/>
    <axis xyz="0 0.28 0.96"/>
    <limit lower="-0.6981317007977318" upper="0.6981317007977318" velocity="5" effort="150"/>
  </joint>
  <link name="L_HIP_R_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00128" ixy="0" ixz="0" iyy="0.00128" iyz="0" izz="0.00128"/>
    </inertial>
  </link>
  <joint name="L_HIP_R" type="revolute">
    <parent link="L_HIP_Y_LINK"/>
    <child link="L_HIP_R_LINK"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4363323129985824" upper="0.7853981633974483" velocity="5" effort="250"/>
  </joint>
  <link name="L_HIP_P_LINK">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.053353125" ixy="0" ixz="0" iyy="0.053353125" iyz="0" izz="0.00950625"/>
    </inertial>
  </link>
  <joint name="L_HIP_P" type="revolute">
    <parent link="L_HIP_R_LINK"/>
    <child link="L_HIP_P_LINK"/>
    <origin xyz="0 0 0" rpy="0 -0.2 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="0.7853981633974483" velocity="5" effort="300"/>
  </joint>
  <link name="L_KNEE_LINK">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.03466875" ixy="0" ixz="0" iyy="0.03466875" iyz="0" izz="0.0045375"/>
    </inertial>
  </link>
  <joint name="L_KNEE" type="revolute">
    <parent link="L_HIP_P_LINK"/>
    <child link="L_KNEE_LINK"/>
    <origin xyz="0 0 -0.36" rpy="0 0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3490658503988659" upper="2.443460952792061" velocity="6" effort="300"/>
  </joint>
  <link name="L_ANKLE_P_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00048" ixy="0" ixz="0" iyy="0.00048" iyz="0" izz="0.00048"/>
    </inertial>
  </link>
  <joint name="L_ANKLE_P" type="revolute">
    <parent link="L_KNEE_LINK"/>
    <child link="L_ANKLE_P_LINK"/>
    <origin xyz="0 0 -0.36" rpy="0 -0.2 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2217304763960306" upper="0.8726646259971648" velocity="5" effort="200"/>
  </joint>
  <link name="L_ANKLE_R_LINK">
    <inertial>
      <origin xyz="0.03 0 -0.06" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.002946666666666667" ixy="0" ixz="0" iyy="0.008666666666666668" iyz="0" izz="0.010946666666666667"/>
    </inertial>
  </link>
  <joint name="L_ANKLE_R" type="revolute">
    <parent link="L_ANKLE_P_LINK"/>
    <child link="L_ANKLE_R_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6108652381980153" upper="0.4363323129985824" velocity="5" effort="150"/>
  </joint>
  <link name="l_ankle_fsensor"/>
  <joint name="L_ANKLE_FSENSOR" type="fixed">
    <parent link="L_ANKLE_R_LINK"/>
    <child link="l_ankle_fsensor"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
  </joint>
  <link name="l_sole"/>
  <joint name="L_SOLE" type="fixed">
    <parent link="l_ankle_fsensor"/>
    <child link="l_sole"/>
    <origin xyz="0 0 -0.05" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="l_knee"/>
  <joint name="L_KNEE_FRONT" type="fixed">
    <parent link="L_KNEE_LINK"/>
    <child link="l_knee"/>
    <origin xyz="0.055 0 -0.03" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="l_thigh"/>
  <joint name="L_THIGH_BACK" type="fixed">
    <parent link="L_HIP_P_LINK"/>
    <child link="l_thigh"/>
    <origin xyz="-0.065 0 -0.18" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="WAIST_Y_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0010416666666666669" ixy="0" ixz="0" iyy="0.0010416666666666669" iyz="0" izz="0.001666666666666667"/>
    </inertial>
  </link>
  <joint name="WAIST_Y" type="revolute">
    <parent link="PELVIS"/>
    <child link="WAIST_Y_LINK"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" velocity="4" effort="200"/>
  </joint>
  <link name="WAIST_P_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0010416666666666669" ixy="0" ixz="0" iyy="0.0010416666666666669" iyz="0" izz="0.001666666666666667"/>
    </inertial>
  </link>
  <joint name="WAIST_P" type="revolute">
    <parent link="WAIST_Y_LINK"/>
    <child link="WAIST_P_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5235987755982988" upper="1.0471975511965976" velocity="4" effort="200"/>
  </joint>
  <link name="TORSO">
    <inertial>
      <origin xyz="-0.02 0 0.22" rpy="0 0 0"/>
      <mass value="14"/>
      <inertia ixx="0.37333333333333335" ixy="0" ixz="0" iyy="0.26553333333333334" iyz="0" izz="0.26553333333333334"/>
    </inertial>
  </link>
  <joint name="WAIST_R" type="revolute">
    <parent link="WAIST_P_LINK"/>
    <child link="TORSO"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5235987755982988" upper="0.5235987755982988" velocity="4" effort="200"/>
  </joint>
  <link name="battery">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.025625" ixy="0" ixz="0" iyy="0.0116" iyz="0" izz="0.017225"/>
    </inertial>
  </link>
  <joint name="BATTERY_MOUNT" type="fixed">
    <parent link="TORSO"/>
    <child link="battery"/>
    <origin xyz="-0.16 0 0.18" rpy="0 0 0.3"/>
  </joint>
  <link name="imu_link"/>
  <joint name="IMU_MOUNT" type="fixed">
    <parent link="PELVIS"/>
    <child link="imu_link"/>
    <origin xyz="-0.02 0.01 0.03" rpy="0.01 -0.02 0.5"/>
  </joint>
  <link name="buttocks"/>
  <joint name="BUTTOCKS" type="fixed">
    <parent link="PELVIS"/>
    <child link="buttocks"/>
    <origin xyz="-0.05 0 -0.08" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="NECK_Y_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000125" ixy="0" ixz="0" iyy="0.000125" iyz="0" izz="0.000125"/>
    </inertial>
  </link>
  <joint name="NECK_Y" type="revolute">
    <parent link="TORSO"/>
    <child link="NECK_Y_LINK"/>
    <origin xyz="0 0 0.46" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3962634015954636" upper="1.3962634015954636" velocity="4" effort="20"/>
  </joint>
  <link name="NECK_R_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000125" ixy="0" ixz="0" iyy="0.000125" iyz="0" izz="0.000125"/>
    </inertial>
  </link>
  <joint name="NECK_R" type="revolute">
    <parent link="NECK_Y_LINK"/>
    <child link="NECK_R_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5235987755982988" upper="0.5235987755982988" velocity="4" effort="20"/>
  </joint>
  <link name="HEAD">
    <inertial>
      <origin xyz="0.02 0 0.1" rpy="0 0 0"/>
      <mass value="2.4"/>
      <inertia ixx="0.01952" ixy="0" ixz="0" iyy="0.0212" iyz="0" izz="0.01768"/>
    </inertial>
  </link>
  <joint name="NECK_P" type="revolute">
    <parent link="NECK_R_LINK"/>
    <child link="HEAD"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6981317007977318" upper="0.8726646259971648" velocity="4" effort="20"/>
  </joint>
  <link name="camera_mount"/>
  <joint name="CAMERA_MOUNT" type="fixed">
    <parent link="HEAD"/>
    <child link="camera_mount"/>
    <origin xyz="0.1 0 0.08" rpy="0 0.2 0"/>
  </joint>
  <link name="camera_optical"/>
  <joint name="CAMERA_OPTICAL" type="fixed">
    <parent link="camera_mount"/>
    <child link="camera_optical"/>
    <origin xyz="0.01 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <link name="R_SHOULDER_P_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0010666666666666667" ixy="0" ixz="0" iyy="0.0010666666666666667" iyz="0" izz="0.0010666666666666667"/>
    </inertial>
  </link>
  <joint name="R_SHOULDER_P" type="revolute">
    <parent link="TORSO"/>
    <child link="R_SHOULDER_P_LINK"/>
    <origin xyz="0 -0.26 0.38" rpy="-0.1 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="1.0471975511965976" velocity="5" effort="80"/>
  </joint>
  <link name="R_SHOULDER_R_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0006533333333333335" ixy="0" ixz="0" iyy="0.0006533333333333335" iyz="0" izz="0.0006533333333333335"/>
    </inertial>
  </link>
  <joint name="R_SHOULDER_R" type="revolute">
    <parent link="R_SHOULDER_P_LINK"/>
    <child link="R_SHOULDER_R_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.7453292519943295" upper="0.2617993877991494" velocity="5" effort="80"/>
  </joint>
  <link name="R_SHOULDER_Y_LINK">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00859" ixy="0" ixz="0" iyy="0.00859" iyz="0" izz="0.0015"/>
    </inertial>
  </link>
  <joint name="R_SHOULDER_Y" type="revolute">
    <parent link="R_SHOULDER_R_LINK"/>
    <child link="R_SHOULDER_Y_LINK"/>
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" velocity="5" effort="80"/>
  </joint>
  <link name="R_ELBOW_P_LINK">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.001205625" ixy="0" ixz="0" iyy="0.001205625" iyz="0" izz="0.00091125"/>
    </inertial>
  </link>
  <joint name="R_ELBOW_P" type="revolute">
    <parent link="R_SHOULDER_Y_LINK"/>
    <child link="R_ELBOW_P_LINK"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.443460952792061" upper="0" velocity="5" effort="80"/>
  </joint>
  <link name="R_ELBOW_Y_LINK">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00124" ixy="0" ixz="0" iyy="0.00124" iyz="0" izz="0.00032"/>
    </inertial>
  </link>
  <joint name="R_ELBOW_Y" type="revolute">
    <parent link="R_ELBOW_P_LINK"/>
    <child link="R_ELBOW_Y_LINK"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" velocity="5" effort="80"/>
  </joint>
  <link name="R_WRIST_R_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000125" ixy="0" ixz="0" iyy="0.000125" iyz="0" izz="0.000125"/>
    </inertial>
  </link>
  <joint name="R_WRIST_R" type="revolute">
    <parent link="R_ELBOW_Y_LINK"/>
    <child link="R_WRIST_R_LINK"/>
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" velocity="5" effort="80"/>
  </joint>
  <link name="R_WRIST_Y_LINK">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0010833333333333335" ixy="0" ixz="0" iyy="0.0009666666666666668" iyz="0" izz="0.0004166666666666667"/>
    </inertial>
  </link>
  <joint name="R_WRIST_Y" type="continuous">
    <parent link="R_WRIST_R_LINK"/>
    <child link="R_WRIST_Y_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit velocity="6" effort="20"/>
  </joint>
  <link name="R_FINGER_LINK">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.75e-05" ixy="0" ixz="0" iyy="3.3333333333333335e-05" iyz="0" izz="1.0833333333333332e-05"/>
    </inertial>
  </link>
  <joint name="R_GRIPPER" type="prismatic">
    <parent link="R_WRIST_Y_LINK"/>
    <child link="R_FINGER_LINK"/>
    <origin xyz="0 -0.03 -0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.1" effort="50"/>
  </joint>
  <link name="r_palm"/>
  <joint name="R_PALM" type="fixed">
    <parent link="R_WRIST_Y_LINK"/>
    <child link="r_palm"/>
    <origin xyz="0 0.04 -0.09" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="r_forearm"/>
  <joint name="R_FOREARM_UNDER" type="fixed">
    <parent link="R_ELBOW_Y_LINK"/>
    <child link="r_forearm"/>
    <origin xyz="-0.04 0 -0.09" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="L_SHOULDER_P_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0010666666666666667" ixy="0" ixz="0" iyy="0.0010666666666666667" iyz="0" izz="0.0010666666666666667"/>
    </inertial>
  </link>
  <joint name="L_SHOULDER_P" type="revolute">
    <parent link="TORSO"/>
    <child link="L_SHOULDER_P_LINK"/>
    <origin xyz="0 0.26 0.38" rpy="0.1 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="1.0471975511965976" velocity="5" effort="80"/>
  </joint>
  <link name="L_SHOULDER_R_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0006533333333333335" ixy="0" ixz="0" iyy="0.0006533333333333335" iyz="0" izz="0.0006533333333333335"/>
    </inertial>
  </link>
  <joint name="L_SHOULDER_R" type="revolute">
    <parent link="L_SHOULDER_P_LINK"/>
    <child link="L_SHOULDER_R_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2617993877991494" upper="1.7453292519943295" velocity="5" effort="80"/>
  </joint>
  <link name="L_SHOULDER_Y_LINK">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00859" ixy="0" ixz="0" iyy="0.00859" iyz="0" izz="0.0015"/>
    </inertial>
  </link>
  <joint name="L_SHOULDER_Y" type="revolute">
    <parent link="L_SHOULDER_R_LINK"/>
    <child link="L_SHOULDER_Y_LINK"/>
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" velocity="5" effort="80"/>
  </joint>
  <link name="L_ELBOW_P_LINK">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.001205625" ixy="0" ixz="0" iyy="0.001205625" iyz="0" izz="0.00091125"/>
    </inertial>
  </link>
  <joint name="L_ELBOW_P" type="revolute">
    <parent link="L_SHOULDER_Y_LINK"/>
    <child link="L_ELBOW_P_LINK"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.443460952792061" upper="0" velocity="5" effort="80"/>
  </joint>
  <link name="L_ELBOW_Y_LINK">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00124" ixy="0" ixz="0" iyy="0.00124" iyz="0" izz="0.00032"/>
    </inertial>
  </link>
  <joint name="L_ELBOW_Y" type="revolute">
    <parent link="L_ELBOW_P_LINK"/>
    <child link="L_ELBOW_Y_LINK"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" velocity="5" effort="80"/>
  </joint>
  <link name="L_WRIST_R_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000125" ixy="0" ixz="0" iyy="0.000125" iyz="0" izz="0.000125"/>
    </inertial>
  </link>
  <joint name="L_WRIST_R" type="revolute">
    <parent link="L_ELBOW_Y_LINK"/>
    <child link="L_WRIST_R_LINK"/>
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" velocity="5" effort="80"/>
  </joint>
  <link name="L_WRIST_Y_LINK">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0010833333333333335" ixy="0" ixz="0" iyy="0.0009666666666666668" iyz="0" izz="0.0004166666666666667"/>
    </inertial>
  </link>
  <joint name="L_WRIST_Y" type="continuous">
    <parent link="L_WRIST_R_LINK"/>
    <child link="L_WRIST_Y_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit velocity="6" effort="20"/>
  </joint>
  <link name="L_FINGER_LINK">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.75e-05" ixy="0" ixz="0" iyy="3.3333333333333335e-05" iyz="0" izz="1.0833333333333332e-05"/>
    </inertial>
  </link>
  <joint name="L_GRIPPER" type="prismatic">
    <parent link="L_WRIST_Y_LINK"/>
    <child link="L_FINGER_LINK"/>
    <origin xyz="0 0.03 -0.12" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.1" effort="50"/>
  </joint>
  <link name="l_palm"/>
  <joint name="L_PALM" type="fixed">
    <parent link="L_WRIST_Y_LINK"/>
    <child link="l_palm"/>
    <origin xyz="0 -0.04 -0.09" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="l_forearm"/>
  <joint name="L_FOREARM_UNDER" type="fixed">
    <parent link="L_ELBOW_Y_LINK"/>
    <child link="l_forearm"/>
    <origin xyz="-0.04 0 -0.09" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="r_glass"/>
  <joint name="R_GLASS" type="fixed">
    <parent link="R_WRIST_Y_LINK"/>
    <child link="r_glass"/>
    <origin xyz="0 0.075 -0.1" rpy="0 1.5707963267948966 0"/>
  </joint>
</robot>
