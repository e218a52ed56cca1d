// The estimator-mode interface: the oracle is the true base on the encoders'
// joint angles; kinematics and
// mocap differ only in the base translation the planner sees; and no update
// allocates (malloc and operator new replaced and counted).
#include <gtest/gtest.h>

#include <random>

#include "estimation/estimator.hpp"
#include "estimation/mocap_estimator.hpp"
#include "model/center_of_mass.hpp"
#include "support/allocation_counter.hpp"  // replaces malloc and operator new in this binary
#include "synthetic_mocap.hpp"
#include "synthetic_robot.hpp"

namespace pab::estimation {
namespace {

using testing::SyntheticMocap;
using testing::SyntheticRobot;
constexpr double kDt = 1.0 / 1500.0;

EstimatorParams mercuryParams(const SyntheticRobot& robot) {
  EstimatorParams params;
  params.kinematics.actuated_joints = testing::mercuryActuatedJoints();
  params.kinematics.initial_base_xy = testing::swayPose(0.0).position.head<2>();
  params.kinematics.ground_height = robot.footAnchor(0).z();
  return params;  // default LEDs: the simulator's 13 columns (name pattern)
}

TEST(EstimatorInterface, ModeNamesRoundTrip) {
  for (EstimatorMode mode : {EstimatorMode::Kinematics, EstimatorMode::Mocap, EstimatorMode::Oracle})
    EXPECT_EQ(parseEstimatorMode(toString(mode)), mode);
  EXPECT_FALSE(parseEstimatorMode("kalman").has_value());
}

// The oracle: the true base state and joint rates, the joint angles the
// encoders read (here 0.01 rad of spring twist away from the true ones).
TEST(EstimatorInterface, OracleIsTheTrueBaseOnTheEncodersJointAngles) {
  SyntheticRobot robot(testing::swayPose, {0});
  GroundTruth truth;
  SensorData sensors;
  robot.sample(0.0, sensors, truth);
  EXPECT_THROW(makeEstimator(EstimatorMode::Oracle, robot.model(), {}, nullptr), std::invalid_argument);
  auto oracle = makeEstimator(EstimatorMode::Oracle, robot.model(), mercuryParams(robot), &truth);
  EXPECT_EQ(oracle->mode(), EstimatorMode::Oracle);
  oracle->reset(sensors, StanceSide::Left);
  const int nj = robot.model().nj;
  for (int k = 1; k <= 300; ++k) {
    robot.sample(k * kDt, sensors, truth);
    ASSERT_EQ(sensors.motor_position, truth.q.tail(nj));  // the synthetic robot has no springs
    sensors.motor_position.array() += 0.01;               // [rad] a spring's twist
    const RobotState& state = oracle->update(sensors, StanceSide::Left);
    ASSERT_EQ(state.q.head<7>(), truth.q.head<7>());
    ASSERT_EQ(state.q.tail(nj), sensors.motor_position);
    ASSERT_EQ(state.v, truth.v);
    ASSERT_EQ(state.com_position, truth.q.head<3>());  // the planner's CoM is the base (Sec. V-A)
    ASSERT_EQ(state.com_velocity, truth.v.head<3>());
    model::Data data(robot.model());
    ASSERT_EQ(state.model_com, model::centerOfMass(robot.model(), data, state.q));  // the model at the estimate
    ASSERT_EQ(state.stance, StanceSide::Left);
    ASSERT_EQ(state.time, k * kDt);
  }
  sensors.motor_position.resize(nj - 1);  // a SensorData of the wrong robot
  EXPECT_THROW(oracle->reset(sensors, StanceSide::Left), std::invalid_argument);
}

// Each SensorData joint entry lands on the model joint robot.yaml's
// actuated_joints names for it, in any order; a joint without an encoder
// keeps its true angle.
TEST(EstimatorInterface, OracleTakesEachEncoderForTheJointItNames) {
  SyntheticRobot robot(testing::swayPose, {0});
  const std::vector<std::string> listed{"l_knee", "l_hip", "l_abduction", "r_knee", "r_hip"};  // no r_abduction
  EstimatorParams params = mercuryParams(robot);
  params.kinematics.actuated_joints = listed;
  GroundTruth truth;
  SensorData sensors;
  robot.sample(0.0, sensors, truth);  // in model order: re-laid out below
  const auto qIndex = [&](const std::string& name) {
    return robot.model().joints[static_cast<std::size_t>(*robot.model().findJoint(name))].qIndex;
  };
  sensors.motor_position.resize(static_cast<Eigen::Index>(listed.size()));
  sensors.motor_velocity.setZero(static_cast<Eigen::Index>(listed.size()));
  for (std::size_t i = 0; i < listed.size(); ++i)  // each entry its joint's angle plus its own offset
    sensors.motor_position[static_cast<Eigen::Index>(i)] = truth.q[qIndex(listed[i])] + 0.01 * static_cast<double>(i + 1);
  auto oracle = makeEstimator(EstimatorMode::Oracle, robot.model(), params, &truth);
  oracle->reset(sensors, StanceSide::Right);
  const RobotState& state = oracle->state();
  for (std::size_t i = 0; i < listed.size(); ++i)
    EXPECT_EQ(state.q[qIndex(listed[i])], sensors.motor_position[static_cast<Eigen::Index>(i)]) << listed[i];
  EXPECT_EQ(state.q[qIndex("r_abduction")], truth.q[qIndex("r_abduction")]);
  EXPECT_EQ(state.v, truth.v);
  params.kinematics.actuated_joints.push_back("no_such_joint");
  EXPECT_THROW(makeEstimator(EstimatorMode::Oracle, robot.model(), params, &truth), std::invalid_argument);
}

// Same sensors into each mode: the joints, orientation and angular velocity
// are the same numbers; only the base translation (what the planner reads)
// changes, and in mocap mode it is the fused one, not the kinematic one.
TEST(EstimatorInterface, ModeChangesOnlyTheBaseTranslation) {
  SyntheticRobot robot(testing::swayPose, {0});
  const EstimatorParams params = mercuryParams(robot);
  auto kinematics = makeEstimator(EstimatorMode::Kinematics, robot.model(), params);
  auto mocap = makeEstimator(EstimatorMode::Mocap, robot.model(), params);
  SyntheticMocap leds(robot.model(), ledFramesMatching(robot.model(), "_led"), 0.002, 3, 6, 1);
  SensorData sensors;
  GroundTruth truth;
  double largest_difference = 0.0;
  for (int k = 0; k <= 1500; ++k) {
    robot.sample(k * kDt, sensors, truth);
    sensors.motor_position[0] += 0.02 * std::sin(2.0 * M_PI * k * kDt);  // kinematic error (see mocap test)
    leds.step(k, k * kDt, truth.q, sensors);
    if (k == 0) {
      kinematics->reset(sensors, StanceSide::Right);
      mocap->reset(sensors, StanceSide::Right);
      continue;
    }
    const RobotState& a = kinematics->update(sensors, StanceSide::Right);
    const RobotState& b = mocap->update(sensors, StanceSide::Right);
    ASSERT_EQ(a.q.tail(a.q.size() - 3), b.q.tail(b.q.size() - 3));
    ASSERT_EQ(a.v.tail(a.v.size() - 3), b.v.tail(b.v.size() - 3));
    ASSERT_EQ(b.kinematic_base_position, a.q.head<3>());
    ASSERT_EQ(b.com_position, b.q.head<3>());
    largest_difference = std::max(largest_difference, (a.q.head<3>() - b.q.head<3>()).norm());
  }
  EXPECT_GT(largest_difference, 0.005);  // the fused base really differs from the kinematic one
}

TEST(EstimatorInterface, UpdatesDoNotAllocate) {
  SyntheticRobot robot(testing::swayPose, {0, 1});
  GroundTruth truth;
  const EstimatorParams params = mercuryParams(robot);
  std::vector<std::unique_ptr<Estimator>> estimators;
  estimators.push_back(makeEstimator(EstimatorMode::Kinematics, robot.model(), params));
  estimators.push_back(makeEstimator(EstimatorMode::Mocap, robot.model(), params));
  estimators.push_back(makeEstimator(EstimatorMode::Oracle, robot.model(), params, &truth));
  SyntheticMocap leds(robot.model(), ledFramesMatching(robot.model(), "_led"), 0.002, 3, 6, 1);
  // Pre-generate the stream so the generator's own allocations stay outside.
  std::vector<SensorData> stream(900);
  std::vector<GroundTruth> truths(stream.size());
  for (std::size_t k = 0; k < stream.size(); ++k) {
    robot.sample(k * kDt, stream[k], truths[k]);
    leds.step(static_cast<int>(k), k * kDt, truths[k].q, stream[k]);
    if (k > 400 && k < 600 && !stream[k].leds.empty()) stream[k].leds[0].visible = false;  // occlusion
  }
  truth = truths[0];
  for (auto& estimator : estimators) estimator->reset(stream[0], StanceSide::Right);
  long allocations = 0;
  for (std::size_t k = 1; k < stream.size(); ++k) {
    truth.q = truths[k].q;  // sized already: no allocation
    truth.v = truths[k].v;
    const StanceSide stance = (k / 150) % 2 == 0 ? StanceSide::Right : StanceSide::Left;  // contact switches
    for (std::size_t e = 0; e < estimators.size(); ++e) {
      const long before = pab::test::allocationCount();
      estimators[e]->update(stream[k], stance);
      const long made = pab::test::allocationCount() - before;
      EXPECT_EQ(made, 0) << toString(estimators[e]->mode()) << " at tick " << k;
      allocations += made;
    }
  }
  EXPECT_EQ(allocations, 0);
  // The counter sees Eigen's heap: a dynamic vector inside the window counts.
  const long before = pab::test::allocationCount();
  { const Eigen::VectorXd probe = Eigen::VectorXd::Zero(10); ASSERT_EQ(probe.size(), 10); }
  EXPECT_GT(pab::test::allocationCount(), before);
}

}  // namespace
}  // namespace pab::estimation
