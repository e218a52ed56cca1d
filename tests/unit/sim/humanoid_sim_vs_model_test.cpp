// Valkyrie and Atlas in ODE (paper Sec. III-D): damped ankles
// (sim.ankles.mode damped: revolute ankles without actuator, URDF damping
// only) and torque-controlled joints (sim.actuators.mode joint_torque, clamped
// at the URDF effort). References: lib/model (CRBA + RNEA, an independent
// algorithm on the same URDF), the URDF tables of robot-models.md, Newton.
//
// As in sim_vs_model_test.cpp: ODE solves the joint constraints at velocity
// level, so the first step after setState misses the centripetal J'v term.
// With random velocities the accelerations are compared over the second step;
// the first step is compared at zero velocity, where it is exact.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/input_error.hpp"
#include "model/dynamics.hpp"
#include "model/kinematics.hpp"
#include "sim_test_support.hpp"

namespace pab::sim {
namespace {

struct Humanoid {
  const char* name;
  std::string urdf;
  std::vector<std::string> ankles;        // pitch and roll of both legs
  std::vector<double> ankle_damping;      // N m s/rad, facts file (URDF <dynamics damping>)
  std::string imu_frame;
  std::vector<std::string> feet;          // right, left
  int joints;                             // actuated (robot-models.md 2 / 3)
  double mass;                            // kg, robot-models.md 2.4 / 3.3
  const char* knee;                       // a joint with its URDF effort
  double knee_effort;                     // N m, robot-models.md 2.1 / 3.1
};

Humanoid valkyrie() {
  return {"valkyrie", PAB_SOURCE_DIR "/robots/valkyrie/valkyrie.urdf",
          {"leftAnklePitch", "leftAnkleRoll", "rightAnklePitch", "rightAnkleRoll"}, {0.1, 0.3, 0.1, 0.3},
          "pelvisMiddleImu_Frame", {"rightFoot", "leftFoot"}, 28, 135.899574, "rightKneePitch", 350.0};
}

Humanoid atlas() {
  return {"atlas", PAB_SOURCE_DIR "/robots/atlas/atlas.urdf",
          {"l_leg_aky", "l_leg_akx", "r_leg_aky", "r_leg_akx"}, {0.1, 0.1, 0.1, 0.1},
          "pelvis", {"r_foot", "l_foot"}, 27, 146.554, "r_leg_kny", 220.0};
}

// Zero gravity, direct solver, rigid joints (test::exactParams), no mismatch;
// damped ankles and joint torques, the modes a Valkyrie / Atlas robot file uses.
SimParams humanoidParams(const Humanoid& robot, double gravity = 0.0) {
  SimParams params = test::exactParams();
  params.world.gravity = gravity;
  params.ankles.mode = AnkleParams::Mode::Damped;
  params.ankles.joints = robot.ankles;
  params.actuators.mode = ActuatorParams::Mode::JointTorque;
  params.imu.frame = robot.imu_frame;
  params.foot_order = robot.feet;
  return params;
}

model::Model controllerModel(const Humanoid& robot, const Simulator& sim) {
  model::ModelOptions options;
  options.jointOrder = sim.jointNames();
  options.gravity = Eigen::Vector3d::Zero();
  return model::loadUrdf(robot.urdf, options);
}

int slotOf(const Simulator& sim, const std::string& joint) {
  const auto& names = sim.jointNames();
  return static_cast<int>(std::find(names.begin(), names.end(), joint) - names.begin());
}

// Per command slot: URDF damping (N m s/rad) and effort (N m), as the sim read them.
Eigen::VectorXd urdfDamping(const Simulator& sim) {
  Eigen::VectorXd out(sim.jointCount());
  for (int k = 0; k < sim.jointCount(); ++k)
    out(k) = sim.description().joints[sim.description().findJoint(sim.jointNames()[k])].damping;
  return out;
}
Eigen::VectorXd urdfEffort(const Simulator& sim) {
  Eigen::VectorXd out(sim.jointCount());
  for (int k = 0; k < sim.jointCount(); ++k)
    out(k) = sim.description().joints[sim.description().findJoint(sim.jointNames()[k])].effort;
  return out;
}

// Random torques within +-0.4 of each joint's effort (no clamp active), and a
// large torque commanded on each damped ankle (which the sim must drop).
ActuatorCommand randomCommand(const Simulator& sim, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  ActuatorCommand command = sim.makeCommand();
  const Eigen::VectorXd effort = urdfEffort(sim);
  for (int k = 0; k < sim.jointCount(); ++k) command.joint_torque(k) = 0.4 * effort(k) * unit(rng);
  for (const std::string& ankle : sim.dampedJointNames()) command.joint_torque(slotOf(sim, ankle)) = 150.0;
  return command;
}

// The generalized force the sim should apply: the command on the driven
// joints, nothing on the damped ankles, minus URDF damping on every joint.
Eigen::VectorXd expectedForce(const Simulator& sim, const ActuatorCommand& command, const Eigen::VectorXd& v) {
  Eigen::VectorXd tau = command.joint_torque - urdfDamping(sim).cwiseProduct(v.tail(sim.jointCount()));
  for (const std::string& ankle : sim.dampedJointNames()) {
    const int k = slotOf(sim, ankle);
    tau(k) = -urdfDamping(sim)(k) * v(6 + k);
  }
  Eigen::VectorXd force = Eigen::VectorXd::Zero(sim.nv());
  force.tail(sim.jointCount()) = tau;
  return force;
}

double relativeError(const Eigen::VectorXd& value, const Eigen::VectorXd& reference) {
  return (value - reference).norm() / reference.norm();
}

class HumanoidSim : public ::testing::TestWithParam<Humanoid (*)()> {
 protected:
  HumanoidSim() : robot(GetParam()()) {}
  Eigen::VectorXd randomQ(const Simulator& sim, std::mt19937_64& rng) const {
    return test::randomConfiguration(sim.description(), test::commandJoints(sim), rng, Eigen::Vector3d(0, 0, 5.0));
  }
  Humanoid robot;
};

TEST_P(HumanoidSim, BuildsWithDampedAnklesHingesAndTheUrdfFigures) {
  Simulator sim(robot.urdf, humanoidParams(robot));
  EXPECT_EQ(sim.jointCount(), robot.joints);
  EXPECT_EQ(sim.description().bodies.size(), static_cast<std::size_t>(robot.joints + 1));  // one body per hinge
  EXPECT_NEAR(sim.description().totalMass(), robot.mass, 1e-6);
  EXPECT_TRUE(sim.ankleNames().empty());  // no universal joints: the ankles stay hinges
  ASSERT_EQ(sim.dampedJointNames().size(), 4u);
  for (std::size_t a = 0; a < robot.ankles.size(); ++a) {
    const int j = sim.description().findJoint(robot.ankles[a]);
    ASSERT_GE(j, 0);
    EXPECT_EQ(sim.description().joints[j].kind, JointKind::Revolute);
    EXPECT_EQ(sim.description().joints[j].damping, robot.ankle_damping[a]) << robot.ankles[a];
  }
  EXPECT_EQ(sim.footNames(), robot.feet);
  EXPECT_EQ(urdfEffort(sim)(slotOf(sim, robot.knee)), robot.knee_effort);
}

TEST_P(HumanoidSim, SecondStepAccelerationsMatchTheModelForRandomTorquesAndVelocities) {
  Simulator sim(robot.urdf, humanoidParams(robot));
  const model::Model model = controllerModel(robot, sim);
  model::Data data(model);
  std::mt19937_64 rng(21);
  GroundTruth first = sim.makeGroundTruth(), second = sim.makeGroundTruth();
  double worst = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomQ(sim, rng);
    const Eigen::VectorXd v = test::randomVelocity(sim.nv(), rng, 1.0);
    const ActuatorCommand command = randomCommand(sim, rng);
    sim.setState(q, v);
    sim.step(command);
    sim.groundTruth(first);
    sim.step(command);
    sim.groundTruth(second);
    const Eigen::VectorXd ode_acceleration = (second.v - first.v) / sim.timeStep();
    const Eigen::VectorXd expected = model::crba(model, data, first.q)
                                         .ldlt()
                                         .solve(expectedForce(sim, command, first.v) -
                                                model::nonlinearEffects(model, data, first.q, first.v));
    const double error = relativeError(ode_acceleration, expected);
    worst = std::max(worst, error);
    EXPECT_LT(error, 1e-3) << "trial " << trial;
  }
  std::printf("%s: worst relative acceleration error, second step: %.3g\n", robot.name, worst);
}

TEST_P(HumanoidSim, FirstStepAtRestMatchesTheModel) {
  Simulator sim(robot.urdf, humanoidParams(robot));
  const model::Model model = controllerModel(robot, sim);
  model::Data data(model);
  std::mt19937_64 rng(22);
  const Eigen::VectorXd q = randomQ(sim, rng);
  const ActuatorCommand command = randomCommand(sim, rng);
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
  sim.step(command);
  const Eigen::VectorXd ode_acceleration = sim.groundTruth().v / sim.timeStep();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sim.nv());
  const Eigen::VectorXd expected = model::crba(model, data, q).ldlt().solve(expectedForce(sim, command, zero));
  const double error = relativeError(ode_acceleration, expected);
  std::printf("%s: relative acceleration error, first step at rest: %.3g\n", robot.name, error);
  EXPECT_LT(error, 1e-6);
}

