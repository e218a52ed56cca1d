// Box contacts with a height-grid terrain: on a terrain of height 0 they are
// ODE's own box-plane contacts (the reference), and a box set on a raised
// column rests on its top carrying its weight.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "sim/terrain_contact.hpp"
#include "sim_test_support.hpp"

namespace pab::sim {
namespace {

struct OdeScope {
  OdeScope() { dInitODE(); }
  ~OdeScope() { dCloseODE(); }
};

std::vector<std::array<double, 4>> sortedContacts(const dContactGeom* c, int n) {
  std::vector<std::array<double, 4>> out;
  for (int i = 0; i < n; ++i) out.push_back({c[i].pos[0], c[i].pos[1], c[i].pos[2], c[i].depth});
  std::sort(out.begin(), out.end());
  return out;
}

TEST(TerrainContact, FlatTerrainGivesOdesBoxPlaneContacts) {
  OdeScope ode;
  dGeomID plane = dCreatePlane(nullptr, 0, 0, 1, 0);
  dGeomID box = dCreateBox(nullptr, 0.2, 0.01, 0.01);  // Mercury's sole
  const terrain::HeightGrid floor;                      // nothing on the floor z = 0
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> tilt(-0.05, 0.05), height(-0.004, 0.008), xy(-0.5, 0.5);
  int compared = 0;
  for (int trial = 0; trial < 500; ++trial) {
    dGeomSetPosition(box, xy(rng), xy(rng), height(rng));
    dMatrix3 R;
    dRFromEulerAngles(R, tilt(rng), tilt(rng), 3.0 * tilt(rng) * 20.0);
    dGeomSetRotation(box, R);
    dContactGeom reference[8], ours[8];
    // A sole on the ground has at most its 4 bottom corners in; with more,
    // ODE keeps 4 by its own order and we keep the deepest, so those differ.
    if (collideBoxWithTerrain(box, floor, 8, ours, sizeof(dContactGeom)) > 4) continue;
    const int n_ref = dCollide(box, plane, 4, reference, sizeof(dContactGeom));
    const int n = collideBoxWithTerrain(box, floor, 4, ours, sizeof(dContactGeom));
    ASSERT_EQ(n, n_ref) << "trial " << trial;
    const auto a = sortedContacts(reference, n_ref), b = sortedContacts(ours, n);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(b[i][k], a[i][k], 1e-12) << "trial " << trial;
      EXPECT_EQ(ours[i].g1, box);
      EXPECT_DOUBLE_EQ(ours[i].normal[2], reference[0].normal[2]);
    }
    compared += n;
  }
  EXPECT_GT(compared, 500);  // the poses did touch, with 1-4 corners
  dGeomDestroy(box);
  dGeomDestroy(plane);
}

TEST(TerrainContact, KeepsTheDeepestCornersAndMeetsColumnTops) {
  OdeScope ode;
  terrain::HeightGrid step;  // x >= 0 is a 2 cm step, 1 cm cells
  step.resolution = 0.01;
  step.x0 = 0.0, step.y0 = -0.5;
  step.nx = 50, step.ny = 100;
  step.top.assign(5000, 0.02);
  dGeomID box = dCreateBox(nullptr, 0.2, 0.01, 0.01);
  dGeomSetPosition(box, 0.0, 0.0, 0.004);  // straddles the step's edge
  dContactGeom c[8];
  // Over the step (top 0.02) all four corners are in: the bottom ones
  // (z = -0.001) 0.021 deep, the top ones (z = 0.009) 0.011; over the floor
  // only the bottom ones, 0.001 deep. Deepest first.
  const int n = collideBoxWithTerrain(box, step, 8, c, sizeof(dContactGeom));
  ASSERT_EQ(n, 6);
  const double depths[6] = {0.021, 0.021, 0.011, 0.011, 0.001, 0.001};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(c[i].depth, depths[i], 1e-12);
    EXPECT_EQ(c[i].pos[0] > 0.0, i < 4);
  }
  EXPECT_EQ(collideBoxWithTerrain(box, step, 1, c, sizeof(dContactGeom)), 1);
  EXPECT_NEAR(c[0].depth, 0.021, 1e-12);  // the deepest first
  dGeomDestroy(box);
}

