// WBDC with passive joints (WbdcParams::passive_joints; paper Sec. III-D:
// Valkyrie's ankles without actuators) on Valkyrie's URDF with 6-D surface
// contacts: the passive joints' torque from Eq. 10 is zero because their rows
// are in the equality, checked against the equations of motion evaluated by
// RNEA (not the CRBA the WBDC uses); the contacts hold; and without the
// option the same problem does ask torque of those joints.
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "control/wbdc.hpp"
#include "model/configuration.hpp"
#include "model/jacobians.hpp"
#include "model/kinematics.hpp"
#include "model/rnea.hpp"
#include "model/urdf_loader.hpp"

namespace pab::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

const char* kAnkles[] = {"leftAnklePitch", "leftAnkleRoll", "rightAnklePitch", "rightAnkleRoll"};

struct Problem {
  model::Model model = model::loadUrdf(PAB_SOURCE_DIR "/robots/valkyrie/valkyrie.urdf", {});
  VectorXd q, v, q_d, v_d, a_d;
  std::vector<WbdcContact> contacts;
  WbdcParams params;

  explicit Problem(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    q = model::neutralConfiguration(model);
    q[2] = 1.0;
    // Knees bent, ankles and hips to match: a crouched stance.
    for (const char* side : {"left", "right"}) {
      q[model.configurationIndex(std::string(side) + "HipPitch")] = -0.4;
      q[model.configurationIndex(std::string(side) + "KneePitch")] = 0.8;
      q[model.configurationIndex(std::string(side) + "AnklePitch")] = -0.4;
    }
    v = VectorXd::NullaryExpr(model.nv, [&] { return 0.3 * u(rng); });
    q_d = q;
    for (int j = 0; j < model.nj; ++j) q_d[7 + j] += 0.05 * u(rng);
    v_d = VectorXd::NullaryExpr(model.nv, [&] { return 0.3 * u(rng); });
    a_d = VectorXd::NullaryExpr(model.nv, [&] { return 1.0 * u(rng); });
    contacts = {{model.frameIndex("rightFoot"), ContactType::kSurface, 3000.0},
                {model.frameIndex("leftFoot"), ContactType::kSurface, 3000.0}};
    params.kp = VectorXd::Constant(model.nj, 700.0);  // facts: Valkyrie Kp 700, Kd 40
    params.kd = VectorXd::Constant(model.nj, 40.0);
    params.relaxation_weight = 1000.0;  // facts: Valkyrie's task weight
  }
  WbdcInput input() const { return WbdcInput{q, v, q_d, v_d, a_d, contacts}; }
};

// [0; tau] - (A qdd + b + g - Jc' F) by RNEA and the model's frame Jacobians.
VectorXd residual(const Problem& p, const WbdcSolution& s) {
  model::Data data(p.model);
  model::forwardKinematics(p.model, data, p.q, p.v);
  VectorXd generalized = model::rnea(p.model, data, p.q, p.v, s.qdd());
  for (std::size_t c = 0; c < p.contacts.size(); ++c) {
    MatrixXd J(6, p.model.nv);
    model::frameJacobian(p.model, data, p.contacts[c].frame, J);
    generalized -= J.transpose() * s.forces().segment<6>(6 * static_cast<Eigen::Index>(c));
  }
  VectorXd expected = VectorXd::Zero(p.model.nv);
  expected.tail(p.model.nj) = s.tau();
  return expected - generalized;
}

TEST(WbdcPassiveJoints, PassiveAnklesGetNoTorqueAndTheDynamicsHold) {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    Problem p(seed);
    for (const char* ankle : kAnkles) p.params.passive_joints.push_back(p.model.jointIndex(ankle));
    Wbdc wbdc(p.model, p.params, 2);
    const WbdcResult r = wbdc.step(p.input());
    ASSERT_TRUE(r.ok()) << "seed " << seed;
    for (const char* ankle : kAnkles)
      EXPECT_NEAR(r.solution->tau()[p.model.jointIndex(ankle)], 0.0, 1e-6) << ankle << ", seed " << seed;
    // Eq. 10 by a second algorithm: the base rows vanish, the joint rows are tau.
    EXPECT_LT(residual(p, *r.solution).lpNorm<Eigen::Infinity>(), 1e-6) << "seed " << seed;
  }
}

