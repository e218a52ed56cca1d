// A passive double pendulum (URDF written here, base welded to the world)
// swings for 10 s: total energy, computed by lib/model as
// 1/2 v' A(q) v - m g . c(q), stays within 1 % of its initial value.

#include <gtest/gtest.h>

#include "model/dynamics.hpp"
#include "sim_test_support.hpp"

namespace pab::sim {
namespace {

const char* kDoublePendulum = R"(<robot name="double_pendulum">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="upper"><inertial><origin xyz="0 0 -0.25"/><mass value="1.0"/>
    <inertia ixx="0.0053" iyy="0.0053" izz="0.0005" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="lower"><inertial><origin xyz="0 0 -0.2"/><mass value="0.6"/>
    <inertia ixx="0.0021" iyy="0.0021" izz="0.0003" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="upper"/><axis xyz="0 1 0"/></joint>
  <joint name="elbow" type="continuous"><parent link="upper"/><child link="lower"/>
    <origin xyz="0 0 -0.5"/><axis xyz="0 1 0"/></joint>
</robot>)";

double energy(const model::Model& model, model::Data& data, const GroundTruth& truth) {
  const Eigen::MatrixXd& mass = model::crba(model, data, truth.q);
  const double kinetic = 0.5 * truth.v.dot(mass * truth.v);
  const Eigen::Vector3d com = model::centerOfMass(model, data, truth.q);
  return kinetic - model.mass * model.gravity.dot(com);
}

TEST(PassivePendulum, LosesLessThanOnePercentEnergyInTenSeconds) {
  SimParams params = test::smallRobotParams("base");
  params.world.fixed_base = true;
  params.world.solver = WorldParams::Solver::Direct;
  Simulator sim(parseRobotDescription(kDoublePendulum, "<pendulum>", params.ankles, params.model_mismatch), params);
  const model::Model model = model::buildModel(kDoublePendulum, "<pendulum>");
  model::Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q(2) = 2.0, q(3) = 1.0;
  q(7) = 1.2, q(8) = -0.8;  // released from rest, well away from the bottom
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
  GroundTruth truth = sim.groundTruth();
  const double initial = energy(model, data, truth);
  GroundTruth hanging = truth;
  hanging.q.tail(2).setZero();
  hanging.v.setZero();
  const double swing = initial - energy(model, data, hanging);
  double worst = 0.0;
  const ActuatorCommand command = sim.makeCommand();
  for (int i = 0; i < 15000; ++i) {
    sim.step(command);
    sim.groundTruth(truth);
    worst = std::max(worst, std::abs(energy(model, data, truth) - initial));
  }
  // Relative to the energy available to the swing (above the hanging rest state).
  EXPECT_LT(worst / std::abs(swing), 0.01);
  std::printf("worst energy error: %.3g of the swing energy %.3f J\n", worst / std::abs(swing), swing);
  EXPECT_GT(truth.v.tail(2).norm(), 0.1);  // still swinging
}

}  // namespace
}  // namespace pab::sim
