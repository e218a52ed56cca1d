// Internal cross-checks: each algorithm against a second way of computing the
// same quantity (another algorithm, finite differences, energy).
#include <gtest/gtest.h>

#include <random>

#include "model/dynamics.hpp"
#include "support/random_state.hpp"
#include "test_models.hpp"

namespace pab::model {
namespace {

constexpr int kStates = 100;

class CrossCheck : public ::testing::TestWithParam<Model (*)()> {
 protected:
  CrossCheck() : model(GetParam()()), data(model) {}
  test::RandomState random() { return test::randomState(model, rng); }
  Eigen::VectorXd moved(const Eigen::VectorXd& q, const Eigen::VectorXd& v, double t) const {
    Eigen::VectorXd out(model.nq);
    integrate(model, q, v, t, out);
    return out;
  }

  Model model;
  Data data;
  std::mt19937 rng{11};
};

TEST_P(CrossCheck, CrbaColumnsEqualRneaWithUnitAccelerations) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv);
  double worst = 0;
  for (int k = 0; k < kStates; ++k) {
    const auto s = random();
    const Eigen::MatrixXd A = crba(model, data, s.q);
    const Eigen::VectorXd g = gravityForces(model, data, s.q);
    for (int i = 0; i < model.nv; ++i) {
      const Eigen::VectorXd column = rnea(model, data, s.q, zero, Eigen::VectorXd::Unit(model.nv, i)) - g;
      worst = std::max(worst, (column - A.col(i)).cwiseAbs().maxCoeff());
    }
    EXPECT_LE((A - A.transpose()).cwiseAbs().maxCoeff(), 0.0);
  }
  EXPECT_LE(worst, 1e-10);
}

TEST_P(CrossCheck, InverseDynamicsSplitsIntoMassBiasAndGravity) {
  for (int k = 0; k < kStates; ++k) {
    const auto s = random();
    const Eigen::VectorXd tau = rnea(model, data, s.q, s.v, s.a);
    const Eigen::VectorXd expected = crba(model, data, s.q) * s.a +
                                     coriolisCentrifugal(model, data, s.q, s.v) +
                                     gravityForces(model, data, s.q);
    EXPECT_LE((tau - expected).cwiseAbs().maxCoeff(), 1e-9);
    const Eigen::VectorXd h = nonlinearEffects(model, data, s.q, s.v);
    EXPECT_LE((h - coriolisCentrifugal(model, data, s.q, s.v) - gravityForces(model, data, s.q))
                  .cwiseAbs().maxCoeff(), 1e-10);
  }
}

// Gravity is -J_com^T m g on the base and joints alike (potential energy).
TEST_P(CrossCheck, GravityIsComJacobianTransposeTimesWeight) {
  for (int k = 0; k < kStates; ++k) {
    const auto s = random();
    const Eigen::VectorXd expected = -comJacobian(model, data, s.q).transpose() * (model.mass * model.gravity);
    EXPECT_LE((gravityForces(model, data, s.q) - expected).cwiseAbs().maxCoeff(), 1e-10);
  }
}

// 0.5 v^T A v against the sum of 0.5 m |v_c|^2 + 0.5 w^T I_c w over bodies and
// 0.5 I_rotor qdot^2 over joints, with body velocities from the kinematics.
TEST_P(CrossCheck, KineticEnergyMatchesSumOverBodies) {
  for (int k = 0; k < kStates; ++k) {
    const auto s = random();
    const double fromMassMatrix = 0.5 * s.v.dot(crba(model, data, s.q) * s.v);
    forwardKinematics(model, data, s.q, s.v);
    double sum = 0;
    for (const Frame& frame : model.frames) {
      if (!frame.isBodyFrame) continue;
      const Body& body = model.bodies[static_cast<std::size_t>(frame.body)];
      const int f = model.frameIndex(frame.name);
      if (body.inertia.mass <= 0) continue;
      const Eigen::Vector3d com = body.inertia.com();
      const Eigen::Matrix3d R = frameRotation(data, f);
      const Eigen::Matrix3d aboutCom =
          body.inertia.rotational + body.inertia.mass * skew(com) * skew(com);
      const Eigen::Vector3d w = frameVelocity(model, data, f).tail<3>();
      const Eigen::Vector3d vc = pointVelocity(model, data, f, com);
      sum += 0.5 * body.inertia.mass * vc.squaredNorm() + 0.5 * w.dot(R * aboutCom * R.transpose() * w);
    }
    for (const Joint& joint : model.joints) sum += 0.5 * joint.rotorInertia * s.v[joint.vIndex] * s.v[joint.vIndex];
    EXPECT_NEAR(fromMassMatrix, sum, 1e-10 * std::max(1.0, sum));
  }
}

