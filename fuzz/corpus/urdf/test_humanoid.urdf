<?xml version="1.0"?>
<!-- Test model for the kinematics suite: general axes, rpy placements, fixed chains,
     a continuous and a prismatic joint. Not a real robot. -->
<robot name="test_humanoid">
  <link name="base"/>
  <link name="pelvis">
    <inertial>
      <origin xyz="0.01 0.0 0.05" rpy="0.1 0.2 0.3"/>
      <mass value="8.0"/>
      <inertia ixx="0.08" ixy="0.001" ixz="0.0005" iyy="0.06" iyz="-0.0008" izz="0.07"/>
    </inertial>
  </link>
  <link name="imu">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="imu_tip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="waist_y">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="waist_p">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="torso">
    <inertial>
      <origin xyz="0.02 0 0.2" rpy="0 0 0"/>
      <mass value="12.0"/>
      <inertia ixx="0.3" ixy="0.001" ixz="0.0005" iyy="0.25" iyz="-0.0008" izz="0.1"/>
    </inertial>
  </link>
  <link name="r_shoulder">
    <inertial>
      <origin xyz="0 -0.05 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="r_forearm">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="r_hand">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="r_finger">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="r_palm"/>
  <link name="neck">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="head">
    <inertial>
      <origin xyz="0.02 0 0.1" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="camera">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="l_hip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="l_thigh">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="l_shank">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.05 0 -0.05" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.02" iyz="-0.0008" izz="0.015"/>
    </inertial>
  </link>
  <link name="l_sole"/>
  <joint name="base_fixed" type="fixed">
    <parent link="base"/>
    <child link="pelvis"/>
    <origin xyz="0.01 0 0.02" rpy="0 0 0.1"/>
  </joint>
  <joint name="imu_fixed" type="fixed">
    <parent link="pelvis"/>
    <child link="imu"/>
    <origin xyz="0.0 0.02 0.1" rpy="0.3 0 0"/>
  </joint>
  <joint name="imu_tip_fixed" type="fixed">
    <parent link="imu"/>
    <child link="imu_tip"/>
    <origin xyz="0.05 0 0" rpy="0 0.4 0"/>
  </joint>
  <joint name="waist_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="waist_y"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.2" effort="100" velocity="3"/>
  </joint>
  <joint name="waist_pitch" type="revolute">
    <parent link="waist_y"/>
    <child link="waist_p"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.2" effort="100" velocity="3"/>
  </joint>
  <joint name="waist_roll" type="revolute">
    <parent link="waist_p"/>
    <child link="torso"/>
    <origin xyz="0 0 0.05" rpy="0.05 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.2" effort="100" velocity="3"/>
  </joint>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="torso"/>
    <child link="r_shoulder"/>
    <origin xyz="0 -0.2 0.35" rpy="0.2 -0.1 0.3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.2" effort="100" velocity="3"/>
  </joint>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder"/>
    <child link="r_upper_arm"/>
    <origin xyz="0 -0.05 0" rpy="0 0 0"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower="-1.5" upper="1.2" effort="100" velocity="3"/>
  </joint>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/>
    <child link="r_forearm"/>
    <origin xyz="0 0 -0.3" rpy="0 0.5 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0.0" effort="100" velocity="3"/>
  </joint>
  <joint name="r_wrist" type="continuous">
    <parent link="r_forearm"/>
    <child link="r_hand"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="5"/>
  </joint>
  <joint name="r_finger_slide" type="prismatic">
    <parent link="r_hand"/>
    <child link="r_finger"/>
    <origin xyz="0.02 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 0.6 -0.8"/>
    <limit lower="0.0" upper="0.04" effort="100" velocity="3"/>
  </joint>
  <joint name="r_palm_fixed" type="fixed">
    <parent link="r_hand"/>
    <child link="r_palm"/>
    <origin xyz="0 0 -0.1" rpy="3.14159 0 0"/>
  </joint>
  <joint name="neck_yaw" type="revolute">
    <parent link="torso"/>
    <child link="neck"/>
    <origin xyz="0 0 0.45" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.2" effort="100" velocity="3"/>
  </joint>
  <joint name="neck_pitch" type="revolute">
    <parent link="neck"/>
    <child link="head"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.2" effort="100" velocity="3"/>
  </joint>
  <joint name="camera_fixed" type="fixed">
    <parent link="head"/>
    <child link="camera"/>
    <origin xyz="0.1 0 0.1" rpy="0 0.2 0"/>
  </joint>
  <joint name="l_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="l_hip"/>
    <origin xyz="0 0.1 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.2" effort="100" velocity="3"/>
  </joint>
  <joint name="l_hip_pitch" type="revolute">
    <parent link="l_hip"/>
    <child link="l_thigh"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0.8 -0.6"/>
    <limit lower="-1.5" upper="1.2" effort="100" velocity="3"/>
  </joint>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/>
    <child link="l_shank"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="100" velocity="3"/>
  </joint>
  <joint name="l_ankle" type="revolute">
    <parent link="l_shank"/>
    <child link="l_foot"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0.05"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.2" effort="100" velocity="3"/>
  </joint>
  <joint name="l_sole_fixed" type="fixed">
    <parent link="l_foot"/>
    <child link="l_sole"/>
    <origin xyz="0.03 0 -0.1" rpy="0 0 0"/>
  </joint>
</robot>
