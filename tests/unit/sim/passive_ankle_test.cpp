// Passive spring-loaded ankles (facts: 0.02 N m/rad, 0.005 N m s/rad, rest
// -0.5 rad): a foot in the air relaxes like the closed-form overdamped
// oscillator I th'' + c th' + k (th - rest) = 0; and the default Mercury sim
// (passive ankles, SEAs, mismatch) stays physical when it falls over.

#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_support.hpp"

namespace pab::sim {
namespace {

using test::kMercuryUrdf;

TEST(PassiveAnkle, FootInTheAirRelaxesToTheRestAngleLikeTheClosedForm) {
  SimParams params = idealParams();
  params.ankles.mode = AnkleParams::Mode::Passive;
  params.world.gravity = 0.0;
  params.world.fixed_base = true;
  Simulator sim(kMercuryUrdf, params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q(2) = 2.0, q(3) = 1.0;
  const double start_pitch = 0.3, start_roll = -0.2;
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()), Eigen::Vector4d(start_pitch, start_roll, start_pitch, start_roll),
               Eigen::Vector4d::Zero());
  // Foot about the ankle: its CoM is at the ankle (URDF), so I = Iyy = Ixx = 1e-5 kg m^2.
  const double inertia = 1e-5, k = params.ankles.stiffness, c = params.ankles.damping;
  const double disc = std::sqrt(c * c - 4 * inertia * k);
  const double r1 = (-c + disc) / (2 * inertia), r2 = (-c - disc) / (2 * inertia);  // both < 0: overdamped
  auto closed_form = [&](double x0, double t) {  // x(0) = x0, x'(0) = 0
    return x0 * (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r2 - r1);
  };
  GroundTruth truth = sim.makeGroundTruth();
  const ActuatorCommand command = sim.makeCommand();
  const double pitch0 = start_pitch - params.ankles.pitch_rest, roll0 = start_roll - params.ankles.roll_rest;
  double worst = 0.0;
  for (int i = 1; i <= 1500; ++i) {
    sim.step(command);
    sim.groundTruth(truth);
    const double t = i * sim.timeStep();
    for (int a = 0; a < 2; ++a) {
      worst = std::max(worst, std::abs(truth.ankle_angles(2 * a) - params.ankles.pitch_rest - closed_form(pitch0, t)) / std::abs(pitch0));
      worst = std::max(worst, std::abs(truth.ankle_angles(2 * a + 1) - params.ankles.roll_rest - closed_form(roll0, t)) / std::abs(roll0));
    }
  }
  // Semi-implicit Euler on the slow mode (time constant 0.25 s, h = 0.67 ms): O(h / tau).
  EXPECT_LT(worst, 5e-3);
  EXPECT_NEAR(truth.ankle_angles(0), params.ankles.pitch_rest + closed_form(pitch0, 1.0), 5e-3 * std::abs(pitch0));
}

TEST(PassiveAnkle, DefaultMercuryFallsOverPhysically) {
  Simulator sim(kMercuryUrdf, SimParams{});  // passive ankles, SEAs, body CoM x = -0.02 m
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q(2) = 0.03535 + 0.4575 + 0.47 + 0.023 + 0.002, q(3) = 1.0;
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
  const ActuatorCommand command = sim.makeCommand();  // zero current: the robot collapses
  GroundTruth truth = sim.makeGroundTruth();
  double lowest_sole = 1.0;
  for (int i = 0; i < 4500; ++i) {
    sim.step(command);
    sim.groundTruth(truth);
    ASSERT_TRUE(truth.q.allFinite() && truth.v.allFinite()) << "step " << i;
    lowest_sole = std::min(lowest_sole, truth.foot_position.row(2).minCoeff());
    for (int a = 0; a < 2; ++a) {
      ASSERT_LE(std::abs(truth.ankle_angles(2 * a)), sim.params().ankles.pitch_limit + 0.05);
      ASSERT_LE(std::abs(truth.ankle_angles(2 * a + 1)), sim.params().ankles.roll_limit + 0.05);
    }
  }
  // The foot frames never sink below the sole boxes' depth (0.018 + 0.005 m) by more than 1 cm.
  EXPECT_GT(lowest_sole, -0.01);
  EXPECT_LT(truth.q(2), 0.6);               // it fell
  EXPECT_LT(truth.v.head<6>().norm(), 0.5);  // and came to rest on the ground
  EXPECT_GT(truth.other_contact_force.z(), 0.0);  // lying on its torso box (sim.contact.extra_boxes)
}

}  // namespace
}  // namespace pab::sim
