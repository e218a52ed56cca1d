# Valkyrie (NASA JSC) with passive ankles, as the paper simulates it
# (Kim et al. 2018, Sec. III-D, Fig. 4: "underactuation of the ankles are
# simulated by adding only damping to the joint"). Data only; the schema is in
# experiments/README.md ("Robot files"). Every value: unit, source. "facts" =
# shared/reference/original-implementation-facts.md; "URDF" = valkyrie.urdf
# (scripts/make_humanoid_urdfs.py from robot-models.md); "chosen" says why.
name: valkyrie
urdf: valkyrie.urdf
# Every movable joint of the URDF, parents first (facts: 28 actuated, nv 34).
actuated_joints: [leftHipYaw, leftHipRoll, leftHipPitch, leftKneePitch, leftAnklePitch, leftAnkleRoll,
                  rightHipYaw, rightHipRoll, rightHipPitch, rightKneePitch, rightAnklePitch, rightAnkleRoll,
                  torsoYaw, torsoPitch, torsoRoll,
                  leftShoulderPitch, leftShoulderRoll, leftShoulderYaw, leftElbowPitch, leftForearmYaw,
                  lowerNeckPitch, neckYaw, upperNeckPitch,
                  rightShoulderPitch, rightShoulderRoll, rightShoulderYaw, rightElbowPitch, rightForearmYaw]
feet: [rightFoot, leftFoot]   # the ankle-roll links carrying the sole boxes (URDF), right then left
planner:
  gravity: 9.81               # [m/s^2] standard gravity
  height: 1.05                # [m] LIP height = the walking pelvis height (facts: body height 1.05 m)
  t_prime: [0.18, 0.18]       # [s] paper Table I (Mercury's; the release gives none for Valkyrie)
  kappa: [0.22, 0.22]         # [-] facts: -0.22 in the release's sign convention
  target: [0, 0]              # [m] balance around the release point
  limits:
    x_min: -0.22              # [m] facts: x step limit +-0.22
    x_max: 0.22               # [m] facts
    y_min: 0.24               # [m] facts: y in [0.24, 0.5]
    y_max: 0.5                # [m] facts
    max_com_velocity: 1.3     # [m/s] Mercury's (facts); none given for Valkyrie
timing:
  control_rate: 1000          # [Hz] facts: Valkyrie and Atlas at 1000 Hz
  init_duration: 1.3          # [s] Mercury's start-up (facts); none given for Valkyrie
  lift_duration: 2.0          # [s] (facts, Mercury)
  release_time: 4.5           # [s] (facts, Mercury)
  double_support: 0.01        # [s] (facts, Mercury)
  transition: 0.03            # [s] before lift-off (facts, Mercury)
  touchdown_transition: 0.03  # [s] after touch-down (facts, Mercury); the paper's Sec. VI phase list has none
  swing: 0.33                 # [s] (facts, Mercury)
