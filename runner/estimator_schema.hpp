#pragma once
// Field lists (config/describe.hpp) for lib/estimation's parameters: the
// `estimator:` section of a robot file. Defaults and their reasoning are
// lib/estimation's (estimation/estimator_params.hpp). The frames the
// estimators read come from the rest of the robot file, so they cannot
// disagree with what the robot carries: the joint order is actuated_joints,
// the feet are feet, the IMU frame is sim.imu.frame, the LEDs are
// sim.mocap's.

#include "config/describe.hpp"
#include "estimation/estimator_params.hpp"

namespace pab::estimation {

template <class V>
void describe(V& v, MocapFusionParams& p) {
  v.field("led_sigma", p.led_sigma, {.unit = "m", .doc = "LED noise per axis the filter assumes (paper: 2 mm)", .min = 0.0, .max = 1.0, .min_exclusive = true});
  v.field("orientation_sigma", p.orientation_sigma, {.unit = "rad", .doc = "tilt error of the orientation that maps an LED to the base (chosen)", .min = 0.0, .max = 1.0});
  v.field("kinematic_velocity_sigma", p.kinematic_velocity_sigma, {.unit = "m/s", .doc = "per-tick noise of the kinematic velocity (chosen, coloured-error equivalent)", .min = 0.0, .max = 1e3, .min_exclusive = true});
  v.field("acceleration_psd", p.acceleration_psd, {.unit = "m^2/s^3", .doc = "error density of the accelerometer prediction (chosen, measured range 0.001-0.01)", .min = 0.0, .max = 1e3, .min_exclusive = true});
  v.field("initial_position_sigma", p.initial_position_sigma, {.unit = "m", .doc = "kinematic start vs the MoCap frame (chosen)", .min = 0.0, .max = 1e3, .min_exclusive = true});
  v.field("initial_velocity_sigma", p.initial_velocity_sigma, {.unit = "m/s", .doc = "the robot starts still (chosen)", .min = 0.0, .max = 1e3, .min_exclusive = true});
  v.field("history_ticks", p.history_ticks, {.unit = "", .doc = "filter history kept for delayed packets (chosen: 16x the latency)", .min = 1.0, .max = 1e6});
}

}  // namespace pab::estimation

namespace pab::runner {

// A robot file's `estimator:` section.
struct RobotEstimator {
  estimation::EstimatorParams params;

  template <class V>
  void describe(V& v) {
    v.field("alignment_samples", params.kinematics.alignment_samples, {.unit = "", .doc = "accelerometer samples averaged for the initial tilt (chosen: 0.1 s)", .min = 1.0, .max = 1e7});
    v.field("initial_yaw", params.kinematics.initial_yaw, {.unit = "rad", .doc = "heading put on the world x axis at the start", .min = -3.2, .max = 3.2});
    v.field("mocap", params.mocap, {.doc = "MoCap fusion Kalman filter (paper Sec. V-B)"});
  }
};

}  // namespace pab::runner
