#include "sim/sim_params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pab::sim {
namespace {

class Checker {
 public:
  explicit Checker(std::vector<std::string>& out) : out_(out) {}

  void positive(const char* key, double value, const char* unit) {
    if (!(value > 0.0) || !std::isfinite(value)) report(key, "must be > 0", value, unit);
  }
  void nonNegative(const char* key, double value, const char* unit) {
    if (!(value >= 0.0) || !std::isfinite(value)) report(key, "must be >= 0", value, unit);
  }
  void inRange(const char* key, double value, double lo, double hi, const char* unit) {
    if (!(value >= lo && value <= hi)) {
      std::ostringstream what;
      what << "must be in [" << lo << ", " << hi << "]";
      report(key, what.str(), value, unit);
    }
  }
  void require(bool ok, const std::string& sentence) {
    if (!ok) out_.push_back(sentence);
  }

 private:
  void report(const char* key, const std::string& rule, double value, const char* unit) {
    std::ostringstream line;
    line << "sim." << key << ' ' << rule << " (" << unit << "), got " << value;
    out_.push_back(line.str());
  }
  std::vector<std::string>& out_;
};

}  // namespace

std::vector<std::string> SimParams::validate() const {
  std::vector<std::string> problems;
  Checker check(problems);

  check.positive("world.time_step", world.time_step, "s");
  check.require(world.time_step <= 0.01,
                "sim.world.time_step must be <= 0.01 s for stable contacts, got " +
                    std::to_string(world.time_step));
  check.nonNegative("world.gravity", world.gravity, "m/s^2");
  check.require(world.quick_iterations >= 1,
                "sim.world.quick_iterations must be >= 1, got " +
                    std::to_string(world.quick_iterations));
  check.inRange("world.quick_sor", world.quick_sor, 0.1, 1.9, "1");
  check.inRange("world.joint_erp", world.joint_erp, 0.0, 1.0, "1");
  check.nonNegative("world.joint_cfm", world.joint_cfm, "1");

  check.nonNegative("contact.friction", contact.friction, "1");
  check.inRange("contact.restitution", contact.restitution, 0.0, 1.0, "1");
  check.positive("contact.stiffness", contact.stiffness, "N/m");
  check.nonNegative("contact.damping", contact.damping, "N s/m");
  check.require(contact.max_points_per_geom >= 1 && contact.max_points_per_geom <= 16,
                "sim.contact.max_points_per_geom must be in [1, 16], got " +
                    std::to_string(contact.max_points_per_geom));
  check.nonNegative("contact.switch_open_force", contact.switch_open_force, "N");
  check.require(contact.switch_close_force >= contact.switch_open_force,
                "sim.contact.switch_close_force (" + std::to_string(contact.switch_close_force) +
                    " N) must be >= sim.contact.switch_open_force (" +
                    std::to_string(contact.switch_open_force) + " N)");

  for (const ContactParams::ExtraBox& box : contact.extra_boxes) {
    check.require(!box.link.empty(), "sim.contact.extra_boxes: every box needs a link");
    check.require((box.size.array() > 0.0).all(),
                  "sim.contact.extra_boxes: box on '" + box.link + "' needs positive edge lengths (m)");
  }
  check.nonNegative("ankles.stiffness", ankles.stiffness, "N m/rad");
  check.nonNegative("ankles.damped_stiffness", ankles.damped_stiffness, "N m/rad");
  check.nonNegative("ankles.damping", ankles.damping, "N m s/rad");
  check.inRange("ankles.pitch_limit", ankles.pitch_limit, 0.0, 1.5, "rad");
  check.inRange("ankles.roll_limit", ankles.roll_limit, 0.0, 1.5, "rad");
  check.require(std::abs(ankles.pitch_rest) <= ankles.pitch_limit,
                "sim.ankles.pitch_rest must lie within +-sim.ankles.pitch_limit");
  check.require(std::abs(ankles.roll_rest) <= ankles.roll_limit,
                "sim.ankles.roll_rest must lie within +-sim.ankles.roll_limit");
  check.require(ankles.mode != AnkleParams::Mode::Passive || !ankles.joints.empty(),
                "sim.ankles.joints must name the URDF's fixed ankle joints when the ankles are passive");
  check.require(ankles.mode != AnkleParams::Mode::Damped || !ankles.joints.empty(),
                "sim.ankles.joints must name the URDF's revolute ankle joints when sim.ankles.mode is damped");
  for (std::size_t i = 0; i < ankles.joints.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      check.require(ankles.joints[i] != ankles.joints[k],
                    "sim.ankles.joints names '" + ankles.joints[i] + "' twice");

  check.positive("actuators.gear_ratio", actuators.gear_ratio, "1");
  check.positive("actuators.torque_constant", actuators.torque_constant, "N m/A");
  check.inRange("actuators.efficiency", actuators.efficiency, 0.01, 1.0, "1");
  check.positive("actuators.current_limit", actuators.current_limit, "A");
  check.positive("actuators.servo_rate", actuators.servo_rate, "Hz");
  if (actuators.mode == ActuatorParams::Mode::SeriesElastic)
    check.positive("actuators.rotor_inertia", actuators.rotor_inertia, "kg m^2");
  else  // no rotor in the torque modes
    check.nonNegative("actuators.rotor_inertia", actuators.rotor_inertia, "kg m^2");
  check.nonNegative("actuators.rotor_damping", actuators.rotor_damping, "N m s/rad");
  check.positive("actuators.spring_stiffness", actuators.spring_stiffness, "N m/rad");
  check.nonNegative("actuators.spring_damping", actuators.spring_damping, "N m s/rad");
  check.require(actuators.servo_rate * world.time_step <= 1.0 + 1e-9 ||
                    actuators.mode != ActuatorParams::Mode::SeriesElastic,
                "sim.actuators.servo_rate must not exceed the simulation rate 1/sim.world.time_step");

  check.require(encoders.motor_counts_per_rev >= 1, "sim.encoders.motor_counts_per_rev must be >= 1");
  check.require(encoders.joint_counts_per_rev >= 1, "sim.encoders.joint_counts_per_rev must be >= 1");
  check.require(encoders.deflection_counts_per_rev >= 1,
                "sim.encoders.deflection_counts_per_rev must be >= 1");

  check.require(!imu.frame.empty(), "sim.imu.frame must name a URDF frame");
  check.nonNegative("imu.gyro_noise_density", imu.gyro_noise_density, "rad/s/sqrt(Hz)");
  check.nonNegative("imu.accel_noise_density", imu.accel_noise_density, "m/s^2/sqrt(Hz)");
  check.nonNegative("imu.gyro_bias_sigma", imu.gyro_bias_sigma, "rad/s");
  check.nonNegative("imu.accel_bias_sigma", imu.accel_bias_sigma, "m/s^2");
  check.nonNegative("imu.gyro_bias_walk", imu.gyro_bias_walk, "rad/s/sqrt(s)");
  check.nonNegative("imu.accel_bias_walk", imu.accel_bias_walk, "m/s^2/sqrt(s)");

  check.require(!mocap.led_name_pattern.empty(), "sim.mocap.led_name_pattern must not be empty");
  check.nonNegative("mocap.noise_sigma", mocap.noise_sigma, "m");
  check.positive("mocap.packet_period", mocap.packet_period, "s");
  check.nonNegative("mocap.latency", mocap.latency, "s");
  check.require(mocap.packet_period >= world.time_step * (1.0 - 1e-9),
                "sim.mocap.packet_period must be >= sim.world.time_step (one packet per step at most)");
  for (const OcclusionWindow& window : mocap.occlusions) {
    check.require(!window.led.empty(), "sim.mocap.occlusions: every window needs an led");
    check.require(window.start >= 0.0 && window.duration > 0.0,
                  "sim.mocap.occlusions: window of '" + window.led +
                      "' needs start >= 0 s and duration > 0 s");
  }

  for (const LinkMismatch& link : model_mismatch.links) {
    check.require(!link.link.empty(), "sim.model_mismatch: every entry needs a link name");
    check.require(link.mass_scale > 0.0 && std::isfinite(link.mass_scale),
                  "sim.model_mismatch: mass_scale of '" + link.link + "' must be > 0");
    check.require(link.com_offset.allFinite(),
                  "sim.model_mismatch: com_offset of '" + link.link + "' must be finite");
  }
  return problems;
}

void SimParams::validateOrThrow() const {
  const std::vector<std::string> problems = validate();
  if (problems.empty()) return;
  std::string message = "invalid simulation parameters:";
  for (const std::string& problem : problems) message += "\n  " + problem;
  throw std::invalid_argument(message);
}

SimParams idealParams() {
  SimParams params;
  params.model_mismatch.links.clear();
  params.contact.extra_boxes.clear();
  params.ankles.mode = AnkleParams::Mode::Welded;
  params.actuators.mode = ActuatorParams::Mode::IdealTorque;
  params.imu.gyro_noise_density = params.imu.accel_noise_density = 0.0;
  params.imu.gyro_bias_sigma = params.imu.accel_bias_sigma = 0.0;
  params.imu.gyro_bias_walk = params.imu.accel_bias_walk = 0.0;
  params.mocap.noise_sigma = 0.0;
  params.mocap.latency = 0.0;
  params.mocap.occlusions.clear();
  return params;
}

}  // namespace pab::sim
