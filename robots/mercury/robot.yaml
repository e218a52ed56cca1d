# Mercury: the passive-ankled biped of the paper (Kim et al. 2018, Sec. II).
# Data only; the schema is in experiments/README.md ("Robot files").
# Every value: unit, source. "facts" = shared/reference/original-implementation-facts.md.
name: mercury
urdf: mercury.urdf            # relative to this file
# Actuated joint order of every joint vector (facts: "Actuated order").
actuated_joints: [r_abduction, r_hip, r_knee, l_abduction, l_hip, l_knee]
feet: [r_foot, l_foot]        # point-contact foot frames, right then left (facts)
planner:
  gravity: 9.81               # [m/s^2] standard gravity
  height: 0.89                # [m] CoM height of the LIP = lift-up body height (facts: "Timing")
  t_prime: [0.18, 0.18]       # [s] velocity-reversal time (x, y), paper Table I
  kappa: [0.12, 0.09]         # [-] bias toward the target (x, y), paper Table I
  target: [0, 0]              # [m] balance around the world origin (paper Sec. IV-A)
  limits:
    x_min: -0.35              # [m] landing relative to the stance foot (facts: "Planner")
    x_max: 0.35               # [m] (facts)
    y_min: 0.08               # [m] toward the swing side (facts)
    y_max: 0.45               # [m] toward the swing side (facts)
    max_com_velocity: 1.3     # [m/s] CoM velocity limit (facts)
timing:
  control_rate: 1500          # [Hz] controller and simulator (facts: "Timing")
  init_duration: 1.3          # [s] joint-position initialisation (facts)
  lift_duration: 2.0          # [s] lift-up to body height (facts)
  release_time: 4.5           # [s] virtual-spring release (facts)
  double_support: 0.01        # [s] (facts)
  transition: 0.03            # [s] before lift-off (facts)
  touchdown_transition: 0.03  # [s] after touch-down (facts); the paper's Sec. VI phase list has none
  swing: 0.33                 # [s] (facts); the nominal cycle 0.01 + 0.03 + 0.33 + 0.03 s is 2.5 steps/s
                              # (paper: 2.7); swings ending at touch-down make it 2.7-2.8 in the closed loop
# The walking controller (paper Sec. III; the same code serves every robot).
# Values from the paper and the facts file, or chosen where they are silent
# (control/walking_controller_params.cpp and the headers it names say why).
controller:
  base_frame: body
  right_leg:
    joints: [r_abduction, r_hip, r_knee]  # hip to foot
    foot: r_foot
    contact: point            # passive ankle: a 3-D force, no moment
    contact_point: [0.0, 0.0, 0.0]  # [m] at the foot (ankle) frame
    abduction: r_abduction    # Eq. 31 roll correction
    hip: r_hip                # Eq. 31 pitch correction
  left_leg:
    joints: [l_abduction, l_hip, l_knee]
    foot: l_foot
    contact: point
    contact_point: [0.0, 0.0, 0.0]  # [m] at the foot (ankle) frame
    abduction: l_abduction
    hip: l_hip
  joint_limits:               # actuated_joints order (facts)
    position_min: [-0.27, -1.5, 0.0, -0.27, -1.5, 0.0]        # [rad]
    position_max: [0.27, 1.5, 2.0, 0.27, 1.5, 2.0]            # [rad]
    torque_min: [-150.0, -100.0, -200.0, -150.0, -100.0, -200.0]  # [N m]
    torque_max: [150.0, 100.0, 100.0, 150.0, 100.0, 100.0]        # [N m]
  posture_tasks:              # stance IK rows (paper Sec. III-A: height, roll, pitch)
    - {frame: body, axis: height}
    - {frame: body, axis: roll}
    - {frame: body, axis: pitch}
  ik_threshold_double_support: 1.0e-5  # [-] facts
  ik_threshold_single_support: 1.0e-7  # [-] facts
  leg_ik:
    tolerance: 1.0e-6         # [m] facts
    max_iterations: 50        # [-] chosen
    max_step: 0.3             # [rad] chosen: no jump to the other knee branch
    threshold: 1.0e-7         # [-] as single support
  swing_targets:
    landing_offset_x: -0.07   # [m] facts: from the base (the paper's text: from the stance foot;
    landing_offset_y: 0.13    # [m] facts   so placed, case 2 and the oracle fall at step 5, docs/case1-case2.md)
    swing_height: 0.1         # [m] facts
    landing_height: stance_foot  # [-] the paper's (stance_touchdown: an ablation, docs/case1-case2.md)
  swing_adjustment:           # Eq. 31, per radian of tilt (facts: -2.0 / -3.0 on quaternion parts)
    mode: eq31                # [-] the paper's Eq. 31 (leg_ik: an ablation, robots/mercury-leg-ik)
    k_roll: -1.0              # [-] the release's gain per radian
    k_pitch: -1.0             # [-] pure kinematic compensation (walking_controller_params.cpp)
  gains:                      # WBDC joint tasks
    stance: {kp: 300.0, kd: 10.0}      # [1/s^2, 1/s] facts: stance Kp 300; Kd chosen where the swing's and the transition's ranges meet
    swing: {kp: 300.0, kd: 12.0}       # [1/s^2, 1/s] facts: Kp 250-400, Kd 10-15
    transition: {kp: 250.0, kd: 8.0}   # [1/s^2, 1/s] facts: Kp 200-300, Kd 5-10
  wbdc:
    relaxation_weight: 100.0       # [1/(m/s^2 or rad/s^2)^2] facts
    tangential_force_weight: 1.0   # [1/N^2] facts
    normal_force_weight: 0.001     # [1/N^2] facts
    moment_weight: 1.0             # [1/(N m)^2] facts (surface contacts only)
    friction_coefficient: 0.3      # [-] facts
    transition_friction_coefficient: 0.5  # [-] facts: "0.5 in the transition contact" (both feet, lift-off and touch-down)
    sole_half_length: 0.08         # [m] facts (surface contacts only)
    sole_half_width: 0.05          # [m] facts (surface contacts only)
    torque_limits: false           # [-] the paper's Eq. 9-10 (true: an ablation, docs/humanoids.md)
  force_bounds:
    lift_up_start: 10.0       # [N] facts
    lift_up_end: 200.0        # [N] facts
    transition_high: 90.0     # [N] facts
    transition_low: 10.0      # [N] facts
    support: 400.0            # [N] chosen: twice the weight
  min_swing_fraction_for_contact: 0.5  # [-] chosen: the target is planned at half swing
  first_swing: right          # chosen; either works
  start_posture:
    leg_height: 0.787         # [m] chosen: 0.08 m below the walking height
    foot_x: 0.0               # [m] chosen: under the model's CoM
    foot_y: 0.13              # [m] facts: the default landing offset
  body_height: 0.89           # [m] facts
  foot_frame_height: 0.023    # [m] the URDF's contact box below the foot frame
  landing_ik_at_predicted_base: true  # chosen (walking_controller_params.hpp)
  estimator_restart_lead: 0.2  # [s] chosen
  swing_duration_adaptation: 0.0  # [-] chosen: 0, as the release
  safety:
    damping: 5.0              # [N m s/rad] chosen
    max_consecutive_qp_failures: 15  # [-] chosen: 10 ms at 1500 Hz
  fall:                       # when a run counts a fall
    min_base_height: 0.6      # [m] chosen: 0.29 m below the 0.89 m walking height, further than any crouch of the start-up (0.81 m)
    max_tilt: 0.5             # [rad] the project's fall definition (roll or pitch beyond 0.5 rad)
