// Sensor models: encoder quantisation, IMU noise and bias statistics, the
// IMU's frame, MoCap timing, noise, latency and occlusion windows,
// determinism per seed.
// Statistical bounds are 5 standard errors (false alarm ~ 6e-7 per check).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "sim/encoder_model.hpp"
#include "sim/imu_model.hpp"
#include "sim/mocap_model.hpp"
#include "sim_test_support.hpp"

namespace pab::sim {
namespace {

using test::kMercuryUrdf;

TEST(Encoder, ReadsWholeCountsBelowTheTrueAngle) {
  const Quantizer encoder(4096);
  const double step = 2.0 * std::numbers::pi / 4096.0;
  EXPECT_DOUBLE_EQ(encoder.step(), step);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> angle(-50.0, 50.0);
  for (int i = 0; i < 10000; ++i) {
    const double truth = angle(rng);
    const double reading = encoder(truth);
    ASSERT_LE(reading, truth);
    ASSERT_GT(reading, truth - step);
    ASSERT_NEAR(reading / step, std::round(reading / step), 1e-6);
  }
}

TEST(Encoder, SimulatorReadingsAreQuantisedAndConsistent) {
  SimParams params;  // series-elastic, Mercury defaults
  Simulator sim(kMercuryUrdf, params);
  std::mt19937_64 rng(2);
  const Eigen::VectorXd q = test::randomConfiguration(sim.description(), test::commandJoints(sim), rng,
                                                      Eigen::Vector3d(0, 0, 3));
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
  sim.step(sim.makeCommand());
  const SensorReadings& s = sim.sensors();
  const GroundTruth truth = sim.groundTruth();
  const double motor_step = 2 * std::numbers::pi / params.encoders.motor_counts_per_rev;
  const double joint_step = 2 * std::numbers::pi / params.encoders.joint_counts_per_rev;
  for (int j = 0; j < sim.jointCount(); ++j) {
    const double rotor = truth.motor_position(j) * params.actuators.gear_ratio;
    EXPECT_LE(s.motor_position(j), rotor);
    EXPECT_GT(s.motor_position(j), rotor - motor_step);
    EXPECT_LE(s.joint_position(j), truth.q(7 + j));
    EXPECT_GT(s.joint_position(j), truth.q(7 + j) - joint_step);
  }
}

TEST(Imu, WhiteNoiseAndTurnOnBiasHaveTheDatasheetStatistics) {
  ImuParams params;
  params.gyro_bias_walk = params.accel_bias_walk = 0.0;  // constant bias for this test
  const double dt = 1.0 / 1500.0;
  ImuModel imu(params, dt, 42);
  const int n = 200000;
  Eigen::Vector3d sum_w = Eigen::Vector3d::Zero(), sum_w2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_f = Eigen::Vector3d::Zero(), sum_f2 = Eigen::Vector3d::Zero();
  const Eigen::Vector3d gravity(0, 0, 9.81);
  for (int i = 0; i < n; ++i) {
    const ImuReading r = imu.sample(Eigen::Vector3d::Zero(), gravity);
    const Eigen::Vector3d w = r.angular_velocity - imu.gyroBias(), f = r.specific_force - gravity - imu.accelBias();
    sum_w += w, sum_w2 += w.cwiseProduct(w), sum_f += f, sum_f2 += f.cwiseProduct(f);
  }
  // 0.15 deg/sqrt(h) and 0.07 m/s/sqrt(h) (STIM-300) sampled at 1500 Hz.
  const double gyro_sigma = 0.15 * std::numbers::pi / 180.0 / 60.0 * std::sqrt(1500.0);
  const double accel_sigma = 0.07 / 60.0 * std::sqrt(1500.0);
  EXPECT_NEAR(imu.gyroSampleSigma(), gyro_sigma, 1e-3 * gyro_sigma);
  EXPECT_NEAR(imu.accelSampleSigma(), accel_sigma, 1e-3 * accel_sigma);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(sum_w(axis) / n, 0.0, 5 * gyro_sigma / std::sqrt(n));
    EXPECT_NEAR(sum_f(axis) / n, 0.0, 5 * accel_sigma / std::sqrt(n));
    // The sample std has relative standard error 1 / sqrt(2 n).
    EXPECT_NEAR(std::sqrt(sum_w2(axis) / n), gyro_sigma, 5 * gyro_sigma / std::sqrt(2.0 * n));
    EXPECT_NEAR(std::sqrt(sum_f2(axis) / n), accel_sigma, 5 * accel_sigma / std::sqrt(2.0 * n));
  }
  // Turn-on bias across seeds: zero mean, the configured sigma.
  const int seeds = 4000;
  double bias_sum = 0.0, bias_sq = 0.0;
  for (int seed = 0; seed < seeds; ++seed) {
    const double b = ImuModel(params, dt, static_cast<std::uint64_t>(seed)).gyroBias().x();
    bias_sum += b, bias_sq += b * b;
  }
  EXPECT_NEAR(bias_sum / seeds, 0.0, 5 * params.gyro_bias_sigma / std::sqrt(seeds));
  EXPECT_NEAR(std::sqrt(bias_sq / seeds), params.gyro_bias_sigma, 5 * params.gyro_bias_sigma / std::sqrt(2.0 * seeds));
}

TEST(Imu, BiasRandomWalkGrowsWithTheSquareRootOfTime) {
  ImuParams params;
  params.gyro_bias_sigma = 0.0;
  const double dt = 1.0 / 1500.0, duration = 1.0;
  const int runs = 2000, steps = static_cast<int>(duration / dt);
  double sq = 0.0;
  for (int run = 0; run < runs; ++run) {
    ImuModel imu(params, dt, 1000 + static_cast<std::uint64_t>(run));
    for (int i = 0; i < steps; ++i) imu.sample(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    sq += imu.gyroBias().y() * imu.gyroBias().y();
  }
  const double expected = params.gyro_bias_walk * std::sqrt(duration);
  EXPECT_NEAR(std::sqrt(sq / runs), expected, 5 * expected / std::sqrt(2.0 * runs));
}

// A 2 kg, 0.2 m cube (isotropic inertia: a free spin keeps its world rate)
// with the IMU on a child link, offset and rotated by URDF rpy, so that the
// IMU frame is neither the world's nor the base's.
const Eigen::Vector3d kImuRpy(0.3, -0.5, 1.1);  // rad, roll pitch yaw of the IMU link on the cube

std::string cubeWithTiltedImu() {
  std::string urdf = test::boxUrdf(2.0, 0.2, 0.2, 0.2);
  urdf.insert(urdf.rfind("</robot>"),
              "<link name='imu'/><joint name='imu_fixed' type='fixed'><parent link='block'/><child link='imu'/>"
              "<origin xyz='0.05 -0.03 0.02' rpy='0.3 -0.5 1.1'/></joint>");
  return urdf;
}

// World-to-IMU rotation's transpose R_imu = R_base R_rpy (URDF: Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Matrix3d imuRotation(const Eigen::VectorXd& q) {
  const Eigen::Matrix3d base = Eigen::Quaterniond(q(3), q(4), q(5), q(6)).normalized().toRotationMatrix();
  const Eigen::Matrix3d rpy = (Eigen::AngleAxisd(kImuRpy.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(kImuRpy.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(kImuRpy.x(), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  return base * rpy;
}

// A tilted base welded to the world (2 m up, out of contact): the
// accelerometer reads the support against gravity, R_imu^T (0, 0, g), in its own frame.
TEST(Imu, SpecificForceOnATiltedFixedBaseIsGravityInTheImuFrame) {
  SimParams params = test::smallRobotParams("imu");  // noise-free IMU
  params.world.fixed_base = true;
  params.world.joint_cfm = 0.0;  // a rigid weld: CFM's give would read as 3e-5 m/s^2 of acceleration
  Simulator sim(parseRobotDescription(cubeWithTiltedImu(), "<cube>", params.ankles, params.model_mismatch), params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q(2) = 2.0;
  q.segment<4>(3) = Eigen::Vector4d(0.9, 0.3, -0.25, 0.2).normalized();  // wxyz: tilted about all axes
  sim.setState(q, Eigen::VectorXd::Zero(6));
  const Eigen::Vector3d expected = imuRotation(q).transpose() * Eigen::Vector3d(0.0, 0.0, params.world.gravity);
  ASSERT_GT((expected - Eigen::Vector3d(0.0, 0.0, params.world.gravity)).norm(), 5.0);  // m/s^2: truly tilted
  const ActuatorCommand command = sim.makeCommand();
  for (int i = 0; i < 150; ++i) {
    sim.step(command);
    ASSERT_LT((sim.sensors().imu.specific_force - expected).norm(), 1e-6) << "step " << i;
    ASSERT_LT(sim.sensors().imu.angular_velocity.norm(), 1e-9);
  }
}

// A free base spinning at a known world rate omega (zero gravity): the gyro
// reads R_imu^T omega, the rotation taken from the true pose at each step.
TEST(Imu, GyroOnASpinningBaseReadsTheRateInTheImuFrame) {
  SimParams params = test::exactParams();
  params.imu.frame = "imu";
  params.ankles.joints.clear();
  params.foot_order.clear();
  Simulator sim(parseRobotDescription(cubeWithTiltedImu(), "<cube>", params.ankles, params.model_mismatch), params);
  const Eigen::Vector3d omega(0.7, -1.3, 2.1);  // rad/s, world frame
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7), v = Eigen::VectorXd::Zero(6);
  q(2) = 2.0;
  q.segment<4>(3) = Eigen::Vector4d(0.9, 0.3, -0.25, 0.2).normalized();
  v.tail<3>() = omega;
  sim.setState(q, v);
  const ActuatorCommand command = sim.makeCommand();
  for (int i = 0; i < 750; ++i) {  // 0.5 s: 1.3 rad turned
    sim.step(command);
    const GroundTruth truth = sim.groundTruth();
    ASSERT_LT((truth.v.tail<3>() - omega).norm(), 1e-9) << "the cube keeps its rate, step " << i;
    const Eigen::Vector3d expected = imuRotation(truth.q).transpose() * omega;
    ASSERT_LT((sim.sensors().imu.angular_velocity - expected).norm(), 1e-9) << "step " << i;
  }
}

TEST(Mocap, PacketsEveryTwoMillisecondsWithLatencyNoiseAndOcclusions) {
  MocapParams params;  // 2 mm, 2 ms, 4 ms latency
  params.occlusions = {{"b", 0.101, 0.05}, {"b", 0.301, 0.05}};  // edges between captures
  const double h = 1.0 / 1500.0;
  MocapModel mocap(params, {"a", "b"}, h, 9);
  Eigen::Matrix3Xd truth(3, 2);
  truth << 1, 2, 3, 4, 5, 6;
  int packets = 0, samples = 0;
  double sum = 0, sq = 0;
  std::uint64_t last_sequence = 0;
  const int steps = 1500;
  for (int i = 1; i <= steps; ++i) {
    const double t = i * h;
    if (mocap.captureDue(t)) mocap.captureAt(t, truth);
    if (!mocap.deliver(t)) continue;
    const MocapPacket& p = mocap.latest();
    ++packets;
    EXPECT_EQ(p.sequence, last_sequence + 1);  // nothing lost
    last_sequence = p.sequence;
    EXPECT_NEAR(p.arrival_time - p.capture_time, 0.004, 1e-12);
    EXPECT_LE(p.arrival_time, t + 1e-12);
    EXPECT_GT(p.arrival_time, t - h);  // delivered on the first step it is due
    // Captured on the first sim step at or after k * 2 ms (the first step ends at h).
    const double k = static_cast<double>(p.sequence - 1);
    EXPECT_GE(p.capture_time, k * 0.002 - 1e-12);
    EXPECT_LE(p.capture_time, k * 0.002 + h + 1e-12);
    const bool hidden = (p.capture_time >= 0.101 && p.capture_time < 0.151) ||
                        (p.capture_time >= 0.301 && p.capture_time < 0.351);
    EXPECT_TRUE(p.visible(0));
    EXPECT_EQ(p.visible(1), !hidden);
    EXPECT_EQ(std::isnan(p.positions(0, 1)), hidden);
    for (int led = 0; led < 2; ++led) {
      if (!p.visible(led)) continue;
      for (int axis = 0; axis < 3; ++axis) {
        const double e = p.positions(axis, led) - truth(axis, led);
        sum += e, sq += e * e, ++samples;
      }
    }
  }
  // Captures at k * 2 ms, k = 0..500; those after 0.996 s are still in flight at 1 s.
  EXPECT_EQ(packets, 499);
  EXPECT_NEAR(sum / samples, 0.0, 5 * 0.002 / std::sqrt(samples));
  EXPECT_NEAR(std::sqrt(sq / samples), 0.002, 5 * 0.002 / std::sqrt(2.0 * samples));
}

TEST(Mocap, DefaultOcclusionsHideTwoLegMarkersInThreeHalfSecondWindows) {
  const MocapParams params;  // facts
  EXPECT_EQ(params.occlusions.size(), 6u);
  double hidden_time = 0.0;
  for (const OcclusionWindow& w : params.occlusions) hidden_time += w.duration;
  EXPECT_DOUBLE_EQ(hidden_time, 2 * 3 * 0.5);
  Simulator sim(kMercuryUrdf, SimParams{});  // the names must be LEDs of Mercury (else it throws)
  SimParams bad;
  bad.mocap.occlusions = {{"r_knee_led", 1.0, 0.5}};
  EXPECT_THROW(Simulator(kMercuryUrdf, bad), std::invalid_argument);
}

TEST(Determinism, SameSeedSameReadingsOtherSeedOtherNoise) {
  auto run = [](std::uint64_t seed) {
    SimParams params;
    params.seed = seed;
    Simulator sim(kMercuryUrdf, params);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
    q(2) = 1.2, q(3) = 1.0;
    sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
    ActuatorCommand command = sim.makeCommand();
    command.motor_current.setConstant(0.5);
    std::vector<double> values;
    for (int i = 0; i < 300; ++i) {
      sim.step(command);
      const SensorReadings& s = sim.sensors();
      for (int a = 0; a < 3; ++a) values.push_back(s.imu.angular_velocity(a)), values.push_back(s.imu.specific_force(a));
      if (s.mocap_new_packet) values.push_back(s.mocap.positions(0, 0));
      values.push_back(s.motor_position(0));
    }
    return values;
  };
  const std::vector<double> a = run(5), b = run(5), c = run(6);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a, b);  // bit-identical
  ASSERT_EQ(a.size(), c.size());
  EXPECT_NE(a, c);
}

}  // namespace
}  // namespace pab::sim
