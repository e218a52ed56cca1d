// Simulator::step allocates nothing after construction: neither C++ nor
// Eigen nor ODE (support/allocation_counter.hpp counts operator new and the
// whole malloc family, which Eigen's dynamic matrices and ODE's default
// allocator go through). The runs
// make and break contacts: Mercury with passive ankles and SEAs drops onto
// the ground and tips over; so does Valkyrie (28 hinges, damped ankles, joint
// torques, 8 contact points on its soles), whose larger world must fit the
// step memory ODE reserves once (sim/ode_robot.cpp).

#include <gtest/gtest.h>

#include <ode/ode.h>

#include <functional>
#include <vector>

#include "sim_test_support.hpp"
#include "support/allocation_counter.hpp"  // operator new and the malloc family (Eigen's, ODE's)

namespace pab::sim {
namespace {

// Drops the robot from base height `base_height` (m, upright, soles above the
// floor) with a sideways push and the command `fill` sets, and counts the
// allocations of `steps` steps after the first; the run lands, so contacts
// come and go.
void expectNoAllocationWhileLanding(const std::string& urdf, const SimParams& params, double base_height,
                                    const std::function<void(ActuatorCommand&)>& fill, int steps) {
  Simulator sim(urdf, params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q(3) = 1.0;
  q(2) = base_height;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(sim.nv());
  v(0) = 0.3;  // m/s, sideways push: it lands unevenly
  sim.setState(q, v);
  ActuatorCommand command = sim.makeCommand();
  fill(command);
  GroundTruth truth = sim.makeGroundTruth();
  SensorData data;
  data.resize(sim.jointCount(), sim.ledNames().size());
  sim.step(command);  // first step sizes ODE's working memory

  int contacts_changed = 0;
  long allocations = 0;
  bool was_closed = false;
  for (int i = 0; i < steps; ++i) {
    const long before = pab::test::allocationCount();
    sim.step(command);
    sim.groundTruth(truth);
    sim.read(data);
    allocations += pab::test::allocationCount() - before;
    const bool closed = sim.sensors().contact_switch.any();
    contacts_changed += closed != was_closed;
    was_closed = closed;
  }
  EXPECT_GT(contacts_changed, 0);  // the run did land
  EXPECT_EQ(allocations, 0) << "over " << steps << " steps, " << contacts_changed << " contact switch changes";
}

// Mercury: soles 6 cm above the floor, some current on every motor.
void expectMercuryNoAllocation(const SimParams& params) {
  expectNoAllocationWhileLanding(
      test::kMercuryUrdf, params, 1.05,
      [](ActuatorCommand& c) { c.motor_current << 0.5, -0.5, 1.0, -0.5, 0.5, 1.0; }, 3000);
}

TEST(Allocation, StepAllocatesNothingAfterConstruction) { expectMercuryNoAllocation(SimParams{}); }

TEST(Allocation, StepOnTerrainAllocatesNothingAfterConstruction) {
  SimParams params;
  auto grid = std::make_shared<terrain::HeightGrid>();  // a 2 cm step at x >= 0
  grid->resolution = 0.01;
  grid->x0 = 0.0, grid->y0 = -1.0;
  grid->nx = grid->ny = 200;
  grid->top.assign(40000, 0.02);
  params.terrain = grid;
  expectMercuryNoAllocation(params);
}

// Default world and contacts, the humanoid modes, Valkyrie's frames.
SimParams valkyrieParams() {
  SimParams params;
  params.ankles.mode = AnkleParams::Mode::Damped;
  params.ankles.joints = {"leftAnklePitch", "leftAnkleRoll", "rightAnklePitch", "rightAnkleRoll"};
  params.actuators.mode = ActuatorParams::Mode::JointTorque;
  params.imu.frame = "pelvisMiddleImu_Frame";
  params.foot_order = {"rightFoot", "leftFoot"};
  params.model_mismatch.links.clear();
  params.contact.extra_boxes.clear();
  params.contact.sole = ContactParams::Sole::Corners;  // as its robot file: 8 contact points on the soles
  params.mocap.occlusions.clear();
  return params;
}

TEST(Allocation, ValkyrieStepAllocatesNothingWhileLanding) {
  // Soles 3 cm above the floor (robot-models.md 2.3: the pelvis 1.171429 m
  // above them); 5 N m on every joint, dropped on the ankles.
  expectNoAllocationWhileLanding(
      PAB_SOURCE_DIR "/robots/valkyrie/valkyrie.urdf", valkyrieParams(), 1.171429 + 0.03,
      [](ActuatorCommand& c) { c.joint_torque.setConstant(5.0); }, 1000);
}

// The counter sees what the tests above count (so their zero means something):
// an Eigen vector (malloc), a C++ allocation (operator new) and ODE's.
TEST(Allocation, CounterSeesEigenOperatorNewAndOde) {
  long before = pab::test::allocationCount();
  Eigen::VectorXd v(64);
  v.setZero();
  EXPECT_GT(pab::test::allocationCount() - before, 0) << "Eigen";
  before = pab::test::allocationCount();
  auto* p = new std::vector<double>(64);
  delete p;
  EXPECT_GT(pab::test::allocationCount() - before, 0) << "operator new";
  before = pab::test::allocationCount();
  dWorldID world = dWorldCreate();
  dWorldDestroy(world);
  EXPECT_GT(pab::test::allocationCount() - before, 0) << "ODE";
}

}  // namespace
}  // namespace pab::sim