// The humanoid's QP at its optimum: surface contacts (6-D wrenches) and the
// passive ankles' rows in the equality, rebuilt from RNEA, the frame
// Jacobians and explicit inverses and solved by its KKT system. Where no
// wrench-cone row is active there (judged with the WBDC's own cone rows,
// only to decide whether to compare), the WBDC's wrenches and rho must be
// that optimum.
TEST(WbdcPassiveJoints, ReturnsTheOptimumOfTheKktSystemWithThePassiveRows) {
  int compared = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    Problem p(seed);
    // Calmer than the other tests' states (a tenth of their velocities,
    // errors and accelerations), so the optimum often lies inside the cones.
    p.v *= 0.1;
    p.v_d *= 0.1;
    p.a_d *= 0.1;
    p.q_d = p.q + 0.1 * (p.q_d - p.q);
    for (const char* ankle : kAnkles) p.params.passive_joints.push_back(p.model.jointIndex(ankle));
    Wbdc wbdc(p.model, p.params, 2);
    const WbdcResult r = wbdc.step(p.input());
    ASSERT_TRUE(r.ok()) << "seed " << seed;
    const model::Model& m = p.model;
    const int nv = m.nv, nf = 6 * static_cast<int>(p.contacts.size());
    model::Data data(m);
    const VectorXd h = model::rnea(m, data, p.q, p.v, VectorXd::Zero(nv));
    const VectorXd g0 = model::rnea(m, data, p.q, VectorXd::Zero(nv), VectorXd::Zero(nv));
    MatrixXd A(nv, nv);
    for (int i = 0; i < nv; ++i) A.col(i) = model::rnea(m, data, p.q, VectorXd::Zero(nv), VectorXd::Unit(nv, i)) - g0;
    model::forwardKinematics(m, data, p.q, p.v);
    MatrixXd Jc(nf, nv);
    VectorXd Jcdot_v(nf);
    for (std::size_t c = 0; c < p.contacts.size(); ++c) {
      MatrixXd J(6, nv);
      model::frameJacobian(m, data, p.contacts[c].frame, J);
      Jc.middleRows(6 * static_cast<int>(c), 6) = J;
      Jcdot_v.segment<6>(6 * static_cast<int>(c)) = model::frameJdotV(m, data, p.contacts[c].frame);
    }
    VectorXd qdd_cmd = p.a_d;
    for (int j = 0; j < m.nj; ++j)
      qdd_cmd[6 + j] += p.params.kd[j] * (p.v_d[6 + j] - p.v[6 + j]) + p.params.kp[j] * (p.q_d[7 + j] - p.q[7 + j]);
    const MatrixXd Ainv = A.inverse();
    const MatrixXd Jc_bar = Ainv * Jc.transpose() * (Jc * Ainv * Jc.transpose()).inverse();
    const MatrixXd Nc = MatrixXd::Identity(nv, nv) - Jc_bar * Jc;
    const VectorXd qdd0 = -Jc_bar * Jcdot_v + Nc * (qdd_cmd + Jc_bar * Jcdot_v);

    std::vector<int> rows = {0, 1, 2, 3, 4, 5};
    for (int j : p.params.passive_joints) rows.push_back(6 + j);
    const int n = nf + nv, me = static_cast<int>(rows.size());
    VectorXd weights(n);
    for (int k = 0; k < nf; ++k)
      weights[k] = k % 6 < 2 ? p.params.tangential_force_weight
                 : k % 6 == 2 ? p.params.normal_force_weight : p.params.moment_weight;
    weights.tail(nv).setConstant(p.params.relaxation_weight);
    const MatrixXd ANc = A * Nc;
    const VectorXd rhs_dyn = A * qdd0 + h;
    MatrixXd CE(me, n);
    VectorXd ce(me);
    for (int i = 0; i < me; ++i) {
      CE.row(i) << -Jc.col(rows[static_cast<std::size_t>(i)]).transpose(), ANc.row(rows[static_cast<std::size_t>(i)]);
      ce[i] = -rhs_dyn[rows[static_cast<std::size_t>(i)]];
    }
    MatrixXd kkt = MatrixXd::Zero(n + me, n + me);
    kkt.topLeftCorner(n, n) = (2.0 * weights).asDiagonal();
    kkt.topRightCorner(n, me) = CE.transpose();
    kkt.bottomLeftCorner(me, n) = CE;
    VectorXd rhs = VectorXd::Zero(n + me);
    rhs.tail(me) = ce;
    const VectorXd x = kkt.fullPivLu().solve(rhs).head(n);
    ASSERT_LT((CE * x - ce).lpNorm<Eigen::Infinity>(), 1e-6) << "seed " << seed;

    const WbdcQpView qp = wbdc.last_qp();
    if (((qp.CI * x - qp.ci).array() > 1e-6).all()) {
      ++compared;
      EXPECT_LT((r.solution->forces() - x.head(nf)).lpNorm<Eigen::Infinity>(), 1e-5) << "seed " << seed;  // N, N m
      EXPECT_LT((r.solution->rho() - x.tail(nv)).lpNorm<Eigen::Infinity>(), 1e-7) << "seed " << seed;
    }
  }
  EXPECT_GE(compared, 6) << "too few states with the optimum inside the wrench cones";
}

TEST(WbdcPassiveJoints, WithoutTheOptionTheAnklesCarryTorque) {
  Problem p(1);
  Wbdc wbdc(p.model, p.params, 2);
  const WbdcResult r = wbdc.step(p.input());
  ASSERT_TRUE(r.ok());
  double largest = 0.0;
  for (const char* ankle : kAnkles) largest = std::max(largest, std::abs(r.solution->tau()[p.model.jointIndex(ankle)]));
  EXPECT_GT(largest, 1.0);  // N m: the equality is what makes them zero
  EXPECT_LT(residual(p, *r.solution).lpNorm<Eigen::Infinity>(), 1e-6);
}

TEST(WbdcPassiveJoints, AnIndexOutsideTheJointsIsRefused) {
  Problem p(1);
  p.params.passive_joints = {p.model.nj};
  EXPECT_THROW(Wbdc(p.model, p.params, 2), std::invalid_argument);
}

}  // namespace
}  // namespace pab::control
