# Atlas (Boston Dynamics DRC v3, no head) with passive ankles, as the paper
# simulates it (Kim et al. 2018, Sec. III-D, Fig. 4: "underactuation of the
# ankles are simulated by adding only damping to the joint"). Data only; the
# schema is in experiments/README.md ("Robot files"); robots/valkyrie/robot.yaml
# is the same robot file for Valkyrie, key by key. Every value: unit, source.
# "facts" = shared/reference/original-implementation-facts.md; "URDF" =
# atlas.urdf (scripts/make_humanoid_urdfs.py from robot-models.md section 3);
# "chosen" says why.
name: atlas
urdf: atlas.urdf
# Every movable joint of the URDF, parents first (facts: 27 actuated, nv 33), in
# the release's order (robot-models.md 3.4: back, arms, legs).
actuated_joints: [back_bkz, back_bky, back_bkx,
                  l_arm_shy, l_arm_shx, l_arm_ely, l_arm_elx, l_arm_wry, l_arm_wrx,
                  r_arm_shy, r_arm_shx, r_arm_ely, r_arm_elx, r_arm_wry, r_arm_wrx,
                  l_leg_hpz, l_leg_hpx, l_leg_hpy, l_leg_kny, l_leg_aky, l_leg_akx,
                  r_leg_hpz, r_leg_hpx, r_leg_hpy, r_leg_kny, r_leg_aky, r_leg_akx]
feet: [r_foot, l_foot]        # the ankle-roll links carrying the sole boxes (URDF), right then left
planner:
  gravity: 9.81               # [m/s^2] standard gravity
  height: 0.872               # [m] LIP height = the walking pelvis height (facts: body height 0.872 m)
  t_prime: [0.18, 0.18]       # [s] paper Table I (Mercury's; the release gives none for Atlas)
  kappa: [0.22, 0.22]         # [-] facts: -0.22 in the release's sign convention
  target: [0, 0]              # [m] balance around the release point
  limits:
    x_min: -0.22              # [m] facts: x step limit +-0.22
    x_max: 0.22               # [m] facts
    y_min: 0.24               # [m] facts: y in [0.24, 0.45] (Atlas)
    y_max: 0.45               # [m] facts
    max_com_velocity: 1.3     # [m/s] Mercury's (facts); none given for Atlas
timing:
  control_rate: 1000          # [Hz] facts: Valkyrie and Atlas at 1000 Hz
  init_duration: 1.3          # [s] Mercury's start-up (facts); none given for Atlas
  lift_duration: 2.0          # [s] (facts, Mercury)
  release_time: 4.5           # [s] (facts, Mercury)
  double_support: 0.01        # [s] (facts, Mercury)
  transition: 0.03            # [s] before lift-off (facts, Mercury)
  touchdown_transition: 0.03  # [s] after touch-down (facts, Mercury); the paper's Sec. VI phase list has none
  swing: 0.33                 # [s] (facts, Mercury)
