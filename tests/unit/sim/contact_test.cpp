// Ground contact: the normal forces that hold a resting body equal its
// weight (statics), and the contact switch closes and opens with the load.

#include <gtest/gtest.h>

#include "sim_test_support.hpp"

namespace pab::sim {
namespace {

using test::kMercuryUrdf;

TEST(Contact, BoxRestingOnTheGroundCarriesItsWeight) {
  const double mass = 2.0;
  SimParams params = test::smallRobotParams("block");
  Simulator sim(parseRobotDescription(test::boxUrdf(mass, 0.2, 0.2, 0.1), "<box>", params.ankles,
                                      params.model_mismatch), params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q(2) = 0.05 + 0.002;  // 2 mm above the ground
  q(3) = 1.0;
  sim.setState(q, Eigen::VectorXd::Zero(6));
  const ActuatorCommand command = sim.makeCommand();
  for (int i = 0; i < 1500; ++i) sim.step(command);  // 1 s to land and settle
  double normal = 0.0;
  const int samples = 750;
  for (int i = 0; i < samples; ++i) {
    sim.step(command);
    normal += sim.groundTruth().contact_force(2, 0) / samples;
    ASSERT_TRUE(sim.sensors().contact_switch(0));
  }
  EXPECT_NEAR(normal, mass * 9.81, 0.01 * mass * 9.81);
  // Penetration: weight / (4 points x stiffness), the softness chosen in ContactParams.
  EXPECT_NEAR(sim.groundTruth().q(2), 0.05 - mass * 9.81 / (4 * params.contact.stiffness), 2e-5);
  // Friction holds it: no drift.
  EXPECT_LT(sim.groundTruth().v.head<3>().norm(), 1e-6);

  q(2) = 0.5;  // lifted: the switch opens on the next step
  sim.setState(q, Eigen::VectorXd::Zero(6));
  sim.step(command);
  EXPECT_FALSE(sim.sensors().contact_switch(0));
  EXPECT_DOUBLE_EQ(sim.groundTruth().contact_force.col(0).norm(), 0.0);
}

TEST(Contact, MercuryStandingOnWeldedFeetCarriesItsWeightAndClosesBothSwitches) {
  SimParams params = idealParams();  // welded ankles: statically stable on the two line feet
  Simulator sim(kMercuryUrdf, params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q(3) = 1.0;
  q(2) = 0.03535 + 0.4575 + 0.47 + 0.018 + 0.005 + 0.001;  // sole 1 mm above the ground
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
  ActuatorCommand command = sim.makeCommand();
  double normal = 0.0;
  const int settle = 3000, samples = 1500;
  for (int i = 0; i < settle + samples; ++i) {
    // Stiff joint-space PD about q = 0 (the test's own controller).
    const GroundTruth truth = sim.groundTruth();
    command.joint_torque = -800.0 * truth.q.tail(sim.jointCount()) - 20.0 * truth.v.tail(sim.jointCount());
    sim.step(command);
    if (i >= settle) normal += sim.groundTruth().contact_force.row(2).sum() / samples;
  }
  const double weight = 20.2752 * 9.81;  // facts: total mass 20.2752 kg
  EXPECT_NEAR(normal, weight, 0.01 * weight);
  EXPECT_TRUE(sim.sensors().contact_switch.all());
  EXPECT_LT(sim.groundTruth().v.norm(), 1e-3);  // standing still
}

TEST(Contact, SlidingBoxStopsAfterTheCoulombDistance) {
  // v0^2 / (2 mu g) with mu = 1.8 (facts), along a friction-pyramid axis.
  SimParams params = test::smallRobotParams("block");
  Simulator sim(parseRobotDescription(test::boxUrdf(2.0, 0.2, 0.2, 0.1), "<box>", params.ankles,
                                      params.model_mismatch), params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q(2) = 0.05, q(3) = 1.0;
  sim.setState(q, Eigen::VectorXd::Zero(6));
  for (int i = 0; i < 1500; ++i) sim.step(sim.makeCommand());  // settle on the ground
  q = sim.groundTruth().q;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
  const double v0 = 1.5;
  v(0) = v0;
  sim.setState(q, v);
  for (int i = 0; i < 1500; ++i) sim.step(sim.makeCommand());
  const double distance = sim.groundTruth().q(0) - q(0);
  const double expected = v0 * v0 / (2.0 * 1.8 * 9.81);
  EXPECT_NEAR(distance, expected, 0.03 * expected);
  EXPECT_LT(std::abs(sim.groundTruth().v(0)), 1e-6);  // stuck again
}

TEST(Contact, SwitchHasHysteresisBetweenOpenAndCloseForce) {
  SimParams params = test::smallRobotParams("block");
  params.contact.switch_close_force = 30.0;  // N, above the 2 kg box's weight (19.6 N)
  params.contact.switch_open_force = 10.0;
  Simulator sim(parseRobotDescription(test::boxUrdf(2.0, 0.2, 0.2, 0.1), "<box>", params.ankles,
                                      params.model_mismatch), params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q(2) = 0.05;
  q(3) = 1.0;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
  v(2) = -0.3;  // landing at 0.3 m/s: the impact peak exceeds 30 N, then the weight alone holds it closed
  sim.setState(q, v);
  bool closed_once = false;
  for (int i = 0; i < 1500; ++i) {
    sim.step(sim.makeCommand());
    closed_once |= sim.sensors().contact_switch(0);
  }
  EXPECT_TRUE(closed_once);
  EXPECT_TRUE(sim.sensors().contact_switch(0));  // 19.6 N > open force: stays closed
  EXPECT_LT(sim.groundTruth().contact_force(2, 0), params.contact.switch_close_force);
}

}  // namespace
}  // namespace pab::sim
