// ODE against lib/model (an independent algorithm: CRBA + RNEA on the same
// URDF): frame placements, and the accelerations of a step against
// A^-1 (S' tau - b), in zero gravity with random torques and velocities.
// The sim runs the controller's model here: no mismatch, welded ankles.
//
// Why the comparison is over the second step: ODE solves the joint
// constraints at velocity level, J(x_k) v_{k+1} = 0. On the first step after
// setState the state is exactly consistent (J v_0 = 0), so the constraint
// impulse carries no centripetal term and (v_1 - v_0)/h misses J'v (an O(1)
// error in |v|^2). From then on v_k lags the constraint by h J'v and the
// impulse supplies it: (v_2 - v_1)/h matches the model at (q_1, v_1) to O(h).
// ERP = CFM = 0 so the drift correction adds nothing; the direct solver so
// the impulses are exact.

#include <gtest/gtest.h>

#include "model/dynamics.hpp"
#include "sim_test_support.hpp"

namespace pab::sim {
namespace {

using test::kMercuryUrdf;

model::Model controllerModel(const Simulator& sim, double gravity) {
  model::ModelOptions options;
  options.jointOrder = sim.jointNames();
  options.gravity = Eigen::Vector3d(0, 0, -gravity);
  return model::loadUrdf(kMercuryUrdf, options);
}

double relativeError(const Eigen::VectorXd& value, const Eigen::VectorXd& reference) {
  return (value - reference).norm() / reference.norm();
}

TEST(SimVsModel, FramePlacementsMatchForwardKinematics) {
  Simulator sim(kMercuryUrdf, idealParams());
  const model::Model model = controllerModel(sim, 9.81);
  model::Data data(model);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = test::randomConfiguration(sim.description(), test::commandJoints(sim), rng,
                                                        Eigen::Vector3d(0.1, 0.2, 1.5));
    sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
    model::forwardKinematics(model, data, q);
    const GroundTruth truth = sim.groundTruth();
    pab::GroundTruth common;
    common.resize(sim.jointCount());
    sim.read(common);
    EXPECT_LT((common.com - model::centerOfMass(model, data, q)).norm(), 1e-12);
    for (std::size_t f = 0; f < sim.footNames().size(); ++f) {
      const int frame = model.frameIndex(sim.footNames()[f]);
      EXPECT_LT((truth.foot_position.col(static_cast<Eigen::Index>(f)) - model::framePosition(data, frame)).norm(), 1e-12);
    }
  }
}

TEST(SimVsModel, MocapLedPositionsMatchForwardKinematics) {
  // Noise-free, latency-free MoCap of a robot at rest in zero gravity.
  Simulator sim(kMercuryUrdf, test::exactParams());
  const model::Model model = controllerModel(sim, 0.0);
  model::Data data(model);
  std::mt19937_64 rng(4);
  const Eigen::VectorXd q = test::randomConfiguration(sim.description(), test::commandJoints(sim), rng,
                                                      Eigen::Vector3d(0.1, 0.2, 1.5));
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
  sim.step(sim.makeCommand());
  ASSERT_TRUE(sim.sensors().mocap_new_packet);
  ASSERT_EQ(sim.ledNames().size(), 13u);  // facts: 13 LEDs
  model::forwardKinematics(model, data, q);
  for (std::size_t led = 0; led < sim.ledNames().size(); ++led) {
    const Eigen::Vector3d expected = model::framePosition(data, model.frameIndex(sim.ledNames()[led]));
    EXPECT_LT((sim.sensors().mocap.positions.col(static_cast<Eigen::Index>(led)) - expected).norm(), 1e-12)
        << sim.ledNames()[led];
  }
}

TEST(SimVsModel, SecondStepAccelerationsMatchMassMatrixAndBiasForces) {
  SimParams params = test::exactParams();
  Simulator sim(kMercuryUrdf, params);
  const model::Model model = controllerModel(sim, 0.0);
  model::Data data(model);
  const double h = sim.timeStep();
  std::mt19937_64 rng(11);
  GroundTruth first = sim.makeGroundTruth(), second = sim.makeGroundTruth();
  double worst = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = test::randomConfiguration(sim.description(), test::commandJoints(sim), rng,
                                                        Eigen::Vector3d(0, 0, 5.0));
    const Eigen::VectorXd v = test::randomVelocity(sim.nv(), rng, 1.0);
    ActuatorCommand command = sim.makeCommand();
    command.joint_torque = test::randomVelocity(sim.jointCount(), rng, 10.0);
    sim.setState(q, v);
    sim.step(command);
    sim.groundTruth(first);
    sim.step(command);
    sim.groundTruth(second);
    const Eigen::VectorXd ode_acceleration = (second.v - first.v) / h;

    Eigen::VectorXd generalized_force = Eigen::VectorXd::Zero(sim.nv());
    generalized_force.tail(sim.jointCount()) = command.joint_torque;
    const Eigen::MatrixXd mass = model::crba(model, data, first.q);
    const Eigen::VectorXd bias = model::nonlinearEffects(model, data, first.q, first.v);
    const Eigen::VectorXd expected = mass.ldlt().solve(generalized_force - bias);
    const double error = relativeError(ode_acceleration, expected);
    worst = std::max(worst, error);
    EXPECT_LT(error, 1e-3) << "trial " << trial;
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("worst relative acceleration error: %.3g\n", worst);
}

TEST(SimVsModel, FirstStepMissesOnlyTheVelocityProductTerms) {
  // The first step's error (see the file comment) vanishes at zero velocity:
  // there A^-1 S' tau is matched exactly; with |v| ~ 1 it is the J'v term.
  SimParams params = test::exactParams();
  Simulator sim(kMercuryUrdf, params);
  const model::Model model = controllerModel(sim, 0.0);
  model::Data data(model);
  std::mt19937_64 rng(5);
  const Eigen::VectorXd q = test::randomConfiguration(sim.description(), test::commandJoints(sim), rng,
                                                      Eigen::Vector3d(0, 0, 5.0));
  ActuatorCommand command = sim.makeCommand();
  command.joint_torque = test::randomVelocity(sim.jointCount(), rng, 10.0);
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
  sim.step(command);
  const Eigen::VectorXd ode_acceleration = sim.groundTruth().v / sim.timeStep();
  Eigen::VectorXd generalized_force = Eigen::VectorXd::Zero(sim.nv());
  generalized_force.tail(sim.jointCount()) = command.joint_torque;
  const Eigen::VectorXd expected = model::crba(model, data, q).ldlt().solve(generalized_force);
  EXPECT_LT(relativeError(ode_acceleration, expected), 1e-6);  // measured 2.2e-7
}

TEST(SimVsModel, CentroidalMomentumMatchesTheModel) {
  Simulator sim(kMercuryUrdf, test::exactParams());
  const model::Model model = controllerModel(sim, 0.0);
  model::Data data(model);
  std::mt19937_64 rng(21);
  GroundTruth truth = sim.makeGroundTruth();
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = test::randomConfiguration(sim.description(), test::commandJoints(sim), rng,
                                                        Eigen::Vector3d(0.1, -0.2, 3.0));
    const Eigen::VectorXd v = test::randomVelocity(sim.nv(), rng, 1.0);
    sim.setState(q, v);
    sim.groundTruth(truth);
    // lib/model's spatial algebra against the simulator's sum over ODE's bodies.
    const Eigen::Vector3d expected = model::centroidalAngularMomentum(model, data, q, v);
    EXPECT_LT((truth.angular_momentum - expected).norm(), 1e-12 * (1.0 + expected.norm())) << "trial " << trial;
    EXPECT_LT((truth.com_velocity - data.comVelocity).norm(), 1e-12) << "trial " << trial;
    EXPECT_LT((truth.com - data.com).norm(), 1e-12) << "trial " << trial;
  }
}

