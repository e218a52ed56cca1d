// Series-elastic actuator: the locked-joint step response against the closed
// form of the damped oscillator, the current limit, and the SEA driving a
// free link in ODE against the continuous-time two-mass solution.

#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "sim/sea_actuator.hpp"
#include "sim_test_support.hpp"

namespace pab::sim {
namespace {

TEST(SeaActuator, LockedJointStepResponseMatchesTheDampedOscillator) {
  const ActuatorParams params;
  const double h = 1.0 / 1500.0;
  const SeaActuator sea(params, h);
  const double n = params.gear_ratio;
  const double inertia = params.rotor_inertia * n * n;
  const double k = params.spring_stiffness, c = params.spring_damping;
  const double current = 2.0;
  // J phi'' + c phi' + k phi = eta N K_t i, from rest.
  const double omega = std::sqrt(k / inertia);
  const double zeta = c / (2.0 * std::sqrt(k * inertia));
  const double omega_d = omega * std::sqrt(1.0 - zeta * zeta);
  const double final_angle = params.efficiency * n * params.torque_constant * current / k;
  ASSERT_LT(zeta, 1.0);  // the chosen spring damping leaves it underdamped
  SeaState motor;
  double worst = 0.0;
  for (int i = 1; i <= 1500; ++i) {
    sea.step(motor, current, 0.0, 0.0);
    const double t = i * h;
    const double decay = std::exp(-zeta * omega * t);
    const double expected = final_angle * (1.0 - decay * (std::cos(omega_d * t) + zeta * omega / omega_d *
                                                                                     std::sin(omega_d * t)));
    worst = std::max(worst, std::abs(motor.position - expected));
  }
  EXPECT_LT(worst, 1e-9 * final_angle);
  // After 1 s the spring holds the stall torque eta N K_t i.
  EXPECT_NEAR(sea.springTorque(motor, 0.0, 0.0), sea.stallTorque(current), 1e-6 * sea.stallTorque(current));
  EXPECT_NEAR(sea.stallTorque(1.0), 0.85 * 102.92 * 0.217, 1e-12);  // facts
}

TEST(SeaActuator, StepAveragedSpringTorqueIsTheMeanOverTheStep) {
  const ActuatorParams params;
  const double h = 1.0 / 1500.0;
  const SeaActuator coarse(params, h);
  const int fine_steps = 1000;
  const SeaActuator fine(params, h / fine_steps);
  SeaState a{0.01, 0.5}, b = a;
  const double average = coarse.step(a, 1.5, 0.002, -0.3);
  double mean = 0.0;  // the same interval sampled finely (midpoint of each sub-step)
  for (int i = 0; i < fine_steps; ++i) mean += fine.step(b, 1.5, 0.002, -0.3) / fine_steps;
  EXPECT_NEAR(average, mean, 1e-9 * std::abs(mean));
  EXPECT_NEAR(a.position, b.position, 1e-12);
}

TEST(SeaActuator, CurrentIsLimitedToThreeAmperes) {
  const SeaActuator sea(ActuatorParams{}, 1.0 / 1500.0);
  EXPECT_DOUBLE_EQ(sea.limitCurrent(10.0), 3.0);
  EXPECT_DOUBLE_EQ(sea.limitCurrent(-7.0), -3.0);
  EXPECT_DOUBLE_EQ(sea.limitCurrent(1.25), 1.25);
}

// A link on a hinge, the base welded to the world, no gravity: with the SEA
// the system is linear, x = [phi, phi', q, q'], x' = F x + G i.
TEST(SeaActuator, DrivesAFreeLinkInOdeLikeTheTwoMassSolution) {
  const double link_inertia = 0.05;  // kg m^2 about the hinge
  const std::string urdf =
      "<robot name='arm'><link name='base'><inertial><mass value='5'/>"
      "<inertia ixx='0.1' iyy='0.1' izz='0.1' ixy='0' ixz='0' iyz='0'/></inertial></link>"
      "<link name='arm'><inertial><mass value='1'/><inertia ixx='0.05' iyy='0.05' izz='0.05' ixy='0' ixz='0' "
      "iyz='0'/></inertial></link><joint name='hinge' type='continuous'><parent link='base'/><child link='arm'/>"
      "<axis xyz='0 0 1'/></joint></robot>";
  SimParams params = test::smallRobotParams("base");
  params.world.gravity = 0.0;
  params.world.fixed_base = true;
  params.world.solver = WorldParams::Solver::Direct;
  params.actuators.mode = ActuatorParams::Mode::SeriesElastic;
  Simulator sim(parseRobotDescription(urdf, "<arm>", params.ankles, params.model_mismatch), params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(8);
  q(3) = 1.0;
  q(2) = 1.0;
  sim.setState(q, Eigen::VectorXd::Zero(7));
  ActuatorCommand command = sim.makeCommand();
  command.motor_current(0) = 10.0;  // beyond the limit: 3 A are applied
  const int steps = 300;            // 0.2 s
  for (int i = 0; i < steps; ++i) {
    sim.step(command);
    ASSERT_DOUBLE_EQ(sim.sensors().motor_current(0), 3.0);
  }

  const ActuatorParams& a = params.actuators;
  const double n = a.gear_ratio, jr = a.rotor_inertia * n * n, k = a.spring_stiffness, c = a.spring_damping;
  Eigen::Matrix<double, 5, 5> system = Eigen::Matrix<double, 5, 5>::Zero();  // [x; i]
  system(0, 1) = 1.0;
  system(1, 0) = -k / jr, system(1, 1) = -c / jr, system(1, 2) = k / jr, system(1, 3) = c / jr;
  system(1, 4) = a.efficiency * n * a.torque_constant / jr;
  system(2, 3) = 1.0;
  system(3, 0) = k / link_inertia, system(3, 1) = c / link_inertia;
  system(3, 2) = -k / link_inertia, system(3, 3) = -c / link_inertia;
  Eigen::Matrix<double, 5, 1> start = Eigen::Matrix<double, 5, 1>::Zero();
  start(4) = 3.0;
  const Eigen::Matrix<double, 5, 1> exact = (system * (steps * sim.timeStep())).exp() * start;
  const GroundTruth truth = sim.groundTruth();
  // Coupling through one explicit torque per step: O(h) agreement.
  EXPECT_NEAR(truth.q(7), exact(2), 0.01 * std::abs(exact(2)));
  EXPECT_NEAR(truth.v(6), exact(3), 0.01 * std::abs(exact(3)));
  EXPECT_NEAR(truth.motor_position(0), exact(0), 0.01 * std::abs(exact(0)));
}

}  // namespace
}  // namespace pab::sim
