// Loading URDFs: Mercury's numbers, joint ordering, fixed-joint merging, and
// one test per kind of bad input (each a single clear line naming the file).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/input_error.hpp"
#include "model/dynamics.hpp"
#include "bad_urdfs.hpp"

namespace pab::model {
namespace {

const std::string kMercury = PAB_SOURCE_DIR "/robots/mercury/mercury.urdf";

TEST(MercuryUrdf, TotalMassIsTheFactsFileValue) {
  const Model model = loadUrdf(kMercury);
  // original-implementation-facts.md: total 20.2752 kg.
  EXPECT_NEAR(totalMass(model), 20.2752, 1e-12);
  EXPECT_EQ(model.nq, 13);
  EXPECT_EQ(model.nv, 12);
  EXPECT_EQ(model.nj, 6);
  EXPECT_EQ(model.bodies.size(), 7u);  // body + 3 per leg; the feet are merged into the shanks
}

TEST(MercuryUrdf, FeetAreFramesMergedIntoTheShanks) {
  const Model model = loadUrdf(kMercury);
  const Frame& foot = model.frames[static_cast<std::size_t>(model.frameIndex("r_foot"))];
  EXPECT_EQ(model.bodies[static_cast<std::size_t>(foot.body)].name, "r_shank");
  EXPECT_TRUE(foot.placementInBody.translation.isApprox(Eigen::Vector3d(0, 0, -0.47)));
  // Shank 0.649 kg at z -0.235 plus foot 0.123 kg at z -0.47 (facts file).
  const Body& shank = model.bodies[static_cast<std::size_t>(model.bodyIndex("r_shank"))];
  EXPECT_NEAR(shank.inertia.mass, 0.772, 1e-12);
  EXPECT_NEAR(shank.inertia.com().z(), (0.649 * -0.235 + 0.123 * -0.47) / 0.772, 1e-12);
  for (const char* frame : {"imu", "l_foot", "body_led0", "r_led4", "l_led2"}) {
    EXPECT_TRUE(model.findFrame(frame).has_value()) << frame;
  }
}

TEST(MercuryUrdf, ExplicitJointOrderFixesTheActuatedOrder) {
  ModelOptions options;
  options.jointOrder = {"r_abduction", "r_hip", "r_knee", "l_abduction", "l_hip", "l_knee"};
  options.rotorInertia = {{"l_knee", 0.25}};
  const Model model = loadUrdf(kMercury, options);
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(model.joints[static_cast<std::size_t>(j)].name, options.jointOrder[static_cast<std::size_t>(j)]);
    EXPECT_EQ(model.velocityIndex(options.jointOrder[static_cast<std::size_t>(j)]), 6 + j);
    EXPECT_EQ(model.configurationIndex(options.jointOrder[static_cast<std::size_t>(j)]), 7 + j);
  }
  EXPECT_EQ(model.joints[5].rotorInertia, 0.25);
  // The rotor inertia lands on the mass matrix diagonal, and only there.
  const Model plain = loadUrdf(kMercury, ModelOptions{options.jointOrder, {}, {0, 0, -9.81}});
  Data data(model), plainData(plain);
  const Eigen::VectorXd q = neutralConfiguration(model);
  Eigen::MatrixXd difference = crba(model, data, q) - crba(plain, plainData, q);
  EXPECT_NEAR(difference(11, 11), 0.25, 1e-15);
  difference(11, 11) = 0;
  EXPECT_EQ(difference.cwiseAbs().maxCoeff(), 0.0);

