// PAB's Valkyrie and Atlas URDFs (scripts/make_humanoid_urdfs.py) against the
// numbers robot-models.md computed independently from the original release
// (sections 2.3/2.4 and 3.3/3.4: "Totals (computed)" and "Joint groups"),
// loaded through PAB's loader and through MuJoCo (tests/support/
// mujoco_reference.cpp writes its MJCF from urdfdom's parse, not from PAB's
// model), and PAB's mass matrix against MuJoCo's at random configurations.
//
// Tolerances: a length or CoM is held to half a unit in its last printed
// digit (e.g. 0.275409 -> 5e-7 m, -0.0239 -> 5e-5 m). Masses are sums of the
// tables' masses, exact in decimal: Atlas's 146.554 and the leg masses to
// 1e-9 kg; Valkyrie's total is exactly 135.8995745 (63 tabulated links +
// 5 x 1e-07 + 8 x 1e-05 kg placeholders), printed as 135.899574, so it is held
// to one unit of that digit, 1e-6 kg. The mass-matrix comparison uses the
// 1e-9 relative bound of mujoco_comparison_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <urdf_parser/urdf_parser.h>

#include "model/dynamics.hpp"
#include "support/mujoco_reference.hpp"
#include "support/random_state.hpp"

namespace pab::model {
namespace {

struct JointFact {
  const char* name;
  Eigen::Vector3d axis;  // as the joint-group table writes it (normalised by the loader)
};

struct Expected {
  const char* name;
  const char* path;
  int links, fixedJoints;
  double totalMass, massTolerance;    // kg
  std::vector<JointFact> joints;      // actuated, in q idx order (Joint groups table)
  const char *leftHip, *rightHip;     // first link of each leg subtree
  double legMass, legMassTolerance;   // kg, each leg
  Eigen::Vector3d com, comTolerance;  // whole-body CoM at q = 0, pelvis frame, m
  const char *leftAnkle, *rightAnkle; // frames at the ankle joints
  double hipWidth, ankleDistance;     // m (lateral distances at q = 0)
  double pelvisAboveAnkle;            // m, sum of z offsets pelvis -> ankle
  double pelvisAboveSole;             // m, to the foot box bottom; NaN: no box in the URDF
  std::vector<std::string> frames;    // sensor frames the tables list
};

const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                      Z = Eigen::Vector3d::UnitZ();

Expected valkyrie() {
  // robot-models.md 2 (header), 2.3, 2.4.
  return {"valkyrie", PAB_SOURCE_DIR "/robots/valkyrie/valkyrie.urdf", 76, 47,
          135.899574, 1e-6,
          {{"leftHipYaw", Z}, {"leftHipRoll", X}, {"leftHipPitch", Y}, {"leftKneePitch", Y},
           {"leftAnklePitch", Y}, {"leftAnkleRoll", X},
           {"rightHipYaw", Z}, {"rightHipRoll", X}, {"rightHipPitch", Y}, {"rightKneePitch", Y},
           {"rightAnklePitch", Y}, {"rightAnkleRoll", X},
           {"torsoYaw", Z}, {"torsoPitch", Y}, {"torsoRoll", X},
           {"leftShoulderPitch", Y}, {"leftShoulderRoll", X}, {"leftShoulderYaw", Y},
           {"leftElbowPitch", Z}, {"leftForearmYaw", Y},
           {"lowerNeckPitch", Y}, {"neckYaw", Z}, {"upperNeckPitch", Y},
           {"rightShoulderPitch", Y}, {"rightShoulderRoll", X}, {"rightShoulderYaw", Y},
           {"rightElbowPitch", Z}, {"rightForearmYaw", Y}},
          "leftHipYawLink", "rightHipYawLink", 24.855, 1e-9,
          {-0.00796, -0.00079, -0.0239}, {5e-6, 5e-6, 5e-5},
          "leftFoot", "rightFoot", 0.2032, 0.275409, 1.083429, 1.171429,
          {"leftCOP_Frame", "rightCOP_Frame", "pelvisMiddleImu_Frame", "pelvisRearImu_Frame",
           "leftTorsoImu_Frame", "leftHazardCamera_Frame", "rightHazardCamera_Frame", "head_imu_link",
           "head_hokuyo_frame", "left_camera_frame", "right_camera_frame"}};
}

Expected atlas() {
  // robot-models.md 3 (header), 3.3, 3.4. The release's feet are meshes; PAB's
  // sole box (scripts/make_humanoid_urdfs.py) puts the sole where 3.3's SDF
  // soft-feet box has it: pelvis 0.9435 above it at q = 0.
  const Eigen::Vector3d shyLeft(0, 0.5, 0.866025), shyRight(0, 0.5, -0.866025);
  return {"atlas", PAB_SOURCE_DIR "/robots/atlas/atlas.urdf", 34, 6,
          146.554, 1e-9,
          {{"back_bkz", Z}, {"back_bky", Y}, {"back_bkx", X},
           {"l_arm_shy", shyLeft}, {"l_arm_shx", X}, {"l_arm_ely", Y}, {"l_arm_elx", X},
           {"l_arm_wry", Y}, {"l_arm_wrx", X},
           {"r_arm_shy", shyRight}, {"r_arm_shx", X}, {"r_arm_ely", Y}, {"r_arm_elx", X},
           {"r_arm_wry", Y}, {"r_arm_wrx", X},
           {"l_leg_hpz", Z}, {"l_leg_hpx", X}, {"l_leg_hpy", Y}, {"l_leg_kny", Y},
           {"l_leg_aky", Y}, {"l_leg_akx", X},
           {"r_leg_hpz", Z}, {"r_leg_hpx", X}, {"r_leg_hpy", Y}, {"r_leg_kny", Y},
           {"r_leg_aky", Y}, {"r_leg_akx", X}},
          "l_uglut", "r_uglut", 18.377, 1e-9,
          {-0.01581, -0.00004, 0.20917}, {5e-6, 5e-6, 5e-6},
          "l_foot", "r_foot", 0.178, 0.178, 0.846, 0.9435,
          {"l_situational_awareness_camera_optical_frame", "r_situational_awareness_camera_optical_frame",
           "rear_situational_awareness_camera_optical_frame"}};
}

class HumanoidUrdf : public ::testing::TestWithParam<Expected (*)()> {
 protected:
  HumanoidUrdf()
      : e(GetParam()()), urdf(test::readFile(e.path)), model(buildModel(urdf, e.path)), data(model),
        reference(model, urdf), q0(neutralConfiguration(model)) {
    reference.setState(q0, Eigen::VectorXd::Zero(model.nv));
    forwardKinematics(model, data, q0);
  }

