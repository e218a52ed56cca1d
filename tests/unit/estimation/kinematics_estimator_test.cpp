// Kinematics estimator against synthetic Mercury data (synthetic_robot.hpp):
// the prescribed base pose is the reference.
#include <gtest/gtest.h>

#include <cmath>

#include "estimation/kinematics_estimator.hpp"
#include "estimation/orientation.hpp"
#include "synthetic_robot.hpp"

namespace pab::estimation {
namespace {

using testing::BasePose;
using testing::SyntheticRobot;

constexpr double kDt = 1.0 / 1500.0;  // [s] Mercury control period (facts)

KinematicsEstimatorParams exactStart(const SyntheticRobot& robot, const BasePose& start, int stance) {
  KinematicsEstimatorParams params;
  params.actuated_joints = testing::mercuryActuatedJoints();
  params.alignment_samples = 1;
  params.initial_base_xy = start.position.head<2>();
  params.ground_height = robot.footAnchor(stance).z();
  return params;
}

double rotationError(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(KinematicsEstimator, RecoversBasePoseAndVelocityFromExactData) {
  SyntheticRobot robot(testing::swayPose, {0});
  robot.imu_lever_arm = false;  // an exact alignment on the turning base
  const BasePose start = testing::swayPose(0.0);
  KinematicsEstimator estimator(robot.model(), exactStart(robot, start, 0));
  SensorData sensors;
  GroundTruth truth;
  robot.sample(0.0, sensors, truth);
  estimator.reset(sensors, StanceSide::Right);

  double worst_position = 0.0, worst_rotation = 0.0, worst_velocity = 0.0;
  for (int k = 0; k <= 1500; ++k) {
    const double t = k * kDt;
    robot.sample(t, sensors, truth);
    const RobotState& state = estimator.update(sensors, StanceSide::Right);
    const BasePose pose = testing::swayPose(t);
    worst_position = std::max(worst_position, (state.q.head<3>() - pose.position).norm());
    const Eigen::Quaterniond quat(state.q[3], state.q[4], state.q[5], state.q[6]);
    worst_rotation = std::max(worst_rotation, rotationError(quat.toRotationMatrix(), pose.rotation));
    worst_velocity = std::max(worst_velocity, (state.v.head<3>() - pose.velocity).norm());
    ASSERT_EQ(state.com_position, state.q.head<3>());  // planner CoM = base (Sec. V-A)
    ASSERT_EQ(state.com_velocity, state.v.head<3>());
    ASSERT_LT((state.v.segment<3>(3) - pose.rotation * pose.body_rate).norm(), 1e-12);
    ASSERT_EQ(state.q.tail(6), sensors.motor_position);
  }
  EXPECT_LT(worst_position, 1e-9);
  EXPECT_LT(worst_rotation, 1e-9);
  // Jacobian velocity vs the closed-form base velocity; the joint rates are
  // central differences of the IK (~1e-10 rad/s).
  EXPECT_LT(worst_velocity, 1e-8);
}

// Orientation with a time-varying rate, Z-Y-X angles in closed form: the
// trapezoid-rate exponential step is second order.
TEST(KinematicsEstimator, GyroIntegrationIsSecondOrder) {
  auto angles = [](double t) { return Eigen::Vector3d(0.2 * std::sin(3.0 * t), 0.15 * std::sin(2.0 * t), 0.5 * std::sin(1.5 * t)); };
  auto rates = [](double t) { return Eigen::Vector3d(0.6 * std::cos(3.0 * t), 0.3 * std::cos(2.0 * t), 0.75 * std::cos(1.5 * t)); };
  auto rotation = [&](double t) {
    const Eigen::Vector3d a = angles(t);  // roll, pitch, yaw
    return Eigen::Matrix3d(Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()));
  };
  // Body rate of R = Rz(yaw) Ry(pitch) Rx(roll): w = Rx^T Ry^T (0,0,yaw') + Rx^T (0,pitch',0) + (roll',0,0).
  auto body_rate = [&](double t) {
    const Eigen::Vector3d a = angles(t), d = rates(t);
    const Eigen::Matrix3d Rx = Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d Ry = Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()).toRotationMatrix();
    return Eigen::Vector3d(Rx.transpose() * Ry.transpose() * Eigen::Vector3d(0, 0, d.z()) +
                           Rx.transpose() * Eigen::Vector3d(0, d.y(), 0) + Eigen::Vector3d(d.x(), 0, 0));
  };
  auto finalError = [&](int steps) {
    const double dt = 1.0 / steps;
    Eigen::Quaterniond q(rotation(0.0));
    for (int k = 1; k <= steps; ++k)
      q = integrateBodyRate(q, 0.5 * (body_rate((k - 1) * dt) + body_rate(k * dt)), dt);
    return rotationError(q.toRotationMatrix(), rotation(1.0));
  };
  const double e1 = finalError(1500), e2 = finalError(3000), e3 = finalError(6000);
  EXPECT_NEAR(e1 / e2, 4.0, 0.4);
  EXPECT_NEAR(e2 / e3, 4.0, 0.4);
  EXPECT_LT(e1, 1e-6);  // 1 s at the 1500 Hz control rate
}

TEST(KinematicsEstimator, ConstantGyroBiasTiltsAtBiasTimesTime) {
  const Eigen::Vector3d bias(1e-3, -2e-3, 0.0);  // [rad/s]
  SyntheticRobot robot([](double) { BasePose p; p.position = {0, 0, 0.9}; return p; }, {0});
  KinematicsEstimator estimator(robot.model(), exactStart(robot, BasePose{}, 0));
  SensorData sensors;
  GroundTruth truth;
  robot.sample(0.0, sensors, truth);
  estimator.reset(sensors, StanceSide::Right);
  const double duration = 2.0;
  const int steps = static_cast<int>(std::lround(duration / kDt));
  for (int k = 1; k <= steps; ++k) {
    robot.sample(k * kDt, sensors, truth);
    sensors.imu.angular_velocity += bias;
    estimator.update(sensors, StanceSide::Right);
  }
  const Eigen::Vector3d rpy = rollPitchYaw(estimator.orientation().toRotationMatrix());
  const double second_order = std::pow(bias.norm() * duration, 2);  // 2e-5 rad
  EXPECT_NEAR(rpy.x(), bias.x() * duration, second_order);
  EXPECT_NEAR(rpy.y(), bias.y() * duration, second_order);
  EXPECT_GT(std::abs(rpy.y()), 3e-3);  // the drift is really there
  // The base hangs from the fixed foot: it swings by (R - I)(-r_foot) ~ tilt x height.
  const Eigen::Vector3d drift = estimator.state().q.head<3>() - Eigen::Vector3d(0, 0, 0.9);
  EXPECT_NEAR(drift.x(), bias.y() * duration * 0.9, 0.15 * std::abs(bias.y() * duration * 0.9));
}

TEST(KinematicsEstimator, GravityAlignmentRecoversRollAndPitch) {
  const double g = 9.81;
  for (double heading : {0.0, 0.7, 2.5}) {
    const Eigen::Matrix3d truth =
        Eigen::AngleAxisd(0.2, Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0)).toRotationMatrix();
    const Eigen::Vector3d reading = truth.transpose() * Eigen::Vector3d(0, 0, g);  // specific force at rest
    const Eigen::Matrix3d estimate = orientationFromGravity(reading, 0.3).toRotationMatrix();
    // Reference: Eigen's Z-Y-X Euler angles of the true tilt (yaw, pitch, roll).
    const Eigen::Vector3d ypr = truth.eulerAngles(2, 1, 0);
    const Eigen::Vector3d rpy = rollPitchYaw(estimate);
    Eigen::Vector3d expected(ypr[2], ypr[1], 0.3);
    if (std::abs(ypr[1]) > M_PI / 2) expected.head<2>() << ypr[2] - std::copysign(M_PI, ypr[2]), M_PI - ypr[1];
    EXPECT_LT((estimate.transpose().col(2) - truth.transpose().col(2)).norm(), 1e-12);
    EXPECT_NEAR(rpy.x(), expected.x(), 1e-12);
    EXPECT_NEAR(rpy.y(), expected.y(), 1e-12);
    EXPECT_NEAR(rpy.z(), 0.3, 1e-12);
  }
}

