// MoCap-fused estimator on synthetic Mercury data with a corrupted kinematics
// (abduction encoder bias, joint-rate noise) and 2 mm LEDs delayed by 4 ms.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include "estimation/mocap_estimator.hpp"
#include "support/mujoco_reference.hpp"
#include "synthetic_mocap.hpp"
#include "synthetic_robot.hpp"

namespace pab::estimation {
namespace {

using testing::SyntheticMocap;
using testing::SyntheticRobot;

constexpr double kDt = 1.0 / 1500.0;  // [s] (facts)
const std::vector<std::string> kBodyLeds{"body_led0", "body_led1", "body_led2"};

EstimatorParams mercuryParams(const SyntheticRobot& robot) {
  EstimatorParams params;
  params.kinematics.actuated_joints = testing::mercuryActuatedJoints();
  params.kinematics.alignment_samples = 1;
  params.kinematics.initial_base_xy = testing::swayPose(0.0).position.head<2>();
  params.kinematics.ground_height = robot.footAnchor(0).z();
  params.mocap.led_frames = kBodyLeds;
  return params;
}

// Kinematics corrupted as on the robot (Fig. 6): an abduction angle error
// that follows the sway (as an ignored spring deflection under the changing
// load would; a constant bias is absorbed by the anchor) and noisy joint rates.
void corruptKinematics(SensorData& sensors, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 0.05);  // [rad/s]
  const double w = 2.0 * M_PI;                          // [rad/s] the lateral sway (swayPose)
  sensors.motor_position[0] += 0.02 * std::sin(w * sensors.time);      // [rad] right abduction
  sensors.motor_velocity[0] += 0.02 * w * std::cos(w * sensors.time);
  for (Eigen::Index j = 0; j < sensors.motor_velocity.size(); ++j) sensors.motor_velocity[j] += normal(rng);
}

struct FusionErrors {
  Eigen::Vector3d rms, rms_kinematic, rms_velocity, rms_kinematic_velocity;
  int dropped = 0, fused = 0;
};

// 3 s of the sway with the corrupted kinematics and 2 mm LEDs (2 ms packets,
// 4 ms latency); the LEDs from `source` when given.
FusionErrors fuse(const SyntheticMocap::LedSource& source = {}) {
  SyntheticRobot robot(testing::swayPose, {0});
  MocapEstimator estimator(robot.model(), mercuryParams(robot));
  SyntheticMocap mocap(robot.model(), kBodyLeds, 0.002, 3, 6, 5);
  if (source) mocap.setLedSource(source);
  std::mt19937 rng(9);
  SensorData sensors;
  GroundTruth truth;
  Eigen::Vector3d squared_error = Eigen::Vector3d::Zero(), squared_kinematic = Eigen::Vector3d::Zero();
  Eigen::Vector3d squared_velocity = Eigen::Vector3d::Zero(), squared_kinematic_velocity = Eigen::Vector3d::Zero();
  int samples = 0;
  for (int k = 0; k <= 4500; ++k) {
    const double t = k * kDt;
    robot.sample(t, sensors, truth);
    corruptKinematics(sensors, rng);
    mocap.step(k, t, truth.q, sensors);
    const RobotState& state = k == 0 ? (estimator.reset(sensors, StanceSide::Right), estimator.state())
                                     : estimator.update(sensors, StanceSide::Right);
    EXPECT_EQ(state.com_position, state.q.head<3>());
    if (t < 0.5) continue;  // convergence from the 1 m prior
    squared_error += (state.q.head<3>() - truth.q.head<3>()).cwiseAbs2();
    squared_kinematic += (state.kinematic_base_position - truth.q.head<3>()).cwiseAbs2();
    squared_velocity += (state.v.head<3>() - truth.v.head<3>()).cwiseAbs2();
    squared_kinematic_velocity += (state.kinematic_base_velocity - truth.v.head<3>()).cwiseAbs2();
    ++samples;
  }
  return {(squared_error / samples).cwiseSqrt(), (squared_kinematic / samples).cwiseSqrt(),
          (squared_velocity / samples).cwiseSqrt(), (squared_kinematic_velocity / samples).cwiseSqrt(),
          estimator.droppedPackets(), estimator.state().mocap_leds_fused};
}

void expectMocapAccuracy(const FusionErrors& e) {
  EXPECT_LT(e.rms.maxCoeff(), 0.002) << e.rms.transpose();                      // paper Sec. VI: down to the MoCap's 2 mm
  EXPECT_GT(e.rms_kinematic.maxCoeff(), 0.01) << e.rms_kinematic.transpose();  // the kinematics alone is off by cm
  // The fused velocity halves the kinematic one's error (0.044 vs 0.089 m/s measured).
  EXPECT_LT(e.rms_velocity.maxCoeff(), 0.6 * e.rms_kinematic_velocity.maxCoeff());
  EXPECT_EQ(e.dropped, 0);
  EXPECT_EQ(e.fused, 3);
}

TEST(MocapEstimator, BasePositionErrorBelowMocapAccuracy) { expectMocapAccuracy(fuse()); }

// The same with the LEDs placed by MuJoCo's kinematics of the URDF, not the
// lib/model kinematics the estimator predicts them with: an error there
// would no longer cancel.
TEST(MocapEstimator, LedsFromMujocosKinematicsGiveTheSameAccuracy) {
  SyntheticRobot robot(testing::swayPose, {0});
  const std::string urdf = pab::test::readFile(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf");
  auto mujoco = std::make_shared<pab::test::MujocoReference>(robot.model(), urdf);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.model().nv);
  int compared = 0;
  expectMocapAccuracy(fuse([&, mujoco](const Eigen::VectorXd& q, std::size_t i) {
    mujoco->setState(q, zero);
    const Eigen::Vector3d led = mujoco->framePosition(kBodyLeds[i]);
    if (compared++ == 0) {  // once: the two kinematics agree where the test starts
      model::Data data(robot.model());
      model::forwardKinematics(robot.model(), data, q);
      EXPECT_LT((model::framePosition(data, robot.model().frameIndex(kBodyLeds[i])) - led).norm(), 1e-12);
    }
    return led;
  }));
  EXPECT_GT(compared, 1000);  // every packet's LEDs came from MuJoCo
}

// One run of the estimator; `hide(k, leds)` edits the delivered LEDs.
template <class Hide>
std::vector<Eigen::VectorXd> run(const EstimatorParams& params, Hide hide) {
  SyntheticRobot robot(testing::swayPose, {0});  // fresh: its IK warm start is state
  MocapEstimator estimator(robot.model(), params);
  SyntheticMocap mocap(robot.model(), kBodyLeds, 0.002, 3, 6, 5);
  std::mt19937 rng(9);
  SensorData sensors;
  GroundTruth truth;
  std::vector<Eigen::VectorXd> states;
  for (int k = 0; k <= 1500; ++k) {
    const double t = k * kDt;
    robot.sample(t, sensors, truth);
    corruptKinematics(sensors, rng);
    mocap.step(k, t, truth.q, sensors);
    if (!sensors.leds.empty()) hide(k, sensors.leds);
    const RobotState& state = k == 0 ? (estimator.reset(sensors, StanceSide::Right), estimator.state())
                                     : estimator.update(sensors, StanceSide::Right);
    Eigen::VectorXd row(state.q.size() + state.v.size());
    row << state.q, state.v;
    states.push_back(row);
  }
  return states;
}

TEST(MocapEstimator, OccludedLedContributesNothing) {
  SyntheticRobot robot(testing::swayPose, {0});
  const EstimatorParams params = mercuryParams(robot);
  auto window = [](int k) { return k >= 300 && k < 900; };
  const auto hidden_nan = run(params, [&](int k, std::vector<LedReading>& leds) {
    if (window(k)) leds[2] = {Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()), false};
  });
  Eigen::Vector3d stale = Eigen::Vector3d::Zero();
  const auto hidden_stale = run(params, [&](int k, std::vector<LedReading>& leds) {
    if (k < 300) stale = leds[2].position;
    if (window(k)) leds[2] = {stale + Eigen::Vector3d(0.05, -0.05, 0.02), false};  // stale and wrong
  });
  // The same LED stream with column 2 declared a leg LED (never fused).
  EstimatorParams two_leds = params;
  two_leds.mocap.led_frames = {"body_led0", "body_led1", "r_led0"};
  const auto absent = run(two_leds, [&](int, std::vector<LedReading>&) {});
  const auto visible = run(params, [&](int, std::vector<LedReading>&) {});

