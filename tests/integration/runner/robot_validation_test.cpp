// A robot file that does not fit its URDF, or that backend `sim` cannot
// simulate, is refused by the built `pab` before anything runs: exit 2, one
// line on stderr naming the file (line:column where there is a YAML node) and
// the offending name, and no run directory.
//
// Each test writes a robot file on disk (robot: bot/robot.yaml) beside a copy
// of Mercury's URDF, breaks one thing, and runs `pab run` on an experiment
// that selects it. Locations are counted by hand in the texts below.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Mercury's robot file, minimal: the keys that name URDF entities (planner and
// timing default to Mercury's in code).
constexpr const char* kRobot =
    "name: mercury\n"
    "urdf: mercury.urdf\n"
    "actuated_joints: [r_abduction, r_hip, r_knee, l_abduction, l_hip, l_knee]\n"
    "feet: [r_foot, l_foot]\n";
// Columns in kRobot line 3: r_abduction 19, r_hip 32, r_knee 39, l_abduction 47,
// l_hip 60, l_knee 67; line 4: r_foot 8, l_foot 16.

class RobotValidation : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("pab-robot-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(dir_ / "bot");
    urdf_ = readFile(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf");
    ASSERT_FALSE(urdf_.empty());
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Replaces `from` (which must occur) by `to` in `text`, every occurrence.
  static std::string replaced(std::string text, const std::string& from, const std::string& to) {
    EXPECT_NE(text.find(from), std::string::npos) << "the test's edit does not apply: " << from;
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
    return text;
  }

  struct Result {
    int code;
    std::string out, err;
  };
  // Writes bot/robot.yaml, bot/mercury.urdf and exp.yaml (backend `backend`,
  // plus `extra` keys), then runs `pab run exp.yaml` in the directory.
  Result run(const std::string& robot, const std::string& urdf, const std::string& backend = "sim",
             const std::string& extra = "") {
    std::ofstream(dir_ / "bot" / "robot.yaml") << robot;
    std::ofstream(dir_ / "bot" / "mercury.urdf") << urdf;
    std::ofstream(dir_ / "exp.yaml") << "description: d\nrobot: bot/robot.yaml\nbackend: " << backend
                                     << "\nsteps: 2\n" << extra;
    const std::string cmd = "cd '" + dir_.string() + "' && '" PAB_BINARY
                            "' run exp.yaml --no-figures --quiet >stdout.txt 2>stderr.txt";
    const int status = std::system(cmd.c_str());
    Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(dir_ / "stdout.txt"),
             readFile(dir_ / "stderr.txt")};
    fs::remove(dir_ / "stdout.txt");
    fs::remove(dir_ / "stderr.txt");
    return r;
  }

  // Exit 2, one line "pab: <where>: ..." holding every piece of `says`, and
  // nothing besides the files the test wrote.
  void expectRefused(const Result& r, const std::string& where, std::initializer_list<std::string> says) const {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err.rfind("pab: " + where + ": ", 0), 0u) << r.err;
    for (const std::string& s : says) EXPECT_NE(r.err.find(s), std::string::npos) << "'" << s << "' in: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
    std::vector<std::string> entries;
    for (const auto& e : fs::directory_iterator(dir_)) entries.push_back(e.path().filename().string());
    std::sort(entries.begin(), entries.end());
    EXPECT_EQ(entries, (std::vector<std::string>{"bot", "exp.yaml"})) << "a run wrote files";
  }

  fs::path dir_;
  std::string urdf_;
};

// The harness itself: the unbroken copy passes every check (shown, not run).
TEST_F(RobotValidation, TheIntactCopyIsAccepted) {
  std::ofstream(dir_ / "bot" / "robot.yaml") << kRobot;
  std::ofstream(dir_ / "bot" / "mercury.urdf") << urdf_;
  std::ofstream(dir_ / "exp.yaml") << "description: d\nrobot: bot/robot.yaml\nbackend: sim\n";
  const std::string cmd = "cd '" + dir_.string() + "' && '" PAB_BINARY "' show exp.yaml >stdout.txt 2>stderr.txt";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << readFile(dir_ / "stderr.txt");
  // Kept absolute, so the shown experiment finds the robot from anywhere.
  EXPECT_NE(readFile(dir_ / "stdout.txt").find("robot: " + (dir_ / "bot" / "robot.yaml").string()), std::string::npos);
}

