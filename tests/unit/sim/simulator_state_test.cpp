// setState / groundTruth round trip: the link-frame <-> CoM bookkeeping and
// ODE's joint angle conventions, checked on random states. Also the step
// timing and the contact-free free fall against the closed form.

#include <gtest/gtest.h>

#include "sim_test_support.hpp"

namespace pab::sim {
namespace {

using test::kMercuryUrdf;

TEST(SimulatorState, RandomStatesReadBackExactly) {
  Simulator sim(kMercuryUrdf, SimParams{});
  std::mt19937_64 rng(7);
  GroundTruth truth = sim.makeGroundTruth();
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = test::randomConfiguration(sim.description(), test::commandJoints(sim), rng,
                                                        Eigen::Vector3d(0.3, -0.2, 2.0));
    const Eigen::VectorXd v = test::randomVelocity(sim.nv(), rng, 1.0);
    Eigen::VectorXd ankles = 0.5 * test::randomVelocity(4, rng, 1.0).cwiseMin(1.0).cwiseMax(-1.0);
    const Eigen::VectorXd ankle_rates = test::randomVelocity(4, rng, 1.0);
    sim.setState(q, v, ankles, ankle_rates);
    sim.groundTruth(truth);
    // Same rotation; the quaternion sign is free.
    const double sign = truth.q.segment<4>(3).dot(q.segment<4>(3)) >= 0 ? 1.0 : -1.0;
    Eigen::VectorXd expected = q;
    expected.segment<4>(3) *= sign;
    EXPECT_LT((truth.q - expected).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
    EXPECT_LT((truth.v - v).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
    EXPECT_LT((truth.ankle_angles - ankles).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((truth.ankle_rates - ankle_rates).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(SimulatorState, FreeFallAcceleratesAtMinusGAndTheAccelerometerReadsZero) {
  SimParams params = idealParams();
  params.ankles.mode = AnkleParams::Mode::Passive;  // all bodies moving freely together
  Simulator sim(kMercuryUrdf, params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q(2) = 10.0;
  q(3) = 1.0;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(sim.nv());
  v(0) = 0.5;  // some horizontal speed: must stay constant
  const Eigen::VectorXd ankles = Eigen::Vector4d(-0.5, 0.0, -0.5, 0.0);  // at the spring rest angle
  sim.setState(q, v, ankles, Eigen::VectorXd::Zero(4));
  ActuatorCommand command = sim.makeCommand();
  const int steps = 750;  // 0.5 s
  for (int i = 0; i < steps; ++i) {
    sim.step(command);
    const GroundTruth truth = sim.groundTruth();
    ASSERT_NEAR(truth.base_acceleration.z(), -9.81, 1e-9);
    ASSERT_NEAR(truth.base_acceleration.x(), 0.0, 1e-9);
    ASSERT_LT(sim.sensors().imu.specific_force.norm(), 1e-9);
  }
  const GroundTruth truth = sim.groundTruth();
  const double t = steps * sim.timeStep();
  EXPECT_DOUBLE_EQ(sim.time(), t);
  // Semi-implicit Euler: z_n = z0 - g h^2 n (n + 1) / 2, exactly.
  const double h = sim.timeStep();
  EXPECT_NEAR(truth.q(2), 10.0 - 9.81 * h * h * steps * (steps + 1) / 2.0, 1e-9);
  EXPECT_NEAR(truth.q(0), 0.5 * t, 1e-9);
  EXPECT_NEAR(truth.v(2), -9.81 * t, 1e-9);
}

TEST(SimulatorState, FillsTheProjectWideSensorData) {
  Simulator sim(kMercuryUrdf, SimParams{});
  ASSERT_EQ(sim.footNames(), (std::vector<std::string>{"r_foot", "l_foot"}));  // SensorData: (right, left)
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q(2) = 0.985, q(3) = 1.0;  // right foot on the ground, left foot lifted by abduction
  for (int j = 0; j < sim.jointCount(); ++j)
    if (sim.jointNames()[j] == "l_abduction") q(7 + j) = 0.2;
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
  ActuatorCommand command = sim.makeCommand();
  for (int i = 0; i < 30; ++i) sim.step(command);
  SensorData data;
  data.resize(sim.jointCount(), sim.ledNames().size());
  sim.read(data);
  const SensorReadings& s = sim.sensors();
  EXPECT_EQ(data.time, s.time);
  for (int j = 0; j < sim.jointCount(); ++j) {
    EXPECT_DOUBLE_EQ(data.motor_position(j), s.motor_position(j) / 102.92);
    EXPECT_DOUBLE_EQ(data.joint_position(j), s.joint_position(j));
  }
  EXPECT_TRUE(data.foot_contact[0]);   // right
  EXPECT_FALSE(data.foot_contact[1]);  // left, lifted
  EXPECT_EQ(data.imu.linear_acceleration, s.imu.specific_force);
  EXPECT_GT(data.mocap_time, 0.0);
  EXPECT_EQ(data.leds[0].visible, s.mocap.visible(0));
  pab::GroundTruth truth;
  truth.resize(sim.jointCount());
  sim.read(truth);
  EXPECT_LT((truth.q - sim.groundTruth().q).norm(), 1e-15);
}

TEST(SimulatorState, BaseForceAcceleratesTheCentreOfMassAtForceOverMass) {
  SimParams params = test::exactParams();  // zero gravity, no contacts
  Simulator sim(kMercuryUrdf, params);
  std::mt19937_64 rng(8);
  const Eigen::VectorXd q = test::randomConfiguration(sim.description(), test::commandJoints(sim), rng,
                                                      Eigen::Vector3d(0, 0, 5));
  sim.setState(q, test::randomVelocity(sim.nv(), rng, 0.5));
  const Eigen::Vector3d force(12.0, -5.0, 30.0);
  sim.setBaseForce(force);
  pab::GroundTruth after;
  after.resize(sim.jointCount());
  const int steps = 300;
  for (int i = 0; i < steps; ++i) sim.step(sim.makeCommand());
  sim.read(after);
  // Newton for the whole robot: the CoM moves as a force-free twin's (same
  // state, internal motion included) plus F / M integrated by semi-implicit
  // Euler, sum_n n h^2 = h^2 n (n + 1) / 2. M = 20.2752 kg (facts).
  const double mass = 20.2752, h = sim.timeStep();
  const Eigen::Vector3d pushed = force / mass * h * h * steps * (steps + 1) / 2.0;
  Simulator free_sim(kMercuryUrdf, params);
  std::mt19937_64 rng2(8);
  const Eigen::VectorXd q2 = test::randomConfiguration(free_sim.description(), test::commandJoints(free_sim), rng2,
                                                       Eigen::Vector3d(0, 0, 5));
  free_sim.setState(q2, test::randomVelocity(free_sim.nv(), rng2, 0.5));
  pab::GroundTruth drift;
  drift.resize(free_sim.jointCount());
  for (int i = 0; i < steps; ++i) free_sim.step(free_sim.makeCommand());
  free_sim.read(drift);
  EXPECT_LT((after.com - drift.com - pushed).norm(), 1e-6 * pushed.norm());
}

TEST(SimulatorState, RejectsWrongSizes) {
  Simulator sim(kMercuryUrdf, SimParams{});
  EXPECT_THROW(sim.setState(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(12)), std::invalid_argument);
  ActuatorCommand command;
  command.motor_current = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(sim.step(command), std::invalid_argument);
  SimParams params;
  params.joint_order = {"r_knee"};
  EXPECT_THROW(Simulator(kMercuryUrdf, params), std::invalid_argument);
  params.joint_order.clear();
  params.imu.frame = "nowhere";
  EXPECT_THROW(Simulator(kMercuryUrdf, params), std::invalid_argument);
  params.imu.frame = "imu";
  params.foot_order = {"r_shank"};  // no collision box
  EXPECT_THROW(Simulator(kMercuryUrdf, params), std::invalid_argument);
  SensorData unsized;
  EXPECT_THROW(sim.read(unsized), std::invalid_argument);
}

}  // namespace
}  // namespace pab::sim