// Relative change of the angular momentum about the CoM, and the largest
// change of the CoM velocity [m/s], over 1 s of random joint torques in zero
// gravity, stepped at `time_step`. Also the largest joint travel [rad].
struct MomentumDrift {
  double angular = 0.0, com_velocity = 0.0, joint_travel = 0.0;
};

MomentumDrift momentumDrift(double time_step) {
  SimParams params = test::exactParams();
  params.world.time_step = time_step;
  Simulator sim(kMercuryUrdf, params);
  std::mt19937_64 rng(22);
  const Eigen::VectorXd q = test::randomConfiguration(sim.description(), test::commandJoints(sim), rng,
                                                      Eigen::Vector3d(0, 0, 5.0));
  sim.setState(q, test::randomVelocity(sim.nv(), rng, 0.5));
  const GroundTruth start = sim.groundTruth();
  ActuatorCommand command = sim.makeCommand();
  GroundTruth now = sim.makeGroundTruth();
  MomentumDrift drift;
  const int steps = static_cast<int>(std::lround(1.0 / time_step));
  for (int k = 0; k < steps; ++k) {
    if (k % (steps / 10) == 0) command.joint_torque = test::randomVelocity(sim.jointCount(), rng, 5.0);
    sim.step(command);
    sim.groundTruth(now);
    drift.joint_travel =
        std::max(drift.joint_travel, (now.q.tail(sim.jointCount()) - q.tail(sim.jointCount())).cwiseAbs().maxCoeff());
    drift.com_velocity = std::max(drift.com_velocity, (now.com_velocity - start.com_velocity).norm());
  }
  drift.angular = (now.angular_momentum - start.angular_momentum).norm() / start.angular_momentum.norm();
  return drift;
}

