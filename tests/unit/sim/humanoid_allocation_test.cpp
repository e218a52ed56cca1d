// Simulator::step allocates nothing after construction for a humanoid too
// (Valkyrie: 28 hinges, damped ankles, joint torques, 8 contact points on its
// sole boxes): neither C++ (global operator new replaced here) nor ODE (its
// allocator hooks counted), while the robot lands and contacts come and go.
// ODE's step memory is reserved once (sim/ode_robot.cpp) and must be enough
// for the larger world.

#include <gtest/gtest.h>
#include <ode/ode.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "sim_test_support.hpp"

namespace {
std::atomic<long> g_new_calls{0};
std::atomic<long> g_ode_calls{0};
std::atomic<bool> g_counting{false};

void* odeAlloc(dsizeint size) {
  if (g_counting) ++g_ode_calls;
  return std::malloc(size);
}
void* odeRealloc(void* ptr, dsizeint, dsizeint size) {
  if (g_counting) ++g_ode_calls;
  return std::realloc(ptr, size);
}
void odeFree(void* ptr, dsizeint) { std::free(ptr); }
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) ++g_new_calls;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// Not inlined: GCC would see free() on what its builtin operator new returned
// (-Wmismatched-new-delete) where this file builds the parameters' vectors.
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace pab::sim {
namespace {

const std::string kValkyrieUrdf = PAB_SOURCE_DIR "/robots/valkyrie/valkyrie.urdf";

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
  params.mocap.occlusions.clear();
  return params;
}

TEST(HumanoidAllocation, ValkyrieStepAllocatesNothingWhileLanding) {
  dSetAllocHandler(odeAlloc);
  dSetReallocHandler(odeRealloc);
  dSetFreeHandler(odeFree);
  Simulator sim(kValkyrieUrdf, valkyrieParams());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q(3) = 1.0;
  q(2) = 1.171429 + 0.03;  // soles 3 cm above the floor (robot-models.md 2.3: pelvis 1.171429 above them)
  Eigen::VectorXd v = Eigen::VectorXd::Zero(sim.nv());
  v(0) = 0.3;  // m/s, sideways push: it lands unevenly
  sim.setState(q, v);
  ActuatorCommand command = sim.makeCommand();
  command.joint_torque.setConstant(5.0);  // N m on every joint, dropped on the ankles
  GroundTruth truth = sim.makeGroundTruth();
  SensorData data;
  data.resize(sim.jointCount(), sim.ledNames().size());
  sim.step(command);  // first step sizes ODE's working memory

  g_new_calls = 0;
  g_ode_calls = 0;
  g_counting = true;
  int contacts_changed = 0;
  bool was_closed = false;
  for (int i = 0; i < 1000; ++i) {
    sim.step(command);
    sim.groundTruth(truth);
    sim.read(data);
    const bool closed = sim.sensors().contact_switch.any();
    contacts_changed += closed != was_closed;
    was_closed = closed;
  }
  g_counting = false;
  EXPECT_GT(contacts_changed, 0);  // the run did land
  EXPECT_EQ(g_new_calls.load(), 0);
  EXPECT_EQ(g_ode_calls.load(), 0);
  std::printf("operator new: %ld, ODE allocations: %ld, switch changes %d\n", g_new_calls.load(),
              g_ode_calls.load(), contacts_changed);
}

}  // namespace
}  // namespace pab::sim