controller:
  base_frame: pelvis
  right_leg:
    joints: [r_leg_hpz, r_leg_hpx, r_leg_hpy, r_leg_kny, r_leg_aky, r_leg_akx]
    foot: r_foot
    contact: surface          # facts: 6-D surface contacts, 17-row wrench cone
    contact_point: [0.0, 0.0, 0.0]  # [m] surfaces: the wrench is at the foot frame (the ankle)
    abduction: r_leg_hpx      # Eq. 31 roll correction (hip roll, URDF axis x)
    hip: r_leg_hpy            # Eq. 31 pitch correction (hip pitch, URDF axis y)
  left_leg:
    joints: [l_leg_hpz, l_leg_hpx, l_leg_hpy, l_leg_kny, l_leg_aky, l_leg_akx]
    foot: l_foot
    contact: surface
    contact_point: [0.0, 0.0, 0.0]  # [m] as the right leg
    abduction: l_leg_hpx
    hip: l_leg_hpy
  # facts: "Stance IK also controls pelvis and torso roll/pitch": back_bky
  # (pitch, axis y) and back_bkx (roll, axis x); back_bkz (yaw) has no task, so
  # it is held with the arms ("hold their initial joint positions"). No neck.
  torso_joints: [back_bky, back_bkx]
  # Paper Sec. III-D: the ankles have no actuator (the simulator's damped
  # ankles below), so the WBDC plans contact forces that need no ankle torque.
  passive_joints: [l_leg_aky, l_leg_akx, r_leg_aky, r_leg_akx]
  held_joints: [back_bkz,
                l_arm_shy, l_arm_shx, l_arm_ely, l_arm_elx, l_arm_wry, l_arm_wrx,
                r_arm_shy, r_arm_shx, r_arm_ely, r_arm_elx, r_arm_wry, r_arm_wrx]
  joint_limits:               # actuated_joints order, the URDF's <limit> lower/upper and effort
    # [rad] position_min/max, [N m] torque_min/max (URDF)
    position_min: [-0.663225, -0.610691, -0.698132,
                   -1.5708, -1.5708, 0.0, 0.0, 0.0, -1.1781,
                   -1.5708, -1.5708, 0.0, -2.35619, 0.0, -1.1781,
                   -0.174533, -0.523599, -1.72072, 0.0, -1.0, -0.8,
                   -1.22173, -0.523599, -1.72072, 0.0, -1.0, -0.8]
    position_max: [0.663225, 0.438427, 0.698132,
                   0.785398, 1.5708, 3.14159, 2.35619, 3.14159, 1.1781,
                   0.785398, 1.5708, 3.14159, 0.0, 3.14159, 1.1781,
                   1.22173, 0.523599, 0.524821, 2.38569, 0.7, 0.8,
                   0.174533, 0.523599, 0.524821, 2.38569, 0.7, 0.8]
    torque_min: [-124.016, -206.843, -200, -212, -170, -114, -114, -114, -60, -212, -170, -114, -114, -114, -60,
                 -110, -180, -260, -220, -700, -90, -110, -180, -260, -220, -700, -90]
    torque_max: [124.016, 206.843, 200, 212, 170, 114, 114, 114, 60, 212, 170, 114, 114, 114, 60,
                 110, 180, 260, 220, 700, 90, 110, 180, 260, 220, 700, 90]
  posture_tasks:              # facts: pelvis height, roll, pitch and torso roll, pitch
    - {frame: pelvis, axis: height}
    - {frame: pelvis, axis: roll}
    - {frame: pelvis, axis: pitch}
    - {frame: utorso, axis: roll}
    - {frame: utorso, axis: pitch}
  ik_threshold_double_support: 1.0e-5  # [-] facts (Mercury's)
  ik_threshold_single_support: 1.0e-7  # [-] facts
  leg_ik:
    tolerance: 1.0e-6         # [m] facts
    max_iterations: 50        # [-] chosen, as Mercury
    max_step: 0.3             # [rad] chosen, as Mercury
    threshold: 1.0e-7         # [-] as single support
    orientation_tolerance: 1.0e-6  # [rad] chosen: 2e-7 m at a toe 0.2 m from the ankle
  swing_targets:
    landing_offset_x: 0.015   # [m] chosen: under the CoM, as the start posture
    # [m] Mercury's (facts: 0.13): the feet 0.26 m apart, inside the facts' y
    # limits [0.24, 0.45]; the hip-yaw joints are only 0.178 apart (URDF).
    landing_offset_y: 0.13
    swing_height: 0.1         # [m] facts (Mercury's)
  # Eq. 31 per radian. facts: -3.0 / -4.0 on quaternion parts (sin(angle/2)),
  # i.e. -1.5 / -2.0 per radian (lib/control/swing_adjustment.hpp); chosen, as
  # Valkyrie and Mercury: -1, the pure kinematic compensation.
  swing_adjustment:
    mode: eq31                # [-] the paper's Eq. 31 (leg_ik: an ablation, robots/mercury-leg-ik)
    k_roll: -1.0              # [-]
    k_pitch: -1.0             # [-] chosen (above): the pure kinematic compensation
  gains:                      # WBDC joint tasks, facts: Atlas Kp 700, Kd 40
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
  # Mercury's (facts) scaled by the weight, 1438 N / 199 N = 7.2; chosen
  force_bounds:
    lift_up_start: 72.0       # [N]
    lift_up_end: 1440.0       # [N] the weight on both feet (146.55 kg, robot-models.md 3.3)
    transition_high: 650.0    # [N]
    transition_low: 72.0      # [N]
    support: 2880.0           # [N] twice the weight
  min_swing_fraction_for_contact: 0.5  # [-] as Mercury
  first_swing: right          # chosen, as Mercury; either works
  start_posture:
    # [m] chosen: 0.04 m below the walking height (0.872 - 0.0975 - 0.04). Not
    # Valkyrie's 0.08: that crouch bends the knees to 1.39 rad, where holding
    # the robot takes about 190 of the knee's 220 N m (URDF effort), and the
    # lift-up saturated the knees and sank the robot (fell at t = 2.5 s).
    leg_height: 0.7345
    foot_x: 0.015             # [m] chosen: under the model's CoM, 0.015 m ahead of the pelvis when standing (as Valkyrie's)
    foot_y: 0.13              # [m] the default landing offset
    joints:                   # [rad] chosen: arms hanging beside the body, elbows bent
      - {joint: back_bkz, position: 0.0}
      - {joint: back_bky, position: 0.0}
      - {joint: back_bkx, position: 0.0}
      - {joint: l_arm_shy, position: 0.0}
      - {joint: l_arm_shx, position: -1.45}
      - {joint: l_arm_ely, position: 1.5708}
      - {joint: l_arm_elx, position: 0.5}
      - {joint: l_arm_wry, position: 1.5708}
      - {joint: l_arm_wrx, position: 0.0}
      - {joint: r_arm_shy, position: 0.0}
      - {joint: r_arm_shx, position: 1.45}
      - {joint: r_arm_ely, position: 1.5708}
      - {joint: r_arm_elx, position: -0.5}
      - {joint: r_arm_wry, position: 1.5708}
      - {joint: r_arm_wrx, position: 0.0}
  body_height: 0.872          # [m] facts
  foot_frame_height: 0.0975   # [m] the ankle above the sole: box at -0.06, 0.075 thick (URDF)
  landing_ik_at_predicted_base: true  # chosen, as Mercury (walking_controller_params.hpp says why)
  estimator_restart_lead: 0.2  # [s] as Mercury
  swing_duration_adaptation: 0.0  # [-] chosen: 0, as Mercury
  safety:
    damping: 36.0             # [N m s/rad] chosen: Mercury's 5 scaled by the weight (7.2)
    max_consecutive_qp_failures: 10  # [-] chosen: 10 ms at 1000 Hz
  fall:                       # when a run counts a fall
    min_base_height: 0.6      # [m] chosen: 0.27 m below the 0.872 m walking height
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
    # [N/m], [N s/m] per point, chosen as Valkyrie's: the 146.6 kg robot on 8
    # points sinks 0.18 mm; about critical damping (2 sqrt(8 k m) / 8 = 8.6e3)
    stiffness: 1.0e6
    damping: 1.0e4
    sole: corners             # chosen: the ankles push the centre of pressure to the sole's edges, where a patch would pivot about its centre (lib/sim/sim_params.hpp)
    max_points_per_geom: 4    # [-] box-plane gives at most 4
    switch_close_force: 100.0  # [N] chosen: 7 % of the weight, as Mercury's 10 %
    switch_open_force: 50.0    # [N] chosen
    extra_boxes:               # chosen: the upper torso with the backpack (CoM -0.09, 0, 0.3), so a fall lands on it
      - link: utorso
        size: [0.4, 0.5, 0.6]      # [m] full edges
        center: [-0.05, 0.0, 0.3]  # [m] in the utorso frame
  ankles:
    mode: damped              # paper Sec. III-D: damping only, URDF values (facts: 0.1)
    joints: [l_leg_aky, l_leg_akx, r_leg_aky, r_leg_akx]
    damped_stiffness: 0.0     # [N m/rad] 0: the paper's damping only
  actuators:
    mode: joint_torque        # no SEAs in the paper's humanoid simulation; URDF effort limits
    gear_ratio: 1.0           # [-] no transmission to model: the motor encoder reads the joint
    rotor_inertia: 0.0        # [kg m^2] not modelled
  servo:                      # low-level PD on the joint with the WBDC feed-forward; chosen
    kp: 2000.0                # [N m/rad] legs and waist, as Valkyrie: holds the 146.6 kg robot
    kd: 40.0                  # [N m s/rad] during the joint initialisation (PD only)
    # Per joint (actuated_joints order). The explicit PD at 1 kHz (h = 1 ms)
    # needs kd h / I and sqrt(kp / I) h well below 1; both are kept <= 0.2 with
    # I the joint's inertia with the base welded and the other joints free,
    # 1 / (A^-1)_jj of the URDF's mass matrix in the start posture (kg m^2):
    # back 2.4 / 10 / 9.9, shoulder shy 0.20, shx 0.49, elbow ely 0.021,
    # elx 0.088, wrist wry 0.0060, wrx 0.0026 (the 2.5 kg hand about its own
    # axis), leg hip 0.27-1.35, knee 0.36 (ankles: damped, no PD). Legs and
    # waist 2000/40; shoulders 1000/20, ely 300/3, elx 300/5, wry 100/1, wrx
    # 50/0.5 (arm damping ratios 0.45-0.7).
    kp_joint: [2000, 2000, 2000, 1000, 1000, 300, 300, 100, 50, 1000, 1000, 300, 300, 100, 50,
               2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000]  # [N m/rad]
    kd_joint: [40, 40, 40, 20, 20, 3, 5, 1, 0.5, 20, 20, 3, 5, 1, 0.5,
               40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40]  # [N m s/rad]
  imu:
    frame: pelvis             # the URDF has no IMU frame: the base link stands in (the oracle estimator reads ground truth)
  mocap:
    led_name_pattern: _led    # the URDF has no LED frames: no mocap estimator for Atlas
    occlusions: []
  model_mismatch:
    links: []                 # the controller's model exactly
  base_spring:                # Mercury's (facts) scaled by the weight ratio 7.2; chosen
    stiffness: 14400.0        # [N/m]
    damping: 2160.0           # [N s/m]