controller:
  base_frame: pelvis
  right_leg:
    joints: [rightHipYaw, rightHipRoll, rightHipPitch, rightKneePitch, rightAnklePitch, rightAnkleRoll]
    foot: rightFoot
    contact: surface          # facts: 6-D surface contacts, 17-row wrench cone
    contact_point: [0.0, 0.0, 0.0]  # [m] surfaces: the wrench is at the foot frame (the ankle)
    abduction: rightHipRoll   # Eq. 31 roll correction
    hip: rightHipPitch        # Eq. 31 pitch correction
  left_leg:
    joints: [leftHipYaw, leftHipRoll, leftHipPitch, leftKneePitch, leftAnklePitch, leftAnkleRoll]
    foot: leftFoot
    contact: surface
    contact_point: [0.0, 0.0, 0.0]  # [m] as the right leg
    abduction: leftHipRoll
    hip: leftHipPitch
  # facts: "Stance IK also controls pelvis and torso roll/pitch"; torso yaw has
  # no task, so it is held with the arms and neck ("hold their initial joint positions").
  torso_joints: [torsoPitch, torsoRoll]
  # Paper Sec. III-D: the ankles have no actuator (the simulator's damped
  # ankles below), so the WBDC plans contact forces that need no ankle torque.
  passive_joints: [leftAnklePitch, leftAnkleRoll, rightAnklePitch, rightAnkleRoll]
  held_joints: [torsoYaw, leftShoulderPitch, leftShoulderRoll, leftShoulderYaw, leftElbowPitch, leftForearmYaw,
                lowerNeckPitch, neckYaw, upperNeckPitch,
                rightShoulderPitch, rightShoulderRoll, rightShoulderYaw, rightElbowPitch, rightForearmYaw]
  joint_limits:               # actuated_joints order, the URDF's <limit> lower/upper and effort
    # [rad] position_min/max, [N m] torque_min/max (URDF)
    position_min: [-0.4141, -0.467, -2.42, -0.083, -0.8644, -0.349, -1.1, -0.5515, -2.42, -0.083, -0.8644, -0.349,
                   -1.329, -0.13, -0.23, -2.85, -1.519, -3.1, -2.174, -2.019, 0.0, -1.04719755, -0.872,
                   -2.85, -1.266, -3.1, -0.12, -2.019]
    position_max: [1.1, 0.5515, 1.619, 2.057, 0.875, 0.348, 0.4141, 0.467, 1.619, 2.057, 0.875, 0.348,
                   1.181, 0.666, 0.255, 2.0, 1.266, 2.18, 0.12, 3.14, 1.162, 1.04719755, 0.0,
                   2.0, 1.519, 2.18, 2.174, 3.14]
    torque_min: [-190, -350, -350, -350, -205, -205, -190, -350, -350, -350, -205, -205,
                 -190, -150, -150, -190, -190, -65, -65, -26, -26, -26, -26, -190, -190, -65, -65, -26]
    torque_max: [190, 350, 350, 350, 205, 205, 190, 350, 350, 350, 205, 205,
                 190, 150, 150, 190, 190, 65, 65, 26, 26, 26, 26, 190, 190, 65, 65, 26]
  posture_tasks:              # facts: pelvis height, roll, pitch and torso roll, pitch
    - {frame: pelvis, axis: height}
    - {frame: pelvis, axis: roll}
    - {frame: pelvis, axis: pitch}
    - {frame: torso, axis: roll}
    - {frame: torso, axis: pitch}
  ik_threshold_double_support: 1.0e-5  # [-] facts (Mercury's)
  ik_threshold_single_support: 1.0e-7  # [-] facts
  leg_ik:
    tolerance: 1.0e-6         # [m] facts
    max_iterations: 50        # [-] chosen, as Mercury
    max_step: 0.3             # [rad] chosen, as Mercury
    threshold: 1.0e-7         # [-] as single support
    orientation_tolerance: 1.0e-6  # [rad] chosen: 2e-7 m at a toe 0.2 m from the ankle
  swing_targets:
    landing_offset_x: 0.033   # [m] chosen: under the CoM, as the start posture
    landing_offset_y: 0.14    # [m] chosen: the hip-yaw joints' 0.1016 plus the knee's 0.036 (URDF)
    swing_height: 0.1         # [m] facts (Mercury's)
  swing_adjustment:           # Eq. 31 per radian (facts: "swing adjustment gains -3.0 / -4.0", read as roll / pitch;
                              # the sentence may also mean Valkyrie / Atlas; unused here: both gains are chosen below)
    mode: eq31                # [-] the paper's Eq. 31 (leg_ik: an ablation, robots/mercury-leg-ik)
    k_roll: -1.0              # [-] pure kinematic compensation, as Mercury (walking_controller_params.cpp)
    k_pitch: -1.0             # [-] pure kinematic compensation, as Mercury
  gains:                      # WBDC joint tasks, facts: Valkyrie Kp 700, Kd 40
    stance: {kp: 700.0, kd: 40.0}      # [1/s^2, 1/s]
    swing: {kp: 700.0, kd: 40.0}       # [1/s^2, 1/s]
    transition: {kp: 700.0, kd: 40.0}  # [1/s^2, 1/s]
  wbdc:                       # facts: weights 1000 task, 1 wrench, 0.001 Fz; mu 0.3; half-sizes
    relaxation_weight: 1000.0      # [1/(m/s^2 or rad/s^2)^2] facts
    tangential_force_weight: 1.0   # [1/N^2] facts
    normal_force_weight: 0.001     # [1/N^2] facts
    moment_weight: 1.0             # [1/(N m)^2] facts
    friction_coefficient: 0.3      # [-] facts
    transition_friction_coefficient: 0.3  # [-] facts: the humanoids' mu 0.3 (the 0.5 is Mercury's)
    sole_half_length: 0.08         # [m] facts
    sole_half_width: 0.05          # [m] facts
    torque_limits: false           # [-] the paper's Eq. 9-10 (true: an ablation, docs/humanoids.md)
  force_bounds:               # Mercury's (facts) scaled by the weight, 1333 N / 199 N = 6.7; chosen
    lift_up_start: 67.0       # [N]
    lift_up_end: 1340.0       # [N] the weight on both feet
    transition_high: 600.0    # [N]
    transition_low: 67.0      # [N]
    support: 2700.0           # [N] twice the weight
  min_swing_fraction_for_contact: 0.5  # [-] as Mercury
  first_swing: right          # chosen, as Mercury; either works
  start_posture:
    leg_height: 0.882         # [m] chosen: 0.08 m below the walking height (1.05 - 0.088 - 0.08)
    foot_x: 0.033             # [m] chosen: under the model's CoM, 0.033 m ahead of the pelvis when standing (as Mercury's)
    foot_y: 0.14              # [m] the default landing offset
    joints:                   # [rad] chosen: arms hanging beside the body, elbows bent
      - {joint: leftShoulderRoll, position: -1.2}
      - {joint: rightShoulderRoll, position: 1.2}
      - {joint: leftElbowPitch, position: -0.8}
      - {joint: rightElbowPitch, position: 0.8}
      - {joint: torsoYaw, position: 0.0}
      - {joint: torsoPitch, position: 0.0}
      - {joint: torsoRoll, position: 0.0}
      - {joint: leftShoulderPitch, position: 0.0}
      - {joint: rightShoulderPitch, position: 0.0}
      - {joint: leftShoulderYaw, position: 0.0}
      - {joint: rightShoulderYaw, position: 0.0}
      - {joint: leftForearmYaw, position: 0.0}
      - {joint: rightForearmYaw, position: 0.0}
      - {joint: neckYaw, position: 0.0}
  body_height: 1.05           # [m] facts
  foot_frame_height: 0.088    # [m] the ankle above the sole: box at -0.056, 0.064 thick (URDF)
  landing_ik_at_predicted_base: true  # chosen, as Mercury (walking_controller_params.hpp says why)
  estimator_restart_lead: 0.2  # [s] as Mercury
  swing_duration_adaptation: 0.0  # [-] chosen: 0, as Mercury
  safety:
    damping: 33.5             # [N m s/rad] chosen: Mercury's 5 scaled by the weight
    max_consecutive_qp_failures: 10  # [-] chosen: 10 ms at 1000 Hz
  fall:                       # when a run counts a fall
    min_base_height: 0.6      # [m] chosen: 0.45 m below the 1.05 m walking height
    max_tilt: 0.5             # [rad] as Mercury
