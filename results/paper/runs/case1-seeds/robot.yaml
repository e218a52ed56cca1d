# robot mercury, fully resolved from: robots/mercury/robot.yaml
# its URDF: robots/mercury/mercury.urdf
# (for reading: a robot of your own `extends` it rather than copying this)
name: mercury  # robot name, as experiments refer to it; a file that extends a robot and sets none goes by its file's (robots/<dir>/robot.yaml: <dir>)
urdf: mercury.urdf  # URDF file, relative to robot.yaml
actuated_joints: [r_abduction, r_hip, r_knee, l_abduction, l_hip, l_knee]  # actuated joint order of every joint vector
feet: [r_foot, l_foot]  # foot contact frames (right, left)
planner:  # LIP planner defaults
  gravity: 9.81  # [m/s^2] gravitational acceleration
  height: 0.89  # [m] constant CoM height h of the LIP (the robot's walking height; Mercury: 0.89 m, facts file)
  t_prime: [0.18, 0.18]  # [s] velocity-reversal time t' (x, y), paper Table I
  kappa: [0.12, 0.09]  # bias toward the target (x, y), paper Table I (Eq. 16 sign)
  target: [0, 0]  # [m] world point the robot balances around (x, y)
  limits:  # kinematic step limits relative to the stance foot
    x_min: -0.35  # [m] most backward landing relative to the stance foot (facts file)
    x_max: 0.35  # [m] most forward landing relative to the stance foot (facts file)
    y_min: 0.08  # [m] least lateral distance toward the swing side (facts file)
    y_max: 0.45  # [m] most lateral distance toward the swing side (facts file)
    max_com_velocity: 1.3  # [m/s] predicted switching velocity clamp (facts file)
timing:  # walking state machine timings
  control_rate: 1500  # [Hz] controller and simulator rate
  init_duration: 1.3  # [s] joint-position initialisation
  lift_duration: 2  # [s] lift-up (contact transition) to body height
  release_time: 4.5  # [s] base released from the virtual spring
  double_support: 0.01  # [s] double-support phase of the walking loop
  transition: 0.03  # [s] contact transition before lift-off
  touchdown_transition: 0.03  # [s] contact transition after touch-down (facts: 0.03; the paper's phase list: none)
  swing: 0.33  # [s] swing phase; the LIP step period