TEST(KinematicsEstimator, AlignmentAveragesAccelerometerNoise) {
  SyntheticRobot robot([](double) {
    BasePose p;
    p.position = {0, 0, 0.9};
    p.rotation = (Eigen::AngleAxisd(0.04, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(-0.06, Eigen::Vector3d::UnitX())).toRotationMatrix();
    return p;
  }, {0});
  KinematicsEstimatorParams params = exactStart(robot, BasePose{}, 0);
  params.alignment_samples = 400;
  KinematicsEstimator estimator(robot.model(), params);
  SensorData sensors;
  GroundTruth truth;
  std::srand(3);
  auto noise = [] { return 0.045 * (std::rand() / double(RAND_MAX) - 0.5) * std::sqrt(12.0); };  // sigma 0.045 m/s^2
  for (int k = 0; k < 400; ++k) {
    robot.sample(k * kDt, sensors, truth);
    sensors.imu.linear_acceleration += Eigen::Vector3d(noise(), noise(), noise());
    if (k == 0) estimator.reset(sensors, StanceSide::Right);
    else estimator.update(sensors, StanceSide::Right);
  }
  const Eigen::Vector3d rpy = rollPitchYaw(estimator.orientation().toRotationMatrix());
  // One sample: sigma 0.045 / 9.81 = 4.6 mrad; 400 samples: 0.23 mrad; 4 sigma.
  EXPECT_NEAR(rpy.x(), -0.06, 1e-3);
  EXPECT_NEAR(rpy.y(), 0.04, 1e-3);
  EXPECT_FALSE(estimator.aligning());
}

// Double support, both feet fixed; the anchor switches right -> left at 0.5 s.
// Exact data: the estimate stays exact. Left-leg encoder bias: the base stays
// continuous at the switch (the new anchor is where the biased kinematics puts
// the left foot, not the true foot position).
TEST(KinematicsEstimator, StanceSwitchKeepsTheBaseContinuous) {
  for (double left_hip_bias : {0.0, 0.01}) {
    SyntheticRobot robot(testing::swayPose, {0, 1});
    robot.imu_lever_arm = false;  // an exact alignment on the turning base
    const BasePose start = testing::swayPose(0.0);
    KinematicsEstimator estimator(robot.model(), exactStart(robot, start, 0));
    SensorData sensors;
    GroundTruth truth;
    Eigen::Vector3d previous_error = Eigen::Vector3d::Zero();
    double worst_error = 0.0, worst_jump = 0.0;
    const int switch_tick = 750;
    for (int k = 0; k <= 1500; ++k) {
      robot.sample(k * kDt, sensors, truth);
      sensors.motor_position[4] += left_hip_bias;
      const StanceSide stance = k < switch_tick ? StanceSide::Right : StanceSide::Left;
      const RobotState& state = k == 0 ? (estimator.reset(sensors, stance), estimator.state())
                                       : estimator.update(sensors, stance);
      const Eigen::Vector3d error = state.q.head<3>() - truth.q.head<3>();
      worst_error = std::max(worst_error, error.norm());
      if (k == switch_tick) {
        EXPECT_LT((error - previous_error).norm(), 1e-12) << "jump at the switch, bias " << left_hip_bias;
        EXPECT_EQ(estimator.state().stance, StanceSide::Left);
      }
      if (k > 0) worst_jump = std::max(worst_jump, (error - previous_error).norm());
      previous_error = error;
    }
    if (left_hip_bias == 0.0) {
      EXPECT_LT(worst_error, 1e-9);
      EXPECT_LT((estimator.anchorPosition() - robot.footAnchor(1)).norm(), 1e-9);
    } else {
      // After the switch the biased leg carries the base: an error appears
      // (0.01 rad x 0.9 m ~ 1 cm scale), but only gradually with the sway.
      EXPECT_GT(worst_error, 1e-4);
      EXPECT_LT(worst_jump, 1e-4);
      EXPECT_GT((estimator.anchorPosition() - robot.footAnchor(1)).norm(), 1e-3);
    }
  }
}

TEST(KinematicsEstimator, MapsSensorJointOrderOntoModelJoints) {
  SyntheticRobot robot(testing::swayPose, {0});
  KinematicsEstimatorParams params = exactStart(robot, testing::swayPose(0.0), 0);
  // SensorData with the legs swapped (left first).
  params.actuated_joints = {"l_abduction", "l_hip", "l_knee", "r_abduction", "r_hip", "r_knee"};
  KinematicsEstimator estimator(robot.model(), params);
  SensorData sensors;
  GroundTruth truth;
  robot.sample(0.1, sensors, truth);
  SensorData swapped = sensors;
  swapped.motor_position << sensors.motor_position.tail(3), sensors.motor_position.head(3);
  swapped.motor_velocity << sensors.motor_velocity.tail(3), sensors.motor_velocity.head(3);
  estimator.reset(swapped, StanceSide::Right);
  EXPECT_EQ(estimator.state().q.tail(6), truth.q.tail(6));
  EXPECT_EQ(estimator.state().v.tail(6), truth.v.tail(6));
  EXPECT_THROW(KinematicsEstimator(robot.model(), [&] { auto p = params; p.actuated_joints[0] = "nope"; return p; }()),
               std::invalid_argument);
}

}  // namespace
}  // namespace pab::estimation