  // Default: depth-first in urdfdom's (name-sorted) child order.
  const Model depthFirst = loadUrdf(kMercury);
  EXPECT_EQ(depthFirst.joints[0].name, "l_abduction");
  EXPECT_EQ(depthFirst.joints[1].name, "l_hip");
}

TEST(MercuryUrdf, JointsCarryTypeAxisAndLimits) {
  const Model model = loadUrdf(kMercury);
  const Joint& knee = model.joints[static_cast<std::size_t>(model.jointIndex("r_knee"))];
  EXPECT_EQ(knee.type, JointType::Revolute);
  EXPECT_TRUE(knee.axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_EQ(knee.lowerLimit, 0.0);
  EXPECT_EQ(knee.upperLimit, 2.0);
  EXPECT_EQ(knee.effortLimit, 200.0);
  EXPECT_THROW(model.jointIndex("r_ankle"), std::out_of_range);  // fixed: a frame, not a joint
}

TEST(JointOrder, RejectsChildBeforeParentUnknownAndDuplicateNames) {
  auto reason = [](std::vector<std::string> order) {
    try {
      loadUrdf(kMercury, ModelOptions{std::move(order), {}, {0, 0, -9.81}});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(reason({"r_hip", "r_abduction"}).find("before its parent joint 'r_abduction'"), std::string::npos);
  EXPECT_NE(reason({"r_ankle"}).find("not a movable joint"), std::string::npos);
  EXPECT_NE(reason({"r_abduction", "r_abduction"}).find("twice"), std::string::npos);
  // A valid prefix: the rest follows depth-first.
  const Model model = loadUrdf(kMercury, ModelOptions{{"r_abduction"}, {}, {0, 0, -9.81}});
  EXPECT_EQ(model.joints[0].name, "r_abduction");
  EXPECT_EQ(model.joints[1].name, "l_abduction");
}

TEST(UrdfLoader, WorldRootWithFloatingJointIsTheSameFloatingBase) {
  const std::string robot = testing::goodLink("base") + testing::goodLink("a") +
                            testing::joint("j", "base", "a", "continuous", "<origin xyz=\"0.1 0 0.2\"/>");
  const Model plain = buildModel("<robot name=\"r\">" + robot + "</robot>", "<plain>");
  const Model withWorld = buildModel(
      "<robot name=\"r\"><link name=\"world\"/><joint name=\"float\" type=\"floating\"><parent link=\"world\"/>"
      "<child link=\"base\"/></joint>" + robot + "</robot>", "<world>");
  EXPECT_EQ(withWorld.bodies[0].name, "base");
  EXPECT_EQ(withWorld.nv, plain.nv);
  EXPECT_FALSE(withWorld.findFrame("world").has_value());
  Data a(plain), b(withWorld);
  Eigen::VectorXd q = neutralConfiguration(plain);
  q[7] = 0.3;
  EXPECT_EQ((crba(plain, a, q) - crba(withWorld, b, q)).cwiseAbs().maxCoeff(), 0.0);
}

TEST(UrdfLoader, RejectsRotorInertiaForUnknownOrNegative) {
  EXPECT_THROW(loadUrdf(kMercury, ModelOptions{{}, {{"r_ankle", 0.1}}, {0, 0, -9.81}}), InputError);
  EXPECT_THROW(loadUrdf(kMercury, ModelOptions{{}, {{"r_knee", -0.1}}, {0, 0, -9.81}}), InputError);
}

TEST(BadUrdf, MissingFileNamesTheFile) {
  try {
    loadUrdf("/nonexistent/robot.urdf");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "/nonexistent/robot.urdf");
    EXPECT_EQ(std::string(e.what()), "/nonexistent/robot.urdf: cannot open the URDF file");
  }
}

// The line an error is placed at, or -1 when the text is accepted.
int errorLine(const std::string& urdf) {
  try {
    buildModel(urdf, "<test>");
  } catch (const InputError& e) {
    return e.where().line;
  }
  return -1;
}

// 1-based line of the first `needle` in `text`.
int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// The same text or name earlier in an unrelated place does not take the error.
TEST(BadUrdfLine, ABadValueIsAtTheAttributeUrdfdomNames) {
  // urdfdom: "Inertial: mass [8.0x] is not a float", after an extension that
  // urdfdom ignores holds the same text.
  const std::string mass =
      "<robot name=\"r\">\n<gazebo reference=\"a\"><mu1 value=\"8.0x\"/></gazebo>\n" + testing::goodLink("base") +
      "\n<link name=\"a\"><inertial>\n<mass value=\"8.0x\"/>\n"
      "<inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>\n" +
      testing::joint("j", "base", "a") + "\n</robot>\n";
  EXPECT_EQ(errorLine(mass), lineOf(mass, "<mass value=\"8.0x\""));
  // urdfdom: "lower value (-1x) is not a valid float".
  const std::string lower =
      "<robot name=\"r\">\n<gazebo><offset value=\"-1x\"/></gazebo>\n" + testing::goodLink("base") + "\n" +
      testing::goodLink("a") + "\n" +
      testing::joint("j", "base", "a", "revolute", "\n<limit lower=\"-1x\" upper=\"1\" effort=\"1\" velocity=\"1\"/>") +
      "\n</robot>\n";
  EXPECT_EQ(errorLine(lower), lineOf(lower, "<limit lower="));
}

// urdfdom: "Unable to parse component [nan] to a double": one component of a
// vector attribute, not a whole `="nan"` value.
TEST(BadUrdfLine, ABadVectorComponentIsAtItsAttribute) {
  const std::string urdf = "<robot name=\"r\">\n" + testing::goodLink("base") + "\n" + testing::goodLink("a") + "\n" +
                           testing::joint("j", "base", "a", "continuous", "\n<origin xyz=\"0.1 nan 0\"/>") +
                           "\n</robot>\n";
  EXPECT_EQ(errorLine(urdf), lineOf(urdf, "<origin xyz="));
  EXPECT_EQ(errorLine(urdf), 5);
}

// Each refusal sits at the element it is about.
TEST(BadUrdfLine, UnsupportedFeaturesAreAtTheirElement) {
  const std::string mimic = "<robot name=\"r\">\n" + testing::goodLink("base") + "\n" + testing::goodLink("a") +
                            "\n" + testing::goodLink("b") + "\n" + testing::joint("j", "base", "a") + "\n" +
                            testing::joint("k", "base", "b", "continuous", "<mimic joint=\"j\"/>") + "\n</robot>\n";
  EXPECT_EQ(errorLine(mimic), lineOf(mimic, "<joint name=\"k\""));
  const std::string world = "<robot name=\"r\">\n" + testing::goodLink("base") + "\n<link name=\"world\"/>\n" +
                            testing::joint("fix", "world", "base", "fixed") + "\n</robot>\n";
  EXPECT_EQ(errorLine(world), lineOf(world, "<link name=\"world\""));
}

TEST(BadUrdfLine, AJointErrorIsAtTheJointNotALinkOfTheSameName) {
  // urdfdom: "Joint [knee] is of type REVOLUTE but it does not specify limits".
  const std::string urdf = "<robot name=\"r\">\n" + testing::goodLink("base") + "\n" + testing::goodLink("knee") +
                           "\n" + testing::joint("knee", "base", "knee", "revolute") + "\n</robot>\n";
  EXPECT_EQ(errorLine(urdf), lineOf(urdf, "<joint name=\"knee\""));
}

TEST(BadUrdfLine, ALinkErrorIsAtTheLinkNotAJointOfTheSameName) {
  // PAB's own check: "link 'a' has mass -2 kg".
  const std::string urdf = "<robot name=\"r\">\n" + testing::goodLink("base") + "\n" +
                           testing::joint("a", "base", "a") +
                           "\n<link name=\"a\"><inertial><mass value=\"-2\"/>"
                           "<inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial>"
                           "</link>\n</robot>\n";
  EXPECT_EQ(errorLine(urdf), lineOf(urdf, "<link name=\"a\""));
}

class BadUrdfFile : public ::testing::TestWithParam<testing::BadUrdf> {};

TEST_P(BadUrdfFile, GivesOneLineNamingTheFileAndTheFault) {
  const testing::BadUrdf& bad = GetParam();
  const std::string path = (std::filesystem::temp_directory_path() / ("pab_model_" + bad.name + ".urdf")).string();
  { std::ofstream(path) << bad.text; }
  // Nothing may reach stderr from urdfdom: capture it around the call.
  ::testing::internal::CaptureStderr();
  std::string message;
  try {
    loadUrdf(path);
  } catch (const InputError& e) {
    message = e.what();
  }
  const std::string stderrText = ::testing::internal::GetCapturedStderr();
  std::filesystem::remove(path);
  ASSERT_FALSE(message.empty()) << bad.name << " was accepted";
  EXPECT_EQ(message.rfind(path, 0), 0u) << message;           // starts with the file
  EXPECT_NE(message.find(bad.expected), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;  // one line
  EXPECT_EQ(stderrText, "");
  std::printf("%s -> %s\n", bad.name.c_str(), message.c_str());
}

INSTANTIATE_TEST_SUITE_P(Faults, BadUrdfFile, ::testing::ValuesIn(testing::badUrdfs()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace pab::model
