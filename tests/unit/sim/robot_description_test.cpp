// The URDF -> rigid bodies step: merging, passive ankles, mismatch, errors.
// References: the URDF's numbers summed and shifted by hand (parallel axis theorem).

#include <gtest/gtest.h>

#include "common/input_error.hpp"
#include "sim/robot_description.hpp"
#include "sim_test_support.hpp"

namespace pab::sim {
namespace {

using test::kMercuryUrdf;

AnkleParams welded() {
  AnkleParams ankles;
  ankles.mode = AnkleParams::Mode::Welded;
  return ankles;
}

TEST(RobotDescription, MercuryPassiveAnklesGiveNineBodiesAndTwoUniversalJoints) {
  const RobotDescription robot = loadRobotDescription(kMercuryUrdf, AnkleParams{}, ModelMismatch{{}});
  EXPECT_EQ(robot.bodies.size(), 9u);
  int revolute = 0, ankles = 0;
  for (const JointSpec& joint : robot.joints) (joint.kind == JointKind::Revolute ? revolute : ankles)++;
  EXPECT_EQ(revolute, 6);
  EXPECT_EQ(ankles, 2);
  // 8 + 2 (2.1656 + 3.2 + 0.649 + 0.123) kg, from the URDF.
  EXPECT_NEAR(robot.totalMass(), 20.2752, 1e-12);
  // 13 LEDs, the IMU, and every link is a frame (9 moving links).
  EXPECT_EQ(robot.frames.size(), 13u + 1u + 9u);
  ASSERT_EQ(robot.boxes.size(), 2u);
  for (const CollisionBoxSpec& box : robot.boxes) {
    EXPECT_TRUE(box.size.isApprox(Eigen::Vector3d(0.2, 0.01, 0.01)));
    EXPECT_TRUE(box.body_to_box.translation().isApprox(Eigen::Vector3d(0, 0, -0.018)));
  }
  const int foot = robot.findJoint("r_ankle");
  ASSERT_GE(foot, 0);
  EXPECT_EQ(robot.joints[foot].kind, JointKind::PassiveAnkle);
  EXPECT_TRUE(robot.joints[foot].parent_to_joint.translation().isApprox(Eigen::Vector3d(0, 0, -0.47)));
}

TEST(RobotDescription, WeldedAnkleMergesFootIntoShankWithParallelAxisInertia) {
  const RobotDescription robot = loadRobotDescription(kMercuryUrdf, welded(), ModelMismatch{{}});
  EXPECT_EQ(robot.bodies.size(), 7u);
  const auto shank = std::find_if(robot.bodies.begin(), robot.bodies.end(),
                                  [](const BodySpec& b) { return b.name == "r_shank"; });
  ASSERT_NE(shank, robot.bodies.end());
  const double m1 = 0.649, z1 = -0.235, m2 = 0.123, z2 = -0.47;
  const double mass = m1 + m2, z = (m1 * z1 + m2 * z2) / mass;
  EXPECT_NEAR(shank->mass, mass, 1e-12);
  EXPECT_TRUE(shank->com.isApprox(Eigen::Vector3d(0, 0, z), 1e-12));
  const double iyy = 0.00338 + m1 * (z1 - z) * (z1 - z) + 0.00001 + m2 * (z2 - z) * (z2 - z);
  EXPECT_NEAR(shank->inertia(1, 1), iyy, 1e-12);
  EXPECT_NEAR(shank->inertia(2, 2), 0.000011 + 0.00001, 1e-12);  // both CoMs on the z axis
  // The foot box now belongs to the shank, 0.47 + 0.018 m below its frame.
  for (const CollisionBoxSpec& box : robot.boxes)
    if (box.link == "r_foot") {
      EXPECT_NEAR(box.body_to_box.translation().z(), -0.488, 1e-12);
    }
}

TEST(RobotDescription, ModelMismatchShiftsCoMAndScalesMass) {
  ModelMismatch mismatch;  // default: the authors' body CoM x = -0.02 m
  mismatch.links.push_back({"r_thigh", Eigen::Vector3d::Zero(), 1.5});
  const RobotDescription robot = loadRobotDescription(kMercuryUrdf, AnkleParams{}, mismatch);
  EXPECT_NEAR(robot.bodies[0].com.x(), -0.02, 1e-12);
  EXPECT_NEAR(robot.bodies[0].com.z(), 0.22524, 1e-12);
  EXPECT_NEAR(robot.totalMass(), 20.2752 + 0.5 * 3.2, 1e-12);
  for (const BodySpec& body : robot.bodies)
    if (body.name == "r_thigh") {
      EXPECT_NEAR(body.inertia(0, 0), 1.5 * 0.038482, 1e-12);
    }
}

TEST(RobotDescription, BadInputThrowsInputErrorNamingTheProblem) {
  EXPECT_THROW(loadRobotDescription("/nonexistent.urdf", AnkleParams{}, ModelMismatch{}), InputError);
  EXPECT_THROW(parseRobotDescription("<robot name='x'><link", "<test>", AnkleParams{}, ModelMismatch{}), InputError);
  ModelMismatch unknown{{{"no_such_link", Eigen::Vector3d::Zero(), 1.0}}};
  try {
    loadRobotDescription(kMercuryUrdf, AnkleParams{}, unknown);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(error.reason().find("no_such_link"), std::string::npos);
  }
  AnkleParams ankles;
  ankles.joints = {"r_knee"};  // not a fixed joint
  EXPECT_THROW(loadRobotDescription(kMercuryUrdf, ankles, ModelMismatch{{}}), InputError);
}

TEST(SimParams, DefaultsAreValidAndEveryBadValueIsReported) {
  EXPECT_TRUE(SimParams{}.validate().empty());
  EXPECT_TRUE(idealParams().validate().empty());
  SimParams bad;
  bad.world.time_step = -1.0;
  bad.contact.stiffness = 0.0;
  bad.contact.switch_close_force = 1.0;  // below the open force 10 N
  bad.actuators.efficiency = 1.5;
  bad.mocap.occlusions.push_back({"r_led3", 1.0, -0.5});
  const std::vector<std::string> problems = bad.validate();
  EXPECT_EQ(problems.size(), 5u);
  bool names_stiffness = false;
  for (const std::string& p : problems) names_stiffness |= p.find("sim.contact.stiffness") != std::string::npos;
  EXPECT_TRUE(names_stiffness);
  EXPECT_THROW(bad.validateOrThrow(), std::invalid_argument);
}

}  // namespace
}  // namespace pab::sim