controller:  # the walking controller (defaults: Mercury, control/walking_controller_params.cpp)
  base_frame: body  # URDF frame of the floating base
  right_leg:  # the right leg
    joints: [r_abduction, r_hip, r_knee]  # the leg's actuated joints, hip to foot
    foot: r_foot  # URDF link of the foot contact
    contact: point  # point: 3-D force (passive ankle); surface: 6-D wrench on a sole
    contact_point: [0, 0, 0]  # [m] point contact in the foot frame
    abduction: r_abduction  # joint Eq. 31 corrects for body roll
    hip: r_hip  # joint Eq. 31 corrects for body pitch
  left_leg:  # the left leg
    joints: [l_abduction, l_hip, l_knee]  # the leg's actuated joints, hip to foot
    foot: l_foot  # URDF link of the foot contact
    contact: point  # point: 3-D force (passive ankle); surface: 6-D wrench on a sole
    contact_point: [0, 0, 0]  # [m] point contact in the foot frame
    abduction: l_abduction  # joint Eq. 31 corrects for body roll
    hip: l_hip  # joint Eq. 31 corrects for body pitch
  joint_limits:  # safety-layer limits, in actuated_joints order
    position_min: [-0.27, -1.5, 0, -0.27, -1.5, 0]  # [rad] per actuated joint (facts)
    position_max: [0.27, 1.5, 2, 0.27, 1.5, 2]  # [rad] per actuated joint (facts)
    torque_min: [-150, -100, -200, -150, -100, -200]  # [N m] per actuated joint (facts)
    torque_max: [150, 100, 100, 150, 100, 100]  # [N m] per actuated joint (facts)
  posture_tasks:  # stance IK task rows J_b (Eq. 1-2; Mercury: body height, roll, pitch)
    - frame: body  # URDF frame the row controls
      axis: height  # height (world z), roll or pitch
    - frame: body  # URDF frame the row controls
      axis: roll  # height (world z), roll or pitch
    - frame: body  # URDF frame the row controls
      axis: pitch  # height (world z), roll or pitch
  ik_threshold_double_support: 1e-05  # stance IK singular value cut-off (facts: 1e-5)
  ik_threshold_single_support: 1e-07  # and in single support (facts: 1e-7)
  leg_ik:  # swing-leg IK (Newton)
    tolerance: 1e-06  # [m] foot position error (facts: 1e-6)
    max_iterations: 50  # Newton iterations (chosen)
    max_step: 0.3  # [rad] largest joint change per iteration (chosen)
    threshold: 1e-07  # singular value cut-off of the leg Jacobian
    orientation_tolerance: 1e-06  # [rad] surface feet: sole orientation error (chosen: 1e-6)
  swing_targets:  # default landing and retract points
    landing_offset_x: -0.07  # [m] default landing point from the base, forward (facts: -0.07)
    landing_offset_y: 0.13  # [m] and outward (facts: 0.13)
    swing_height: 0.1  # [m] above the ground at mid swing (facts: 0.1)
    landing_height: stance_foot  # the ground height the swing's landing aims at and its apex rises from: stance_foot (the paper: the stance foot frame as estimated now, on its loaded leg) or stance_touchdown (an ablation: the stance foot's estimated height when its contact switch closed, its leg unloaded; the current estimate before that)
  swing_adjustment:  # Eq. 31: how the swing leg follows the body's tilt
    mode: eq31  # eq31: the paper's gains on abduction and hip; leg_ik: the swing leg re-solved each tick so the foot stays where the upright-base trajectory puts it, height included (an ablation)
    k_roll: -1  # Eq. 31 K_phi, rad of abduction per rad of roll
    k_pitch: -1  # Eq. 31 K_psi, rad of hip per rad of pitch
  gains:  # WBDC joint task gains per phase
    stance:  # stance joints (facts: Kp 300)
      kp: 300  # [1/s^2] joint task stiffness (Eq. 9)
      kd: 10  # [1/s] joint task damping (Eq. 9)
    swing:  # swing leg (facts: Kp 250-400, Kd 10-15)
      kp: 300  # [1/s^2] joint task stiffness (Eq. 9)
      kd: 12  # [1/s] joint task damping (Eq. 9)
    transition:  # moving leg in a transition (facts: Kp 200-300, Kd 5-10)
      kp: 250  # [1/s^2] joint task stiffness (Eq. 9)
      kd: 8  # [1/s] joint task damping (Eq. 9)
  wbdc:  # whole-body dynamic controller QP (Eq. 9-10)
    relaxation_weight: 100  # [1/(m/s^2 or rad/s^2)^2] cost R on the task relaxation (facts: 100)
    tangential_force_weight: 1  # [1/N^2] cost on Fx, Fy (facts: 1)
    normal_force_weight: 0.001  # [1/N^2] cost on Fz (facts: 0.001)
    moment_weight: 1  # [1/(N m)^2] cost on surface-contact moments (facts: 1)
    friction_coefficient: 0.3  # friction pyramid (facts: 0.3)
    transition_friction_coefficient: 0.5  # the pyramid's in the lift-off and touch-down transitions, both feet (facts: Mercury 0.5; the humanoids' mu 0.3)
    sole_half_length: 0.08  # [m] surface contacts (facts: 0.08)
    sole_half_width: 0.05  # [m] surface contacts (facts: 0.05)
    torque_limits: false  # ablation: controller.joint_limits' torques as QP rows (the paper's Eq. 9-10 has none; false: clipped after the QP)
  force_bounds:  # normal-force bounds of the contact transitions
    lift_up_start: 10  # [N] both feet at the start of the lift-up (facts: 10)
    lift_up_end: 200  # [N] and at its end (facts: 200)
    transition_high: 90  # [N] moving foot, loaded end of a transition (facts: 90)
    transition_low: 10  # [N] moving foot, unloaded end (facts: 10)
    support: 400  # [N] a foot in full contact while walking (chosen: twice the weight)
  min_swing_fraction_for_contact: 0.5  # a contact switch ends the swing only after this fraction (chosen)
  first_swing: right  # leg of the first step
  start_posture:  # posture of the joint initialisation
    leg_height: 0.787  # [m] base origin above the foot frames before the lift-up (chosen)
    foot_x: 0  # [m] foot forward offset from the base (chosen)
    foot_y: 0.13  # [m] foot lateral offset from the base (facts: 0.13)
    joints: []  # start angles of joints outside the legs (default: the middle of each range)
  torso_joints: []  # joints outside the legs the stance IK moves by the posture tasks (a waist)
  passive_joints: []  # joints without an actuator (passive ankles): the WBDC gives them zero torque
  held_joints: []  # joints held at their start angle throughout (facts: humanoids' arms and neck)
  body_height: 0.89  # [m] base height target after the lift-up (facts: 0.89)
  foot_frame_height: 0.023  # [m] foot frame above the ground, sole flat
  landing_ik_at_predicted_base: true  # landing IK at the planner's predicted base (true) or the current one
  planner_state: base  # what the planner plans with: base (the paper, Sec. V-A) or alip (whole-body CoM, velocity from the angular momentum about the stance foot; an ablation)
  estimator_restart_lead: 0.2  # [s] estimator restart before the joint initialisation ends (chosen)
  swing_duration_adaptation: 0  # filter of the expected swing time toward measured ones (0: nominal)
  safety:  # safety layer
    damping: 5  # [N m s/rad] damping-mode torque per joint (chosen)
    max_consecutive_qp_failures: 15  # QP failures in a row before damping mode (chosen)
  fall:  # when a run counts the robot fallen (base pose, ground truth in sim, the estimate on hardware)
    min_base_height: 0.6  # [m] base origin height below which the run counts a fall (chosen: well below any crouch)
    max_tilt: 0.5  # [rad] |roll| or |pitch| of the base beyond which the run counts a fall (issue: 0.5)
