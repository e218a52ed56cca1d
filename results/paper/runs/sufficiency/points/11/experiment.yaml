# lip-case2, fully resolved from:
#   <embedded:experiments/lip-case2.yaml>
#   --set noise.distribution=extreme
#   --set log.seeds=0
#   --set expect.min_steps=~
#   --set expect.min_survival_rate=~
#   --set expect.max_lateral_velocity=~
#   --set expect.ball_inside_feasible=~
#   --set noise.delta_max=0.02
#   --set noise.eta_max=0
# robot defaults: robots/mercury/robot.yaml
name: lip-case2  # name in the outputs (run directory, summary.json); default the file's name, so a run directory's experiment.yaml keeps its experiment's; not inherited by `extends`
description: "LIP, paper case 2 errors (delta 0.002, eta 0.015): balances"  # one line for `pab list`
robot: robot.yaml  # robot name (robots/<name>/robot.yaml)
backend: lip  # what runs the experiment (`pab list` shows the backends)
seed: 1  # first random seed, at most 2^63 - 1; seed k of M uses seed + k (--seed overrides)
seeds: 100  # number of seeds M (independent error realisations)
steps: 1000  # footsteps per seed N
planner:  # LIP velocity-reversal planner (default: the robot's)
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
lip:  # footstep-level LIP model (backend lip)
  step_period: 0.33  # [s] time between foot switches T (default: the robot's timing.swing)
  step_limit: 0.4  # [m] largest feasible step |p - x| per axis; beyond it the robot falls (paper Sec. IV-B: 0.4)
  initial_position: [0, 0.05]  # [m] CoM position relative to the target at the first switch (x, y)
  initial_velocity: [0, 0]  # [m/s] CoM velocity at the first switch (x, y)
  skip_steps: 0  # first switches left out of the position, velocity and step statistics of every seed
noise:  # bounded observation and landing errors (Eq. 19-20)
  delta_max: 0.02  # [m, m/s] observation error bound |delta| (Eq. 20); the state is (position, velocity)
  eta_max: 0  # [m] landing error bound |eta| (Eq. 20)
  distribution: extreme  # how errors are drawn within the bounds, independently per step and axis
log:  # what log.csv holds
  seeds: 0  # how many seeds (from the first) log every step to log.csv; metrics cover all
  trace_every: 0  # [ticks] backend sim: trace.csv (true, estimated, kinematic base state) every this many ticks for the logged seeds; 0 none
  trace_dynamics: false  # backend sim: trace.csv also has the true base orientation, whole-body CoM, centroidal angular momentum, foot positions and ground forces (what tests the LIP), and where the commanded joints put the feet on the true base
sim:  # closed loop on the ODE simulator (backend sim)
  estimator: mocap  # state estimator: kinematics (case 1), mocap (case 2), oracle (the true base state, tests only)
  swing_adjustment: true  # swing-leg trajectory adjustment of paper Eq. 31
  skip_steps: 10  # first steps left out of the landing and velocity statistics
  terrain:  # the ground (lib/terrain): flat floor, generated OctoMap bumps or an OctoMap file
    kind: flat  # flat (the floor z = 0), bumps (generated OctoMap) or file (an OctoMap .bt)
    file: ""  # kind file: OctoMap binary map (.bt), relative to the experiment file naming it (to the working directory in --set)
    resolution: 0.01  # [m] kind bumps: voxel edge
    tile: 0.1  # [m] kind bumps: tile edge, whole voxels
    max_height: 0.01  # [m] kind bumps: highest tile, whole voxels (levels 0, r, 2r, ... equally likely)
    extent: 2  # [m] kind bumps: tiles cover [-extent/2, extent/2]^2
    clear_half_width: 0.3  # [m] kind bumps: tiles within this of the origin stay flat (start-up)
    seed: 1  # kind bumps: tile heights
  release_push:  # a seeded random push on the base at the release (the initial perturbation of each seed)
    impulse: 0  # [N s] largest horizontal impulse on the base at the release; each seed draws its direction and a magnitude in [0, impulse] (0: no push)
    duration: 0.1  # [s] the push is a constant force over this time from the release
  hold_base: false  # the start-up's virtual spring keeps holding the base in x-y after the release: the robot steps held (a bring-up stage); false: released, as the paper
  terrain_aware: false  # the controller knows the terrain map: each landing at the map's height (control/ground_map.hpp); false: blind, as the paper's robot
hardware:  # closed loop on a robot over UDP (backend hardware; `pab bridge` emulates one)
  estimator: mocap  # state estimator: kinematics (case 1) or mocap (case 2); oracle needs a simulator
  swing_adjustment: true  # swing-leg trajectory adjustment of paper Eq. 31
  skip_steps: 10  # first steps left out of the landing and velocity statistics
  host: "127.0.0.1"  # the robot's bridge: IPv4 address or host name
  port: 7700  # the bridge's UDP port
  local_port: 0  # our UDP port; 0: any free one
  timeout: 0.1  # [s] watchdog: no sensor packet for this long ends the run (link lost); longer than one control period
  connect_timeout: 5  # [s] how long to wait for the robot's first answer before giving up (nothing is written)
  hello_period: 0.1  # [s] hello resent this often until the robot answers
  resend_periods: 3  # [ticks] control periods without a sensor packet before the last command is sent again (same sequence: a lost datagram)
expect:  # what the run must show; `pab run` exits 1 if any fails
  min_steps: ~  # every seed completes at least this many steps
  min_survival_rate: ~  # fraction of seeds that never exceed the step limit, at least
  max_survival_rate: ~  # fraction of seeds that survive, at most (a case that must fail)
  max_lateral_velocity: ~  # [m/s] max |y velocity| at the switches of surviving steps, at most
  max_typical_window_lateral_velocity: ~  # [m/s] sim: the typical four-step phase path (Fig. 7b): median over every four consecutive switches after sim.skip_steps of their max |y velocity|, at most (worst seed)
  max_lateral_position: ~  # [m] max |y| at the switches of surviving steps, at most
  max_step: ~  # [m] largest |p - x| over all steps and axes, at most
  ball_inside_feasible: ~  # the Eq. 30 uncertainty ball (lateral axis) lies inside the feasible set: true or false
  min_fall_step: ~  # sim: every seed that fell did so at this step or later (fails if none fell)
  max_fall_step: ~  # sim: every seed that fell did so by this step (fails if none fell)
  min_peak_lateral_velocity: ~  # [m/s] sim: peak |y velocity| through the completed steps, at least (worst seed: smallest)
  min_lateral_estimation_error: ~  # [m] sim: max |estimated - true base y| through the completed steps, at least (smallest over seeds)
  max_lateral_estimation_error: ~  # [m] sim: max |estimated - true base y| through the completed steps, at most (largest over seeds)
  min_median_landing_error: ~  # [m] sim: median landing error, at least (smallest over seeds)
  max_median_landing_error: ~  # [m] sim: median landing error, at most (largest over seeds)
  min_median_landing_error_within_reach: ~  # [m] sim: median landing error of the steps before the first target beyond the leg's reach, at least (smallest over seeds)
  max_median_landing_error_within_reach: ~  # [m] sim: the same median, at most (largest over seeds)
  min_median_seed_landing_error_within_reach: ~  # [m] sim: the median seed's median landing error of the steps before the first target beyond reach, at least
  max_median_seed_landing_error_within_reach: ~  # [m] sim: the median seed's same median, at most
  min_touchdown_height_range: ~  # [m] sim: spread of the true foot heights at the touch-downs, at least (largest over seeds): the feet met the terrain
