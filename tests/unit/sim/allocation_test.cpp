// Simulator::step allocates nothing after construction: neither C++ (global
// operator new replaced here) nor ODE (its allocator hooks counted). The run
// makes and breaks contacts: Mercury with passive ankles and SEAs drops onto
// the ground and tips over.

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
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace pab::sim {
namespace {

// Drops Mercury from 6 cm with a sideways push and counts the allocations of
// 3000 steps after the first; the run lands, so contacts come and go.
void expectNoAllocationWhileLanding(const SimParams& params) {
  dSetAllocHandler(odeAlloc);
  dSetReallocHandler(odeRealloc);
  dSetFreeHandler(odeFree);
  Simulator sim(test::kMercuryUrdf, params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q(3) = 1.0;
  q(2) = 1.05;  // soles 6 cm above the floor
  Eigen::VectorXd v = Eigen::VectorXd::Zero(sim.nv());
  v(0) = 0.3;
  sim.setState(q, v);
  ActuatorCommand command = sim.makeCommand();
  command.motor_current << 0.5, -0.5, 1.0, -0.5, 0.5, 1.0;
  GroundTruth truth = sim.makeGroundTruth();
  SensorData data;
  data.resize(sim.jointCount(), sim.ledNames().size());
  sim.step(command);  // first step sizes ODE's working memory

  g_new_calls = 0;
  g_ode_calls = 0;
  g_counting = true;
  int contacts_changed = 0;
  bool was_closed = false;
  for (int i = 0; i < 3000; ++i) {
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

TEST(Allocation, StepAllocatesNothingAfterConstruction) { expectNoAllocationWhileLanding(SimParams{}); }

TEST(Allocation, StepOnTerrainAllocatesNothingAfterConstruction) {
  SimParams params;
  auto grid = std::make_shared<terrain::HeightGrid>();  // a 2 cm step at x >= 0
  grid->resolution = 0.01;
  grid->x0 = 0.0, grid->y0 = -1.0;
  grid->nx = grid->ny = 200;
  grid->top.assign(40000, 0.02);
  params.terrain = grid;
  expectNoAllocationWhileLanding(params);
}

}  // namespace
}  // namespace pab::sim