TEST(TerrainContact, BoxOnARaisedColumnRestsOnItsTopCarryingItsWeight) {
  const double mass = 2.0;
  SimParams params = test::smallRobotParams("block");
  auto grid = std::make_shared<terrain::HeightGrid>();
  grid->resolution = 0.01;
  grid->x0 = -0.5, grid->y0 = -0.5;
  grid->nx = grid->ny = 100;
  grid->top.assign(10000, 0.03);  // a 1 m x 1 m, 3 cm high block
  params.terrain = grid;
  Simulator sim(parseRobotDescription(test::boxUrdf(mass, 0.2, 0.2, 0.1), "<box>", params.ankles,
                                      params.model_mismatch), params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q(2) = 0.03 + 0.05 + 0.002;  // 2 mm above the block
  q(3) = 1.0;
  sim.setState(q, Eigen::VectorXd::Zero(6));
  const ActuatorCommand command = sim.makeCommand();
  for (int i = 0; i < 1500; ++i) sim.step(command);
  double normal = 0.0;
  for (int i = 0; i < 750; ++i) {
    sim.step(command);
    normal += sim.groundTruth().contact_force(2, 0) / 750;
  }
  EXPECT_NEAR(normal, mass * 9.81, 0.01 * mass * 9.81);
  // The same sink as on the floor (tests/unit/sim/contact_test), 3 cm higher.
  EXPECT_NEAR(sim.groundTruth().q(2), 0.03 + 0.05 - mass * 9.81 / (4 * params.contact.stiffness), 2e-5);
  EXPECT_TRUE(sim.sensors().contact_switch(0));
}

// The patch sole (ContactParams::Sole) takes four contacts only when they are
// one face resting on one surface. On a terrain the four deepest corners
// need not be: a toe driven into a step's side gives its end face's four
// corners, top and bottom; a sole across two column tops, its bottom corners
// over two heights. Those keep their corner contacts.
TEST(TerrainContact, PatchSoleOnlyWhereTheFourCornersAreOneFaceOnOneSurface) {
  const auto contactsAfterOneStep = [](double floor_top, double step_top, double x, double z) {
    SimParams params = test::smallRobotParams("block");
    params.contact.sole = ContactParams::Sole::Patch;
    auto grid = std::make_shared<terrain::HeightGrid>();  // x >= 0 at step_top, x < 0 at floor_top
    grid->resolution = 0.01;
    grid->x0 = -0.5, grid->y0 = -0.5;
    grid->nx = grid->ny = 100;
    grid->top.resize(10000);
    for (int i = 0; i < 100; ++i)
      for (int j = 0; j < 100; ++j) grid->top[static_cast<std::size_t>(j * 100 + i)] = i >= 50 ? step_top : floor_top;
    params.terrain = grid;
    Simulator sim(parseRobotDescription(test::boxUrdf(0.5, 0.2, 0.01, 0.01), "<box>", params.ankles,
                                        params.model_mismatch), params);  // Mercury's sole
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    q(0) = x, q(2) = z, q(3) = 1.0;
    sim.setState(q, Eigen::VectorXd::Zero(6));
    sim.step(sim.makeCommand());
    return sim.groundTruth().contact_points;
  };
  // Flat on a 2 cm top, sunk 0.5 mm: one patch.
  EXPECT_EQ(contactsAfterOneStep(0.0, 0.02, 0.2, 0.02 + 0.005 - 0.0005), 1);
  // The toe 3 mm into the 2 cm step's side, the box 7-17 mm up: its end
  // face's four corners, both faces' corners.
  EXPECT_EQ(contactsAfterOneStep(0.0, 0.02, -0.097, 0.012), 4);
  // Across a 1 mm step, 0.5 mm into the floor: four bottom corners over
  // two surfaces.
  EXPECT_EQ(contactsAfterOneStep(0.0, 0.001, 0.0, 0.005 - 0.0005), 4);
}

}  // namespace
}  // namespace pab::sim
