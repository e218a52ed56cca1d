#pragma once
// Field lists (config/describe.hpp) for lib/sim's parameter structs: the
// `sim:` section of a robot file. lib/sim stays free of YAML; the defaults,
// units and sources are lib/sim's own (sim/sim_params.hpp), so a robot file
// that leaves a key out gets the value documented there. Three keys are not
// here because the robot file has them elsewhere: the time step is
// 1 / timing.control_rate, the joint order is actuated_joints, the foot
// order is feet; the noise seed is the experiment's.

#include <array>
#include <span>

#include "config/describe.hpp"
#include "control/low_level_controller.hpp"
#include "sim/sim_params.hpp"

namespace pab::sim {

constexpr std::array<config::EnumEntry<WorldParams::Solver>, 2> kSolverNames{
    {{WorldParams::Solver::Direct, "direct"}, {WorldParams::Solver::Quick, "quick"}}};
constexpr std::span<const config::EnumEntry<WorldParams::Solver>> enumEntries(WorldParams::Solver) {
  return kSolverNames;
}
constexpr std::array<config::EnumEntry<ContactParams::Sole>, 2> kSoleNames{
    {{ContactParams::Sole::Corners, "corners"}, {ContactParams::Sole::Patch, "patch"}}};
constexpr std::span<const config::EnumEntry<ContactParams::Sole>> enumEntries(ContactParams::Sole) {
  return kSoleNames;
}
constexpr std::array<config::EnumEntry<AnkleParams::Mode>, 3> kAnkleModeNames{
    {{AnkleParams::Mode::Passive, "passive"}, {AnkleParams::Mode::Welded, "welded"},
     {AnkleParams::Mode::Damped, "damped"}}};
constexpr std::span<const config::EnumEntry<AnkleParams::Mode>> enumEntries(AnkleParams::Mode) {
  return kAnkleModeNames;
}
constexpr std::array<config::EnumEntry<ActuatorParams::Mode>, 3> kActuatorModeNames{
    {{ActuatorParams::Mode::SeriesElastic, "series_elastic"}, {ActuatorParams::Mode::IdealTorque, "ideal_torque"},
     {ActuatorParams::Mode::JointTorque, "joint_torque"}}};
constexpr std::span<const config::EnumEntry<ActuatorParams::Mode>> enumEntries(ActuatorParams::Mode) {
  return kActuatorModeNames;
}

template <class V>
void describe(V& v, WorldParams& w) {
  v.field("gravity", w.gravity, {.unit = "m/s^2", .doc = "gravitational acceleration, along -z", .min = 0.0, .max = 100.0});
  v.field("solver", w.solver, {.unit = "-", .doc = "direct: dWorldStep (exact LCP); quick: dWorldQuickStep (iterative)"});
  v.field("quick_iterations", w.quick_iterations, {.unit = "", .doc = "quick solver iterations (ODE default 20)", .min = 1.0, .max = 10000.0});
  v.field("quick_sor", w.quick_sor, {.unit = "", .doc = "quick solver over-relaxation (ODE default 1.3)", .min = 0.0, .max = 2.0, .min_exclusive = true});
  v.field("joint_erp", w.joint_erp, {.unit = "", .doc = "joint error reduction per step (ODE's recommended 0.2)", .min = 0.0, .max = 1.0});
  v.field("joint_cfm", w.joint_cfm, {.unit = "m/(N s) or rad/(N m s)", .doc = "joint constraint force mixing, keeps the LCP regular", .min = 0.0, .max = 1.0});
}

template <class V>
void describe(V& v, ContactParams::ExtraBox& b) {
  v.field("link", b.link, {.unit = "-", .doc = "URDF link the box is fixed to"});
  v.field("size", b.size, {.unit = "m", .doc = "full edge lengths (x, y, z)", .min = 0.0, .max = 10.0, .min_exclusive = true});
  v.field("center", b.center, {.unit = "m", .doc = "box centre in the link frame", .min = -10.0, .max = 10.0});
}

template <class V>
void describe(V& v, ContactParams& c) {
  v.field("friction", c.friction, {.unit = "", .doc = "Coulomb coefficient (facts: 1.8)", .min = 0.0, .max = 100.0});
  v.field("restitution", c.restitution, {.unit = "", .doc = "bounce (facts: 0)", .min = 0.0, .max = 1.0});
  v.field("stiffness", c.stiffness, {.unit = "N/m", .doc = "contact spring per point (chosen; ODE ERP/CFM from it)", .min = 0.0, .max = 1e12, .min_exclusive = true});
  v.field("damping", c.damping, {.unit = "N s/m", .doc = "contact damper per point (chosen, slightly overdamped)", .min = 0.0, .max = 1e12});
  v.field("sole", c.sole, {.unit = "-", .doc = "a box lying on a face: corners, one contact per corner (12 LCP rows); patch, one with rolling and spin friction (6 rows; the centre of pressure on the face, the corners' torsion; pivots about its centre at the moment bound)"});
  v.field("max_points_per_geom", c.max_points_per_geom, {.unit = "", .doc = "contact points per collision pair (box-plane: 4)", .min = 1.0, .max = 16.0});
  v.field("switch_close_force", c.switch_close_force, {.unit = "N", .doc = "foot contact switch closes above this normal force", .min = 0.0, .max = 1e6});
  v.field("switch_open_force", c.switch_open_force, {.unit = "N", .doc = "and opens below this one (hysteresis)", .min = 0.0, .max = 1e6});
  v.field("extra_boxes", c.extra_boxes, {.doc = "collision boxes beyond the URDF's soles (a fallen robot lands on them)"});
}

template <class V>
void describe(V& v, AnkleParams& a) {
  v.field("mode", a.mode, {.unit = "-", .doc = "passive: spring-loaded pitch-roll joint; welded: the controller model; damped: revolute ankles without actuator, URDF damping only (paper Sec. III-D)"});
  v.field("joints", a.joints, {.unit = "-", .doc = "passive: the URDF's fixed ankle joints the sim frees; damped: revolute joints of actuated_joints whose command the sim drops"});
  v.field("stiffness", a.stiffness, {.unit = "N m/rad", .doc = "ankle spring (facts: 0.02); this and the next five: passive only", .min = 0.0, .max = 1e6});
  v.field("damping", a.damping, {.unit = "N m s/rad", .doc = "ankle damper (facts: 0.005)", .min = 0.0, .max = 1e6});
  v.field("pitch_rest", a.pitch_rest, {.unit = "rad", .doc = "spring rest angle, pitch (facts: -0.5)", .min = -3.2, .max = 3.2});
  v.field("roll_rest", a.roll_rest, {.unit = "rad", .doc = "spring rest angle, roll (chosen: symmetric foot)", .min = -3.2, .max = 3.2});
  v.field("pitch_limit", a.pitch_limit, {.unit = "rad", .doc = "mechanical range |pitch| <= limit (chosen)", .min = 0.0, .max = 3.2, .min_exclusive = true});
  v.field("roll_limit", a.roll_limit, {.unit = "rad", .doc = "mechanical range |roll| <= limit (chosen)", .min = 0.0, .max = 3.2, .min_exclusive = true});
  v.field("damped_stiffness", a.damped_stiffness, {.unit = "N m/rad", .doc = "damped only: centring spring toward the foot square to the shank (0: damping only, the paper)", .min = 0.0, .max = 1e6});
}

template <class V>
void describe(V& v, ActuatorParams& a) {
  v.field("mode", a.mode, {.unit = "-", .doc = "series_elastic: motor, gear and spring; joint_torque: the command torque on the joint, clamped at the URDF effort; ideal_torque: unclamped, tests only"});
  v.field("gear_ratio", a.gear_ratio, {.unit = "", .doc = "motor rad per joint rad (facts: 102.92); torque modes: scales the motor encoder only", .min = 0.0, .max = 1e5, .min_exclusive = true});
  v.field("torque_constant", a.torque_constant, {.unit = "N m/A", .doc = "motor torque constant (facts: 0.217)", .min = 0.0, .max = 100.0, .min_exclusive = true});
  v.field("efficiency", a.efficiency, {.unit = "", .doc = "drivetrain efficiency (facts: 0.85)", .min = 0.0, .max = 1.0, .min_exclusive = true});
  v.field("current_limit", a.current_limit, {.unit = "A", .doc = "symmetric current clip (facts: 3)", .min = 0.0, .max = 1e4, .min_exclusive = true});
  v.field("servo_rate", a.servo_rate, {.unit = "Hz", .doc = "current commands held for 1 / rate (facts: 1 kHz)", .min = 0.0, .max = 1e6, .min_exclusive = true});
  v.field("rotor_inertia", a.rotor_inertia, {.unit = "kg m^2", .doc = "motor side (chosen, lib/sim/sim_params.hpp); > 0 for series_elastic, may be 0 otherwise", .min = 0.0, .max = 1.0});
  v.field("rotor_damping", a.rotor_damping, {.unit = "N m s/rad", .doc = "motor-side viscous friction (chosen)", .min = 0.0, .max = 1e3});
  v.field("spring_stiffness", a.spring_stiffness, {.unit = "N m/rad", .doc = "SEA spring, joint side (chosen, lib/sim/sim_params.hpp)", .min = 0.0, .max = 1e9, .min_exclusive = true});
  v.field("spring_damping", a.spring_damping, {.unit = "N m s/rad", .doc = "SEA spring damping, joint side (chosen)", .min = 0.0, .max = 1e6});
}

template <class V>
void describe(V& v, EncoderParams& e) {
  v.field("motor_counts_per_rev", e.motor_counts_per_rev, {.unit = "", .doc = "motor incremental encoder (chosen)", .min = 1.0, .max = 1e9});
  v.field("joint_counts_per_rev", e.joint_counts_per_rev, {.unit = "", .doc = "joint absolute encoder (chosen)", .min = 1.0, .max = 1e9});
  v.field("deflection_counts_per_rev", e.deflection_counts_per_rev, {.unit = "", .doc = "spring deflection sensor (chosen)", .min = 1.0, .max = 1e9});
}

template <class V>
void describe(V& v, ImuParams& i) {
  v.field("frame", i.frame, {.unit = "-", .doc = "URDF frame of the IMU"});
  v.field("gyro_noise_density", i.gyro_noise_density, {.unit = "rad/s/sqrt(Hz)", .doc = "angular random walk (STIM-300 class)", .min = 0.0, .max = 1.0});
  v.field("accel_noise_density", i.accel_noise_density, {.unit = "m/s^2/sqrt(Hz)", .doc = "velocity random walk (STIM-300 class)", .min = 0.0, .max = 10.0});
  v.field("gyro_bias_sigma", i.gyro_bias_sigma, {.unit = "rad/s", .doc = "turn-on bias, drawn per seed (chosen)", .min = 0.0, .max = 1.0});
  v.field("accel_bias_sigma", i.accel_bias_sigma, {.unit = "m/s^2", .doc = "turn-on bias, drawn per seed (chosen)", .min = 0.0, .max = 10.0});
  v.field("gyro_bias_walk", i.gyro_bias_walk, {.unit = "rad/s/sqrt(s)", .doc = "bias random walk (chosen)", .min = 0.0, .max = 1.0});
  v.field("accel_bias_walk", i.accel_bias_walk, {.unit = "m/s^2/sqrt(s)", .doc = "bias random walk (chosen)", .min = 0.0, .max = 10.0});
}

template <class V>
void describe(V& v, OcclusionWindow& w) {
  v.field("led", w.led, {.unit = "-", .doc = "URDF frame of the hidden LED"});
  v.field("start", w.start, {.unit = "s", .doc = "since the start of the run", .min = 0.0, .max = 1e6});
  v.field("duration", w.duration, {.unit = "s", .doc = "how long it stays hidden", .min = 0.0, .max = 1e6, .min_exclusive = true});
}

template <class V>
void describe(V& v, MocapParams& m) {
  v.field("led_name_pattern", m.led_name_pattern, {.unit = "-", .doc = "LEDs are the URDF frames whose name contains this"});
  v.field("leds", m.leds, {.unit = "-", .doc = "column order of the LEDs; empty: the matching frames sorted by name"});
  v.field("noise_sigma", m.noise_sigma, {.unit = "m", .doc = "per axis (facts: 2 mm)", .min = 0.0, .max = 1.0});
  v.field("packet_period", m.packet_period, {.unit = "s", .doc = "between packets (facts: 2 ms)", .min = 0.0, .max = 10.0, .min_exclusive = true});
  v.field("latency", m.latency, {.unit = "s", .doc = "capture to delivery (chosen: 4 ms)", .min = 0.0, .max = 10.0});
  v.field("occlusions", m.occlusions, {.doc = "windows in which one LED is hidden (facts: the release hid leg markers)"});
}

template <class V>
void describe(V& v, LinkMismatch& l) {
  v.field("link", l.link, {.unit = "-", .doc = "URDF link of the simulated robot that differs"});
  v.field("com_offset", l.com_offset, {.unit = "m", .doc = "added to the URDF CoM, link frame", .min = -10.0, .max = 10.0});
  v.field("mass_scale", l.mass_scale, {.unit = "", .doc = "scales mass and inertia", .min = 0.0, .max = 100.0, .min_exclusive = true});
}

template <class V>
void describe(V& v, ModelMismatch& m) {
  v.field("links", m.links, {.doc = "per-link differences from the controller's URDF (facts: body CoM x -0.02 m)"});
}

}  // namespace pab::sim