TEST(SimVsModel, MomentumIsConservedUnderJointTorquesInZeroGravity) {
  // No external force: the joint torques and constraint impulses are internal,
  // so the CoM velocity stays put exactly and the angular momentum about the
  // CoM up to ODE's first-order time stepping (the error halves with the step).
  const MomentumDrift coarse = momentumDrift(1.0 / 1500.0), fine = momentumDrift(1.0 / 6000.0);
  std::printf("angular momentum drift over 1 s: %.3g at 1500 Hz, %.3g at 6000 Hz\n", coarse.angular, fine.angular);
  EXPECT_GT(coarse.joint_travel, 0.3);  // the limbs did move [rad]
  EXPECT_LT(coarse.com_velocity, 1e-9);
  EXPECT_LT(fine.com_velocity, 1e-9);
  EXPECT_LT(coarse.angular, 0.05);                 // measured 0.015
  EXPECT_LT(fine.angular, 0.4 * coarse.angular);   // first order: 0.25 expected
}

TEST(SimVsModel, ContactForcesAccountForTheCentreOfMassMotion) {
  // Newton for the whole robot: the change of its momentum over a step is
  // (ground forces + weight) h, the ground forces being the contact joints'
  // feedback of that step. Mercury dropped 5 cm onto the floor, no torques.
  SimParams params = idealParams();
  Simulator sim(kMercuryUrdf, params);
  const double h = sim.timeStep(), g = params.world.gravity;
  double mass = 0.0;
  for (const BodySpec& b : sim.description().bodies) mass += b.mass;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q[3] = 1.0;
  q[2] = 0.05 - sim.groundTruth().foot_position.row(2).minCoeff() + 0.023;  // feet 5 cm above the floor (boxes 23 mm below)
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
  GroundTruth before = sim.groundTruth(), after = sim.makeGroundTruth();
  const ActuatorCommand command = sim.makeCommand();
  double worst = 0.0, peak_force = 0.0;
  for (int k = 0; k < 600; ++k) {
    sim.step(command);
    sim.groundTruth(after);
    const Eigen::Vector3d external = after.contact_force.rowwise().sum() + after.other_contact_force -
                                     Eigen::Vector3d(0, 0, mass * g);
    const Eigen::Vector3d momentum_change = mass * (after.com_velocity - before.com_velocity);
    worst = std::max(worst, (momentum_change - external * h).norm());
    peak_force = std::max(peak_force, after.contact_force.rowwise().sum().norm());
    before = after;
  }
  std::printf("momentum balance: worst %.3g N s per step, peak ground force %.0f N\n", worst, peak_force);
  EXPECT_GT(peak_force, mass * g);  // it did land
  EXPECT_LT(worst, 1e-9 * mass * g * h);
}

}  // namespace
}  // namespace pab::sim