estimator:  # state estimators (defaults: lib/estimation/estimator_params.hpp)
  alignment_samples: 150  # accelerometer samples averaged for the initial tilt (chosen: 0.1 s)
  initial_yaw: 0  # [rad] heading put on the world x axis at the start
  mocap:  # MoCap fusion Kalman filter (paper Sec. V-B)
    led_sigma: 0.002  # [m] LED noise per axis the filter assumes (paper: 2 mm)
    orientation_sigma: 0.002  # [rad] tilt error of the orientation that maps an LED to the base (chosen)
    kinematic_velocity_sigma: 2  # [m/s] per-tick noise of the kinematic velocity (chosen, coloured-error equivalent)
    acceleration_psd: 0.003  # [m^2/s^3] error density of the accelerometer prediction (chosen, measured range 0.001-0.01)
    initial_position_sigma: 1  # [m] kinematic start vs the MoCap frame (chosen)
    initial_velocity_sigma: 0.1  # [m/s] the robot starts still (chosen)
    history_ticks: 96  # filter history kept for delayed packets (chosen: 16x the latency)
sim:  # the simulated robot and world (backend sim; defaults: Mercury, lib/sim/sim_params.hpp)
  world:  # ODE world and solver (the time step is 1 / timing.control_rate)
    gravity: 9.81  # [m/s^2] gravitational acceleration, along -z
    solver: direct  # direct: dWorldStep (exact LCP); quick: dWorldQuickStep (iterative)
    quick_iterations: 20  # quick solver iterations (ODE default 20)
    quick_sor: 1.3  # quick solver over-relaxation (ODE default 1.3)
    joint_erp: 0.2  # joint error reduction per step (ODE's recommended 0.2)
    joint_cfm: 1e-09  # [m/(N s) or rad/(N m s)] joint constraint force mixing, keeps the LCP regular
  contact:  # foot-ground contact and the contact switches
    friction: 1.8  # Coulomb coefficient (facts: 1.8)
    restitution: 0  # bounce (facts: 0)
    stiffness: 2e+05  # [N/m] contact spring per point (chosen; ODE ERP/CFM from it)
    damping: 2000  # [N s/m] contact damper per point (chosen, slightly overdamped)
    sole: patch  # a box lying on a face: corners, one contact per corner (12 LCP rows); patch, one with rolling and spin friction (6 rows; the centre of pressure on the face, the corners' torsion; pivots about its centre at the moment bound)
    max_points_per_geom: 4  # contact points per collision pair (box-plane: 4)
    switch_close_force: 20  # [N] foot contact switch closes above this normal force
    switch_open_force: 10  # [N] and opens below this one (hysteresis)
    extra_boxes:  # collision boxes beyond the URDF's soles (a fallen robot lands on them)
      - link: body  # URDF link the box is fixed to
        size: [0.1, 0.3, 0.4]  # [m] full edge lengths (x, y, z)
        center: [0, 0, 0.2]  # [m] box centre in the link frame
  ankles:  # unactuated ankles: passive spring-loaded, or damped
    mode: passive  # passive: spring-loaded pitch-roll joint; welded: the controller model; damped: revolute ankles without actuator, URDF damping only (paper Sec. III-D)
    joints: [r_ankle, l_ankle]  # passive: the URDF's fixed ankle joints the sim frees; damped: revolute joints of actuated_joints whose command the sim drops
    stiffness: 0.02  # [N m/rad] ankle spring (facts: 0.02); this and the next five: passive only
    damping: 0.005  # [N m s/rad] ankle damper (facts: 0.005)
    pitch_rest: -0.5  # [rad] spring rest angle, pitch (facts: -0.5)
    roll_rest: 0  # [rad] spring rest angle, roll (chosen: symmetric foot)
    pitch_limit: 1.2  # [rad] mechanical range |pitch| <= limit (chosen)
    roll_limit: 0.6  # [rad] mechanical range |roll| <= limit (chosen)
    damped_stiffness: 0  # [N m/rad] damped only: centring spring toward the foot square to the shank (0: damping only, the paper)
  actuators:  # the actuators, every actuated joint alike: series-elastic, or joint torque
    mode: series_elastic  # series_elastic: motor, gear and spring; joint_torque: the command torque on the joint, clamped at the URDF effort; ideal_torque: unclamped, tests only
    gear_ratio: 102.92  # motor rad per joint rad (facts: 102.92); torque modes: scales the motor encoder only
    torque_constant: 0.217  # [N m/A] motor torque constant (facts: 0.217)
    efficiency: 0.85  # drivetrain efficiency (facts: 0.85)
    current_limit: 3  # [A] symmetric current clip (facts: 3)
    servo_rate: 1000  # [Hz] current commands held for 1 / rate (facts: 1 kHz)
    rotor_inertia: 5e-06  # [kg m^2] motor side (chosen, lib/sim/sim_params.hpp); > 0 for series_elastic, may be 0 otherwise
    rotor_damping: 0  # [N m s/rad] motor-side viscous friction (chosen)
    spring_stiffness: 1500  # [N m/rad] SEA spring, joint side (chosen, lib/sim/sim_params.hpp)
    spring_damping: 2  # [N m s/rad] SEA spring damping, joint side (chosen)
  servo:  # the low-level PD the paper runs on the motor encoder
    kp: 300  # [N m/rad] joint-side PD on the motor encoder (chosen, control/low_level_controller.hpp)
    kd: 10  # [N m s/rad] joint-side PD damping (chosen)
    kp_joint: []  # [N m/rad] joint_torque actuators: kp per actuated joint (empty: kp on all)
    kd_joint: []  # [N m s/rad] joint_torque actuators: kd per actuated joint (empty: kd on all)
  encoders:  # motor, joint and deflection encoders
    motor_counts_per_rev: 4096  # motor incremental encoder (chosen)
    joint_counts_per_rev: 16384  # joint absolute encoder (chosen)
    deflection_counts_per_rev: 65536  # spring deflection sensor (chosen)
  imu:  # IMU noise and bias
    frame: imu  # URDF frame of the IMU
    gyro_noise_density: 4.363e-05  # [rad/s/sqrt(Hz)] angular random walk (STIM-300 class)
    accel_noise_density: 0.001167  # [m/s^2/sqrt(Hz)] velocity random walk (STIM-300 class)
    gyro_bias_sigma: 4.85e-05  # [rad/s] turn-on bias, drawn per seed (chosen)
    accel_bias_sigma: 0.00981  # [m/s^2] turn-on bias, drawn per seed (chosen)
    gyro_bias_walk: 2.4e-06  # [rad/s/sqrt(s)] bias random walk (chosen)
    accel_bias_walk: 0.00049  # [m/s^2/sqrt(s)] bias random walk (chosen)
  mocap:  # motion capture LEDs
    led_name_pattern: _led  # LEDs are the URDF frames whose name contains this
    leds: []  # column order of the LEDs; empty: the matching frames sorted by name
    noise_sigma: 0.002  # [m] per axis (facts: 2 mm)
    packet_period: 0.002  # [s] between packets (facts: 2 ms)
    latency: 0.004  # [s] capture to delivery (chosen: 4 ms)
    occlusions:  # windows in which one LED is hidden (facts: the release hid leg markers)
      - led: r_led3  # URDF frame of the hidden LED
        start: 6  # [s] since the start of the run
        duration: 0.5  # [s] how long it stays hidden
      - led: l_led3  # URDF frame of the hidden LED
        start: 6  # [s] since the start of the run
        duration: 0.5  # [s] how long it stays hidden
      - led: r_led3  # URDF frame of the hidden LED
        start: 7.5  # [s] since the start of the run
        duration: 0.5  # [s] how long it stays hidden
      - led: l_led3  # URDF frame of the hidden LED
        start: 7.5  # [s] since the start of the run
        duration: 0.5  # [s] how long it stays hidden
      - led: r_led3  # URDF frame of the hidden LED
        start: 9  # [s] since the start of the run
        duration: 0.5  # [s] how long it stays hidden
      - led: l_led3  # URDF frame of the hidden LED
        start: 9  # [s] since the start of the run
        duration: 0.5  # [s] how long it stays hidden
  model_mismatch:  # how the simulated robot differs from the controller's model
    links:  # per-link differences from the controller's URDF (facts: body CoM x -0.02 m)
      - link: body  # URDF link of the simulated robot that differs
        com_offset: [-0.02347, 0, 0]  # [m] added to the URDF CoM, link frame
        mass_scale: 1  # scales mass and inertia
  base_spring:  # virtual spring holding the base until the release
    stiffness: 2000  # [N/m] x and y (facts: 2000)
    damping: 300  # [N s/m] x and y (facts: 300)
