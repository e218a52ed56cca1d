<?xml version="1.0"?>
<!-- Boston Dynamics Atlas (DRC v3, no head), the model of the Humanoid_2018
     release (robot name there: drc_skeleton; 27 revolute joints). Written for
     PAB by scripts/make_humanoid_urdfs.py from the tables of
     shared/reference/robot-models.md section 3 (joint origins, axes, limits,
     effort, velocity, damping, safety controllers; link masses, CoMs,
     inertias). Meshes are not available: no <visual>, and no mesh
     <collision>. The release's feet are meshes too, so each foot gets a sole
     box chosen for PAB: 0.16 x 0.10 m (the controller's foot half-sizes 0.08
     and 0.05), centred under the ankle as the release simulator's foot box,
     its bottom 0.0975 below the ankle and 0.075 thick as the SDF soft-feet
     box (robot-models.md 3.3; pelvis 0.9435 above the sole at q = 0). The
     optical frames have no inertial, as in the release. Units: m, rad, kg,
     kg m^2, N m, rad/s. -->
<robot name="atlas">
  <link name="pelvis">
    <inertial><origin xyz="0.0111 0 0.0271"/><mass value="17.882"/>
      <inertia ixx="0.1244" ixy="0.0008" ixz="-0.0007" iyy="0.0958" iyz="-0.0005" izz="0.1167"/></inertial>
  </link>
  <link name="ltorso">
    <inertial><origin xyz="-0.0112984 -3.15366e-06 0.0746835"/><mass value="2.409"/>
      <inertia ixx="0.0039092" ixy="-5.04491e-08" ixz="-0.000342157" iyy="0.00341694" iyz="4.87119e-07" izz="0.00174492"/></inertial>
  </link>
  <joint name="back_bkz" type="revolute">
    <parent link="pelvis"/><child link="ltorso"/><origin xyz="-0.0125 0 0" rpy="0 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.663225" upper="0.663225" effort="124.016" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10.663225" soft_upper_limit="10.663225"/>
  </joint>
  <link name="mtorso">
    <inertial><origin xyz="-0.00816266 -0.0131245 0.0305974"/><mass value="0.69"/>
      <inertia ixx="0.000454181" ixy="-6.10764e-05" ixz="3.94009e-05" iyy="0.000483282" iyz="5.27463e-05" izz="0.000444215"/></inertial>
  </link>
  <joint name="back_bky" type="revolute">
    <parent link="ltorso"/><child link="mtorso"/><origin xyz="0 0 0.16197" rpy="0 -0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.610691" upper="0.438427" effort="206.843" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10.610691" soft_upper_limit="10.438427"/>
  </joint>
  <link name="utorso">
    <inertial><origin xyz="-0.0923 0 0.3"/><mass value="52.007"/>
      <inertia ixx="1.466" ixy="0.00362" ixz="0.336" iyy="1.51" iyz="0.001" izz="1.3"/></inertial>
  </link>
  <joint name="back_bkx" type="revolute">
    <parent link="mtorso"/><child link="utorso"/><origin xyz="0 0 0.05" rpy="0 -0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.698132" upper="0.698132" effort="200" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10.698132" soft_upper_limit="10.698132"/>
  </joint>
  <link name="l_clav">
    <inertial><origin xyz="0 0.048 0.084"/><mass value="3.45"/>
      <inertia ixx="0.011" ixy="0" ixz="0" iyy="0.009" iyz="-0.004" izz="0.004"/></inertial>
  </link>
  <joint name="l_arm_shy" type="revolute">
    <parent link="utorso"/><child link="l_clav"/><origin xyz="0.06441 0.13866 0.10718" rpy="0 -0 0"/>
    <axis xyz="0 0.5 0.866025"/>
    <limit lower="-1.5708" upper="0.785398" effort="212" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-11.5708" soft_upper_limit="10.785398"/>
  </joint>
  <link name="l_scap">
    <inertial><origin xyz="0 0 0"/><mass value="3.012"/>
      <inertia ixx="0.00319" ixy="0" ixz="0" iyy="0.00583" iyz="0" izz="0.00583"/></inertial>
  </link>
  <joint name="l_arm_shx" type="revolute">
    <parent link="l_clav"/><child link="l_scap"/><origin xyz="0 0.14035 0.19609" rpy="0 -0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5708" upper="1.5708" effort="170" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-11.5708" soft_upper_limit="11.5708"/>
  </joint>
  <link name="l_uarm">
    <inertial><origin xyz="0 -0.065 0"/><mass value="3.388"/>
      <inertia ixx="0.00656" ixy="0" ixz="0" iyy="0.00358" iyz="0" izz="0.00656"/></inertial>
  </link>
  <joint name="l_arm_ely" type="revolute">
    <parent link="l_scap"/><child link="l_uarm"/><origin xyz="0 0.187 0.016" rpy="0 -0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="3.14159" effort="114" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10" soft_upper_limit="13.14159"/>
  </joint>
  <link name="l_larm">
    <inertial><origin xyz="0 0 0"/><mass value="2.509"/>
      <inertia ixx="0.00265" ixy="0" ixz="0" iyy="0.00446" iyz="0" izz="0.00446"/></inertial>
  </link>
  <joint name="l_arm_elx" type="revolute">
    <parent link="l_uarm"/><child link="l_larm"/><origin xyz="0 0.119 0.00921" rpy="0 -0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.35619" effort="114" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10" soft_upper_limit="12.35619"/>
  </joint>
  <link name="l_farm">
    <inertial><origin xyz="0 -0.065 0"/><mass value="3.388"/>
      <inertia ixx="0.00656" ixy="0" ixz="0" iyy="0.00358" iyz="0" izz="0.00656"/></inertial>
  </link>
  <joint name="l_arm_wry" type="revolute">
    <parent link="l_larm"/><child link="l_farm"/><origin xyz="0 0.187 -0.00921" rpy="0 -0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="3.14159" effort="114" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10" soft_upper_limit="13.14159"/>
  </joint>
  <link name="l_hand">
    <inertial><origin xyz="0 0 0"/><mass value="2.509"/>
      <inertia ixx="0.00265" ixy="0" ixz="0" iyy="0.00446" iyz="0" izz="0.00446"/></inertial>
  </link>
  <joint name="l_arm_wrx" type="revolute">
    <parent link="l_farm"/><child link="l_hand"/><origin xyz="0 0.119 0.00921" rpy="0 -0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.1781" upper="1.1781" effort="60" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-11.1781" soft_upper_limit="11.1781"/>
  </joint>
  <link name="l_situational_awareness_camera_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>
  <joint name="l_situational_awareness_camera_joint" type="fixed">
    <parent link="utorso"/><child link="l_situational_awareness_camera_link"/><origin xyz="0.216409 0.121799 0.406759" rpy="-1.57079633 0 1.30899694"/>
  </joint>
  <link name="l_situational_awareness_camera_optical_frame"/>
  <joint name="l_situational_awareness_camera_optical_frame_joint" type="fixed">
    <parent link="l_situational_awareness_camera_link"/><child link="l_situational_awareness_camera_optical_frame"/><origin xyz="0 0 0" rpy="-1.5708 0.0 -1.5708"/>
  </joint>
  <link name="r_clav">
    <inertial><origin xyz="0 -0.048 0.084"/><mass value="3.45"/>
      <inertia ixx="0.011" ixy="0" ixz="0" iyy="0.009" iyz="0.004" izz="0.004"/></inertial>
  </link>
  <joint name="r_arm_shy" type="revolute">
    <parent link="utorso"/><child link="r_clav"/><origin xyz="0.06441 -0.13866 0.10718" rpy="0 -0 0"/>
    <axis xyz="0 0.5 -0.866025"/>
    <limit lower="-1.5708" upper="0.785398" effort="212" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-11.5708" soft_upper_limit="10.785398"/>
  </joint>
  <link name="r_scap">
    <inertial><origin xyz="0 0 0"/><mass value="3.012"/>
      <inertia ixx="0.00319" ixy="0" ixz="0" iyy="0.00583" iyz="0" izz="0.00583"/></inertial>
  </link>
  <joint name="r_arm_shx" type="revolute">
    <parent link="r_clav"/><child link="r_scap"/><origin xyz="0 -0.14035 0.19609" rpy="0 -0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5708" upper="1.5708" effort="170" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-11.5708" soft_upper_limit="11.5708"/>
  </joint>
  <link name="r_uarm">
    <inertial><origin xyz="0 0.065 0"/><mass value="3.388"/>
      <inertia ixx="0.00656" ixy="0" ixz="0" iyy="0.00358" iyz="0" izz="0.00656"/></inertial>
  </link>
  <joint name="r_arm_ely" type="revolute">
    <parent link="r_scap"/><child link="r_uarm"/><origin xyz="0 -0.187 0.016" rpy="0 -0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="3.14159" effort="114" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10" soft_upper_limit="13.14159"/>
  </joint>
  <link name="r_larm">
    <inertial><origin xyz="0 0 0"/><mass value="2.509"/>
      <inertia ixx="0.00265" ixy="0" ixz="0" iyy="0.00446" iyz="0" izz="0.00446"/></inertial>
  </link>
  <joint name="r_arm_elx" type="revolute">
    <parent link="r_uarm"/><child link="r_larm"/><origin xyz="0 -0.119 0.00921" rpy="0 -0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.35619" upper="0" effort="114" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-12.35619" soft_upper_limit="10"/>
  </joint>
  <link name="r_farm">
    <inertial><origin xyz="0 0.065 0"/><mass value="3.388"/>
      <inertia ixx="0.00656" ixy="0" ixz="0" iyy="0.00358" iyz="0" izz="0.00656"/></inertial>
  </link>
  <joint name="r_arm_wry" type="revolute">
    <parent link="r_larm"/><child link="r_farm"/><origin xyz="0 -0.187 -0.00921" rpy="0 -0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="3.14159" effort="114" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10" soft_upper_limit="13.14159"/>
  </joint>
  <link name="r_hand">
    <inertial><origin xyz="0 0 0"/><mass value="2.509"/>
      <inertia ixx="0.00265" ixy="0" ixz="0" iyy="0.00446" iyz="0" izz="0.00446"/></inertial>
  </link>
  <joint name="r_arm_wrx" type="revolute">
    <parent link="r_farm"/><child link="r_hand"/><origin xyz="0 -0.119 0.00921" rpy="0 -0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.1781" upper="1.1781" effort="60" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-11.1781" soft_upper_limit="11.1781"/>
  </joint>
  <link name="r_situational_awareness_camera_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>
  <joint name="r_situational_awareness_camera_joint" type="fixed">
    <parent link="utorso"/><child link="r_situational_awareness_camera_link"/><origin xyz="0.216409 -0.121799 0.406759" rpy="1.57079633 0 -1.30899694"/>
  </joint>
  <link name="r_situational_awareness_camera_optical_frame"/>
  <joint name="r_situational_awareness_camera_optical_frame_joint" type="fixed">
    <parent link="r_situational_awareness_camera_link"/><child link="r_situational_awareness_camera_optical_frame"/><origin xyz="0 0 0" rpy="-1.5708 0.0 -1.5708"/>
  </joint>
  <link name="rear_situational_awareness_camera_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>
  <joint name="rear_situational_awareness_camera_joint" type="fixed">
    <parent link="utorso"/><child link="rear_situational_awareness_camera_link"/><origin xyz="-0.0026 0.0264 0.6649" rpy="0 0 3.14159"/>
  </joint>
  <link name="rear_situational_awareness_camera_optical_frame"/>
  <joint name="rear_situational_awareness_camera_optical_frame_joint" type="fixed">
    <parent link="rear_situational_awareness_camera_link"/><child link="rear_situational_awareness_camera_optical_frame"/><origin xyz="0 0 0" rpy="-1.5708 0.0 -1.5708"/>
  </joint>
  <link name="l_uglut">
    <inertial><origin xyz="0.00529262 -0.00344732 0.00313046"/><mass value="0.648"/>
      <inertia ixx="0.00074276" ixy="-3.79607e-08" ixz="-2.79549e-05" iyy="0.000688179" iyz="-3.2735e-08" izz="0.00041242"/></inertial>
  </link>
  <joint name="l_leg_hpz" type="revolute">
    <parent link="pelvis"/><child link="l_uglut"/><origin xyz="0 0.089 0" rpy="0 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.174533" upper="1.22173" effort="110" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10.174533" soft_upper_limit="11.22173"/>
  </joint>
  <link name="l_lglut">
    <inertial><origin xyz="0.0133341 0.0170484 -0.0312052"/><mass value="0.866"/>
      <inertia ixx="0.000691326" ixy="-2.24344e-05" ixz="2.50508e-06" iyy="0.00126856" iyz="0.000137862" izz="0.00106487"/></inertial>
  </link>
  <joint name="l_leg_hpx" type="revolute">
    <parent link="l_uglut"/><child link="l_lglut"/><origin xyz="0 0 0" rpy="0 -0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" effort="180" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10.523599" soft_upper_limit="10.523599"/>
  </joint>
  <link name="l_uleg">
    <inertial><origin xyz="0 0 -0.21"/><mass value="9.209"/>
      <inertia ixx="0.09" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="l_leg_hpy" type="revolute">
    <parent link="l_lglut"/><child link="l_uleg"/><origin xyz="0.05 0 -0.05" rpy="0 -0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.72072" upper="0.524821" effort="260" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-11.72072" soft_upper_limit="10.524821"/>
  </joint>
  <link name="l_lleg">
    <inertial><origin xyz="0.001 0 -0.187"/><mass value="5.479"/>
      <inertia ixx="0.077" ixy="0" ixz="-0.003" iyy="0.076" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="l_leg_kny" type="revolute">
    <parent link="l_uleg"/><child link="l_lleg"/><origin xyz="-0.05 0 -0.374" rpy="0 -0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.38569" effort="220" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10" soft_upper_limit="12.38569"/>
  </joint>
  <link name="l_talus">
    <inertial><origin xyz="0 0 0"/><mass value="0.125"/>
      <inertia ixx="1.01674e-05" ixy="0" ixz="0" iyy="8.42775e-06" iyz="0" izz="1.30101e-05"/></inertial>
  </link>
  <joint name="l_leg_aky" type="revolute">
    <parent link="l_lleg"/><child link="l_talus"/><origin xyz="0 0 -0.422" rpy="0 -0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="0.7" effort="700" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-11" soft_upper_limit="10.7"/>
  </joint>
  <link name="l_foot">
    <inertial><origin xyz="0.027 0 -0.067"/><mass value="2.05"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.007" iyz="0" izz="0.008"/></inertial>
    <collision><origin xyz="0 0 -0.06" rpy="0 0 0"/><geometry><box size="0.16 0.1 0.075"/></geometry></collision>
  </link>
  <joint name="l_leg_akx" type="revolute">
    <parent link="l_talus"/><child link="l_foot"/><origin xyz="0 0 0" rpy="0 -0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="90" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10.8" soft_upper_limit="10.8"/>
  </joint>
  <link name="r_uglut">
    <inertial><origin xyz="0.00529262 0.00344732 0.00313046"/><mass value="0.648"/>
      <inertia ixx="0.00074276" ixy="3.79607e-08" ixz="-2.79549e-05" iyy="0.000688179" iyz="3.2735e-08" izz="0.00041242"/></inertial>
  </link>
  <joint name="r_leg_hpz" type="revolute">
    <parent link="pelvis"/><child link="r_uglut"/><origin xyz="0 -0.089 0" rpy="0 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.22173" upper="0.174533" effort="110" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-11.22173" soft_upper_limit="10.174533"/>
  </joint>
  <link name="r_lglut">
    <inertial><origin xyz="0.0133341 -0.0170484 -0.0312052"/><mass value="0.866"/>
      <inertia ixx="0.000691326" ixy="2.24344e-05" ixz="2.50508e-06" iyy="0.00126856" iyz="-0.000137862" izz="0.00106487"/></inertial>
  </link>
  <joint name="r_leg_hpx" type="revolute">
    <parent link="r_uglut"/><child link="r_lglut"/><origin xyz="0 0 0" rpy="0 -0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" effort="180" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10.523599" soft_upper_limit="10.523599"/>
  </joint>
  <link name="r_uleg">
    <inertial><origin xyz="0 0 -0.21"/><mass value="9.209"/>
      <inertia ixx="0.09" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="r_leg_hpy" type="revolute">
    <parent link="r_lglut"/><child link="r_uleg"/><origin xyz="0.05 0 -0.05" rpy="0 -0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.72072" upper="0.524821" effort="260" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-11.72072" soft_upper_limit="10.524821"/>
  </joint>
  <link name="r_lleg">
    <inertial><origin xyz="0.001 0 -0.187"/><mass value="5.479"/>
      <inertia ixx="0.077" ixy="-0" ixz="-0.003" iyy="0.076" iyz="-0" izz="0.01"/></inertial>
  </link>
  <joint name="r_leg_kny" type="revolute">
    <parent link="r_uleg"/><child link="r_lleg"/><origin xyz="-0.05 0 -0.374" rpy="0 -0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.38569" effort="220" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10" soft_upper_limit="12.38569"/>
  </joint>
  <link name="r_talus">
    <inertial><origin xyz="0 0 0"/><mass value="0.125"/>
      <inertia ixx="1.01674e-05" ixy="0" ixz="0" iyy="8.42775e-06" iyz="0" izz="1.30101e-05"/></inertial>
  </link>
  <joint name="r_leg_aky" type="revolute">
    <parent link="r_lleg"/><child link="r_talus"/><origin xyz="0 0 -0.422" rpy="0 -0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="0.7" effort="700" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-11" soft_upper_limit="10.7"/>
  </joint>
  <link name="r_foot">
    <inertial><origin xyz="0.027 0 -0.067"/><mass value="2.05"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.007" iyz="0" izz="0.008"/></inertial>
    <collision><origin xyz="0 0 -0.06" rpy="0 0 0"/><geometry><box size="0.16 0.1 0.075"/></geometry></collision>
  </link>
  <joint name="r_leg_akx" type="revolute">
    <parent link="r_talus"/><child link="r_foot"/><origin xyz="0 0 0" rpy="0 -0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="90" velocity="12"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller k_position="100" k_velocity="100" soft_lower_limit="-10.8" soft_upper_limit="10.8"/>
  </joint>
</robot>