TEST_F(RobotValidation, ActuatedJointNotInTheUrdfGetsDidYouMean) {
  const auto r = run(replaced(kRobot, "r_knee,", "r_kneee,"), urdf_);
  expectRefused(r, "bot/robot.yaml:3:39", {"joint 'r_kneee'", "bot/mercury.urdf", "did you mean 'r_knee'?"});
}

TEST_F(RobotValidation, ActuatedJointThatIsFixedInTheUrdf) {
  const auto r = run(replaced(kRobot, "r_knee,", "r_ankle,"), urdf_);
  expectRefused(r, "bot/robot.yaml:3:39", {"joint 'r_ankle'", "bot/mercury.urdf", "is fixed"});
}

TEST_F(RobotValidation, ActuatedJointListedTwice) {
  const auto r = run(replaced(kRobot, "r_knee,", "r_hip,"), urdf_);
  expectRefused(r, "bot/robot.yaml:3:39", {"joint 'r_hip' is listed twice", "line 3, column 32"});
}

TEST_F(RobotValidation, MovableJointMissingFromTheList) {
  const auto r = run(replaced(kRobot, ", l_knee]", "]"), urdf_);
  expectRefused(r, "bot/robot.yaml:3:18", {"lacks joint 'l_knee'", "bot/mercury.urdf"});
}

TEST_F(RobotValidation, ChildJointBeforeItsParent) {
  const auto r = run(replaced(kRobot, "r_hip, r_knee", "r_knee, r_hip"), urdf_);
  expectRefused(r, "bot/robot.yaml:3:18", {"'r_knee' before its parent joint 'r_hip'"});
}

TEST_F(RobotValidation, FootThatIsNotALinkGetsDidYouMean) {
  const auto r = run(replaced(kRobot, "l_foot]", "l_fot]"), urdf_);
  expectRefused(r, "bot/robot.yaml:4:16", {"foot frame 'l_fot'", "bot/mercury.urdf", "did you mean 'l_foot'?"});
}

// The controller's base and posture-task frames are checked at load, as the
// feet are (they were met only when the controller was built, exit 1 after
// the run directory existed).
TEST_F(RobotValidation, ControllerFramesThatAreNotLinksGetDidYouMean) {
  const auto base = run(std::string(kRobot) + "controller:\n  base_frame: bdy\n", urdf_);
  expectRefused(base, "bot/robot.yaml:6:15",
                {"controller.base_frame names frame 'bdy'", "bot/mercury.urdf", "did you mean 'body'?"});
  const auto task = run(std::string(kRobot) +
                            "controller:\n  posture_tasks:\n    - {frame: body, axis: height}\n"
                            "    - {frame: bodyy, axis: roll}\n",
                        urdf_);
  expectRefused(task, "bot/robot.yaml:8:15", {"controller.posture_tasks[1].frame names frame 'bodyy'"});
}

TEST_F(RobotValidation, NotExactlyTwoFeet) {
  const auto r = run(replaced(kRobot, "[r_foot, l_foot]", "[r_foot, l_foot, r_shank]"), urdf_, "lip");
  expectRefused(r, "bot/robot.yaml:4:7", {"exactly two foot frames", "got 3"});
}

TEST_F(RobotValidation, TheSameFootTwice) {
  const auto r = run(replaced(kRobot, "l_foot]", "r_foot]"), urdf_, "lip");
  expectRefused(r, "bot/robot.yaml:4:16", {"feet names 'r_foot' twice"});
}

