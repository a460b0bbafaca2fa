<?xml version="1.0"?>
<!-- Test robot for the collision module: a base with two 2-link arms and a fixed tool. -->
<robot name="twoarm">
  <link name="base"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="r_upper"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="r_fore"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="r_tool"/>
  <link name="l_upper"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="l_fore"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="r_shoulder" type="revolute">
    <parent link="base"/><child link="r_upper"/><origin xyz="0 -0.2 0.3" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper"/><child link="r_fore"/><origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <joint name="r_tool_fixed" type="fixed">
    <parent link="r_fore"/><child link="r_tool"/><origin xyz="0 0 -0.25" rpy="0.3 0 0"/>
  </joint>
  <joint name="l_shoulder" type="revolute">
    <parent link="base"/><child link="l_upper"/><origin xyz="0 0.2 0.3" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper"/><child link="l_fore"/><origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
</robot>
