<?xml version="1.0"?>
<!-- Mercury, controller model. Written for PAB from the numbers in
     shared/reference/original-implementation-facts.md (joint origins, masses,
     CoMs, inertias, limits, LED and IMU positions) and robot-models.md (shank
     and foot inertia). The legs are exact mirrors in y: the calibration
     offsets of the authors' file are left out of the controller model.
     effort is the larger magnitude of the release's torque limits (knee: -200 N m);
     the asymmetric limits live in robot.yaml. velocity is not in the release:
     10 rad/s is a loose bound above what 2.7 steps/s needs (about 5 rad/s).
     Units: m, kg, kg m^2, rad, N m, rad/s. -->
<robot name="mercury">
  <link name="body">
    <inertial><origin xyz="0.00347 0 0.22524"/><mass value="8.0"/>
      <inertia ixx="0.3006167" ixy="0" ixz="0" iyy="0.23837" iyz="0" izz="0.09690467"/></inertial>
  </link>
  <!-- IMU (STIM-300 on the robot) -->
  <link name="imu"/>
  <joint name="imu_fixed" type="fixed"><parent link="body"/><child link="imu"/><origin xyz="-0.02 -0.07 0.22"/></joint>
  <!-- MoCap LEDs on the body -->
  <link name="body_led0"/>
  <joint name="body_led0_fixed" type="fixed"><parent link="body"/><child link="body_led0"/><origin xyz="0.077 0 0"/></joint>
  <link name="body_led1"/>
  <joint name="body_led1_fixed" type="fixed"><parent link="body"/><child link="body_led1"/><origin xyz="0.077 0.142 0.3"/></joint>
  <link name="body_led2"/>
  <joint name="body_led2_fixed" type="fixed"><parent link="body"/><child link="body_led2"/><origin xyz="0.077 -0.142 0.3"/></joint>
  <!-- right leg: abduction (x), hip (y), knee (y); point foot at the ankle -->
  <link name="r_abduction_link">
    <inertial><origin xyz="-0.03416 -0.00075 0.04293"/><mass value="2.1656"/>
      <inertia ixx="0.003735" ixy="0" ixz="0" iyy="0.01391" iyz="0" izz="0.01355"/></inertial>
  </link>
  <joint name="r_abduction" type="revolute"><parent link="body"/><child link="r_abduction_link"/>
    <origin xyz="0 -0.1397 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.27" upper="0.27" effort="150" velocity="10"/></joint>
  <link name="r_thigh">
    <inertial><origin xyz="-0.00396 1.8e-05 -0.175"/><mass value="3.2"/>
      <inertia ixx="0.038482" ixy="0" ixz="0" iyy="0.039835" iyz="0" izz="0.0042934"/></inertial>
  </link>
  <joint name="r_hip" type="revolute"><parent link="r_abduction_link"/><child link="r_thigh"/>
    <origin xyz="0 0 -0.03535"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="100" velocity="10"/></joint>
  <link name="r_shank">
    <inertial><origin xyz="0 0 -0.235"/><mass value="0.649"/>
      <inertia ixx="0.00338" ixy="0" ixz="0" iyy="0.00338" iyz="0" izz="0.000011"/></inertial>
  </link>
  <joint name="r_knee" type="revolute"><parent link="r_thigh"/><child link="r_shank"/>
    <origin xyz="0.0181 0.005 -0.4575"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="2.0" effort="200" velocity="10"/></joint>
  <!-- foot: the contact point; its sole box is the simulator's contact geometry -->
  <link name="r_foot">
    <inertial><mass value="0.123"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
    <collision><origin xyz="0 0 -0.018"/><geometry><box size="0.2 0.01 0.01"/></geometry></collision>
  </link>
  <joint name="r_ankle" type="fixed"><parent link="r_shank"/><child link="r_foot"/>
    <origin xyz="0 0 -0.47"/></joint>
  <link name="r_led0"/>
  <joint name="r_led0_fixed" type="fixed"><parent link="r_thigh"/><child link="r_led0"/><origin xyz="0.075 0 -0.093"/></joint>
  <link name="r_led1"/>
  <joint name="r_led1_fixed" type="fixed"><parent link="r_thigh"/><child link="r_led1"/><origin xyz="0.075 0 -0.42"/></joint>
  <link name="r_led2"/>
  <joint name="r_led2_fixed" type="fixed"><parent link="r_shank"/><child link="r_led2"/><origin xyz="0.035 0 -0.050"/></joint>
  <link name="r_led3"/>
  <joint name="r_led3_fixed" type="fixed"><parent link="r_shank"/><child link="r_led3"/><origin xyz="0 -0.025 -0.47"/></joint>
  <link name="r_led4"/>
  <joint name="r_led4_fixed" type="fixed"><parent link="r_shank"/><child link="r_led4"/><origin xyz="0 0.025 -0.47"/></joint>
  <!-- left leg: abduction (x), hip (y), knee (y); point foot at the ankle -->
  <link name="l_abduction_link">
    <inertial><origin xyz="-0.03416 0.00075 0.04293"/><mass value="2.1656"/>
      <inertia ixx="0.003735" ixy="0" ixz="0" iyy="0.01391" iyz="0" izz="0.01355"/></inertial>
  </link>
  <joint name="l_abduction" type="revolute"><parent link="body"/><child link="l_abduction_link"/>
    <origin xyz="0 0.1397 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.27" upper="0.27" effort="150" velocity="10"/></joint>
  <link name="l_thigh">
    <inertial><origin xyz="-0.00396 -1.8e-05 -0.175"/><mass value="3.2"/>
      <inertia ixx="0.038482" ixy="0" ixz="0" iyy="0.039835" iyz="0" izz="0.0042934"/></inertial>
  </link>
  <joint name="l_hip" type="revolute"><parent link="l_abduction_link"/><child link="l_thigh"/>
    <origin xyz="0 0 -0.03535"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="100" velocity="10"/></joint>
  <link name="l_shank">
    <inertial><origin xyz="0 0 -0.235"/><mass value="0.649"/>
      <inertia ixx="0.00338" ixy="0" ixz="0" iyy="0.00338" iyz="0" izz="0.000011"/></inertial>
  </link>
  <joint name="l_knee" type="revolute"><parent link="l_thigh"/><child link="l_shank"/>
    <origin xyz="0.0181 -0.005 -0.4575"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="2.0" effort="200" velocity="10"/></joint>
  <!-- foot: the contact point; its sole box is the simulator's contact geometry -->
  <link name="l_foot">
    <inertial><mass value="0.123"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
    <collision><origin xyz="0 0 -0.018"/><geometry><box size="0.2 0.01 0.01"/></geometry></collision>
  </link>
  <joint name="l_ankle" type="fixed"><parent link="l_shank"/><child link="l_foot"/>
    <origin xyz="0 0 -0.47"/></joint>
  <link name="l_led0"/>
  <joint name="l_led0_fixed" type="fixed"><parent link="l_thigh"/><child link="l_led0"/><origin xyz="0.075 0 -0.098"/></joint>
  <link name="l_led1"/>
  <joint name="l_led1_fixed" type="fixed"><parent link="l_thigh"/><child link="l_led1"/><origin xyz="0.075 0 -0.42"/></joint>
  <link name="l_led2"/>
  <joint name="l_led2_fixed" type="fixed"><parent link="l_shank"/><child link="l_led2"/><origin xyz="0.04 0 -0.045"/></joint>
  <link name="l_led3"/>
  <joint name="l_led3_fixed" type="fixed"><parent link="l_shank"/><child link="l_led3"/><origin xyz="0 0.017 -0.47"/></joint>
  <link name="l_led4"/>
  <joint name="l_led4_fixed" type="fixed"><parent link="l_shank"/><child link="l_led4"/><origin xyz="0 -0.033 -0.47"/></joint>
</robot>