// 1-based line of the first `needle` in `text`.
int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// The URDF is checked for every backend, also the footstep-level one.
TEST_F(RobotValidation, UrdfWithMalformedXml) {
  // Without its '>', the body link's attributes run on into the next line,
  // whose first element (indented 4) cannot be an attribute.
  const std::string link = "  <link name=\"body\">\n    <";
  const int line = lineOf(urdf_, link) + 1;
  const auto r = run(kRobot, replaced(urdf_, link, "  <link name=\"body\"\n    <"), "lip");
  expectRefused(r, "bot/mercury.urdf:" + std::to_string(line) + ":5", {"malformed XML"});
}

TEST_F(RobotValidation, UrdfThatUrdfdomRejects) {
  // A revolute joint needs <limit>; the error points at the joint's line.
  const std::string fixed = "name=\"r_ankle\" type=\"fixed\"";
  const int line = lineOf(urdf_, fixed);
  const auto r = run(kRobot, replaced(urdf_, fixed, "name=\"r_ankle\" type=\"revolute\""), "lip");
  expectRefused(r, "bot/mercury.urdf:" + std::to_string(line), {"not a valid URDF", "r_ankle", "limits"});
}

TEST_F(RobotValidation, ReleaseBeforeTheLiftUpEnds) {
  const auto r = run(std::string(kRobot) + "timing:\n  release_time: 3.0\n", urdf_, "lip");
  expectRefused(r, "bot/robot.yaml:6:17", {"timing.release_time = 3 s", "3.3 s"});
}

TEST_F(RobotValidation, ControlRateTheSimulatorCannotStepAt) {
  // 500 Hz: the SEA servo (1000 Hz) would be latched less often than it runs.
  const auto r = run(std::string(kRobot) + "timing:\n  control_rate: 500\n", urdf_);
  expectRefused(r, "bot/robot.yaml:6:17", {"timing.control_rate = 500 Hz", "sim.actuators.servo_rate"});
  EXPECT_EQ(r.err.find("sim.world.time_step"), std::string::npos) << "no key of a robot file: " << r.err;
}

TEST_F(RobotValidation, FeetOtherThanTheControllersForBackendSim) {
  const auto r = run(replaced(kRobot, "[r_foot, l_foot]", "[l_foot, r_foot]"), urdf_);
  expectRefused(r, "bot/robot.yaml:4:8", {"right foot at 'r_foot'", "not 'l_foot'"});
}

// Every actuated joint has one role in the controller (a leg, held_joints or
// torso_joints), and passive_joints are leg joints.
TEST_F(RobotValidation, JointsWithoutOrWithTwoControllerRolesForBackendSim) {
  const std::string legs = "controller:\n  right_leg:\n    joints: [r_abduction, r_hip]\n";
  expectRefused(run(std::string(kRobot) + legs, urdf_), "bot/robot.yaml:3:18",
                {"actuated joint 'r_knee' has no role", "controller.held_joints"});
  expectRefused(run(std::string(kRobot) + "controller:\n  held_joints: [r_knee]\n", urdf_), "bot/robot.yaml:6:16",
                {"joint 'r_knee' is in controller.right_leg and in controller.held_joints"});
  expectRefused(run(std::string(kRobot) + "controller:\n  passive_joints: [r_kne]\n", urdf_), "bot/robot.yaml:6:19",
                {"controller.passive_joints names 'r_kne'", "a leg joint"});
}

TEST_F(RobotValidation, FootWithoutACollisionBoxForBackendSim) {
  const std::string box = "<collision><origin xyz=\"0 0 -0.018\"/><geometry><box size=\"0.2 0.01 0.01\"/></geometry></collision>";
  const std::size_t foot = urdf_.find("<link name=\"r_foot\">");
  ASSERT_NE(foot, std::string::npos);
  std::string urdf = urdf_;
  urdf.erase(urdf.find(box, foot), box.size());
  const auto r = run(kRobot, urdf);
  expectRefused(r, "bot/robot.yaml:4:8", {"foot 'r_foot' has no <collision> box", "bot/mercury.urdf"});
}

TEST_F(RobotValidation, ImuFrameMissingFromTheUrdf) {
  const auto r = run(kRobot, replaced(urdf_, "\"imu\"", "\"imu_board\""));
  expectRefused(r, "bot/mercury.urdf", {"sim.imu.frame", "'imu'"});
}

