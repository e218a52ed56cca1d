<?xml version="1.0"?>
<!-- NASA Valkyrie, the 'simple' model of the Humanoid_2018 release (28
     revolute joints; wrists and fingers fixed). Written for PAB by
     scripts/make_humanoid_urdfs.py from the tables of
     shared/reference/robot-models.md section 2 (joint origins, axes, limits,
     effort, velocity, damping; link masses, CoMs, inertias, foot boxes).
     Left out: meshes (no <visual>, no mesh <collision>), the head box and
     hokuyo cylinder collisions (only the feet's boxes are contact geometry),
     <controller_gains> and <transmission>. Placeholder frames listed only by
     mass (1e-07 / 1e-05 kg) carry the inertia of a solid 1 cm cube of that
     mass. Units: m, rad, kg, kg m^2, N m, rad/s. -->
<robot name="valkyrie">
  <link name="pelvis">
    <inertial><origin xyz="-0.00532 -0.003512 -0.0036"/><mass value="8.22"/>
      <inertia ixx="0.11866378" ixy="-0.000143482" ixz="0.003271293" iyy="0.097963425" iyz="0.002159545" izz="0.083854638"/></inertial>
  </link>
  <link name="leftHipYawLink">
    <inertial><origin xyz="0.02176 -0.00131 0.03867"/><mass value="2.39"/>
      <inertia ixx="0.017260978" ixy="0.0" ixz="0.0" iyy="0.014866198" iyz="0.0" izz="0.011238178"/></inertial>
  </link>
  <joint name="leftHipYaw" type="revolute">
    <parent link="pelvis"/><child link="leftHipYawLink"/><origin xyz="0.0 0.1016 -0.1853" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.4141" upper="1.1" effort="190" velocity="5.89"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftHipRollLink">
    <inertial><origin xyz="0.012959 0.00755 -0.015950"/><mass value="3.665"/>
      <inertia ixx="0.005978962" ixy="-0.000234823" ixz="0.000553962" iyy="0.009372646" iyz="0.000778956" izz="0.008193117"/></inertial>
  </link>
  <joint name="leftHipRoll" type="revolute">
    <parent link="leftHipYawLink"/><child link="leftHipRollLink"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.467" upper="0.5515" effort="350" velocity="7"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftHipPitchLink">
    <inertial><origin xyz="0.016691 0.091397 -0.207875"/><mass value="10.2"/>
      <inertia ixx="0.24083413" ixy="3.5915e-05" ixz="0.003699383" iyy="0.25689705" iyz="-0.001333005" izz="0.023276352"/></inertial>
  </link>
  <joint name="leftHipPitch" type="revolute">
    <parent link="leftHipRollLink"/><child link="leftHipPitchLink"/><origin xyz="0.0 0.0 -0.0609" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.42" upper="1.619" effort="350" velocity="6.11"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftKneePitchLink">
    <inertial><origin xyz="-0.022183 0.001703 -0.189418"/><mass value="6.2"/>
      <inertia ixx="0.086935683" ixy="9.929e-05" ixz="0.000573207" iyy="0.091584066" iyz="0.000313745" izz="0.014017272"/></inertial>
  </link>
  <joint name="leftKneePitch" type="revolute">
    <parent link="leftHipPitchLink"/><child link="leftKneePitchLink"/><origin xyz="0.000112225 0.0361046 -0.430959" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.083" upper="2.057" effort="350" velocity="6.11"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftAnklePitchLink">
    <inertial><origin xyz="0.0 0.0 0.0"/><mass value="0.03"/>
      <inertia ixx="4.377e-06" ixy="0.0" ixz="0.0" iyy="4.322e-06" iyz="0.0" izz="7.015e-06"/></inertial>
  </link>
  <joint name="leftAnklePitch" type="revolute">
    <parent link="leftKneePitchLink"/><child link="leftAnklePitchLink"/><origin xyz="-0.0102381 0.0 -0.40627" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8644" upper="0.875" effort="205" velocity="11"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftFoot">
    <inertial><origin xyz="0.037702 0.005161 -0.047634"/><mass value="2.27"/>
      <inertia ixx="0.00623936" ixy="0.000217174" ixz="0.001340587" iyy="0.017786991" iyz="-0.000187749" izz="0.020774433"/></inertial>
    <collision><origin xyz="0.066 0.0 -0.056" rpy="0.0 0.0 0.0"/><geometry><box size="0.27 0.16 0.064"/></geometry></collision>
  </link>
  <joint name="leftAnkleRoll" type="revolute">
    <parent link="leftAnklePitchLink"/><child link="leftFoot"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349" upper="0.348" effort="205" velocity="11"/>
    <dynamics damping="0.3" friction="0.0"/>
  </joint>
  <link name="leftCOP_Frame">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/>
      <inertia ixx="8.33333333333e-05" ixy="0.0" ixz="0.0" iyy="8.33333333333e-05" iyz="0.0" izz="0.000125"/></inertial>
  </link>
  <joint name="leftCOP_Offset" type="fixed">
    <parent link="leftFoot"/><child link="leftCOP_Frame"/><origin xyz="0.0189 0.0 -0.0783" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="pelvisMiddleImu_Frame">
    <inertial><origin xyz="0 0 0"/><mass value="1e-07"/>
      <inertia ixx="1.6666666666666666e-12" ixy="0" ixz="0" iyy="1.6666666666666666e-12" iyz="0" izz="1.6666666666666666e-12"/></inertial>
  </link>
  <joint name="pelvisMiddleImu_Offset" type="fixed">
    <parent link="pelvis"/><child link="pelvisMiddleImu_Frame"/><origin xyz="0.0 0.0 -0.10819638" rpy="3.14159 0.0 0.0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="pelvisRearImu_Frame">
    <inertial><origin xyz="0 0 0"/><mass value="1e-07"/>
      <inertia ixx="1.6666666666666666e-12" ixy="0" ixz="0" iyy="1.6666666666666666e-12" iyz="0" izz="1.6666666666666666e-12"/></inertial>
  </link>
  <joint name="pelvisRearImu_Offset" type="fixed">
    <parent link="pelvis"/><child link="pelvisRearImu_Frame"/><origin xyz="-0.075844901 0.0 -0.111056426" rpy="-3.14159 0.476467 -3.14159"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="rightHipYawLink">
    <inertial><origin xyz="0.02176 0.00131 0.03867"/><mass value="2.39"/>
      <inertia ixx="0.017260978" ixy="0.0" ixz="0.0" iyy="0.014866198" iyz="0.0" izz="0.011238178"/></inertial>
  </link>
  <joint name="rightHipYaw" type="revolute">
    <parent link="pelvis"/><child link="rightHipYawLink"/><origin xyz="0.0 -0.1016 -0.1853" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.1" upper="0.4141" effort="190" velocity="5.89"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="rightHipRollLink">
    <inertial><origin xyz="0.012959 -0.00755 -0.015950"/><mass value="3.665"/>
      <inertia ixx="0.005978962" ixy="0.000234823" ixz="0.000553962" iyy="0.009372646" iyz="-0.000778956" izz="0.008193117"/></inertial>
  </link>
  <joint name="rightHipRoll" type="revolute">
    <parent link="rightHipYawLink"/><child link="rightHipRollLink"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5515" upper="0.467" effort="350" velocity="7"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="rightHipPitchLink">
    <inertial><origin xyz="0.016691 -0.091397 -0.207875"/><mass value="10.2"/>
      <inertia ixx="0.24083413" ixy="-3.5915e-05" ixz="0.003699383" iyy="0.25689705" iyz="0.001333005" izz="0.023276352"/></inertial>
  </link>
  <joint name="rightHipPitch" type="revolute">
    <parent link="rightHipRollLink"/><child link="rightHipPitchLink"/><origin xyz="0.0 0.0 -0.0609" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.42" upper="1.619" effort="350" velocity="6.11"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="rightKneePitchLink">
    <inertial><origin xyz="-0.022183 0.001703 -0.189418"/><mass value="6.2"/>
      <inertia ixx="0.086935683" ixy="9.929e-05" ixz="0.000573207" iyy="0.091584066" iyz="0.000313745" izz="0.014017272"/></inertial>
  </link>
  <joint name="rightKneePitch" type="revolute">
    <parent link="rightHipPitchLink"/><child link="rightKneePitchLink"/><origin xyz="0.000112225 -0.0361046 -0.430959" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.083" upper="2.057" effort="350" velocity="6.11"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="rightAnklePitchLink">
    <inertial><origin xyz="0.0 0.0 0.0"/><mass value="0.03"/>
      <inertia ixx="4.377e-06" ixy="0.0" ixz="0.0" iyy="4.322e-06" iyz="0.0" izz="7.015e-06"/></inertial>
  </link>
  <joint name="rightAnklePitch" type="revolute">
    <parent link="rightKneePitchLink"/><child link="rightAnklePitchLink"/><origin xyz="-0.0102381 0.0 -0.40627" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8644" upper="0.875" effort="205" velocity="11"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="rightFoot">
    <inertial><origin xyz="0.037702 0.005161 -0.047634"/><mass value="2.27"/>
      <inertia ixx="0.00623936" ixy="0.000217174" ixz="0.001340587" iyy="0.017786991" iyz="-0.000187749" izz="0.020774433"/></inertial>
    <collision><origin xyz="0.066 0.0 -0.056" rpy="0.0 0.0 0.0"/><geometry><box size="0.27 0.16 0.064"/></geometry></collision>
  </link>
  <joint name="rightAnkleRoll" type="revolute">
    <parent link="rightAnklePitchLink"/><child link="rightFoot"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349" upper="0.348" effort="205" velocity="11"/>
    <dynamics damping="0.3" friction="0.0"/>
  </joint>
  <link name="rightCOP_Frame">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/>
      <inertia ixx="8.33333333333e-05" ixy="0.0" ixz="0.0" iyy="8.33333333333e-05" iyz="0.0" izz="0.000125"/></inertial>
  </link>
  <joint name="rightCOP_Offset" type="fixed">
    <parent link="rightFoot"/><child link="rightCOP_Frame"/><origin xyz="0.0189 0.0 -0.0783" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="torsoYawLink">
    <inertial><origin xyz="0.000000 0.000000 -0.010000"/><mass value="0.5"/>
      <inertia ixx="0.000608427" ixy="-1.172e-06" ixz="1.647e-06" iyy="0.000620328" iyz="-2.33e-07" izz="0.001078108"/></inertial>
  </link>
  <joint name="torsoYaw" type="revolute">
    <parent link="pelvis"/><child link="torsoYawLink"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.329" upper="1.181" effort="190" velocity="5.89"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="torsoPitchLink">
    <inertial><origin xyz="0.000000 0.000000 0.005000"/><mass value="0.1"/>
      <inertia ixx="3.032e-05" ixy="0.0" ixz="-1.145e-06" iyy="2.1274e-05" iyz="0.0" izz="2.8285e-05"/></inertial>
  </link>
  <joint name="torsoPitch" type="revolute">
    <parent link="torsoYawLink"/><child link="torsoPitchLink"/><origin xyz="0.04191 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.13" upper="0.666" effort="150" velocity="9"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="torso">
    <inertial><origin xyz="-0.095548 -0.003337 0.243098"/><mass value="39.47"/>
      <inertia ixx="0.87326933" ixy="9.9563e-05" ixz="0.061345211" iyy="1.0108485" iyz="0.00181849" izz="0.77839801"/></inertial>
  </link>
  <joint name="torsoRoll" type="revolute">
    <parent link="torsoPitchLink"/><child link="torso"/><origin xyz="0.0 0.0 0.0203" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.23" upper="0.255" effort="150" velocity="9"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftHazardCamera_Frame">
    <inertial><origin xyz="0 0 0"/><mass value="1e-07"/>
      <inertia ixx="1.6666666666666666e-12" ixy="0" ixz="0" iyy="1.6666666666666666e-12" iyz="0" izz="1.6666666666666666e-12"/></inertial>
  </link>
  <joint name="leftHazardCamera_Offset" type="fixed">
    <parent link="torso"/><child link="leftHazardCamera_Frame"/><origin xyz="0.0345 0.0406 0.1135" rpy="1.57 0.0 1.57"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="leftShoulderPitchLink">
    <inertial><origin xyz="-0.012 0.251 0.000000"/><mass value="2.65"/>
      <inertia ixx="0.013718167" ixy="0.0" ixz="0.0" iyy="0.010502833" iyz="0.0" izz="0.014806433"/></inertial>
  </link>
  <joint name="leftShoulderPitch" type="revolute">
    <parent link="torso"/><child link="leftShoulderPitchLink"/><origin xyz="-0.0316 0.0 0.2984" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.85" upper="2.0" effort="190" velocity="5.89"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftShoulderRollLink">
    <inertial><origin xyz="-0.008513 0.02068 -0.001088"/><mass value="3.97"/>
      <inertia ixx="0.014598842" ixy="-0.00066764" ixz="-3.629e-05" iyy="0.006452136" iyz="-8.283e-05" izz="0.016848319"/></inertial>
  </link>
  <joint name="leftShoulderRoll" type="revolute">
    <parent link="leftShoulderPitchLink"/><child link="leftShoulderRollLink"/><origin xyz="0.0 0.2499 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.519" upper="1.266" effort="190" velocity="5.89"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftShoulderYawLink">
    <inertial><origin xyz="-0.004304 0.209832 0.007295"/><mass value="3.085"/>
      <inertia ixx="0.039355177" ixy="-0.007827077" ixz="-0.000753947" iyy="0.004905765" iyz="0.002723873" izz="0.041879481"/></inertial>
  </link>
  <joint name="leftShoulderYaw" type="revolute">
    <parent link="leftShoulderRollLink"/><child link="leftShoulderYawLink"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="2.18" effort="65" velocity="11.5"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftElbowPitchLink">
    <inertial><origin xyz="-0.020344 0.014722 0.0223"/><mass value="1.83"/>
      <inertia ixx="0.003314516" ixy="0.000535099" ixz="0.000728077" iyy="0.003505669" iyz="-0.000423865" izz="0.003011283"/></inertial>
  </link>
  <joint name="leftElbowPitch" type="revolute">
    <parent link="leftShoulderYawLink"/><child link="leftElbowPitchLink"/><origin xyz="0.0254 0.33 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.174" upper="0.12" effort="65" velocity="11.5"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftForearmLink">
    <inertial><origin xyz="0.015000 0.13 0.019564"/><mass value="2.476"/>
      <inertia ixx="0.01175543" ixy="0.001300853" ixz="-0.000727141" iyy="0.005071567" iyz="0.001695416" izz="0.011365657"/></inertial>
  </link>
  <joint name="leftForearmYaw" type="revolute">
    <parent link="leftElbowPitchLink"/><child link="leftForearmLink"/><origin xyz="-0.0254 0 0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.019" upper="3.14" effort="26" velocity="5"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftWristRollLink">
    <inertial><origin xyz="0 0.0 0"/><mass value="0.14"/>
      <inertia ixx="3.0251e-05" ixy="1.25e-07" ixz="3.6e-08" iyy="3.772e-05" iyz="0.0" izz="9.395e-06"/></inertial>
  </link>
  <joint name="leftWristRoll" type="fixed">
    <parent link="leftForearmLink"/><child link="leftWristRollLink"/><origin xyz="0.0 0.2871 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.62" upper="0.625" effort="14" velocity="1"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftPalm">
    <inertial><origin xyz="0.002954 0.052034 -0.000236"/><mass value="0.712"/>
      <inertia ixx="0.000943493" ixy="3.4393e-05" ixz="3.8828e-05" iyy="0.000711024" iyz="-2.3429e-05" izz="0.000610199"/></inertial>
  </link>
  <joint name="leftWristPitch" type="fixed">
    <parent link="leftWristRollLink"/><child link="leftPalm"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.36" upper="0.49" effort="14" velocity="1"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="leftIndexFingerPitch1Link">
    <inertial><origin xyz="0 0.02 0"/><mass value="0.02"/>
      <inertia ixx="4.232e-06" ixy="6e-08" ixz="8e-09" iyy="1.215e-06" iyz="-7e-09" izz="3.892e-06"/></inertial>
  </link>
  <joint name="leftIndexFingerPitch1" type="fixed">
    <parent link="leftPalm"/><child link="leftIndexFingerPitch1Link"/><origin xyz="0.0022 0.0976 0.0235" rpy="0.1745 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="-0.0" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftIndexFingerPitch2Link">
    <inertial><origin xyz="0 0.013 0"/><mass value="0.018"/>
      <inertia ixx="1.562e-06" ixy="1.7e-08" ixz="1.3e-08" iyy="7.22e-07" iyz="3.1e-08" izz="1.255e-06"/></inertial>
  </link>
  <joint name="leftIndexFingerPitch2" type="fixed">
    <parent link="leftIndexFingerPitch1Link"/><child link="leftIndexFingerPitch2Link"/><origin xyz="0.0 0.0381 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.658" upper="-0.0" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftIndexFingerPitch3Link">
    <inertial><origin xyz="0 0.01 0"/><mass value="0.01"/>
      <inertia ixx="6.02e-07" ixy="2.4e-08" ixz="-0.0" iyy="2.09e-07" iyz="1.7e-08" izz="5.02e-07"/></inertial>
  </link>
  <joint name="leftIndexFingerPitch3" type="fixed">
    <parent link="leftIndexFingerPitch2Link"/><child link="leftIndexFingerPitch3Link"/><origin xyz="0.0 0.0229 0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.92" upper="-0.0" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftMiddleFingerPitch1Link">
    <inertial><origin xyz="0 0.02 0"/><mass value="0.02"/>
      <inertia ixx="5.148e-06" ixy="4.2e-08" ixz="1.1e-08" iyy="1.322e-06" iyz="-4e-09" izz="4.592e-06"/></inertial>
  </link>
  <joint name="leftMiddleFingerPitch1" type="fixed">
    <parent link="leftPalm"/><child link="leftMiddleFingerPitch1Link"/><origin xyz="0.0022 0.097 -0.0119" rpy="-0.1222 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.658" upper="-0.0" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftMiddleFingerPitch2Link">
    <inertial><origin xyz="0 0.013 0"/><mass value="0.011"/>
      <inertia ixx="1.97e-06" ixy="-3.4e-08" ixz="1.1e-08" iyy="5.54e-07" iyz="-7.8e-08" izz="2.272e-06"/></inertial>
  </link>
  <joint name="leftMiddleFingerPitch2" type="fixed">
    <parent link="leftMiddleFingerPitch1Link"/><child link="leftMiddleFingerPitch2Link"/><origin xyz="0.0 0.0381 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.92" upper="-0.0" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftMiddleFingerPitch3Link">
    <inertial><origin xyz="0 0.01 0"/><mass value="0.006"/>
      <inertia ixx="3.96e-07" ixy="9e-09" ixz="1e-09" iyy="1.6e-07" iyz="1.6e-08" izz="3.03e-07"/></inertial>
  </link>
  <joint name="leftMiddleFingerPitch3" type="fixed">
    <parent link="leftMiddleFingerPitch2Link"/><child link="leftMiddleFingerPitch3Link"/><origin xyz="0.0 0.0229 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="-0.0" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftPinkyPitch1Link">
    <inertial><origin xyz="0 0.02 0"/><mass value="0.02"/>
      <inertia ixx="5.148e-06" ixy="4.2e-08" ixz="1.1e-08" iyy="1.322e-06" iyz="-4e-09" izz="4.592e-06"/></inertial>
  </link>
  <joint name="leftPinkyPitch1" type="fixed">
    <parent link="leftPalm"/><child link="leftPinkyPitch1Link"/><origin xyz="0.0022 0.0838 -0.041" rpy="-0.1222 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="-0.0" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftPinkyPitch2Link">
    <inertial><origin xyz="0 0.013 0"/><mass value="0.011"/>
      <inertia ixx="1.97e-06" ixy="-3.4e-08" ixz="1.1e-08" iyy="5.54e-07" iyz="-7.8e-08" izz="2.272e-06"/></inertial>
  </link>
  <joint name="leftPinkyPitch2" type="fixed">
    <parent link="leftPinkyPitch1Link"/><child link="leftPinkyPitch2Link"/><origin xyz="0.0 0.0381 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.658" upper="-0.0" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftPinkyPitch3Link">
    <inertial><origin xyz="0 0.01 0"/><mass value="0.006"/>
      <inertia ixx="3.96e-07" ixy="9e-09" ixz="1e-09" iyy="1.6e-07" iyz="1.6e-08" izz="3.03e-07"/></inertial>
  </link>
  <joint name="leftPinkyPitch3" type="fixed">
    <parent link="leftPinkyPitch2Link"/><child link="leftPinkyPitch3Link"/><origin xyz="0.0 0.0229 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.92" upper="-0.0" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftThumbRollLink">
    <inertial><origin xyz="0 0.0 0.01"/><mass value="0.017"/>
      <inertia ixx="2.7778767e-06" ixy="5.6718533e-09" ixz="9.5523207e-08" iyy="3.5462642e-06" iyz="-3.663718e-08" izz="1.3553297e-06"/></inertial>
  </link>
  <joint name="leftThumbRoll" type="fixed">
    <parent link="leftPalm"/><child link="leftThumbRollLink"/><origin xyz="0.0049 0.0351 0.0228" rpy="-0.3491 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.356" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftThumbPitch1Link">
    <inertial><origin xyz="0.0 0.005 0.02"/><mass value="0.02"/>
      <inertia ixx="4.239e-06" ixy="0.0" ixz="0.0" iyy="4.582e-06" iyz="-0.0" izz="1.47e-06"/></inertial>
  </link>
  <joint name="leftThumbPitch1" type="fixed">
    <parent link="leftThumbRollLink"/><child link="leftThumbPitch1Link"/><origin xyz="0.0 0.0 0.0229" rpy="0.3491 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.658" upper="-0.0" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftThumbPitch2Link">
    <inertial><origin xyz="0 0.004 0.017"/><mass value="0.013"/>
      <inertia ixx="1.266e-06" ixy="0.0" ixz="0.0" iyy="1.503e-06" iyz="0.0" izz="6.99e-07"/></inertial>
  </link>
  <joint name="leftThumbPitch2" type="fixed">
    <parent link="leftThumbPitch1Link"/><child link="leftThumbPitch2Link"/><origin xyz="0.0 0.0066 0.0375" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.92" upper="-0.0" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftThumbPitch3Link">
    <inertial><origin xyz="0 0.004 0.01"/><mass value="0.006"/>
      <inertia ixx="3.22e-07" ixy="0.0" ixz="0.0" iyy="4.06e-07" iyz="0.0" izz="2.1e-07"/></inertial>
  </link>
  <joint name="leftThumbPitch3" type="fixed">
    <parent link="leftThumbPitch2Link"/><child link="leftThumbPitch3Link"/><origin xyz="0.0 0.0049 0.0275" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.57" upper="-0.0" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="leftTorsoImu_Frame">
    <inertial><origin xyz="0 0 0"/><mass value="1e-07"/>
      <inertia ixx="1.6666666666666666e-12" ixy="0" ixz="0" iyy="1.6666666666666666e-12" iyz="0" izz="1.6666666666666666e-12"/></inertial>
  </link>
  <joint name="leftTorsoImu_Offset" type="fixed">
    <parent link="torso"/><child link="leftTorsoImu_Frame"/><origin xyz="-0.0627634 0.134239 0.3630676" rpy="-1.5707 0.0 0.0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="lowerNeckPitchLink">
    <inertial><origin xyz="-0.020000 0.000000 0.040000"/><mass value="1.05"/>
      <inertia ixx="0.001470716" ixy="-0.000126021" ixz="0.000632521" iyy="0.001851919" iyz="0.000243012" izz="0.000832117"/></inertial>
  </link>
  <joint name="lowerNeckPitch" type="revolute">
    <parent link="torso"/><child link="lowerNeckPitchLink"/><origin xyz="0.0203518 0.0 0.33845" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.162" effort="26" velocity="5"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="neckYawLink">
    <inertial><origin xyz="-0.030000 -0.010000 0.150000"/><mass value="1.4"/>
      <inertia ixx="0.001997698" ixy="-0.000180062" ixz="0.000723677" iyy="0.002919928" iyz="0.000246467" izz="0.002119751"/></inertial>
  </link>
  <joint name="neckYaw" type="revolute">
    <parent link="lowerNeckPitchLink"/><child link="neckYawLink"/><origin xyz="-0.051924 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.04719755" upper="1.04719755" effort="26" velocity="5"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="upperNeckPitchLink">
    <inertial><origin xyz="0.100912 0.005783 0.034787"/><mass value="3.89"/>
      <inertia ixx="0.039847525" ixy="-0.000470418" ixz="-0.002829842" iyy="0.041418564" iyz="-0.000782564" izz="0.036841236"/></inertial>
  </link>
  <joint name="upperNeckPitch" type="revolute">
    <parent link="neckYawLink"/><child link="upperNeckPitchLink"/><origin xyz="-0.06 0 0.195997" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.872" upper="0.0" effort="26" velocity="5"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="head">
    <inertial><origin xyz="-0.075493 3.3383E-05 0.02774"/><mass value="1.41984"/>
      <inertia ixx="0.0039688" ixy="-1.5797E-06" ixz="-0.00089293" iyy="0.0041178" iyz="-6.8415E-07" izz="0.0035243"/></inertial>
  </link>
  <joint name="multisense_head_root_joint" type="fixed">
    <parent link="upperNeckPitchLink"/><child link="head"/><origin xyz="0.183585961 0.0 0.075353826" rpy="-3.14159 0.130899694 0.0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="center_bottom_led_frame">
    <inertial><origin xyz="0 0 0"/><mass value="1e-05"/>
      <inertia ixx="1.6666666666666669e-10" ixy="0" ixz="0" iyy="1.6666666666666669e-10" iyz="0" izz="1.6666666666666669e-10"/></inertial>
  </link>
  <joint name="center_bottom_led_frame_joint" type="fixed">
    <parent link="head"/><child link="center_bottom_led_frame"/><origin xyz="0.01125 0.0 -0.0155"/>
  </joint>
  <link name="center_top_led_frame">
    <inertial><origin xyz="0 0 0"/><mass value="1e-05"/>
      <inertia ixx="1.6666666666666669e-10" ixy="0" ixz="0" iyy="1.6666666666666669e-10" iyz="0" izz="1.6666666666666669e-10"/></inertial>
  </link>
  <joint name="center_top_led_frame_joint" type="fixed">
    <parent link="head"/><child link="center_top_led_frame"/><origin xyz="0.01125 0.0 0.0105"/>
  </joint>
  <link name="head_imu_link">
    <inertial><origin xyz="0 0 0"/><mass value="1e-05"/>
      <inertia ixx="1.6666666666666669e-10" ixy="0" ixz="0" iyy="1.6666666666666669e-10" iyz="0" izz="1.6666666666666669e-10"/></inertial>
  </link>
  <joint name="head_imu_joint" type="fixed">
    <parent link="head"/><child link="head_imu_link"/><origin xyz="-0.0475 0.035 0.0" rpy="0 0 0"/>
  </joint>
  <link name="hokuyo_link">
    <inertial><origin xyz="0.032428 0.0004084 -0.0041835"/><mass value="0.057654"/>
      <inertia ixx="3.7174E-05" ixy="4.9927E-08" ixz="1.1015E-05" iyy="4.2412E-05" iyz="-9.8165E-09" izz="4.167E-05"/></inertial>
  </link>
  <joint name="hokuyo_joint" type="fixed">
    <parent link="head"/><child link="hokuyo_link"/><origin xyz="-0.0446 0 0.0880" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <link name="head_hokuyo_frame">
    <inertial><origin xyz="0 0 0"/><mass value="1e-05"/>
      <inertia ixx="1.6666666666666669e-10" ixy="0" ixz="0" iyy="1.6666666666666669e-10" iyz="0" izz="1.6666666666666669e-10"/></inertial>
  </link>
  <joint name="head_hokuyo_joint" type="fixed">
    <parent link="hokuyo_link"/><child link="head_hokuyo_frame"/><origin xyz="0.03 0 0.015" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="left_camera_frame">
    <inertial><origin xyz="0 0 0"/><mass value="1e-05"/>
      <inertia ixx="1.6666666666666669e-10" ixy="0" ixz="0" iyy="1.6666666666666669e-10" iyz="0" izz="1.6666666666666669e-10"/></inertial>
  </link>
  <joint name="left_camera_frame_joint" type="fixed">
    <parent link="head"/><child link="left_camera_frame"/><origin xyz="0.0 0.035 -0.002"/>
  </joint>
  <link name="left_led_frame">
    <inertial><origin xyz="0 0 0"/><mass value="1e-05"/>
      <inertia ixx="1.6666666666666669e-10" ixy="0" ixz="0" iyy="1.6666666666666669e-10" iyz="0" izz="1.6666666666666669e-10"/></inertial>
  </link>
  <joint name="left_led_frame_joint" type="fixed">
    <parent link="head"/><child link="left_led_frame"/><origin xyz="-0.01443 0.07452 0.050346" rpy="0 -0.15 0.53"/>
  </joint>
  <link name="right_camera_frame">
    <inertial><origin xyz="0 0 0"/><mass value="1e-05"/>
      <inertia ixx="1.6666666666666669e-10" ixy="0" ixz="0" iyy="1.6666666666666669e-10" iyz="0" izz="1.6666666666666669e-10"/></inertial>
  </link>
  <joint name="right_camera_frame_joint" type="fixed">
    <parent link="head"/><child link="right_camera_frame"/><origin xyz="0.0 -0.035 -0.002"/>
  </joint>
  <link name="right_led_frame">
    <inertial><origin xyz="0 0 0"/><mass value="1e-05"/>
      <inertia ixx="1.6666666666666669e-10" ixy="0" ixz="0" iyy="1.6666666666666669e-10" iyz="0" izz="1.6666666666666669e-10"/></inertial>
  </link>
  <joint name="right_led_frame_joint" type="fixed">
    <parent link="head"/><child link="right_led_frame"/><origin xyz="-0.01443 -0.07452 0.050346" rpy="0 -0.15 -0.53"/>
  </joint>
  <link name="rightHazardCamera_Frame">
    <inertial><origin xyz="0 0 0"/><mass value="1e-07"/>
      <inertia ixx="1.6666666666666666e-12" ixy="0" ixz="0" iyy="1.6666666666666666e-12" iyz="0" izz="1.6666666666666666e-12"/></inertial>
  </link>
  <joint name="rightHazardCamera_Offset" type="fixed">
    <parent link="torso"/><child link="rightHazardCamera_Frame"/><origin xyz="0.0345 -0.0406 0.1135" rpy="1.57 0.0 1.57"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="rightShoulderPitchLink">
    <inertial><origin xyz="0.012 -0.251 0.000000"/><mass value="2.65"/>
      <inertia ixx="0.013718167" ixy="0.0" ixz="0.0" iyy="0.010502833" iyz="0.0" izz="0.014806433"/></inertial>
  </link>
  <joint name="rightShoulderPitch" type="revolute">
    <parent link="torso"/><child link="rightShoulderPitchLink"/><origin xyz="-0.0316 0.0 0.2984" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.85" upper="2.0" effort="190" velocity="5.89"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="rightShoulderRollLink">
    <inertial><origin xyz="0.008513 -0.02068 -0.001088"/><mass value="3.97"/>
      <inertia ixx="0.014598842" ixy="-0.00066764" ixz="3.629e-05" iyy="0.006452136" iyz="8.283e-05" izz="0.016848319"/></inertial>
  </link>
  <joint name="rightShoulderRoll" type="revolute">
    <parent link="rightShoulderPitchLink"/><child link="rightShoulderRollLink"/><origin xyz="0.0 -0.2499 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.266" upper="1.519" effort="190" velocity="5.89"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="rightShoulderYawLink">
    <inertial><origin xyz="-0.004304 -0.209832 -0.007295"/><mass value="3.085"/>
      <inertia ixx="0.039355177" ixy="0.007827077" ixz="0.000753947" iyy="0.004905765" iyz="-0.002723873" izz="0.041879481"/></inertial>
  </link>
  <joint name="rightShoulderYaw" type="revolute">
    <parent link="rightShoulderRollLink"/><child link="rightShoulderYawLink"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="2.18" effort="65" velocity="11.5"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="rightElbowPitchLink">
    <inertial><origin xyz="-0.020344 -0.014722 -0.0223"/><mass value="1.83"/>
      <inertia ixx="0.003314516" ixy="-0.000535099" ixz="-0.000728077" iyy="0.003505669" iyz="-0.000423865" izz="0.003011283"/></inertial>
  </link>
  <joint name="rightElbowPitch" type="revolute">
    <parent link="rightShoulderYawLink"/><child link="rightElbowPitchLink"/><origin xyz="0.0254 -0.33 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.12" upper="2.174" effort="65" velocity="11.5"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="rightForearmLink">
    <inertial><origin xyz="0.015000 -0.13 0.019564"/><mass value="2.476"/>
      <inertia ixx="0.01175543" ixy="-0.001300853" ixz="-0.000727141" iyy="0.005071567" iyz="-0.001695416" izz="0.011365657"/></inertial>
  </link>
  <joint name="rightForearmYaw" type="revolute">
    <parent link="rightElbowPitchLink"/><child link="rightForearmLink"/><origin xyz="-0.0254 0 0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.019" upper="3.14" effort="26" velocity="5"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="rightWristRollLink">
    <inertial><origin xyz="0 -0.0 0"/><mass value="0.14"/>
      <inertia ixx="3.0251e-05" ixy="-1.25e-07" ixz="-3.6e-08" iyy="3.772e-05" iyz="0.0" izz="9.395e-06"/></inertial>
  </link>
  <joint name="rightWristRoll" type="fixed">
    <parent link="rightForearmLink"/><child link="rightWristRollLink"/><origin xyz="0.0 -0.2871 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.625" upper="0.62" effort="14" velocity="1"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="rightPalm">
    <inertial><origin xyz="0.002954 -0.052034 -0.000236"/><mass value="0.712"/>
      <inertia ixx="0.000943493" ixy="3.4393e-05" ixz="-3.8828e-05" iyy="0.000711024" iyz="2.3429e-05" izz="0.000610199"/></inertial>
  </link>
  <joint name="rightWristPitch" type="fixed">
    <parent link="rightWristRollLink"/><child link="rightPalm"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.49" upper="0.36" effort="14" velocity="1"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <link name="rightIndexFingerPitch1Link">
    <inertial><origin xyz="0 -0.02 0"/><mass value="0.02"/>
      <inertia ixx="4.232e-06" ixy="-6e-08" ixz="-8e-09" iyy="1.215e-06" iyz="-7e-09" izz="3.892e-06"/></inertial>
  </link>
  <joint name="rightIndexFingerPitch1" type="fixed">
    <parent link="rightPalm"/><child link="rightIndexFingerPitch1Link"/><origin xyz="0.0022 -0.0976 0.0235" rpy="-0.1745 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.57" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="rightIndexFingerPitch2Link">
    <inertial><origin xyz="0 -0.013 0"/><mass value="0.018"/>
      <inertia ixx="1.562e-06" ixy="-1.7e-08" ixz="-1.3e-08" iyy="7.22e-07" iyz="3.1e-08" izz="1.255e-06"/></inertial>
  </link>
  <joint name="rightIndexFingerPitch2" type="fixed">
    <parent link="rightIndexFingerPitch1Link"/><child link="rightIndexFingerPitch2Link"/><origin xyz="0.0 -0.0381 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.658" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="rightIndexFingerPitch3Link">
    <inertial><origin xyz="0 -0.01 0"/><mass value="0.01"/>
      <inertia ixx="6.02e-07" ixy="-2.4e-08" ixz="0.0" iyy="2.09e-07" iyz="1.7e-08" izz="5.02e-07"/></inertial>
  </link>
  <joint name="rightIndexFingerPitch3" type="fixed">
    <parent link="rightIndexFingerPitch2Link"/><child link="rightIndexFingerPitch3Link"/><origin xyz="0.0 -0.0229 0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.92" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="rightMiddleFingerPitch1Link">
    <inertial><origin xyz="0 -0.02 0"/><mass value="0.02"/>
      <inertia ixx="5.148e-06" ixy="-4.2e-08" ixz="-1.1e-08" iyy="1.322e-06" iyz="-4e-09" izz="4.592e-06"/></inertial>
  </link>
  <joint name="rightMiddleFingerPitch1" type="fixed">
    <parent link="rightPalm"/><child link="rightMiddleFingerPitch1Link"/><origin xyz="0.0022 -0.097 -0.0119" rpy="0.1222 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.658" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="rightMiddleFingerPitch2Link">
    <inertial><origin xyz="0 -0.013 0"/><mass value="0.011"/>
      <inertia ixx="1.97e-06" ixy="3.4e-08" ixz="-1.1e-08" iyy="5.54e-07" iyz="-7.8e-08" izz="2.272e-06"/></inertial>
  </link>
  <joint name="rightMiddleFingerPitch2" type="fixed">
    <parent link="rightMiddleFingerPitch1Link"/><child link="rightMiddleFingerPitch2Link"/><origin xyz="0.0 -0.0381 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.92" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="rightMiddleFingerPitch3Link">
    <inertial><origin xyz="0 -0.01 0"/><mass value="0.006"/>
      <inertia ixx="3.96e-07" ixy="-9e-09" ixz="-1e-09" iyy="1.6e-07" iyz="1.6e-08" izz="3.03e-07"/></inertial>
  </link>
  <joint name="rightMiddleFingerPitch3" type="fixed">
    <parent link="rightMiddleFingerPitch2Link"/><child link="rightMiddleFingerPitch3Link"/><origin xyz="0.0 -0.0229 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.57" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="rightPinkyPitch1Link">
    <inertial><origin xyz="0 -0.02 0"/><mass value="0.02"/>
      <inertia ixx="5.148e-06" ixy="-4.2e-08" ixz="-1.1e-08" iyy="1.322e-06" iyz="-4e-09" izz="4.592e-06"/></inertial>
  </link>
  <joint name="rightPinkyPitch1" type="fixed">
    <parent link="rightPalm"/><child link="rightPinkyPitch1Link"/><origin xyz="0.0022 -0.0838 -0.041" rpy="0.1222 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.57" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="rightPinkyPitch2Link">
    <inertial><origin xyz="0 -0.013 0"/><mass value="0.011"/>
      <inertia ixx="1.97e-06" ixy="3.4e-08" ixz="-1.1e-08" iyy="5.54e-07" iyz="-7.8e-08" izz="2.272e-06"/></inertial>
  </link>
  <joint name="rightPinkyPitch2" type="fixed">
    <parent link="rightPinkyPitch1Link"/><child link="rightPinkyPitch2Link"/><origin xyz="0.0 -0.0381 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.658" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="rightPinkyPitch3Link">
    <inertial><origin xyz="0 -0.01 0"/><mass value="0.006"/>
      <inertia ixx="3.96e-07" ixy="-9e-09" ixz="-1e-09" iyy="1.6e-07" iyz="1.6e-08" izz="3.03e-07"/></inertial>
  </link>
  <joint name="rightPinkyPitch3" type="fixed">
    <parent link="rightPinkyPitch2Link"/><child link="rightPinkyPitch3Link"/><origin xyz="0.0 -0.0229 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.92" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="rightThumbRollLink">
    <inertial><origin xyz="0 -0.0 0.01"/><mass value="0.017"/>
      <inertia ixx="2.7778767e-06" ixy="5.6718533e-09" ixz="-9.5523207e-08" iyy="3.5462642e-06" iyz="3.663718e-08" izz="1.3553297e-06"/></inertial>
  </link>
  <joint name="rightThumbRoll" type="fixed">
    <parent link="rightPalm"/><child link="rightThumbRollLink"/><origin xyz="0.0049 -0.0351 0.0228" rpy="0.3491 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.356" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="rightThumbPitch1Link">
    <inertial><origin xyz="0.0 -0.005 0.02"/><mass value="0.02"/>
      <inertia ixx="4.239e-06" ixy="0.0" ixz="-0.0" iyy="4.582e-06" iyz="0.0" izz="1.47e-06"/></inertial>
  </link>
  <joint name="rightThumbPitch1" type="fixed">
    <parent link="rightThumbRollLink"/><child link="rightThumbPitch1Link"/><origin xyz="0.0 0.0 0.0229" rpy="-0.3491 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="1.658" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="rightThumbPitch2Link">
    <inertial><origin xyz="0 -0.004 0.017"/><mass value="0.013"/>
      <inertia ixx="1.266e-06" ixy="0.0" ixz="-0.0" iyy="1.503e-06" iyz="-0.0" izz="6.99e-07"/></inertial>
  </link>
  <joint name="rightThumbPitch2" type="fixed">
    <parent link="rightThumbPitch1Link"/><child link="rightThumbPitch2Link"/><origin xyz="0.0 -0.0066 0.0375" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="1.92" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
  <link name="rightThumbPitch3Link">
    <inertial><origin xyz="0 -0.004 0.01"/><mass value="0.006"/>
      <inertia ixx="3.22e-07" ixy="0.0" ixz="0.0" iyy="4.06e-07" iyz="0.0" izz="2.1e-07"/></inertial>
  </link>
  <joint name="rightThumbPitch3" type="fixed">
    <parent link="rightThumbPitch2Link"/><child link="rightThumbPitch3Link"/><origin xyz="0.0 -0.0049 0.0275" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="1.57" effort="10" velocity="1"/>
    <dynamics damping="1.0" friction="0.0"/>
  </joint>
</robot>