# State estimation (paper Sec. V-B; lib/estimation/estimator_params.hpp says
# why each value). Its frames come from the rest of this file: joints from
# actuated_joints, feet from feet, the IMU and LEDs from sim.imu and sim.mocap.
estimator:
  alignment_samples: 150      # [-] 0.1 s of still accelerometer for the initial tilt, chosen
  initial_yaw: 0.0            # [rad] the start heading is world x
  mocap:
    led_sigma: 0.002          # [m] paper: MoCap accuracy 2 mm
    orientation_sigma: 0.002  # [rad] chosen: above the gyro drift over a run
    kinematic_velocity_sigma: 2.0  # [m/s] chosen: coloured 0.3 m/s over 0.03 s, per tick
    acceleration_psd: 0.003   # [m^2/s^3] chosen; balances for 0.001-0.01 (measured)
    initial_position_sigma: 1.0   # [m] chosen
    initial_velocity_sigma: 0.1   # [m/s] chosen: starts still
    history_ticks: 96         # [-] 64 ms at 1500 Hz, 16x the MoCap latency
# The simulated Mercury (backend sim). Every value is lib/sim's default
# (lib/sim/sim_params.hpp has the reasoning); written out so the robot is all
# here. The time step is 1 / timing.control_rate, the joint and foot orders
# are actuated_joints and feet.
sim:
  world:
    gravity: 9.81             # [m/s^2] along -z
    solver: direct            # dWorldStep: exact, and faster than QuickStep for 9 bodies (tests/bench/sim)
    quick_iterations: 20      # [-] QuickStep only: ODE's default
    quick_sor: 1.3            # [-] QuickStep only: ODE's default
    joint_erp: 0.2            # [-] ODE's recommended joint error reduction
    joint_cfm: 1.0e-9         # [m/(N s) or rad/(N m s), ODE's CFM] keeps the LCP regular in double precision
  contact:
    friction: 1.8             # [-] facts
    restitution: 0.0          # [-] facts
    stiffness: 2.0e5          # [N/m] per point, chosen: 0.12 mm sink standing on 8 points
    damping: 2.0e3            # [N s/m] per point, chosen: slightly over critical, no bounce
    sole: patch               # chosen: a flat sole as one contact in half the LCP rows, its centre of pressure bounded to the sole; the passive ankles keep its moment far inside the bound (lib/sim/sim_params.hpp)
    max_points_per_geom: 4    # [-] box-plane gives at most 4
    switch_close_force: 20.0  # [N] contact switch closes (about 10 % of the weight), chosen
    switch_open_force: 10.0   # [N] and opens (hysteresis), chosen
    extra_boxes:              # so a falling robot lands on its torso (robot-models.md: the authors' sim adds a body cylinder)
      - link: body
        size: [0.1, 0.3, 0.4]     # [m] the torso's extent, chosen
        center: [0.0, 0.0, 0.2]   # [m] around the body CoM
  ankles:
    mode: passive             # spring-loaded pitch-roll joint, yaw locked (paper Fig. 1: passive ankles,
                              # yaw limited; the release's sim had pitch only)
    joints: [r_ankle, l_ankle]  # fixed in the URDF (the controller's model)
    stiffness: 0.02           # [N m/rad] facts (pitch; roll chosen the same)
    damping: 0.005            # [N m s/rad] facts (pitch; roll chosen the same)
    pitch_rest: -0.5          # [rad] facts
    roll_rest: 0.0            # [rad] chosen: symmetric foot
    pitch_limit: 1.2          # [rad] mechanical range, chosen
    roll_limit: 0.6           # [rad] mechanical range, chosen
  actuators:                  # Meka SEA, all six joints
    mode: series_elastic
    gear_ratio: 102.92        # [-] facts
    torque_constant: 0.217    # [N m/A] facts
    efficiency: 0.85          # [-] facts
    current_limit: 3.0        # [A] facts
    servo_rate: 1000.0        # [Hz] facts: current commands held for 1 ms
    rotor_inertia: 5.0e-6     # [kg m^2] motor side, chosen (EC-4pole 30 class plus screw)
    rotor_damping: 0.0        # [N m s/rad] motor side, chosen: no source gives the motors' viscous friction; the SEA spring damping and the servo's Kd carry the damping
    spring_stiffness: 1500.0  # [N m/rad] chosen: 0.04 rad at the 57 N m current limit
    spring_damping: 2.0       # [N m s/rad] chosen: about 0.1 of critical
  servo:                      # the paper's low-level PD on the motor encoder
    kp: 300.0                 # [N m/rad] chosen (control/low_level_controller.hpp)
    kd: 10.0                  # [N m s/rad] chosen
  encoders:
    motor_counts_per_rev: 4096        # [-] 1024-line quadrature, chosen
    joint_counts_per_rev: 16384       # [-] 14-bit absolute, chosen
    deflection_counts_per_rev: 65536  # [-] 16-bit, chosen
  imu:                        # STIM-300 class (facts: the robot carries one)
    frame: imu
    gyro_noise_density: 4.363e-5   # [rad/s/sqrt(Hz)] 0.15 deg/sqrt(h), datasheet
    accel_noise_density: 1.167e-3  # [m/s^2/sqrt(Hz)] 0.07 m/s/sqrt(h), datasheet
    gyro_bias_sigma: 4.85e-5       # [rad/s] 10 deg/h turn-on bias, chosen
    accel_bias_sigma: 9.81e-3      # [m/s^2] 1 mg, chosen
    gyro_bias_walk: 2.4e-6         # [rad/s/sqrt(s)] chosen
    accel_bias_walk: 4.9e-4        # [m/s^2/sqrt(s)] chosen
  mocap:
    led_name_pattern: _led    # the URDF's LED frames (facts: 13 LEDs)
    leds: []                  # column order: the matching frames sorted by name
    noise_sigma: 0.002        # [m] facts: MoCap accuracy 2 mm
    packet_period: 0.002      # [s] facts: packets every 2 ms
    latency: 0.004            # [s] chosen: two packets
    occlusions:               # [s] start, duration; facts: the release hid leg markers in 0.5 s windows;
                              # chosen: one foot LED per leg, three windows 1.5 s apart from 1.5 s
                              # after the release, so the filter meets occlusion while walking
      - {led: r_led3, start: 6.0, duration: 0.5}
      - {led: l_led3, start: 6.0, duration: 0.5}
      - {led: r_led3, start: 7.5, duration: 0.5}
      - {led: l_led3, start: 7.5, duration: 0.5}
      - {led: r_led3, start: 9.0, duration: 0.5}
      - {led: l_led3, start: 9.0, duration: 0.5}
  model_mismatch:
    links:                    # facts: the authors' simulator had the body CoM at x = -0.02 m
      - link: body
        com_offset: [-0.02347, 0.0, 0.0]  # [m] from the URDF's 0.00347
        mass_scale: 1.0                   # [-] facts: the authors' simulator changed only the body CoM, not the masses
  base_spring:                # holds the base in x-y until timing.release_time
    stiffness: 2000.0         # [N/m] facts
    damping: 300.0            # [N s/m] facts