namespace pab::control {

template <class V>
void describe(V& v, ServoGains& g) {
  v.field("kp", g.kp, {.unit = "N m/rad", .doc = "joint-side PD on the motor encoder (chosen, control/low_level_controller.hpp)", .min = 0.0, .max = 1e6});
  v.field("kd", g.kd, {.unit = "N m s/rad", .doc = "joint-side PD damping (chosen)", .min = 0.0, .max = 1e6});
  v.field("kp_joint", g.kp_joint, {.unit = "N m/rad", .doc = "joint_torque actuators: kp per actuated joint (empty: kp on all)", .min = 0.0, .max = 1e6});
  v.field("kd_joint", g.kd_joint, {.unit = "N m s/rad", .doc = "joint_torque actuators: kd per actuated joint (empty: kd on all)", .min = 0.0, .max = 1e6});
}

}  // namespace pab::control

namespace pab::runner {

// The virtual spring that holds the base in x-y until timing.release_time
// (facts: "held in x,y by a virtual spring (kp 2000, kd 300)").
struct BaseSpring {
  double stiffness = 2000.0;  // N/m [facts]
  double damping = 300.0;     // N s/m [facts]

  template <class V>
  void describe(V& v) {
    v.field("stiffness", stiffness, {.unit = "N/m", .doc = "x and y (facts: 2000)", .min = 0.0, .max = 1e9});
    v.field("damping", damping, {.unit = "N s/m", .doc = "x and y (facts: 300)", .min = 0.0, .max = 1e9});
  }
};

// A robot file's `sim:` section: the simulated robot and world.
struct RobotSim {
  sim::SimParams params;
  control::ServoGains servo;
  BaseSpring base_spring;

  template <class V>
  void describe(V& v) {
    v.field("world", params.world, {.doc = "ODE world and solver (the time step is 1 / timing.control_rate)"});
    v.field("contact", params.contact, {.doc = "foot-ground contact and the contact switches"});
    v.field("ankles", params.ankles, {.doc = "unactuated ankles: passive spring-loaded, or damped"});
    v.field("actuators", params.actuators, {.doc = "the actuators, every actuated joint alike: series-elastic, or joint torque"});
    v.field("servo", servo, {.doc = "the low-level PD the paper runs on the motor encoder"});
    v.field("encoders", params.encoders, {.doc = "motor, joint and deflection encoders"});
    v.field("imu", params.imu, {.doc = "IMU noise and bias"});
    v.field("mocap", params.mocap, {.doc = "motion capture LEDs"});
    v.field("model_mismatch", params.model_mismatch, {.doc = "how the simulated robot differs from the controller's model"});
    v.field("base_spring", base_spring, {.doc = "virtual spring holding the base until the release"});
  }
};

}  // namespace pab::runner
