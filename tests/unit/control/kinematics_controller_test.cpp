// Kinematics controller (paper Eq. 1-4) on Mercury: the first-order IK step
// removes the posture error up to second order while the contact feet stay
// still to first order, the step equals the minimum-norm solution computed a
// second way (orthonormal null-space basis + complete orthogonal
// decomposition), and Eq. 4 composes stance and swing joints.
#include "control/kinematics_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>

#include "model/configuration.hpp"
#include "model/jacobians.hpp"
#include "model/kinematics.hpp"
#include "model/urdf_loader.hpp"
#include "support/allocation_counter.hpp"

namespace pab::control {
namespace {

const model::Model& mercury() {
  static const model::Model m = model::loadUrdf(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf");
  return m;
}

// Standing, knees bent, base tilted by (roll, pitch) and moved: a generic
// configuration (no symmetry for the solver to exploit).
Eigen::VectorXd perturbedStance(double roll, double pitch) {
  const model::Model& m = mercury();
  Eigen::VectorXd q = model::neutralConfiguration(m);
  q.head<3>() << 0.013, -0.021, 0.87;
  const Eigen::Quaterniond R(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  q.segment<4>(3) << R.w(), R.x(), R.y(), R.z();
  const auto set = [&](const char* joint, double value) { q[m.configurationIndex(joint)] = value; };
  set("r_abduction", 0.04);
  set("r_hip", -0.35);
  set("r_knee", 0.72);
  set("l_abduction", -0.02);
  set("l_hip", -0.28);
  set("l_knee", 0.61);
  return q;
}

struct Case {
  std::array<bool, 2> contact;
  const char* name;
};
const Case kCases[] = {{{true, true}, "double"}, {{true, false}, "right stance"}, {{false, true}, "left stance"}};

// Posture error (height, roll, pitch) of scale eps: the base is tilted by eps
// times a fixed direction and the height target is eps * 0.5 above the base.
struct Problem {
  Eigen::VectorXd q;
  Eigen::Vector3d target;
};
Problem problem(KinematicsController& kc, double eps) {
  Problem p{perturbedStance(0.8 * eps, -0.6 * eps), Eigen::Vector3d::Zero()};
  Eigen::Vector3d e;
  kc.taskErrorAt(p.q, Eigen::Vector3d::Zero(), e);  // e[0] = -height
  p.target << -e[0] + 0.5 * eps, 0.0, 0.0;
  return p;
}

TEST(KinematicsController, StepRemovesThePostureErrorToSecondOrderWithFeetFixed) {
  const model::Model& m = mercury();
  KinematicsController kc(m, mercuryBiped());
  model::Data data(m);
  Eigen::MatrixXd Jfoot(3, m.nv);
  for (const Case& c : kCases) {
    double first_e0 = 0.0, first_e1 = 0.0;
    for (double eps : {1e-2, 1e-3, 1e-4}) {
      const Problem p = problem(kc, eps);
      kc.solveStance(p.q, c.contact, p.target);
      const Eigen::Vector3d e0 = kc.taskError();
      ASSERT_GT(e0.norm(), 0.5 * eps) << c.name;
      // Linearisation: J_b dq = dx exactly, J_c dq = 0.
      EXPECT_LT((kc.taskJacobian() * kc.deltaQ() - e0).norm(), 1e-12) << c.name;
      EXPECT_LT((kc.contactJacobian() * kc.deltaQ()).norm(), 1e-9 * eps) << c.name;
      // Take the step (base included) and measure again.
      Eigen::VectorXd q1(m.nq);
      model::integrate(m, p.q, kc.deltaQ(), 1.0, q1);
      Eigen::Vector3d e1;
      kc.taskErrorAt(q1, p.target, e1);

      EXPECT_LT(e1.norm(), 0.05 * e0.norm() * e0.norm()) << c.name << " eps " << eps;  // measured <= 0.02
      // The contact feet move only to second order.
      for (Side s : kSides) {
        if (!c.contact[static_cast<std::size_t>(index(s))]) continue;
        model::forwardKinematics(m, data, p.q);
        const Eigen::Vector3d before = footPosition(data, kc.biped().leg(s));
        model::forwardKinematics(m, data, q1);
        const Eigen::Vector3d after = footPosition(data, kc.biped().leg(s));
        EXPECT_LT((after - before).norm(), 5.0 * kc.deltaQ().squaredNorm()) << c.name;
      }
      if (first_e0 == 0.0) {
        first_e0 = e0.norm();
        first_e1 = e1.norm();
      } else if (eps == 1e-4) {
        // Order of convergence over two decades of eps: at least 2 (measured:
        // 2.0 in single support, 2.3 in double support, where the quadratic
        // term is small and the cubic one shows).
        const double order = std::log(first_e1 / e1.norm()) / std::log(first_e0 / e0.norm());
        EXPECT_GT(order, 1.8) << c.name;
      }
    }
  }
}

TEST(KinematicsController, StepIsTheMinimumNormSolutionInTheContactNullSpace) {
  const model::Model& m = mercury();
  KinematicsController kc(m, mercuryBiped());
  for (const Case& c : kCases) {
    const Problem p = problem(kc, 2e-2);
    kc.solveStance(p.q, c.contact, p.target);
    // Second method: Z = orthonormal basis of ker(J_c) from a full SVD, then
    // dq = Z (J_b Z)^+ dx with a complete orthogonal decomposition.
    const Eigen::MatrixXd Jc = kc.contactJacobian();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jc, Eigen::ComputeFullV);
    const Eigen::Index rank = svd.rank();
    const Eigen::MatrixXd Z = svd.matrixV().rightCols(m.nv - rank);
    const Eigen::MatrixXd JbZ = kc.taskJacobian() * Z;
    const Eigen::VectorXd y = JbZ.completeOrthogonalDecomposition().solve(kc.taskError());
    const Eigen::VectorXd dq_ref = Z * y;
    EXPECT_LT((kc.deltaQ() - dq_ref).norm(), 1e-10 * dq_ref.norm()) << c.name;
    EXPECT_EQ(kc.taskRank(), 3) << c.name;
    // N_c is the orthogonal projector onto ker(J_c).
    EXPECT_LT((kc.contactNullSpace() - Z * Z.transpose()).norm(), 1e-10) << c.name;
  }
}

TEST(KinematicsController, SingleSupportLeavesTheSwingLegToTheTrajectory) {
  const model::Model& m = mercury();
  KinematicsController kc(m, mercuryBiped());
  const Problem p = problem(kc, 1e-2);
  kc.solveStance(p.q, {false, true}, p.target);  // left stance, right swings
  const ResolvedLeg& swing = kc.biped().leg(Side::Right);
  const ResolvedLeg& stance = kc.biped().leg(Side::Left);
  for (int j : swing.joints) EXPECT_LT(std::abs(kc.deltaQ()[6 + j]), 1e-14);
  // Eq. 3: stance joints = q + dq.
  for (int j : stance.joints) EXPECT_DOUBLE_EQ(kc.qDesired()[j], p.q[7 + j] + kc.deltaQ()[6 + j]);
  // Eq. 4: swing joints replaced, stance joints untouched.
  const Eigen::VectorXd stance_before = kc.qDesired();
  const Eigen::Vector3d qs(0.1, -0.6, 1.2), qds(0.5, -1.0, 2.0), qdds(3.0, 4.0, -5.0);
  kc.setSwingLeg(Side::Right, qs, qds, qdds);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(kc.qDesired()[swing.joints[k]], qs[static_cast<Eigen::Index>(k)]);
    EXPECT_EQ(kc.qdotDesired()[swing.joints[k]], qds[static_cast<Eigen::Index>(k)]);
    EXPECT_EQ(kc.qddotDesired()[swing.joints[k]], qdds[static_cast<Eigen::Index>(k)]);
    EXPECT_EQ(kc.qDesired()[stance.joints[k]], stance_before[stance.joints[k]]);
    EXPECT_EQ(kc.qdotDesired()[stance.joints[k]], 0.0);
  }
}

TEST(KinematicsController, TargetRatesGiveStanceVelocitiesThatKeepTheFeetStill) {
  const model::Model& m = mercury();
  KinematicsController kc(m, mercuryBiped());
  const Problem p = problem(kc, 1e-2);
  const Eigen::Vector3d rate(0.3, 0.0, -0.1);  // rising 0.3 m/s, pitching back 0.1 rad/s
  for (const Case& c : kCases) {
    kc.solveStance(p.q, c.contact, p.target, rate);
    // Rebuild the full velocity: v = (J_b N_c)^+ xdot_d has the joints as its tail,
    // and by construction J_b v = xdot_d, J_c v = 0. Check both from the joint
    // part alone: the base part is whatever keeps the feet still.
    const Eigen::MatrixXd JbN = kc.taskJacobian() * kc.contactNullSpace();
    const Eigen::VectorXd v = JbN.completeOrthogonalDecomposition().solve(rate);
    EXPECT_LT((v.tail(m.nj) - kc.qdotDesired()).norm(), 1e-10) << c.name;
    EXPECT_LT((kc.taskJacobian() * v - rate).norm(), 1e-10) << c.name;
    EXPECT_LT((kc.contactJacobian() * v).norm(), 1e-10) << c.name;
    EXPECT_TRUE(kc.qddotDesired().isZero(0.0));
  }
  // Without rates the stance velocities are zero.
  kc.solveStance(p.q, {true, true}, p.target);
  EXPECT_TRUE(kc.qdotDesired().isZero(0.0));
}

TEST(KinematicsController, SharedKinematicsGiveTheSameBitsAndAreWhatIsRead) {
  // The walking controller hands the stance IK the kinematics pass (with
  // velocities) the WBDC reads too: the result is solveStance's to the bit.
  const model::Model& m = mercury();
  KinematicsController own(m, mercuryBiped()), shared(m, mercuryBiped());
  const Problem p = problem(own, 1e-2);
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(m.nv, -0.4, 0.7);
  const Eigen::Vector3d rate(0.3, 0.0, -0.1);
  model::Data data(m);
  model::forwardKinematics(m, data, p.q, v);
  for (const Case& c : kCases) {
    own.solveStance(p.q, c.contact, p.target, rate);
    shared.solveStance(data, p.q, c.contact, p.target, rate);
    EXPECT_EQ(shared.deltaQ(), own.deltaQ()) << c.name;
    EXPECT_EQ(shared.qDesired(), own.qDesired()) << c.name;
    EXPECT_EQ(shared.qdotDesired(), own.qdotDesired()) << c.name;
    EXPECT_EQ(shared.contactNullSpace(), own.contactNullSpace()) << c.name;
  }
  // The given pass is what is read: kinematics of another configuration move the step.
  model::forwardKinematics(m, data, perturbedStance(0.05, -0.03), v);
  shared.solveStance(data, p.q, {true, true}, p.target, rate);
  own.solveStance(p.q, {true, true}, p.target, rate);
  EXPECT_GT((shared.deltaQ() - own.deltaQ()).norm(), 1e-3);
}

TEST(KinematicsController, TaskRowsAreData) {
  // Height and pitch only (e.g. a planar robot): two rows, J_b rows follow.
  const model::Model& m = mercury();
  KinematicsControllerParams params;
  params.rows = {{"body", PostureAxis::Pitch}, {"body", PostureAxis::Height}};
  KinematicsController kc(m, mercuryBiped(), params);
  const Eigen::VectorXd q = perturbedStance(0.01, 0.02);
  kc.solveStance(q, {true, true}, Eigen::Vector2d(0.0, 0.9));
  model::Data data(m);
  model::forwardKinematics(m, data, q);
  Eigen::MatrixXd J(6, m.nv);
  model::frameJacobian(m, data, m.frameIndex("body"), J);
  EXPECT_EQ(kc.taskJacobian().row(0), J.row(4));
  EXPECT_EQ(kc.taskJacobian().row(1), J.row(2));
  EXPECT_NEAR(kc.taskError()[1], 0.9 - model::framePosition(data, m.frameIndex("body")).z(), 1e-15);
  EXPECT_LT((kc.taskJacobian() * kc.deltaQ() - kc.taskError()).norm(), 1e-12);
  EXPECT_THROW((KinematicsController{m, mercuryBiped(), {{{"no_such_link", PostureAxis::Roll}}}}), std::out_of_range);
}

TEST(KinematicsController, OrientationErrorIsTheRollPitchOfTheRotationVector) {
  const model::Model& m = mercury();
  KinematicsController kc(m, mercuryBiped());
  // Pure roll of the base by 0.1 rad, yaw 0.05 (kept): error = -0.1 about x of the yawed frame.
  Eigen::VectorXd q = perturbedStance(0.1, 0.0);
  Eigen::Vector3d e;
  kc.taskErrorAt(q, Eigen::Vector3d(0.9, 0.0, 0.0), e);
  const Eigen::Vector3d expected = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(-0.1, 0, 0);
  EXPECT_NEAR(e[1], expected.x(), 1e-12);
  EXPECT_NEAR(e[2], expected.y(), 1e-12);
  EXPECT_NEAR(e[0], 0.9 - 0.87, 1e-12);
  // A roll target equal to the actual roll gives zero error.
  kc.taskErrorAt(q, Eigen::Vector3d(0.87, 0.1, 0.0), e);
  EXPECT_LT(e.norm(), 1e-12);
}

TEST(KinematicsController, PerTickFunctionsDoNotAllocate) {
  const model::Model& m = mercury();
  KinematicsController kc(m, mercuryBiped());
  const Problem p = problem(kc, 1e-2);
  Eigen::Vector3d e;
  const Eigen::Vector3d leg(0.1, -0.5, 1.0);
  // Count first, assert after: a failing EXPECT allocates its message.
  long counts[7] = {};
  model::Data data(m);
  model::forwardKinematics(m, data, p.q);
  test::AllocationCounter counter;
  for (int k = 0; k < 3; ++k) {
    counter.reset();
    kc.solveStance(p.q, kCases[k].contact, p.target);
    counts[k] = counter.count();
  }
  counter.reset();
  kc.solveStance(p.q, {false, false}, p.target, p.target);
  counts[3] = counter.count();
  counter.reset();
  kc.setSwingLeg(Side::Left, leg, leg, leg);
  counts[4] = counter.count();
  counter.reset();
  kc.taskErrorAt(p.q, p.target, e);
  counts[5] = counter.count();
  counter.reset();
  kc.solveStance(data, p.q, kCases[0].contact, p.target, p.target);
  counts[6] = counter.count();
  const char* what[7] = {"solveStance double", "solveStance right", "solveStance left",
                         "solveStance none, with rates", "setSwingLeg", "taskErrorAt",
                         "solveStance from shared kinematics, with rates"};
  for (int k = 0; k < 7; ++k) EXPECT_EQ(counts[k], 0) << what[k];
}

}  // namespace
}  // namespace pab::control
