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
  transition: 0.03            # [s] (facts)
  swing: 0.33                 # [s] (facts; paper: 2.7 steps/s)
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
    joint_cfm: 1.0e-9         # [-] keeps the LCP regular in double precision
  contact:
    friction: 1.8             # [-] facts
    restitution: 0.0          # [-] facts
    stiffness: 2.0e5          # [N/m] per point, chosen: 0.12 mm sink standing on 8 points
    damping: 2.0e3            # [N s/m] per point, chosen: slightly over critical, no bounce
    max_points_per_geom: 4    # [-] box-plane gives at most 4
    switch_close_force: 20.0  # [N] contact switch closes (about 10 % of the weight), chosen
    switch_open_force: 10.0   # [N] and opens (hysteresis), chosen
    extra_boxes:              # so a falling robot lands on its torso (facts: the authors' body cylinder)
      - link: body
        size: [0.1, 0.3, 0.4]     # [m] the torso's extent, chosen
        center: [0.0, 0.0, 0.2]   # [m] around the body CoM
  ankles:
    mode: passive             # spring-loaded pitch-roll joint, yaw locked
    joints: [r_ankle, l_ankle]  # fixed in the URDF (the controller's model)
    stiffness: 0.02           # [N m/rad] facts
    damping: 0.005            # [N m s/rad] facts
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
    rotor_damping: 0.0        # [N m s/rad] motor side, chosen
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
    occlusions:               # facts: the release hid leg markers in 0.5 s windows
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
        mass_scale: 1.0
  base_spring:                # holds the base in x-y until timing.release_time
    stiffness: 2000.0         # [N/m] facts
    damping: 300.0            # [N s/m] facts