  ASSERT_EQ(hidden_nan.size(), hidden_stale.size());
  for (std::size_t k = 0; k < hidden_nan.size(); ++k) ASSERT_EQ(hidden_nan[k], hidden_stale[k]) << "tick " << k;
  // The window is on delivered packets: before tick 300 the hidden run equals the visible one.
  for (std::size_t k = 0; k < 300; ++k) ASSERT_EQ(hidden_nan[k], visible[k]) << "tick " << k;
  EXPECT_NE(hidden_nan[800], visible[800]);
  // LED 2 hidden throughout equals the estimator that has only LEDs 0 and 1.
  const auto hidden_always = run(params, [&](int, std::vector<LedReading>& leds) {
    leds[2].visible = false;
    leds[2].position.setConstant(std::numeric_limits<double>::quiet_NaN());
  });
  for (std::size_t k = 0; k < absent.size(); ++k) ASSERT_EQ(hidden_always[k], absent[k]) << "tick " << k;
}

TEST(MocapEstimator, AllLedsHiddenLeavesTheKinematicVelocityOnly) {
  SyntheticRobot robot(testing::swayPose, {0});
  const EstimatorParams params = mercuryParams(robot);
  const auto hidden = run(params, [](int, std::vector<LedReading>& leds) {
    for (LedReading& led : leds) led.visible = false;
  });
  // Reference: the filter with no packet at all, i.e. a MoCap-less stream.
  MocapEstimator estimator(robot.model(), params);
  std::mt19937 rng(9);
  SensorData sensors;
  GroundTruth truth;
  for (int k = 0; k <= 1500; ++k) {
    robot.sample(k * kDt, sensors, truth);
    corruptKinematics(sensors, rng);
    const RobotState& state = k == 0 ? (estimator.reset(sensors, StanceSide::Right), estimator.state())
                                     : estimator.update(sensors, StanceSide::Right);
    ASSERT_EQ(hidden[static_cast<std::size_t>(k)].head(state.q.size()), state.q) << "tick " << k;
  }
}

TEST(MocapEstimator, RejectsModelsWithoutBodyLeds) {
  SyntheticRobot robot(testing::swayPose, {0});
  EstimatorParams params = mercuryParams(robot);
  params.mocap.led_frames = {"r_led0", "l_led3"};
  EXPECT_THROW(MocapEstimator(robot.model(), params), std::invalid_argument);
  params.mocap.led_frames = {"no_such_led"};
  EXPECT_THROW(MocapEstimator(robot.model(), params), std::invalid_argument);
  // Default: the simulator's LED columns, 13 on Mercury (facts), 3 on the body.
  EXPECT_EQ(ledFramesMatching(robot.model(), "_led").size(), 13u);
}

}  // namespace
}  // namespace pab::estimation
