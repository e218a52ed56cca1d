// Robot files that extend another (runner/robot_config.hpp): each file's keys
// over its parent's, the URDF beside the file that names it, errors at the
// `extends` key. The references are the parents loaded on their own.
#include <gtest/gtest.h>

#include "config/yaml_writer.hpp"
#include "embedded_files.hpp"
#include "robot_config.hpp"
#include "test_files.hpp"

namespace {

using pab::InputError;
using pab::runner::LoadedRobot;
using pab::runner::loadRobot;
using pab::test::TempDir;

std::string embedded(const std::string& path) { return std::string(*pab::runner::embeddedFile(path)); }

std::string printed(const LoadedRobot& robot) { return pab::config::toYaml(robot.config, false); }

TEST(RobotExtends, ChildKeysOverTheEmbeddedParent) {
  TempDir dir;
  const auto child = dir.write("slow.yaml", "extends: mercury\nname: slow\ntiming:\n  swing: 0.4\n");
  const LoadedRobot slow = loadRobot(child.string(), pab::SourceLocation{});
  LoadedRobot expected = loadRobot("mercury", pab::SourceLocation{});
  expected.config.name = "slow";
  expected.config.timing.swing = 0.4;
  EXPECT_EQ(printed(slow), printed(expected));
  EXPECT_EQ(slow.where("timing.swing").line, 4);
  EXPECT_EQ(slow.where("timing.swing").file, child.string());
  EXPECT_EQ(slow.where("sim.ankles.stiffness").file, "<embedded:robots/mercury/robot.yaml>");
  EXPECT_EQ(slow.urdf_label, "<embedded:robots/mercury/mercury.urdf>");  // beside the file that names it
  EXPECT_EQ(slow.urdf_text, expected.urdf_text);
}

TEST(RobotExtends, ParentOnDiskByRelativePathWithItsUrdfBesideIt) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "base");
  dir.write("base/robot.yaml", embedded("robots/mercury/robot.yaml"));
  dir.write("base/mercury.urdf", embedded("robots/mercury/mercury.urdf"));
  const auto child = dir.write("child.yaml", "extends: base/robot.yaml\nfeet: [l_foot, r_foot]\n");
  const LoadedRobot robot = loadRobot(child.string(), pab::SourceLocation{});
  EXPECT_EQ(robot.config.feet, (std::vector<std::string>{"l_foot", "r_foot"}));
  EXPECT_EQ(robot.where("feet[1]").file, child.string());
  EXPECT_EQ(robot.urdf_path, (dir.path() / "base" / "mercury.urdf").lexically_normal().string());
}

TEST(RobotExtends, BadParentsFailAtTheExtendsKey) {
  TempDir dir;
  const auto unknown = dir.write("a.yaml", "extends: mercuri\n");
  try {
    loadRobot(unknown.string(), pab::SourceLocation{});
    FAIL() << "an unknown parent loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.where().column, 10);
    EXPECT_NE(e.reason().find("unknown robot 'mercuri'"), std::string::npos) << e.reason();
    EXPECT_NE(e.reason().find("mercury"), std::string::npos) << e.reason();  // did you mean
  }
  dir.write("b.yaml", "extends: c.yaml\n");
  const auto c = dir.write("c.yaml", "extends: b.yaml\n");
  try {
    loadRobot(c.string(), pab::SourceLocation{});
    FAIL() << "a cycle loaded";
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find("cyclic extends"), std::string::npos) << e.reason();
  }
  const auto missing = dir.write("d.yaml", "extends: nowhere/robot.yaml\n");
  EXPECT_THROW(loadRobot(missing.string(), pab::SourceLocation{}), InputError);
}

TEST(RobotExtends, SecondExtendsIsADuplicateKey) {
  TempDir dir;
  const auto f = dir.write("two.yaml", "extends: mercury\nname: two\nextends: valkyrie\n");
  try {
    loadRobot(f.string(), pab::SourceLocation{});
    FAIL() << "a robot file with two extends loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, f.string());
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 1);
    EXPECT_EQ(e.reason(), "duplicate key 'extends'");
  }
}

// The embedded ablation robot is Valkyrie with torque-controlled ankles and
// nothing else changed.
TEST(RobotExtends, ValkyrieActuatedAnklesIsValkyrieWithActuatedAnkles) {
  const LoadedRobot variant = loadRobot("valkyrie-actuated-ankles", pab::SourceLocation{});
  LoadedRobot expected = loadRobot("valkyrie", pab::SourceLocation{});
  ASSERT_FALSE(expected.config.controller.params.passive_joints.empty());
  expected.config.name = "valkyrie-actuated-ankles";
  expected.config.controller.params.passive_joints.clear();
  expected.config.sim.params.ankles.mode = pab::sim::AnkleParams::Mode::Welded;
  expected.config.sim.params.ankles.joints.clear();
  EXPECT_EQ(printed(variant), printed(expected));
  EXPECT_EQ(variant.urdf_text, expected.urdf_text);
}

}  // namespace