TEST_P(HumanoidSim, TorqueCommandedOnADampedAnkleHasNoEffect) {
  // Two identical simulators, one step from the same state: commands that
  // differ only on the damped ankles give bit-identical states.
  const SimParams params = humanoidParams(robot);
  Simulator a(robot.urdf, params), b(robot.urdf, params);
  std::mt19937_64 rng(23);
  const Eigen::VectorXd q = randomQ(a, rng);
  const Eigen::VectorXd v = test::randomVelocity(a.nv(), rng, 1.0);
  ActuatorCommand command = randomCommand(a, rng);
  ActuatorCommand other = command;
  for (const std::string& ankle : a.dampedJointNames()) other.joint_torque(slotOf(a, ankle)) = -200.0;
  a.setState(q, v);
  b.setState(q, v);
  a.step(command);
  b.step(other);
  const GroundTruth ta = a.groundTruth(), tb = b.groundTruth();
  EXPECT_EQ((ta.q - tb.q).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((ta.v - tb.v).cwiseAbs().maxCoeff(), 0.0);
  for (const std::string& ankle : a.dampedJointNames()) EXPECT_EQ(ta.joint_torque(slotOf(a, ankle)), 0.0);
}

TEST_P(HumanoidSim, DampedAnkleFeelsExactlyItsUrdfDamping) {
  // The same step with and without the ankles' URDF damping: ODE is linear in
  // the applied torques at one state, so the velocity difference is
  // h A(q)^-1 S' (-d qdot) over the ankle columns.
  const SimParams params = humanoidParams(robot);
  RobotDescription undamped = loadRobotDescription(robot.urdf, params.ankles, params.model_mismatch);
  for (const std::string& ankle : robot.ankles) undamped.joints[undamped.findJoint(ankle)].damping = 0.0;
  Simulator damped(robot.urdf, params), free(std::move(undamped), params);
  const model::Model model = controllerModel(robot, damped);
  model::Data data(model);
  std::mt19937_64 rng(24);
  const Eigen::VectorXd q = randomQ(damped, rng);
  Eigen::VectorXd v = test::randomVelocity(damped.nv(), rng, 1.0);
  Eigen::VectorXd ankle_force = Eigen::VectorXd::Zero(damped.nv());
  for (std::size_t a = 0; a < robot.ankles.size(); ++a) {
    const int k = slotOf(damped, robot.ankles[a]);
    v(6 + k) = 3.0;                                        // rad/s
    ankle_force(6 + k) = -robot.ankle_damping[a] * 3.0;     // facts: the URDF damping
  }
  const ActuatorCommand command = randomCommand(damped, rng);
  damped.setState(q, v);
  free.setState(q, v);
  damped.step(command);
  free.step(command);
  const Eigen::VectorXd difference = damped.groundTruth().v - free.groundTruth().v;
  const Eigen::VectorXd expected = damped.timeStep() * model::crba(model, data, q).ldlt().solve(ankle_force);
  const double error = relativeError(difference, expected);
  std::printf("%s: ankle damping's velocity change %.3g rad/s, relative error %.3g\n", robot.name,
              expected.norm(), error);
  EXPECT_GT(expected.norm(), 1e-3);
  EXPECT_LT(error, 1e-5);
}

TEST_P(HumanoidSim, DampedAnkleCentringSpringIsMinusStiffnessTimesAngle) {
  // The same step with and without sim.ankles.damped_stiffness: the velocity
  // difference is h A(q)^-1 S' (-k q) over the ankle columns (ODE is linear in
  // the applied torques at one state); the default 0 adds nothing.
  SimParams params = humanoidParams(robot);
  Simulator plain(robot.urdf, params);
  params.ankles.damped_stiffness = 10.0;  // N m/rad
  Simulator sprung(robot.urdf, params);
  const model::Model model = controllerModel(robot, sprung);
  model::Data data(model);
  std::mt19937_64 rng(31);
  const Eigen::VectorXd q = randomQ(sprung, rng);
  const Eigen::VectorXd v = test::randomVelocity(sprung.nv(), rng, 1.0);
  Eigen::VectorXd spring_force = Eigen::VectorXd::Zero(sprung.nv());
  for (const std::string& ankle : robot.ankles) {
    const int k = slotOf(sprung, ankle);
    spring_force(6 + k) = -10.0 * q(7 + k);
  }
  const ActuatorCommand command = randomCommand(sprung, rng);
  plain.setState(q, v);
  sprung.setState(q, v);
  plain.step(command);
  sprung.step(command);
  const Eigen::VectorXd difference = sprung.groundTruth().v - plain.groundTruth().v;
  const Eigen::VectorXd expected = sprung.timeStep() * model::crba(model, data, q).ldlt().solve(spring_force);
  EXPECT_GT(expected.norm(), 1e-4);
  EXPECT_LT(relativeError(difference, expected), 1e-5);
}

TEST_P(HumanoidSim, FreeFallAcceleratesTheCentreOfMassAtMinusG) {
  // Random posture, velocities and torques: internal forces cancel, so the
  // centre of mass falls at -g (second difference of semi-implicit Euler).
  const double g = 9.81;
  Simulator sim(robot.urdf, humanoidParams(robot, g));
  std::mt19937_64 rng(25);
  sim.setState(randomQ(sim, rng), test::randomVelocity(sim.nv(), rng, 1.0));
  const ActuatorCommand command = randomCommand(sim, rng);
  pab::GroundTruth truth;
  truth.resize(sim.jointCount());
  std::vector<Eigen::Vector3d> com;
  for (int i = 0; i < 4; ++i) {
    sim.read(truth);
    com.push_back(truth.com);
    sim.step(command);
  }
  const double h2 = sim.timeStep() * sim.timeStep();
  for (int i = 1; i + 1 < 4; ++i) {
    const Eigen::Vector3d acceleration = (com[i + 1] - 2.0 * com[i] + com[i - 1]) / h2;
    EXPECT_LT((acceleration - Eigen::Vector3d(0, 0, -g)).norm(), 1e-5) << acceleration.transpose();
  }
  // At rest with no torque: every body falls alike, the base at -g, joints still.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q(2) = 5.0, q(3) = 1.0;
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
  sim.step(sim.makeCommand());
  const GroundTruth rest = sim.groundTruth();
  EXPECT_LT((rest.base_acceleration - Eigen::Vector3d(0, 0, -g)).norm(), 1e-9);
  EXPECT_LT(rest.v.tail(sim.jointCount()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_P(HumanoidSim, JointTorqueIsClampedAtTheUrdfEffort) {
  Simulator sim(robot.urdf, humanoidParams(robot));
  std::mt19937_64 rng(27);
  sim.setState(randomQ(sim, rng), Eigen::VectorXd::Zero(sim.nv()));  // in the air, off the joint stops
  ActuatorCommand command = sim.makeCommand();
  const int knee = slotOf(sim, robot.knee);
  command.joint_torque(knee) = 1e5;
  sim.step(command);
  EXPECT_EQ(sim.groundTruth().joint_torque(knee), robot.knee_effort);
  command.joint_torque(knee) = -1e5;
  sim.step(command);
  EXPECT_EQ(sim.groundTruth().joint_torque(knee), -robot.knee_effort);
}

TEST_P(HumanoidSim, DampedAnkleEncodersReadTheJointInEitherActuatorMode) {
  for (const ActuatorParams::Mode mode : {ActuatorParams::Mode::JointTorque, ActuatorParams::Mode::SeriesElastic}) {
    SimParams params = humanoidParams(robot);
    params.actuators.mode = mode;
    Simulator sim(robot.urdf, params);
    std::mt19937_64 rng(26);
    sim.setState(randomQ(sim, rng), test::randomVelocity(sim.nv(), rng, 1.0));
    ActuatorCommand command = sim.makeCommand();
    command.motor_current.setConstant(2.0);  // A, on every joint: dropped on the ankles
    command.joint_torque.setConstant(20.0);  // N m
    for (int i = 0; i < 3; ++i) sim.step(command);
    const SensorReadings& s = sim.sensors();
    const GroundTruth truth = sim.groundTruth();
    const double ratio = params.actuators.gear_ratio;
    const double motor_count = 2.0 * std::numbers::pi / params.encoders.motor_counts_per_rev;  // rad at the rotor
    for (const std::string& ankle : sim.dampedJointNames()) {
      const int k = slotOf(sim, ankle);
      EXPECT_NEAR(s.motor_position(k), ratio * truth.q(7 + k), motor_count) << ankle;
      EXPECT_EQ(truth.motor_position(k), truth.q(7 + k)) << ankle;
      EXPECT_EQ(s.spring_deflection(k), 0.0) << ankle;
      EXPECT_EQ(s.motor_current(k), 0.0) << ankle;
      EXPECT_EQ(truth.joint_torque(k), 0.0) << ankle;
    }
    if (mode == ActuatorParams::Mode::SeriesElastic) {  // the other joints keep their SEA
      EXPECT_GT(std::abs(truth.joint_torque(slotOf(sim, robot.knee))), 0.0);
      EXPECT_EQ(s.motor_current(slotOf(sim, robot.knee)), 2.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, HumanoidSim, ::testing::Values(&valkyrie, &atlas),
                         [](const auto& info) { return info.index == 0 ? "Valkyrie" : "Atlas"; });

// What sim.ankles.joints names must be in each mode, and the errors' keys.
TEST(DampedAnkleValidation, EachProblemNamesItsKey) {
  const Humanoid robot = valkyrie();
  SimParams params = humanoidParams(robot);

  params.ankles.joints.clear();
  ASSERT_EQ(params.validate().size(), 1u);
  EXPECT_TRUE(params.validate().front().starts_with("sim.ankles.joints must name the URDF's revolute"));
  params.ankles.joints = {"leftAnklePitch", "leftAnklePitch"};
  ASSERT_EQ(params.validate().size(), 1u);
  EXPECT_TRUE(params.validate().front().starts_with("sim.ankles.joints names 'leftAnklePitch' twice"));

  auto reason = [&](const std::vector<std::string>& joints) -> std::string {
    params.ankles.joints = joints;
    try {
      Simulator sim(robot.urdf, params);
    } catch (const InputError& error) {
      return error.reason();
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "";
  };
  EXPECT_TRUE(reason({"noSuchJoint"}).starts_with("sim.ankles.joints names joint 'noSuchJoint', which the URDF"));
  // A fixed URDF joint is a passive ankle's kind, not a damped one's.
  EXPECT_TRUE(reason({"leftCOP_Offset"}).starts_with("sim.ankles.joints: joint 'leftCOP_Offset' must be revolute"));
  // A joint the description has no hinge for (Mercury's fixed r_ankle, welded
  // into the shank) is no actuated joint to damp.
  SimParams mercury = test::exactParams();
  const RobotDescription welded = loadRobotDescription(test::kMercuryUrdf, mercury.ankles, mercury.model_mismatch);
  mercury.ankles.mode = AnkleParams::Mode::Damped;
  mercury.ankles.joints = {"r_ankle"};
  try {
    Simulator sim(welded, mercury);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    EXPECT_TRUE(what.starts_with("sim.ankles.joints names 'r_ankle', which is not one of the actuated")) << what;
  }
}

TEST(JointTorqueValidation, AJointWithoutEffortLimitIsRefusedAtTheModeKey) {
  // A continuous joint without <limit>: no effort to clamp at.
  const std::string urdf =
      "<robot name='arm'><link name='base'><inertial><mass value='1'/><inertia ixx='0.01' iyy='0.01' izz='0.01' "
      "ixy='0' ixz='0' iyz='0'/></inertial></link><link name='arm'><inertial><mass value='1'/><inertia "
      "ixx='0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'/></inertial></link><joint name='shoulder' "
      "type='continuous'><parent link='base'/><child link='arm'/><axis xyz='0 1 0'/></joint></robot>";
  SimParams params = test::smallRobotParams("base");
  params.actuators.mode = ActuatorParams::Mode::JointTorque;
  try {
    Simulator sim(parseRobotDescription(urdf, "<arm>", params.ankles, params.model_mismatch), params);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_TRUE(std::string(error.what()).starts_with("sim.actuators.mode joint_torque clamps")) << error.what();
  }
  params.actuators.mode = ActuatorParams::Mode::IdealTorque;  // unclamped: fine
  EXPECT_NO_THROW(Simulator(parseRobotDescription(urdf, "<arm>", params.ankles, params.model_mismatch), params));
}

TEST(ActuatorModes, OnlyTheSeriesElasticModeNeedsARotor) {
  SimParams params;
  params.actuators.rotor_inertia = 0.0;
  ASSERT_EQ(params.validate().size(), 1u);
  EXPECT_TRUE(params.validate().front().starts_with("sim.actuators.rotor_inertia must be > 0"));
  params.actuators.mode = ActuatorParams::Mode::JointTorque;
  EXPECT_TRUE(params.validate().empty());
}

}  // namespace
}  // namespace pab::sim