estimator:
  alignment_samples: 100      # [-] 0.1 s at 1000 Hz, as Mercury
  initial_yaw: 0.0            # [rad] the start heading is world x, as Mercury
sim:
  world:
    gravity: 9.81             # [m/s^2] along -z
    solver: direct            # dWorldStep, as Mercury
    quick_iterations: 20      # [-] QuickStep only: ODE's default
    quick_sor: 1.3            # [-] QuickStep only: ODE's default
    joint_erp: 0.2            # [-] ODE's recommended joint error reduction
    joint_cfm: 1.0e-9         # [m/(N s) or rad/(N m s), ODE's CFM] as Mercury: keeps the LCP regular
  contact:
    friction: 1.0             # [-] chosen: rubber sole on a floor (the release's sim: 0.8, robot-models.md;
                              # with 0.8 no seed of valkyrie-actuated-ankles-seeds walks 20 steps: docs/humanoids.md)
    restitution: 0.0          # [-] as Mercury (facts)
    # [N/m], [N s/m] per point, chosen: the 136 kg robot on 8 points sinks 0.17 mm;
    # about critical damping (2 sqrt(8 k m) / 8 = 8.2e3)
    stiffness: 1.0e6
    damping: 1.0e4
    sole: corners             # chosen: the ankles push the centre of pressure to the sole's edges, where a patch would pivot about its centre (lib/sim/sim_params.hpp)
    max_points_per_geom: 4    # [-] box-plane gives at most 4
    switch_close_force: 100.0  # [N] chosen: 7.5 % of the weight, as Mercury's 10 %
    switch_open_force: 50.0    # [N] chosen
    extra_boxes:               # chosen: the torso's extent, so a fall lands on it
      - link: torso
        size: [0.3, 0.45, 0.5]     # [m] full edges
        center: [0.0, 0.0, 0.25]   # [m] in the torso frame
  ankles:
    mode: damped              # paper Sec. III-D: damping only, URDF values (facts: 0.1 pitch, 0.3 roll)
    joints: [leftAnklePitch, leftAnkleRoll, rightAnklePitch, rightAnkleRoll]
    # [N m/rad] 0: the paper's damping only. (10, a spring-loaded passive ankle
    # as Mercury's, keeps the swing foot level: docs/humanoids.md.)
    damped_stiffness: 0.0
  actuators:
    mode: joint_torque        # no SEAs in the paper's humanoid simulation; URDF effort limits
    gear_ratio: 1.0           # [-] no transmission to model: the motor encoder reads the joint
    rotor_inertia: 0.0        # [kg m^2] not modelled
  servo:                      # low-level PD on the joint with the WBDC feed-forward; chosen
    kp: 2000.0                # [N m/rad] legs and waist: holds the 136 kg robot during the
    kd: 40.0                  # [N m s/rad] joint initialisation (PD only) within 0.09 rad
    # Per joint (actuated_joints order): the explicit PD at 1 kHz needs kd h / I
    # well below 1 and sqrt(kp / I) h below 0.5 on the light distal links
    # (forearm yaw about 0.006 kg m^2, lib/sim's Valkyrie benchmark); legs and waist as above,
    # shoulders pitch/roll 1000/20, shoulder yaw and elbow 300/5, forearm yaw and neck 100/1.
    kp_joint: [2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000,
               2000, 2000, 2000, 1000, 1000, 300, 300, 100, 100, 100, 100, 1000, 1000, 300, 300, 100]  # [N m/rad]
    kd_joint: [40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40,
               40, 40, 40, 20, 20, 5, 5, 1, 1, 1, 1, 20, 20, 5, 5, 1]  # [N m s/rad]
  imu:
    frame: pelvisMiddleImu_Frame  # URDF
  mocap:
    led_name_pattern: _led_frame  # the URDF's head LEDs; no body LEDs, so no mocap estimator
    occlusions: []
  model_mismatch:
    links: []                 # the controller's model exactly
  base_spring:                # Mercury's (facts) scaled by the mass ratio 6.7; chosen
    stiffness: 13400.0        # [N/m]
    damping: 2000.0           # [N s/m]