// Jacobians against central differences of positions along q (+) eps e_i.
TEST_P(CrossCheck, JacobiansMatchFiniteDifferencesOfPositions) {
  const double eps = 1e-6;
  const Eigen::Vector3d offset(0.02, 0.05, -0.04);
  Eigen::MatrixXd J(3, model.nv), Jframe(6, model.nv);
  for (int k = 0; k < 20; ++k) {
    const auto s = random();
    const Eigen::MatrixXd Jcom = comJacobian(model, data, s.q);
    for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
      forwardKinematics(model, data, s.q);
      pointJacobian(model, data, f, offset, J);
      frameJacobian(model, data, f, Jframe);
      const Eigen::Matrix3d R0 = frameRotation(data, f);
      for (int i = 0; i < model.nv; ++i) {
        const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv, i);
        forwardKinematics(model, data, moved(s.q, e, eps));
        const Eigen::Vector3d plus = pointPosition(data, f, offset);
        const Eigen::Vector3d origin_plus = framePosition(data, f);
        const Eigen::Matrix3d Rplus = frameRotation(data, f);
        forwardKinematics(model, data, moved(s.q, e, -eps));
        const Eigen::Vector3d minus = pointPosition(data, f, offset);
        const Eigen::Vector3d origin_minus = framePosition(data, f);
        const Eigen::Matrix3d Rminus = frameRotation(data, f);
        EXPECT_LE(((plus - minus) / (2 * eps) - J.col(i)).cwiseAbs().maxCoeff(), 1e-7);
        // Linear rows of the frame Jacobian: the frame origin's velocity.
        EXPECT_LE(((origin_plus - origin_minus) / (2 * eps) - Jframe.col(i).head<3>()).cwiseAbs().maxCoeff(), 1e-7);
        // Angular rows: the world angular velocity is vee(dR/dt R^T).
        const Eigen::Matrix3d W = (Rplus - Rminus) / (2 * eps) * R0.transpose();
        const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
        EXPECT_LE((w - Jframe.col(i).tail<3>()).cwiseAbs().maxCoeff(), 1e-7);
      }
    }
    for (int i = 0; i < model.nv; ++i) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv, i);
      const Eigen::Vector3d plus = centerOfMass(model, data, moved(s.q, e, eps));
      const Eigen::Vector3d minus = centerOfMass(model, data, moved(s.q, e, -eps));
      EXPECT_LE(((plus - minus) / (2 * eps) - Jcom.col(i)).cwiseAbs().maxCoeff(), 1e-7);
    }
  }
}

// Jdot v against central differences of J(q(t)) v along q(t) = q (+) v t,
// which is the exact motion with dv/dt = 0.
TEST_P(CrossCheck, JdotVMatchesFiniteDifferencesOfJv) {
  const double eps = 1e-5;
  const Eigen::Vector3d offset(-0.03, 0.01, 0.06);
  Eigen::MatrixXd J(3, model.nv), J6(6, model.nv);
  auto frameJv = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& v, int f) {
    forwardKinematics(model, data, q);
    frameJacobian(model, data, f, J6);
    return Vector6d(J6 * v);
  };
  auto pointJv = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& v, int f) {
    forwardKinematics(model, data, q);
    pointJacobian(model, data, f, offset, J);
    return Eigen::Vector3d(J * v);
  };
  double worst = 0;
  for (int k = 0; k < 20; ++k) {
    const auto s = random();
    for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
      const Vector6d frameFd =
          (frameJv(moved(s.q, s.v, eps), s.v, f) - frameJv(moved(s.q, s.v, -eps), s.v, f)) / (2 * eps);
      const Eigen::Vector3d pointFd =
          (pointJv(moved(s.q, s.v, eps), s.v, f) - pointJv(moved(s.q, s.v, -eps), s.v, f)) / (2 * eps);
      forwardKinematics(model, data, s.q, s.v);
      worst = std::max(worst, (frameJdotV(model, data, f) - frameFd).cwiseAbs().maxCoeff());
      worst = std::max(worst, (pointJdotV(model, data, f, offset) - pointFd).cwiseAbs().maxCoeff());
      // J v equals the velocity the kinematics propagates.
      EXPECT_LE((frameVelocity(model, data, f) - frameJv(s.q, s.v, f)).cwiseAbs().maxCoeff(), 1e-12);
    }
    // Evaluate each product before the next call overwrites data.comJacobian.
    const Eigen::Vector3d comPlus = comJacobian(model, data, moved(s.q, s.v, eps)) * s.v;
    const Eigen::Vector3d comMinus = comJacobian(model, data, moved(s.q, s.v, -eps)) * s.v;
    const Eigen::Vector3d comFd = (comPlus - comMinus) / (2 * eps);
    centerOfMass(model, data, s.q, s.v);
    worst = std::max(worst, (data.comJdotV - comFd).cwiseAbs().maxCoeff());
    EXPECT_LE((data.comVelocity - comJacobian(model, data, s.q) * s.v).cwiseAbs().maxCoeff(), 1e-12);
  }
  EXPECT_LE(worst, 1e-5);
}

TEST_P(CrossCheck, DifferenceInvertsIntegrate) {
  for (int k = 0; k < kStates; ++k) {
    const auto s = random();
    const Eigen::VectorXd v = 0.5 * s.v;  // base rotation below pi
    Eigen::VectorXd back(model.nv);
    difference(model, s.q, moved(s.q, v, 1.0), back);
    EXPECT_LE((back - v).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// A base turned by 3 pi / 2 about z (a quaternion with w < 0) differs from
// the identity by the shorter -pi / 2, not +3 pi / 2.
TEST_P(CrossCheck, DifferenceTakesTheShorterBaseRotation) {
  const Eigen::VectorXd q0 = neutralConfiguration(model);
  Eigen::VectorXd q1 = q0;
  const double half = 0.75 * M_PI;  // half of 3 pi / 2
  q1[3] = std::cos(half);
  q1[4] = 0.0;
  q1[5] = 0.0;
  q1[6] = std::sin(half);
  ASSERT_LT(q1[3], 0.0);
  Eigen::VectorXd v(model.nv);
  difference(model, q0, q1, v);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(model.nv);
  expected[5] = -0.5 * M_PI;
  EXPECT_LE((v - expected).cwiseAbs().maxCoeff(), 1e-14);
}

INSTANTIATE_TEST_SUITE_P(Models, CrossCheck,
                         ::testing::Values(&testing::mercuryModel, &testing::randomTreeModel),
                         [](const auto& info) { return info.index == 0 ? "Mercury" : "RandomTree30"; });

}  // namespace
}  // namespace pab::model