  // Sum of PAB body masses in the subtree of the body `link` is on.
  double subtreeMass(const std::string& link) const {
    double mass = 0;
    std::vector<int> open{model.bodyIndex(link)};
    while (!open.empty()) {
      const Body& body = model.bodies[static_cast<std::size_t>(open.back())];
      open.pop_back();
      mass += body.inertia.mass;
      open.insert(open.end(), body.children.begin(), body.children.end());
    }
    return mass;
  }
  Eigen::Vector3d pab(const std::string& frame) const { return framePosition(data, model.frameIndex(frame)); }
  int mujocoBody(const std::string& link) const {
    const int id = mj_name2id(reference.mujocoModel(), mjOBJ_BODY, link.c_str());
    EXPECT_GE(id, 0) << link;
    return id;
  }

  Expected e;
  std::string urdf;
  Model model;
  Data data;
  test::MujocoReference reference;
  Eigen::VectorXd q0;  // base at the world origin, joints at zero
};

TEST_P(HumanoidUrdf, LinkAndJointCountsMatchTheTables) {
  const auto parsed = urdf::parseURDF(urdf);
  ASSERT_TRUE(parsed);
  int fixed = 0, revolute = 0;
  for (const auto& [name, joint] : parsed->joints_) {
    fixed += joint->type == urdf::Joint::FIXED;
    revolute += joint->type == urdf::Joint::REVOLUTE;
  }
  EXPECT_EQ(static_cast<int>(parsed->links_.size()), e.links);
  EXPECT_EQ(static_cast<int>(parsed->joints_.size()), e.links - 1);
  EXPECT_EQ(fixed, e.fixedJoints);
  EXPECT_EQ(revolute, static_cast<int>(e.joints.size()));
  EXPECT_EQ(parsed->getRoot()->name, "pelvis");
  EXPECT_EQ(static_cast<int>(model.frames.size()), e.links);  // one PAB frame per link
  for (const std::string& frame : e.frames) EXPECT_TRUE(model.findFrame(frame)) << frame;
}

TEST_P(HumanoidUrdf, TotalMass) {
  std::printf("%s: total mass %.9f kg (PAB), %.9f kg (MuJoCo)\n", e.name, totalMass(model),
              reference.mujocoModel()->body_subtreemass[mujocoBody("pelvis")]);
  EXPECT_NEAR(totalMass(model), e.totalMass, e.massTolerance);
  const mjModel* m = reference.mujocoModel();
  EXPECT_NEAR(m->body_subtreemass[mujocoBody("pelvis")], e.totalMass, e.massTolerance);
}

TEST_P(HumanoidUrdf, ActuatedJointsInTheTablesOrder) {
  const int n = static_cast<int>(e.joints.size());
  ASSERT_EQ(model.nj, n);
  EXPECT_EQ(model.nv, 6 + n);
  EXPECT_EQ(model.nq, 7 + n);
  const mjModel* m = reference.mujocoModel();
  ASSERT_EQ(m->njnt, 1 + n);  // the free joint, then the hinges
  EXPECT_EQ(m->nv, 6 + n);
  for (int j = 0; j < n; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    EXPECT_EQ(joint.name, e.joints[static_cast<std::size_t>(j)].name) << j;
    EXPECT_EQ(joint.type, JointType::Revolute) << joint.name;
    EXPECT_LE((joint.axis - e.joints[static_cast<std::size_t>(j)].axis.normalized()).norm(), 1e-12) << joint.name;
    EXPECT_STREQ(mj_id2name(m, mjOBJ_JOINT, 1 + j), joint.name.c_str());  // MuJoCo's own tree order
    EXPECT_EQ(m->jnt_dofadr[1 + j], 6 + j) << joint.name;
  }
}

TEST_P(HumanoidUrdf, LegSubtreeMasses) {
  const mjModel* m = reference.mujocoModel();
  for (const char* hip : {e.leftHip, e.rightHip}) {
    std::printf("%s: subtree of %s %.9f kg\n", e.name, hip, subtreeMass(hip));
    EXPECT_NEAR(subtreeMass(hip), e.legMass, e.legMassTolerance) << hip;
    EXPECT_NEAR(m->body_subtreemass[mujocoBody(hip)], e.legMass, e.legMassTolerance) << hip;
  }
  EXPECT_NEAR(subtreeMass(e.leftHip), subtreeMass(e.rightHip), 1e-12);  // mirror legs
}

TEST_P(HumanoidUrdf, CenterOfMassAtZeroConfiguration) {
  const Eigen::Vector3d com = centerOfMass(model, data, q0);
  const Eigen::Vector3d mujocoCom = reference.com();
  std::printf("%s: CoM at q = 0 (%.6f, %.6f, %.6f) m, MuJoCo (%.6f, %.6f, %.6f) m\n", e.name, com.x(),
              com.y(), com.z(), mujocoCom.x(), mujocoCom.y(), mujocoCom.z());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(com[i], e.com[i], e.comTolerance[i]) << i;
    EXPECT_NEAR(mujocoCom[i], e.com[i], e.comTolerance[i]) << i;
  }
}

TEST_P(HumanoidUrdf, LegGeometryAtZeroConfiguration) {
  const Eigen::Vector3d leftHip = pab(e.leftHip), rightHip = pab(e.rightHip);
  const Eigen::Vector3d leftAnkle = pab(e.leftAnkle), rightAnkle = pab(e.rightAnkle);
  std::printf("%s: hip width %.7f m, ankle distance %.7f m, pelvis above ankles %.7f / %.7f m\n", e.name,
              leftHip.y() - rightHip.y(), leftAnkle.y() - rightAnkle.y(), -leftAnkle.z(), -rightAnkle.z());
  EXPECT_NEAR(leftHip.y() - rightHip.y(), e.hipWidth, 5e-7);
  EXPECT_NEAR(leftAnkle.y() - rightAnkle.y(), e.ankleDistance, 5e-7);
  EXPECT_NEAR(-leftAnkle.z(), e.pelvisAboveAnkle, 5e-7);
  EXPECT_NEAR(-rightAnkle.z(), e.pelvisAboveAnkle, 5e-7);
  for (const char* frame : {e.leftHip, e.rightHip, e.leftAnkle, e.rightAnkle}) {
    EXPECT_LE((pab(frame) - reference.framePosition(frame)).cwiseAbs().maxCoeff(), 1e-12) << frame;
  }
  if (std::isnan(e.pelvisAboveSole)) return;
  // Sole: the bottom of the foot's collision box, read from the URDF.
  const auto parsed = urdf::parseURDF(urdf);
  for (const char* foot : {e.leftAnkle, e.rightAnkle}) {
    const auto link = parsed->getLink(foot);
    ASSERT_TRUE(link && link->collision) << foot;
    const auto& box = static_cast<const urdf::Box&>(*link->collision->geometry);
    const double soleInFoot = link->collision->origin.position.z - box.dim.z / 2;
    std::printf("%s: pelvis above the %s sole %.7f m\n", e.name, foot, -(pab(foot).z() + soleInFoot));
    EXPECT_NEAR(-(pab(foot).z() + soleInFoot), e.pelvisAboveSole, 5e-7) << foot;
    EXPECT_NEAR(-(reference.framePosition(foot).z() + soleInFoot), e.pelvisAboveSole, 5e-7) << foot;
  }
}

TEST_P(HumanoidUrdf, MassMatrixEqualsMujocosAtRandomConfigurations) {
  std::mt19937 rng(7);
  double worst = 0;
  for (int k = 0; k < 20; ++k) {
    const test::RandomState s = test::randomState(model, rng);
    reference.setState(s.q, s.v);
    const Eigen::MatrixXd A = crba(model, data, s.q);
    const Eigen::MatrixXd Aref = reference.massMatrix();
    worst = std::max(worst, (A - Aref).cwiseAbs().maxCoeff() / Aref.cwiseAbs().maxCoeff());
  }
  std::printf("%s: mass matrix against MuJoCo over 20 states, worst relative %.2e\n", e.name, worst);
  EXPECT_LE(worst, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Robots, HumanoidUrdf, ::testing::Values(&valkyrie, &atlas),
                         [](const auto& info) { return info.index == 0 ? "Valkyrie" : "Atlas"; });

// Valkyrie's COP frames (the release's contact reference): 0.0783 below the
// ankle, so the pelvis is 1.161729 above them at q = 0 (robot-models.md 2.3).
TEST(ValkyrieUrdf, CopFramesBelowTheAnkles) {
  const Model model = loadUrdf(PAB_SOURCE_DIR "/robots/valkyrie/valkyrie.urdf");
  Data data(model);
  forwardKinematics(model, data, neutralConfiguration(model));
  for (const char* frame : {"leftCOP_Frame", "rightCOP_Frame"}) {
    EXPECT_NEAR(-framePosition(data, model.frameIndex(frame)).z(), 1.161729, 5e-7) << frame;
  }
}

}  // namespace
}  // namespace pab::model
