// Ground contact: the normal forces that hold a resting body equal its
// weight (statics), the contact switch closes and opens with the load, and
// a box lying on a face is held alike as four corner contacts or as one patch
// (ContactParams::Sole): the same statics, sliding, tipping thresholds (the
// centre of pressure reaches the face's edge) and the torsion their friction
// bounds give, each against its closed form.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <ode/ode.h>
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <numbers>
#include <string>

#include "sim_test_support.hpp"

namespace pab::sim {
namespace {

using test::kMercuryUrdf;

// Each test runs with both sole models.
class SoleContact : public ::testing::TestWithParam<ContactParams::Sole> {
 protected:
  SimParams blockParams() const {
    SimParams params = test::smallRobotParams("block");
    params.contact.sole = GetParam();
    return params;
  }
  bool patch() const { return GetParam() == ContactParams::Sole::Patch; }
};

INSTANTIATE_TEST_SUITE_P(Sole, SoleContact, ::testing::Values(ContactParams::Sole::Patch, ContactParams::Sole::Corners),
                         [](const auto& info) {
                           return std::string(info.param == ContactParams::Sole::Patch ? "Patch" : "Corners");
                         });

TEST_P(SoleContact, BoxRestingOnTheGroundCarriesItsWeight) {
  const double mass = 2.0;
  SimParams params = blockParams();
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
  EXPECT_NEAR(sim.groundTruth().q(2), 0.05 - mass * 9.81 / (4 * params.contact.stiffness), 1e-9);
  // Friction holds it: no drift.
  EXPECT_LT(sim.groundTruth().v.head<3>().norm(), 1e-6);
  EXPECT_EQ(sim.groundTruth().contact_points, patch() ? 1 : 4);

  q(2) = 0.5;  // lifted: the switch opens on the next step
  sim.setState(q, Eigen::VectorXd::Zero(6));
  sim.step(command);
  EXPECT_FALSE(sim.sensors().contact_switch(0));
  EXPECT_DOUBLE_EQ(sim.groundTruth().contact_force.col(0).norm(), 0.0);
}

TEST_P(SoleContact, MercuryStandingOnWeldedFeetCarriesItsWeightAndClosesBothSwitches) {
  SimParams params = idealParams();  // welded ankles: statically stable on the two line feet
  params.contact.sole = GetParam();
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
  EXPECT_EQ(sim.groundTruth().contact_points, patch() ? 2 : 8);  // each sole one patch, or its four corners
}

TEST_P(SoleContact, SlidingBoxStopsAfterTheCoulombDistance) {
  // v0^2 / (2 mu g) with mu = 1.8 (facts), along a friction-pyramid axis.
  SimParams params = blockParams();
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

// ODE's Dantzig solver reports "LCP internal error" (a degenerate pivot it
// recovers from) for four corner contacts whose load has shifted onto one
// edge, as in the tipping test below; silenced there so the test log stays
// clean.
struct QuietOdeMessages {
  QuietOdeMessages() : saved(dGetMessageHandler()) { dSetMessageHandler([](int, const char*, va_list) {}); }
  ~QuietOdeMessages() { dSetMessageHandler(saved); }
  QuietOdeMessages(const QuietOdeMessages&) = delete;
  QuietOdeMessages& operator=(const QuietOdeMessages&) = delete;
  dMessageFunction* saved;
};

// Largest rotation (rad) from its start of a tall block (edges `size`, set
// down in orientation `start`, its CoM 0.2 m up) pushed sideways at its CoM
// for 1 s, or until it passes 0.2 rad.
double tiltUnderPush(const SimParams& params, const Eigen::Vector3d& size, const Eigen::Quaterniond& start,
                     const Eigen::Vector3d& push) {
  const QuietOdeMessages quiet;
  Simulator sim(parseRobotDescription(test::boxUrdf(2.0, size.x(), size.y(), size.z()), "<box>", params.ankles,
                                      params.model_mismatch), params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q(2) = 0.2;
  q(3) = start.w(), q(4) = start.x(), q(5) = start.y(), q(6) = start.z();
  sim.setState(q, Eigen::VectorXd::Zero(6));
  for (int i = 0; i < 750; ++i) sim.step(sim.makeCommand());  // settle
  sim.setBaseForce(push);
  double tilt = 0.0;
  for (int i = 0; i < 1500; ++i) {
    sim.step(sim.makeCommand());
    const Eigen::Vector4d& wxyz = sim.groundTruth().q.segment<4>(3);
    const Eigen::Quaterniond r(wxyz(0), wxyz(1), wxyz(2), wxyz(3));
    tilt = std::max(tilt, start.angularDistance(r));
    if (tilt > 0.2) break;  // tipping over; spare ODE the block's fall onto its side
  }
  return tilt;
}

// The sole's half extents along world x and y: it tips about an edge when
// the push's moment F h (h = 0.2 m) exceeds the weight's W x half extent,
// long before it slides (mu = 1.8). Upright, yawed (the patch's axes follow
// the box), lying on its side (the face across box axis x, not z) and both.
struct TippingCase {
  const char* name;
  Eigen::Vector3d size;  // m, box edges
  Eigen::Quaterniond start;
  double half_x, half_y;  // m, the sole's half extents along world x and y
};

TEST_P(SoleContact, TallBlockTipsWhenTheCentreOfPressureWouldLeaveTheSole) {
  const SimParams params = blockParams();
  const double weight = 2.0 * 9.81, height = 0.2;
  const double half_pi = std::numbers::pi / 2;
  const TippingCase cases[] = {
      {"upright", {0.1, 0.2, 0.4}, Eigen::Quaterniond::Identity(), 0.05, 0.1},
      {"yawed", {0.1, 0.2, 0.4}, Eigen::Quaterniond(Eigen::AngleAxisd(half_pi, Eigen::Vector3d::UnitZ())), 0.1, 0.05},
      {"on its side", {0.4, 0.2, 0.1}, Eigen::Quaterniond(Eigen::AngleAxisd(-half_pi, Eigen::Vector3d::UnitY())), 0.05,
       0.1},
      // Not a rotation about one axis, so its transpose turns other faces down.
      {"on its side, yawed", {0.4, 0.2, 0.1},
       Eigen::Quaterniond(Eigen::AngleAxisd(half_pi, Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(-half_pi, Eigen::Vector3d::UnitY())),
       0.1, 0.05},
  };
  for (const TippingCase& c : cases) {
    const double along_x = weight * c.half_x / height, along_y = weight * c.half_y / height;
    EXPECT_LT(tiltUnderPush(params, c.size, c.start, {0.8 * along_x, 0, 0}), 2e-3) << c.name;
    EXPECT_GT(tiltUnderPush(params, c.size, c.start, {1.2 * along_x, 0, 0}), 0.1) << c.name;
    EXPECT_LT(tiltUnderPush(params, c.size, c.start, {0, 0.8 * along_y, 0}), 2e-3) << c.name;
    EXPECT_GT(tiltUnderPush(params, c.size, c.start, {0, 1.2 * along_y, 0}), 0.1) << c.name;
  }
}

TEST_P(SoleContact, SpinningBoxStopsWithinTheTorsionItsFrictionBounds) {
  // A 0.2 m square sole spun at w0 about the vertical. The patch bounds the
  // torsion at mu W r (r the half diagonal), so it stops after
  // w0^2 Iz / (2 mu W r). The corners' friction pyramids (axes x and y) saturate
  // both axes at each corner, whose spin velocity is diagonal: sqrt(2) mu W r,
  // an angle sqrt(2) shorter.
  SimParams params = blockParams();
  params.contact.friction = 0.1;  // [-] a slow stop, many steps to measure
  const double mass = 2.0, side = 0.2, w0 = 3.0;
  Simulator sim(parseRobotDescription(test::boxUrdf(mass, side, side, 0.1), "<box>", params.ankles,
                                      params.model_mismatch), params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q(2) = 0.05, q(3) = 1.0;
  sim.setState(q, Eigen::VectorXd::Zero(6));
  for (int i = 0; i < 750; ++i) sim.step(sim.makeCommand());
  q = sim.groundTruth().q;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
  v(5) = w0;
  sim.setState(q, v);
  double angle = 0.0;
  for (int i = 0; i < 1500; ++i) {
    sim.step(sim.makeCommand());
    angle += sim.groundTruth().v(5) * params.world.time_step;
  }
  const double iz = mass * 2 * side * side / 12, r = std::hypot(0.5 * side, 0.5 * side);
  const double patch_angle = w0 * w0 * iz / (2 * params.contact.friction * mass * 9.81 * r);
  EXPECT_NEAR(angle, patch() ? patch_angle : patch_angle / std::sqrt(2.0), 0.05 * patch_angle);
  EXPECT_LT(std::abs(sim.groundTruth().v(5)), 1e-6);  // stopped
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
