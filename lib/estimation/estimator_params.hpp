#pragma once
// Parameters of the estimators, plain structs with defaults in code. Every
// value carries its unit and source ("facts" = the authors' release, see
// shared/reference/original-implementation-facts.md).

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace pab::estimation {

struct KinematicsEstimatorParams {
  // Model joint of each SensorData joint entry (robot.yaml `actuated_joints`).
  // Empty: SensorData joints are the model's joints in model order.
  std::vector<std::string> actuated_joints;
  // Point-contact foot frames, right then left (robot.yaml `feet`, facts).
  std::array<std::string, 2> foot_frames{"r_foot", "l_foot"};
  // IMU frame in the URDF (facts: IMU at (-0.02, -0.07, 0.22) in the body).
  // Its rotation maps IMU readings into the body frame (identity on Mercury).
  std::string imu_frame = "imu";
  // Accelerometer samples averaged for the initial tilt, during which the
  // robot must be still. Chosen: 150 samples = 0.1 s at 1500 Hz cut the tilt
  // error of a STIM-300-class accelerometer (0.045 m/s^2 per sample, sim
  // ImuParams) from 4.6 mrad to 0.4 mrad; the joint-position initialisation
  // (1.3 s, facts) keeps the robot still far longer.
  int alignment_samples = 150;
  double initial_yaw = 0.0;                                  // [rad] unobservable from gravity; world x = initial heading
  Eigen::Vector2d initial_base_xy = Eigen::Vector2d::Zero();  // [m] where the world origin is put
  double ground_height = 0.0;                                // [m] the stance foot's height at reset
};

// MoCap / kinematics Kalman fusion (paper Sec. V-B). Per axis the state is
// base position and velocity with white-noise acceleration; the kinematic base
// velocity and the body-LED positions are its measurements.
struct MocapFusionParams {
  // URDF frame of each SensorData::leds entry. Empty: every frame whose name
  // contains led_name_pattern, sorted by name (the simulator's column order,
  // sim::MocapParams::led_name_pattern). Only LEDs on the base body are fused.
  std::vector<std::string> led_frames;
  std::string led_name_pattern = "_led";
  double led_sigma = 0.002;  // [m] per axis; paper Sec. VI / facts: MoCap accuracy 2 mm
  // [rad] tilt error of the gyro-integrated orientation that maps an LED to the
  // base (adds (sigma * |offset|)^2 to the LED variance). Chosen: four times
  // the sim's gyro drift over a 10 s run (10 deg/h bias: 0.5 mrad), to cover
  // the alignment error (0.4 mrad) and flexibility.
  double orientation_sigma = 0.002;
  // [m/s] noise of the stance-leg kinematic base velocity, per tick. Its
  // errors are coloured: bursts of 0.2-0.5 m/s while the load moves between
  // the legs (the ignored SEA deflection changes at ~1 rad/s through the 0.03 s
  // transition) and a gait-following fluctuation (Fig. 6(b)). A first-order
  // Markov error of std s and correlation time tau has the low-frequency
  // density of white samples with sigma^2 dt = 2 s^2 tau: s = 0.3 m/s,
  // tau = 0.03 s at dt = 1/1500 s give sigma = 2.85. Chosen 2.0 (first
  // derived without the 2; case 2 over seeds 1-20 is the same with 2.85:
  // all balance, typical four steps 0.100 against 0.1025 m/s in the median,
  // largest observation error 23 mm(/s) either way; 2026-12-21).
  double kinematic_velocity_sigma = 2.0;
  // [m^2/s^3] spectral density of the error of the accelerometer-predicted
  // acceleration. White noise alone is 1.4e-6 (sim::ImuParams, STIM-300
  // class); it is dominated by slow errors: the tilt error leaks gravity
  // (orientation_sigma 2 mrad x 9.81 = 0.02 m/s^2) plus the 1 mg bias,
  // ~0.03 m/s^2 that decorrelates over ~3 s (the gyro drift and the MoCap
  // corrections): as a first-order Markov error, q = 2 x 0.03^2 x 3 = 0.0054.
  // Chosen 0.003 (first derived without the 2). Measured in the closed loop
  // (100 steps, Mercury): q 0.001-0.01 balance with 4-9 mm/s velocity error;
  // 1 (white-noise tracker scale) fell; over case 2's seeds 1-20 0.0054 gives
  // the same outcome with a larger largest observation error (29 against
  // 23 mm(/s) in the median; 2026-12-21), so 0.003 stays.
  double acceleration_psd = 0.003;
  double initial_position_sigma = 1.0;  // [m] kinematic start vs MoCap frame: unknown to ~1 m (chosen)
  double initial_velocity_sigma = 0.1;  // [m/s] the robot starts still (chosen)
  // Ticks of filter history kept for delayed packets. Chosen: 96 ticks = 64 ms
  // at 1500 Hz, 16 times the simulated 4 ms latency (sim::MocapParams).
  int history_ticks = 96;
};

struct EstimatorParams {
  KinematicsEstimatorParams kinematics;
  MocapFusionParams mocap;
};

}  // namespace pab::estimation
