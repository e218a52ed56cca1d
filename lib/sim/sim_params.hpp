#pragma once
// Parameters of the simulated robot and world: a robot file's `sim:` section
// (its field list is runner/sim_schema.hpp). Plain structs with defaults for
// Mercury; every number carries its unit and its source ("facts" =
// shared/reference/original-implementation-facts.md).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "terrain/height_grid.hpp"

namespace pab::sim {

// ODE world and solver.
struct WorldParams {
  double time_step = 1.0 / 1500.0;  // s; facts: controller and simulator at 1500 Hz
  double gravity = 9.81;            // m/s^2, along -z; standard gravity
  enum class Solver { Quick, Direct };
  // Direct: dWorldStep (exact LCP, O(n^3)); Quick: dWorldQuickStep (iterative
  // SOR, O(n) per iteration). For Mercury's 9 bodies the direct solver is both
  // exact and faster: 13 us per step against 35 us for QuickStep at 50
  // iterations (tests/bench/sim, CPU time on this machine), so it is the default.
  Solver solver = Solver::Direct;
  // QuickStep only: 20 iterations is ODE's default; W = 1.3 its default SOR.
  int quick_iterations = 20;
  double quick_sor = 1.3;
  // Joint constraint softness. ERP 0.2 is ODE's recommended value (removes 20 %
  // of a joint error per step); CFM 1e-9 keeps the LCP regular in double.
  double joint_erp = 0.2;    // [-]
  double joint_cfm = 1e-9;   // m/(N s) or rad/(N m s), ODE's CFM
  // Weld the base to the world (test benches, a robot hanging in its frame).
  bool fixed_base = false;
};

// Foot-ground contact (facts: box 0.2 x 0.01 x 0.01 m 0.018 m below the foot
// frame, friction 1.8, restitution 0; the box comes from the URDF <collision>).
struct ContactParams {
  double friction = 1.8;     // Coulomb coefficient, facts
  double restitution = 0.0;  // facts
  // Contact softness as a spring-damper per contact point, mapped to ODE's
  // ERP = h k / (h k + c), CFM = 1 / (h k + c) (ODE manual, "soft constraint");
  // at h = 1/1500 s: ERP = 0.0625, CFM = 4.7e-4 m/(N s).
  // k = 2e5 N/m: the 20.3 kg robot on 8 points (two flat soles, 4 box corners
  // each) sinks 0.12 mm, 0.25 mm on one foot: a rigid floor for the
  // controller, yet soft enough for a regular LCP at 1500 Hz.
  // c = 2e3 N s/m: critical damping of the robot on the 8 points would be
  // 2 sqrt(8 k m) / 8 = 1.4e3 N s/m per point; slightly overdamped, so
  // landings do not bounce (facts: restitution 0). Both chosen, not from the release.
  double stiffness = 2.0e5;   // N/m per contact point
  double damping = 2.0e3;     // N s/m per contact point
  int max_points_per_geom = 4;  // [-] ODE box-plane gives at most 4
  // How a box lying on a face (its four corners in contact with one surface,
  // along one normal: a sole, or a fallen robot's torso box) enters ODE's LCP:
  //  - Corners: one contact per corner, each with its friction pyramid (12 rows).
  //  - Patch: one contact at the corners' centroid with their four springs and
  //    dampers in parallel, a friction pyramid along the face's axes on the
  //    total load, and rolling and spin friction bounded at the face's half
  //    extents and friction times its half diagonal, times the load: the
  //    centre of pressure anywhere on the face, and the torsion of four
  //    corners with friction cones (their pyramids allow up to mu N times the
  //    half extents' sum), in 6 rows. Anything else in contact (an edge, a
  //    corner, a face over two terrain heights) stays corners.
  // Each bounded LCP row costs about 1 us of ODE's pivoting (docs/speed.md),
  // so Patch halves the contacts' cost; tests/unit/sim/contact_test.cpp holds
  // the two to the same statics, sliding and tipping thresholds.
  // Where they differ: the patch bounds sliding, rolling and spin apart, where
  // the corners share their friction between sliding and torsion; it has no
  // tilt stiffness (its rolling rows hold velocity, so a small tilt a landing
  // leaves stays, where the corners' springs level it); and at its moment
  // bound it pivots about the face's centre, not its edge, until the far
  // corners lift and the corners take over. A passive ankle passes the sole
  // little more than its weak spring's moment (Mercury: 0.02 N m/rad, facts),
  // far inside the bound (its 1 cm wide sole at 200 N: 1 N m); actuated ankles
  // reach it, so the humanoids' robot files choose Corners. Mercury's default:
  // Patch.
  enum class Sole : std::uint8_t { Corners, Patch };
  Sole sole = Sole::Patch;
  // Contact switch (the real robot's foot limit switch): closes when the foot's
  // normal force exceeds close_force, opens below open_force (hysteresis keeps a
  // grazing foot from chattering). 20 N is about 10 % of the robot weight.
  double switch_close_force = 20.0;  // N, chosen
  double switch_open_force = 10.0;   // N, chosen
  // Collision boxes beyond the URDF's (which has only the soles), so a robot
  // that falls lands on its body instead of sinking through the floor. They
  // are not feet: no switch, and their force is reported apart. Default: the
  // authors' simulator added a body cylinder (0.05 x 0.1 x 0.05); a box of the
  // torso's extent is used instead (chosen: 0.1 x 0.3 x 0.4 m centred 0.2 m above
  // the body origin, where the body CoM is).
  struct ExtraBox {
    std::string link;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();    // m, full edges
    Eigen::Vector3d center = Eigen::Vector3d::Zero();  // m, link frame
  };
  std::vector<ExtraBox> extra_boxes{{"body", Eigen::Vector3d(0.1, 0.3, 0.4), Eigen::Vector3d(0.0, 0.0, 0.2)}};
};

// The ankles the sim makes unactuated. Three modes, and `joints` means a
// different kind of URDF joint in each:
//  - Passive (Mercury): `joints` are FIXED URDF joints, welded in the
//    controller's model; the sim frees each into a pitch-roll universal joint
//    (yaw locked) with a spring-damper (facts: "ankles free to rotate,
//    spring-loaded: stiffness 0.02 N m/rad, damping 0.005 N m s/rad, rest angle
//    -0.5 rad"; the release's ankle was pitch only, so the roll axis gets the
//    same spring with rest angle 0). They are not actuated joints.
//  - Damped (Valkyrie, Atlas; paper Sec. III-D: "underactuation of the ankles
//    are simulated by adding only damping to the joint"): `joints` are REVOLUTE
//    URDF joints, hinges in both the controller's model and the sim, listed in
//    the actuated joints (they keep a command slot and encoders), but with no
//    actuator: the command for them is dropped and the only torque is
//    -d qdot with each joint's URDF <dynamics damping> d (facts: Valkyrie ankle
//    pitch 0.1, roll 0.3 N m s/rad, Atlas 0.1). Their motor encoder reads the
//    joint, with zero spring deflection and zero current. The spring, rest and
//    limit values below are not used (the URDF's joint limits are the stops).
//  - Welded: no ankle joint at all, the controller's model (foot fixed).
struct AnkleParams {
  enum class Mode { Passive, Welded, Damped };
  Mode mode = Mode::Passive;
  // Passive: fixed URDF joints; Damped: revolute URDF joints among the actuated ones.
  std::vector<std::string> joints{"r_ankle", "l_ankle"};
  // Passive only:
  double stiffness = 0.02;         // N m/rad, facts
  double damping = 0.005;          // N m s/rad, facts
  double pitch_rest = -0.5;        // rad, facts
  double roll_rest = 0.0;          // rad, chosen (symmetric foot)
  // Mechanical range, chosen: a passive foot swings freely but stays a foot.
  // Wider than any walking angle (the rest pitch -0.5 rad plus the legs'
  // swing), narrow enough that a foot cannot fold flat against its shank.
  double pitch_limit = 1.2;  // rad, |pitch| <= limit
  double roll_limit = 0.6;   // rad, |roll| <= limit
  // Damped only: a centring spring toward the foot square to the shank
  // (joint angle 0), beside the URDF damping. 0 is the paper's humanoid
  // ankle, damping only; a spring-loaded passive ankle, as Mercury's, keeps a
  // swing foot from hanging by its own weight.
  double damped_stiffness = 0.0;  // N m/rad
};

// The actuators of the actuated joints (sim.ankles' damped joints excepted).
//  - SeriesElastic (Mercury): a Meka SEA per joint, same values for all six
//    Mercury joints: the command is a motor current (ActuatorCommand::motor_current).
//  - JointTorque (Valkyrie, Atlas: torque-controlled joints, no SEAs in the
//    paper's simulation): the command ActuatorCommand::joint_torque is applied
//    to the joint as it is, clamped at the joint's URDF <limit effort>; no
//    motor, gear, current or servo rate. gear_ratio only scales the motor
//    encoder (motor_position reads gear_ratio x joint angle, quantised at
//    motor_counts_per_rev); the other figures below are unused.
//  - IdealTorque (tests, the controller's model exactly): like JointTorque
//    without the effort clamp.
struct ActuatorParams {
  enum class Mode { SeriesElastic, IdealTorque, JointTorque };
  Mode mode = Mode::SeriesElastic;
  double gear_ratio = 102.92;      // motor rad per joint rad, facts
  double torque_constant = 0.217;  // N m/A, facts
  double efficiency = 0.85;        // [-] facts (applied to the motor torque both ways)
  double current_limit = 3.0;      // A, facts
  double servo_rate = 1000.0;      // Hz, facts: current commands are held for 1 ms
  // Rotor inertia, not in the release: 5e-6 kg m^2 is a 100-200 W brushless
  // motor of the Maxon EC-4pole 30 class (3.3e-6) plus the ball-screw/pulley,
  // i.e. 0.053 kg m^2 reflected through 102.92^2, about a shank about its knee.
  // > 0 for SeriesElastic; the torque modes have no rotor (0 allowed, so a
  // robot file can say so and the controller's model adds none).
  double rotor_inertia = 5.0e-6;   // kg m^2, motor side
  double rotor_damping = 0.0;      // N m s/rad, motor side viscous friction, chosen: no source gives
                                   // it; the SEA spring damping and the servo's Kd carry the damping
  // Spring, not in the release: Meka's SEA springs are a few hundred to a few
  // thousand N m/rad at the joint; 1500 N m/rad deflects 0.04 rad at the 57 N m
  // the 3 A current limit allows, and puts the locked-joint rotor resonance at
  // sqrt(k / (J N^2)) = 168 rad/s (27 Hz), a typical SEA bandwidth.
  double spring_stiffness = 1500.0;  // N m/rad, joint side
  // Spring (plus transmission) damping: about 0.1 of critical for that mode.
  double spring_damping = 2.0;       // N m s/rad, joint side
};

// Motor encoder, joint absolute encoder and spring-deflection sensor.
struct EncoderParams {
  // Motor incremental encoder: 4096 counts/rev (a 1024-line quadrature encoder),
  // i.e. 1.5e-5 rad at the joint through 102.92. Chosen.
  int motor_counts_per_rev = 4096;
  // Joint absolute encoder: 14 bit (magnetic absolute encoder class), 3.8e-4 rad. Chosen.
  int joint_counts_per_rev = 16384;
  // Spring deflection sensor: 16 bit per rev (9.6e-5 rad, 0.14 N m at 1500 N m/rad). Chosen.
  int deflection_counts_per_rev = 65536;
};

// IMU: STIM-300 class (facts: the real robot carries a STIM-300), at the URDF
// frame `imu`. Datasheet figures: gyro angular random walk 0.15 deg/sqrt(h),
// bias instability 0.5 deg/h; accelerometer velocity random walk
// 0.07 m/s/sqrt(h), bias instability 0.05 mg. White noise per sample is
// density * sqrt(sample rate); sampled every sim step.
struct ImuParams {
  std::string frame = "imu";
  double gyro_noise_density = 4.363e-5;   // rad/s/sqrt(Hz) = 0.15 deg/sqrt(h) / 60
  double accel_noise_density = 1.167e-3;  // m/s^2/sqrt(Hz) = 0.07 m/s/sqrt(h) / 60
  // Turn-on bias, drawn once per seed: residual after factory calibration,
  // chosen about 20x the bias instability (not a datasheet value).
  double gyro_bias_sigma = 4.85e-5;   // rad/s (10 deg/h)
  double accel_bias_sigma = 9.81e-3;  // m/s^2 (1 mg)
  // Bias random walk, modelling the bias instability over a 10 s experiment.
  double gyro_bias_walk = 2.4e-6;   // rad/s/sqrt(s) (0.5 deg/h per sqrt(s), chosen)
  double accel_bias_walk = 4.9e-4;  // m/s^2/sqrt(s) (0.05 mg per sqrt(s), chosen)
};

// One occlusion window of one LED.
struct OcclusionWindow {
  std::string led;   // URDF frame name
  double start = 0;  // s
  double duration = 0;  // s
};

// Motion capture (PhaseSpace-class active LEDs).
struct MocapParams {
  // LEDs: URDF frames whose name contains this (facts: 13 LEDs).
  std::string led_name_pattern = "_led";
  // Column order of the LEDs (robot.yaml order); empty: every frame matching
  // the pattern, sorted by name.
  std::vector<std::string> leds;
  double noise_sigma = 0.002;     // m per axis; facts: "MoCap accuracy 2 mm"
  double packet_period = 0.002;   // s; facts: packets every 2 ms
  // Latency from capture to delivery: not in the release; 4 ms is two packets,
  // typical of a 500 Hz active-marker system over the network. Chosen.
  double latency = 0.004;         // s
  // Facts: the authors' simulator hid two leg markers in three 0.5 s windows.
  // Chosen: one foot LED per leg, three windows 1.5 s apart from 1.5 s after
  // the 4.5 s release, so the filter meets occlusion while walking.
  std::vector<OcclusionWindow> occlusions{
      {"r_led3", 6.0, 0.5}, {"l_led3", 6.0, 0.5},
      {"r_led3", 7.5, 0.5}, {"l_led3", 7.5, 0.5},
      {"r_led3", 9.0, 0.5}, {"l_led3", 9.0, 0.5}};
};

// Differences between the simulated robot and the controller's model.
struct LinkMismatch {
  std::string link;
  Eigen::Vector3d com_offset = Eigen::Vector3d::Zero();  // m, added to the URDF CoM (link frame)
  double mass_scale = 1.0;  // [-] scales mass and inertia (same shape, other density); facts: the
                            // authors' simulator changed only the body CoM, not the masses
};

struct ModelMismatch {
  // Facts: the authors' simulator had the body CoM at x = -0.02 m instead of
  // the controller model's 0.00347 m.
  std::vector<LinkMismatch> links{{"body", Eigen::Vector3d(-0.02347, 0.0, 0.0), 1.0}};
};

struct SimParams {
  WorldParams world;
  ContactParams contact;
  AnkleParams ankles;
  ActuatorParams actuators;
  EncoderParams encoders;
  ImuParams imu;
  MocapParams mocap;
  ModelMismatch model_mismatch;
  // Order of the actuated joints in commands and readings; empty = URDF tree order.
  std::vector<std::string> joint_order;
  // Order of the feet (links with URDF collision boxes) in readings; pab::SensorData
  // has (right, left). Feet not listed follow in tree order.
  std::vector<std::string> foot_order{"r_foot", "l_foot"};
  std::uint64_t seed = 1;  // all sensor noise derives from it
  // Ground above the floor z = 0 (lib/terrain, e.g. from an OctoMap); null:
  // the flat floor. Shared, read-only: seeds of one run use the same map.
  std::shared_ptr<const terrain::HeightGrid> terrain;

  // Every inconsistency found, one sentence each ("sim.contact.stiffness must be
  // > 0 (N/m), got -1"); empty when valid. Checks names against the URDF elsewhere.
  std::vector<std::string> validate() const;
  // Throws std::invalid_argument listing all of validate()'s problems.
  void validateOrThrow() const;
};

// The controller's model exactly: no mismatch, welded ankles, ideal torques,
// noise-free sensors (quantisation kept). For tests and oracle runs.
SimParams idealParams();

}  // namespace pab::sim