TEST_F(RobotValidation, ModelMismatchLinkMissingFromTheUrdf) {
  // sim.model_mismatch (the authors' body CoM offset) names the link `body`.
  // The controller's own frames follow the rename; the default ones would be refused first.
  const auto r = run(std::string(kRobot) +
                         "controller:\n  base_frame: torso\n  posture_tasks:\n    - {frame: torso, axis: height}\n"
                         "    - {frame: torso, axis: roll}\n    - {frame: torso, axis: pitch}\n",
                     replaced(urdf_, "\"body\"", "\"torso\""));
  expectRefused(r, "bot/mercury.urdf", {"sim.model_mismatch", "'body'"});
  // Not set in the file: the error says where the name came from.
  const auto inherited = run(kRobot, replaced(urdf_, "\"body\"", "\"torso\""));
  expectRefused(inherited, "bot/robot.yaml:1:1",
                {"controller.base_frame names frame 'body'", "expected one of: torso", "not set in this file"});
}

TEST_F(RobotValidation, OccludedLedMissingFromTheUrdf) {
  const auto r = run(kRobot, replaced(urdf_, "\"r_led3\"", "\"r_led9\""));
  expectRefused(r, "bot/mercury.urdf", {"sim.mocap.occlusions", "'r_led3'"});
}

// The robot file's sim section (runner/sim_schema.hpp): a bad value, a
// rule across keys and a name the URDF lacks each point at the robot file's
// line, not at the URDF.
TEST_F(RobotValidation, SimSectionKeyWithATypo) {
  const auto r = run(std::string(kRobot) + "sim:\n  contact:\n    friciton: 0.5\n", urdf_);
  expectRefused(r, "bot/robot.yaml:7:5", {"unknown key 'friciton' in 'sim.contact'", "did you mean 'friction'?"});
}

TEST_F(RobotValidation, SimSectionValueOutOfRange) {
  const auto r = run(std::string(kRobot) + "sim:\n  actuators:\n    efficiency: 1.5\n", urdf_);
  expectRefused(r, "bot/robot.yaml:7:17", {"sim.actuators.efficiency", "(0, 1]"});
}

TEST_F(RobotValidation, SimSectionContactSwitchThatOpensAboveItsCloseForce) {
  const auto r = run(std::string(kRobot) + "sim:\n  contact:\n    switch_close_force: 5\n", urdf_);
  expectRefused(r, "bot/robot.yaml:7:25", {"robot file: sim.contact.switch_close_force", "switch_open_force"});
}

// A check across two keys points at the one the robot's own file sets, not
// at its partner in the robot it extends.
TEST_F(RobotValidation, CrossKeyCheckPointsIntoTheFileThatExtends) {
  const auto r = run("extends: mercury\nsim:\n  contact:\n    switch_open_force: 30\n", urdf_);
  expectRefused(r, "bot/robot.yaml:4:24", {"sim.contact.switch_close_force", "sim.contact.switch_open_force (30"});
}

TEST_F(RobotValidation, SimSectionAnkleJointTheUrdfLacks) {
  const auto r = run(std::string(kRobot) + "sim:\n  ankles:\n    joints: [r_ankle, l_ankel]\n", urdf_);
  expectRefused(r, "bot/robot.yaml:7:13", {"sim.ankles.joints names joint 'l_ankel'", "URDF does not have"});
}

TEST_F(RobotValidation, SimSectionMismatchedLinkTheUrdfLacks) {
  const auto r = run(std::string(kRobot) + "sim:\n  model_mismatch:\n    links:\n      - {link: torso, mass_scale: 1.1}\n",
                     urdf_);
  expectRefused(r, "bot/robot.yaml:7:5", {"sim.model_mismatch names link 'torso'"});
}

TEST_F(RobotValidation, SimSectionOcclusionOfAnLedTheUrdfLacks) {
  const auto r = run(std::string(kRobot) + "sim:\n  mocap:\n    occlusions: [{led: r_led9, start: 5, duration: 1}]\n",
                     urdf_);
  expectRefused(r, "bot/robot.yaml:7:17", {"sim.mocap.occlusions", "'r_led9'"});
}

// The controller section: its legs must drive the actuated joints and stand
// on the feet, per-joint vectors need one entry per joint.
TEST_F(RobotValidation, ControllerLegJointNotActuated) {
  const auto r = run(std::string(kRobot) + "controller:\n  right_leg:\n    joints: [r_abduction, r_hip, r_kne]\n", urdf_);
  expectRefused(r, "bot/robot.yaml:7:13", {"right leg drives joint 'r_kne'", "actuated_joints does not list"});
}

// A URDF with other joint names under the default legs: the message says the
// leg is not this file's.
TEST_F(RobotValidation, ControllerLegNotSetHereSaysItIsInherited) {
  const std::string robot = replaced(kRobot, "r_knee,", "r_knee_pitch,");
  const auto r = run(robot, replaced(urdf_, "\"r_knee\"", "\"r_knee_pitch\""));
  expectRefused(r, "bot/robot.yaml:3:18", {"right leg drives joint 'r_knee'",
                                         "controller.right_leg.joints is not set in this file"});
}

TEST_F(RobotValidation, ControllerEq31JointOutsideItsLeg) {
  const auto r = run(std::string(kRobot) + "controller:\n  left_leg:\n    hip: r_hip\n", urdf_);
  expectRefused(r, "bot/robot.yaml:7:10", {"Eq. 31 joint 'r_hip'", "left leg"});
}

TEST_F(RobotValidation, ControllerJointLimitsOfTheWrongLength) {
  const auto r = run(std::string(kRobot) + "controller:\n  joint_limits:\n    torque_max: [1, 2, 3]\n", urdf_);
  expectRefused(r, "bot/robot.yaml:7:17", {"controller.joint_limits.torque_max has 3 entries", "(6)"});
}

TEST_F(RobotValidation, ControllerFootOtherThanTheRobotsFeet) {
  const auto r = run(std::string(kRobot) + "controller:\n  left_leg:\n    foot: l_shank\n", urdf_);
  expectRefused(r, "bot/robot.yaml:7:11", {"left foot at 'l_shank'", "not 'l_foot'"});
}

// Not a name check: a robot is its files. Mercury's files under another name
// run in backend sim (two steps after the start-up).
TEST_F(RobotValidation, AnyRobotNameRunsInBackendSim) {
  const auto r = run(replaced(kRobot, "name: mercury", "name: my_biped"), urdf_);
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST_F(RobotValidation, MocapEstimatorWithoutABodyLed) {
  const auto r = run(kRobot, replaced(urdf_, "\"body_led", "\"bodymarker"), "sim", "sim: {estimator: mocap}\n");
  expectRefused(r, "bot/mercury.urdf", {"mocap", "LED on the base body"});
}

TEST_F(RobotValidation, SkipStepsLeaveNoStepForAnExpectation) {
  // exp.yaml: line 5 is "sim: {skip_steps: 2}" (steps: 2 on line 4).
  const auto r = run(kRobot, urdf_, "sim", "sim: {skip_steps: 2}\nexpect: {max_lateral_velocity: 0.3}\n");
  expectRefused(r, "exp.yaml:5:19", {"sim.skip_steps = 2", "expect.max_lateral_velocity", "< steps"});
}

TEST_F(RobotValidation, RobotFileThatDoesNotExist) {
  std::ofstream(dir_ / "exp.yaml") << "description: d\nrobot: nowhere/robot.yaml\n";
  const std::string cmd = "cd '" + dir_.string() + "' && '" PAB_BINARY "' run exp.yaml >stdout.txt 2>stderr.txt";
  const int status = std::system(cmd.c_str());
  const std::string err = readFile(dir_ / "stderr.txt");
  EXPECT_EQ(WEXITSTATUS(status), 2) << err;
  EXPECT_EQ(err.rfind("pab: exp.yaml:2:8: no such robot file 'nowhere/robot.yaml'", 0), 0u) << err;
  EXPECT_FALSE(fs::exists(dir_ / "results"));
}

}  // namespace
