// WBDC (paper Eq. 9-10) on Mercury: the equations of motion and contact
// constraints checked with a second algorithm (RNEA instead of CRBA, the CoM
// Jacobian for Newton's law), cone and bound feasibility, the effect of the
// normal-force bounds, rotor inertia, bad input, and no allocation per step.

#include "control/wbdc.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "model/center_of_mass.hpp"
#include "model/configuration.hpp"
#include "model/jacobians.hpp"
#include "model/kinematics.hpp"
#include "model/rnea.hpp"
#include "model/urdf_loader.hpp"
#include "support/allocation_counter.hpp"
#include "support/random_joint_task.hpp"

namespace pab::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

const std::vector<std::string> kJointOrder = {"r_abduction", "r_hip", "r_knee",
                                              "l_abduction", "l_hip", "l_knee"};

model::Model load_mercury(bool with_rotor_inertia) {
  model::ModelOptions options;
  options.jointOrder = kJointOrder;
  if (with_rotor_inertia) {
    // Test values of the order of a reflected Meka rotor (ratio 102.92),
    // distinct per joint so a wrong index would show.
    for (std::size_t j = 0; j < kJointOrder.size(); ++j) {
      options.rotorInertia[kJointOrder[j]] = 0.05 + 0.02 * static_cast<double>(j);
    }
  }
  return model::loadUrdf(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf", options);
}

WbdcParams mercury_params() {
  WbdcParams params;
  params.kp = VectorXd::Constant(6, 300.0);  // facts: stance-config Kp 300
  params.kd = VectorXd::Constant(6, 10.0);   // facts: Kd 5-15
  return params;
}

// Knees bent, feet roughly under the hips, base 0.85 m up.
VectorXd standing_configuration(const model::Model& model) {
  VectorXd q = model::neutralConfiguration(model);
  q[2] = 0.85;
  const double joints[6] = {-0.03, -0.35, 0.7, 0.03, -0.35, 0.7};
  for (int j = 0; j < 6; ++j) q[7 + j] = joints[j];
  return q;
}

// Point feet carry no moment about the line through them, so Mercury stands
// still only with its CoM above that line (the paper's point: it must keep
// stepping). This configuration puts it there: both hips solved by the secant
// method so that the CoM and the feet have the same x.
VectorXd balanced_configuration(const model::Model& model) {
  model::Data data(model);
  const int right = model.frameIndex("r_foot");
  auto offset = [&](double hip) {
    VectorXd q = standing_configuration(model);
    q[7 + 1] = q[7 + 4] = hip;
    model::forwardKinematics(model, data, q);
    const double foot_x = model::framePosition(data, right).x();
    return model::centerOfMass(model, data, q).x() - foot_x;
  };
  double h0 = -0.35, h1 = -0.30, f0 = offset(h0), f1 = offset(h1);
  for (int k = 0; k < 50 && std::abs(f1) > 1e-14; ++k) {
    const double h2 = h1 - f1 * (h1 - h0) / (f1 - f0);
    h0 = h1, f0 = f1, h1 = h2, f1 = offset(h1);
  }
  VectorXd q = standing_configuration(model);
  q[7 + 1] = q[7 + 4] = h1;
  return q;
}

struct Scenario {
  VectorXd q, v, q_d, v_d, a_d;
  std::vector<WbdcContact> contacts;
};

WbdcInput input_of(const Scenario& s) {
  return WbdcInput{s.q, s.v, s.q_d, s.v_d, s.a_d, s.contacts};
}

// A moving state: random velocity, tracking errors and feed-forward.
Scenario moving(const model::Model& model, std::vector<WbdcContact> contacts, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scenario s;
  s.q = standing_configuration(model);
  s.q[3] = std::cos(0.05), s.q[4] = std::sin(0.05);  // a little roll
  s.v = VectorXd::NullaryExpr(model.nv, [&] { return 0.5 * u(rng); });
  test::JointTask task = test::randomJointTask(model, s.q, rng);
  s.q_d = std::move(task.q_d), s.v_d = std::move(task.v_d), s.a_d = std::move(task.a_d);
  s.contacts = std::move(contacts);
  return s;
}

Scenario at_rest(const model::Model& model, std::vector<WbdcContact> contacts, bool balanced = false) {
  Scenario s;
  s.q = balanced ? balanced_configuration(model) : standing_configuration(model);
  s.v = VectorXd::Zero(model.nv);
  s.q_d = s.q;
  s.v_d = VectorXd::Zero(model.nv);
  s.a_d = VectorXd::Zero(model.nv);
  s.contacts = std::move(contacts);
  return s;
}

class WbdcTest : public ::testing::Test {
 protected:
  WbdcTest()
      : model_(load_mercury(true)),
        right_(model_.frameIndex("r_foot")),
        left_(model_.frameIndex("l_foot")) {}

  std::vector<WbdcContact> double_stance(double right_bound = 500.0, double left_bound = 500.0) const {
    return {{right_, ContactType::kPoint, right_bound}, {left_, ContactType::kPoint, left_bound}};
  }
  std::vector<WbdcContact> right_stance() const { return {{right_, ContactType::kPoint, 500.0}}; }

  // Checks Eq. 9-10 on a solution with quantities the controller did not use:
  // RNEA for A qdd + b + g, the model's point Jacobians and Jdot v.
  void expect_consistent(const Scenario& s, const WbdcSolution& sol, const WbdcParams& params) {
    model::Data data(model_);
    const VectorXd qdd = sol.qdd();
    const VectorXd F = sol.forces();
    model::forwardKinematics(model_, data, s.q, s.v);
    const int nf = static_cast<int>(F.size());
    MatrixXd Jc(nf, model_.nv);
    VectorXd Jcdot_v(nf);
    for (std::size_t c = 0; c < s.contacts.size(); ++c) {
      const int r = 3 * static_cast<int>(c);
      MatrixXd J(3, model_.nv);
      model::pointJacobian(model_, data, s.contacts[c].frame, s.contacts[c].point, J);
      Jc.middleRows(r, 3) = J;
      Jcdot_v.segment<3>(r) = model::pointJdotV(model_, data, s.contacts[c].frame, s.contacts[c].point);
    }
    // A qdd + b + g = S' tau + Jc' F.
    VectorXd generalized = model::rnea(model_, data, s.q, s.v, qdd);
    generalized -= Jc.transpose() * F;
    EXPECT_LT(generalized.head(6).lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_LT((generalized.tail(6) - sol.tau()).lpNorm<Eigen::Infinity>(), 1e-9);
    // Jc qdd + Jcdot v = 0.
    EXPECT_LT((Jc * qdd + Jcdot_v).lpNorm<Eigen::Infinity>(), 1e-9);
    // Friction pyramid and normal-force bounds.
    for (std::size_t c = 0; c < s.contacts.size(); ++c) {
      const double mu =
          s.contacts[c].in_transition ? params.transition_friction_coefficient : params.friction_coefficient;
      const Eigen::Vector3d f = F.segment<3>(3 * static_cast<int>(c));
      EXPECT_GE(f.z(), -1e-9);
      EXPECT_LE(std::abs(f.x()), mu * f.z() + 1e-9);
      EXPECT_LE(std::abs(f.y()), mu * f.z() + 1e-9);
      EXPECT_LE(f.z(), s.contacts[c].max_normal_force + 1e-9);
    }
  }

  model::Model model_;
  int right_, left_;
};

TEST_F(WbdcTest, DoubleStanceMeetsDynamicsContactsAndCone) {
  Wbdc wbdc(model_, mercury_params(), 2);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Scenario s = moving(model_, double_stance(), seed);
    const WbdcResult r = wbdc.step(input_of(s));
    ASSERT_TRUE(r.ok()) << to_string(r.status) << " / " << qp::to_string(r.qp_status);
    expect_consistent(s, *r.solution, wbdc.params());
  }
}

TEST_F(WbdcTest, SingleStanceAndTransitionMeetDynamicsContactsAndCone) {
  Wbdc wbdc(model_, mercury_params(), 2);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Scenario single = moving(model_, right_stance(), seed);
    const WbdcResult r = wbdc.step(input_of(single));
    ASSERT_TRUE(r.ok()) << to_string(r.status);
    EXPECT_EQ(r.solution->forces().size(), 3);
    expect_consistent(single, *r.solution, wbdc.params());
    // Mid-transition (facts: the lifting foot's bound ramps 90 -> 10 N).
    const Scenario transition = moving(model_, double_stance(90.0, 10.0), seed);
    const WbdcResult t = wbdc.step(input_of(transition));
    ASSERT_TRUE(t.ok()) << to_string(t.status);
    expect_consistent(transition, *t.solution, wbdc.params());
  }
}

// A point contact away from its frame's origin (a robot file's contact_point):
// the solution meets Eq. 9-10 with the Jacobian of that point, which the
// origin's does not stand in for.
TEST_F(WbdcTest, PointContactsAwayFromTheFrameOriginUseThatPoint) {
  Wbdc wbdc(model_, mercury_params(), 2);
  std::vector<WbdcContact> contacts = double_stance();
  contacts[0].point = Eigen::Vector3d(0.03, -0.01, -0.018);  // [m] a point 3.6 cm from the ankle
  contacts[1].point = Eigen::Vector3d(-0.02, 0.01, -0.018);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Scenario s = moving(model_, contacts, seed);
    const WbdcResult r = wbdc.step(input_of(s));
    ASSERT_TRUE(r.ok()) << to_string(r.status);
    expect_consistent(s, *r.solution, wbdc.params());
  }
}

// A contact in a transition takes the transition's friction coefficient
// (facts: 0.3, and 0.5 in the transition contact). With a stance cone of 0.02
// the moving scenarios' tangential demand presses against it; flagged as in
// transition, the same contacts use up to 0.5 of their normal force.
TEST_F(WbdcTest, ContactsInTransitionTakeTheTransitionFrictionCoefficient) {
  WbdcParams params = mercury_params();
  params.friction_coefficient = 0.02;
  params.transition_friction_coefficient = 0.5;
  Wbdc wbdc(model_, params, 2);
  double stance_ratio = 0.0, transition_ratio = 0.0;  // largest |f_t| / f_z seen
  const auto largest_ratio = [](const WbdcSolution& sol) {
    double ratio = 0.0;
    for (int c = 0; c < sol.forces().size() / 3; ++c) {
      const Eigen::Vector3d f = sol.forces().segment<3>(3 * c);
      if (f.z() > 1.0) ratio = std::max(ratio, f.head<2>().lpNorm<Eigen::Infinity>() / f.z());
    }
    return ratio;
  };
  for (unsigned seed = 1; seed <= 5; ++seed) {
    Scenario s = moving(model_, double_stance(), seed);
    const WbdcResult stance = wbdc.step(input_of(s));
    ASSERT_TRUE(stance.ok()) << to_string(stance.status);
    expect_consistent(s, *stance.solution, wbdc.params());
    stance_ratio = std::max(stance_ratio, largest_ratio(*stance.solution));
    for (WbdcContact& c : s.contacts) c.in_transition = true;
    const WbdcResult transition = wbdc.step(input_of(s));
    ASSERT_TRUE(transition.ok()) << to_string(transition.status);
    expect_consistent(s, *transition.solution, wbdc.params());
    transition_ratio = std::max(transition_ratio, largest_ratio(*transition.solution));
  }
  EXPECT_LE(stance_ratio, 0.02 + 1e-9);
  EXPECT_GT(transition_ratio, 0.05);  // the wider cone is used, not only allowed
  EXPECT_LE(transition_ratio, 0.5 + 1e-9);
}

// With zero velocity and zero commanded acceleration the contact forces carry
// the weight. Newton's law for the whole robot, sum F + m g = m Jcom qdd,
// holds exactly in every stance and configuration (it is the linear part of
// the floating-base rows). A static solution (rho = 0) exists only with the
// CoM above the line through the feet (balanced_configuration); there the QP
// still trades the relaxation (weight R) against the force cost (weight W),
// by O(W/R): the normal forces sum to m g within 1e-6 N with R = 1e8 and
// within 0.1 % with the facts' R = 100. Elsewhere, and in single stance on a
// point foot, the robot must fall and only Newton's law holds.
// Eq. 9's QP is solved to its optimum, not just to a feasible point: the
// same QP rebuilt here from a second algorithm (A and b + g from RNEA, the
// dynamically consistent inverse by explicit inverses, the PD law written
// out) and solved as an equality-constrained least-norm problem by its KKT
// system. Where that optimum lies strictly inside every friction pyramid and
// force bound it is the optimum of the full QP, and the WBDC must return it.
TEST_F(WbdcTest, ReturnsTheOptimumOfEq9AsTheKktSystemGivesIt) {
  const WbdcParams params = mercury_params();
  Wbdc wbdc(model_, params, 2);
  model::Data data(model_);
  const int nv = model_.nv;
  int compared = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const Scenario s = moving(model_, seed % 3 == 0 ? right_stance() : double_stance(), seed);
    const WbdcResult r = wbdc.step(input_of(s));
    ASSERT_TRUE(r.ok()) << to_string(r.status);
    const int nf = 3 * static_cast<int>(s.contacts.size());

    const VectorXd h = model::rnea(model_, data, s.q, s.v, VectorXd::Zero(nv));
    const VectorXd g0 = model::rnea(model_, data, s.q, VectorXd::Zero(nv), VectorXd::Zero(nv));
    MatrixXd A(nv, nv);
    for (int i = 0; i < nv; ++i)
      A.col(i) = model::rnea(model_, data, s.q, VectorXd::Zero(nv), VectorXd::Unit(nv, i)) - g0;
    model::forwardKinematics(model_, data, s.q, s.v);
    MatrixXd Jc(nf, nv);
    VectorXd Jcdot_v(nf);
    for (std::size_t c = 0; c < s.contacts.size(); ++c) {
      MatrixXd J(3, nv);
      model::pointJacobian(model_, data, s.contacts[c].frame, Eigen::Vector3d::Zero(), J);
      Jc.middleRows(3 * static_cast<int>(c), 3) = J;
      Jcdot_v.segment<3>(3 * static_cast<int>(c)) =
          model::pointJdotV(model_, data, s.contacts[c].frame, Eigen::Vector3d::Zero());
    }
    VectorXd qdd_cmd = s.a_d;
    for (int j = 0; j < model_.nj; ++j)
      qdd_cmd[6 + j] += params.kd[j] * (s.v_d[6 + j] - s.v[6 + j]) + params.kp[j] * (s.q_d[7 + j] - s.q[7 + j]);
    const MatrixXd Ainv = A.inverse();
    const MatrixXd Jc_bar = Ainv * Jc.transpose() * (Jc * Ainv * Jc.transpose()).inverse();
    const MatrixXd Nc = MatrixXd::Identity(nv, nv) - Jc_bar * Jc;
    const VectorXd qdd0 = -Jc_bar * Jcdot_v + Nc * (qdd_cmd + Jc_bar * Jcdot_v);

    // x = [F; rho]: minimise F' W F + rho' R rho subject to the floating
    // base's rows of A (qdd0 + Nc rho) + b + g - Jc' F = 0.
    const int n = nf + nv;
    VectorXd weights(n);
    for (int k = 0; k < nf; ++k) weights[k] = k % 3 == 2 ? params.normal_force_weight : params.tangential_force_weight;
    weights.tail(nv).setConstant(params.relaxation_weight);
    MatrixXd CE(6, n);
    CE << -Jc.leftCols(6).transpose(), (A * Nc).topRows(6);
    const VectorXd ce = -(A * qdd0 + h).head(6);
    MatrixXd kkt = MatrixXd::Zero(n + 6, n + 6);
    kkt.topLeftCorner(n, n) = (2.0 * weights).asDiagonal();
    kkt.topRightCorner(n, 6) = CE.transpose();
    kkt.bottomLeftCorner(6, n) = CE;
    VectorXd rhs = VectorXd::Zero(n + 6);
    rhs.tail(6) = ce;
    const VectorXd x = kkt.fullPivLu().solve(rhs).head(n);
    ASSERT_LT((CE * x - ce).lpNorm<Eigen::Infinity>(), 1e-8) << "seed " << seed;

    // Strictly inside every pyramid face and bound: no inequality is active.
    bool interior = true;
    const double mu = params.friction_coefficient;
    for (std::size_t c = 0; c < s.contacts.size(); ++c) {
      const Eigen::Vector3d f = x.segment<3>(3 * static_cast<int>(c));
      interior = interior && f.z() > 1e-6 && std::abs(f.x()) < mu * f.z() - 1e-6 &&
                 std::abs(f.y()) < mu * f.z() - 1e-6 && f.z() < s.contacts[c].max_normal_force - 1e-6;
    }
    if (!interior) continue;
    ++compared;
    const WbdcSolution& sol = *r.solution;
    EXPECT_LT((sol.forces() - x.head(nf)).lpNorm<Eigen::Infinity>(), 1e-6) << "seed " << seed;  // N
    EXPECT_LT((sol.rho() - x.tail(nv)).lpNorm<Eigen::Infinity>(), 1e-8) << "seed " << seed;
    EXPECT_LT((sol.qdd() - (qdd0 + Nc * x.tail(nv))).lpNorm<Eigen::Infinity>(), 1e-8) << "seed " << seed;
  }
  EXPECT_GE(compared, 6) << "too few scenarios with the optimum inside the cone to compare";
}

TEST_F(WbdcTest, ForcesAtRestCarryTheWeight) {
  model::Data data(model_);
  const double mg = model_.mass * 9.81;
  WbdcParams stiff = mercury_params();
  stiff.relaxation_weight = 1e8;
  struct Case {
    Scenario s;
    WbdcParams params;
    double weight_tolerance;  // N
  };
  const Case cases[] = {{at_rest(model_, double_stance(), true), mercury_params(), 1e-3 * mg},
                        {at_rest(model_, double_stance(), true), stiff, 1e-6},
                        {at_rest(model_, double_stance()), mercury_params(), 0.5 * mg},
                        {at_rest(model_, right_stance()), mercury_params(), 0.5 * mg},
                        {at_rest(model_, right_stance(), true), stiff, 0.5 * mg}};
  for (const Case& c : cases) {
    Wbdc wbdc(model_, c.params, 2);
    const Scenario& s = c.s;
    const WbdcResult r = wbdc.step(input_of(s));
    ASSERT_TRUE(r.ok());
    const VectorXd F = r.solution->forces();
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    for (Eigen::Index k = 0; k < F.size() / 3; ++k) total += F.segment<3>(3 * k);
    const MatrixXd& Jcom = model::comJacobian(model_, data, s.q);
    const Eigen::Vector3d com_acceleration = Jcom * r.solution->qdd();
    EXPECT_LT((total + model_.mass * model_.gravity - model_.mass * com_acceleration).norm(), 1e-9);
    EXPECT_NEAR(total.z(), mg, c.weight_tolerance);
    std::printf("%zu contact(s), R %g: sum Fz - m g = %.3g N, CoM acceleration %.3g m/s^2\n",
                s.contacts.size(), c.params.relaxation_weight, total.z() - mg, com_acceleration.norm());
  }
}

// A bound of zero on one foot in a two-contact list gives that foot no force
// at all, as a single stance does; a 10 N bound mid-transition binds, since
// the even split of the weight would put about half of it on that foot.
TEST_F(WbdcTest, BoundsMoveTheLoadToTheStanceFoot) {
  Wbdc wbdc(model_, mercury_params(), 2);
  const Scenario zero = at_rest(model_, double_stance(500.0, 0.0));
  const WbdcResult r = wbdc.step(input_of(zero));
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r.solution->forces().tail(3).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_GT(r.solution->forces()[2], 0.9 * model_.mass * 9.81);

  const Scenario free_split = at_rest(model_, double_stance());
  const WbdcResult even = wbdc.step(input_of(free_split));
  ASSERT_TRUE(even.ok());
  const double left_unbounded = even.solution->forces()[5];
  EXPECT_GT(left_unbounded, 50.0);
  const Scenario transition = at_rest(model_, double_stance(500.0, 10.0));
  const WbdcResult t = wbdc.step(input_of(transition));
  ASSERT_TRUE(t.ok());
  EXPECT_NEAR(t.solution->forces()[5], 10.0, 1e-9);
}

// Eq. 10 with A = A_rigid + A_rotor: the torque is the rigid-body inverse
// dynamics of the returned qdd and F plus exactly A_rotor qdd on each joint.
TEST_F(WbdcTest, RotorInertiaAddsExactlyRotorTimesAcceleration) {
  const model::Model rigid = load_mercury(false);
  Wbdc wbdc(model_, mercury_params(), 2);
  model::Data rigid_data(rigid);
  for (const auto& contacts : {double_stance(), right_stance()}) {
    const Scenario s = moving(model_, contacts, 11);
    const WbdcResult r = wbdc.step(input_of(s));
    ASSERT_TRUE(r.ok());
    const VectorXd qdd = r.solution->qdd();
    const VectorXd F = r.solution->forces();
    VectorXd rigid_tau = model::rnea(rigid, rigid_data, s.q, s.v, qdd);
    for (std::size_t c = 0; c < s.contacts.size(); ++c) {
      MatrixXd J(3, rigid.nv);
      model::pointJacobian(rigid, rigid_data, s.contacts[c].frame, Eigen::Vector3d::Zero(), J);
      rigid_tau -= J.transpose() * F.segment<3>(3 * static_cast<int>(c));
    }
    for (int j = 0; j < 6; ++j) {
      const double rotor = model_.joints[static_cast<std::size_t>(j)].rotorInertia;
      EXPECT_GT(rotor, 0.0);
      EXPECT_NEAR(r.solution->tau()[j] - rigid_tau[6 + j], rotor * qdd[6 + j], 1e-9) << "joint " << j;
    }
  }
}

TEST_F(WbdcTest, RejectsBadInputWithoutSolution) {
  Wbdc wbdc(model_, mercury_params(), 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto expect_bad = [&](const Scenario& s) {
    const WbdcResult r = wbdc.step(input_of(s));
    EXPECT_EQ(r.status, WbdcStatus::kBadInput);
    EXPECT_EQ(r.solution, nullptr);
  };
  Scenario s = at_rest(model_, double_stance());
  ASSERT_TRUE(wbdc.step(input_of(s)).ok());
  Scenario bad = s;
  bad.q[8] = nan;
  expect_bad(bad);
  bad = s;
  bad.contacts[0].frame = -1;
  expect_bad(bad);
  bad = s;
  bad.contacts[1].max_normal_force = -1.0;
  expect_bad(bad);
  bad = s;
  bad.contacts.push_back(bad.contacts[0]);
  expect_bad(bad);  // more than max_contacts
  bad = s;
  bad.v = VectorXd::Zero(5);
  expect_bad(bad);
  EXPECT_THROW(Wbdc(model_, WbdcParams{}, 2), std::invalid_argument);
}

// The torque-limit ablation (WbdcParams::torque_limits): limits that no
// solution reaches change nothing; tight ones hold the torques inside them
// with Eq. 9-10 still met (the task relaxed instead), and their step does not
// allocate.
TEST_F(WbdcTest, TorqueLimitsHoldTheTorquesAndLeaveLooseProblemsAlone) {
  Wbdc free(model_, mercury_params(), 2);
  WbdcParams loose = mercury_params();
  loose.torque_limits = true;
  loose.torque_min = VectorXd::Constant(6, -1e6);
  loose.torque_max = VectorXd::Constant(6, 1e6);
  Wbdc wide(model_, loose, 2);
  WbdcParams tight = mercury_params();
  tight.torque_limits = true;
  tight.torque_min = VectorXd::Constant(6, -8.0);  // N m: below what these states ask
  tight.torque_max = VectorXd::Constant(6, 8.0);
  Wbdc limited(model_, tight, 2);
  int bound = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Scenario s = moving(model_, seed % 2 ? double_stance() : right_stance(), seed);
    const WbdcResult a = free.step(input_of(s));
    const WbdcResult b = wide.step(input_of(s));
    ASSERT_TRUE(a.ok() && b.ok()) << seed;
    EXPECT_LT((a.solution->tau() - b.solution->tau()).lpNorm<Eigen::Infinity>(), 1e-9) << seed;
    const double demand = a.solution->tau().lpNorm<Eigen::Infinity>();
    const WbdcResult c = limited.step(input_of(s));
    ASSERT_TRUE(c.ok()) << seed << ": " << qp::to_string(c.qp_status);
    EXPECT_LE(c.solution->tau().lpNorm<Eigen::Infinity>(), 8.0 + 1e-8) << seed;
    expect_consistent(s, *c.solution, tight);
    if (demand > 8.0) {
      ++bound;
      EXPECT_GT(c.solution->rho().norm(), a.solution->rho().norm()) << seed << ": the task gave way";
    }
  }
  EXPECT_GE(bound, 3) << "the tight limits must bind in most of these states";
  const Scenario s = moving(model_, double_stance(), 2);
  const WbdcInput input = input_of(s);
  (void)limited.step(input);
  test::AllocationCounter counter;
  (void)limited.step(input);
  EXPECT_EQ(counter.count(), 0);
}

TEST_F(WbdcTest, SharedKinematicsGiveTheSameBitsAndAreWhatIsRead) {
  // The walking controller hands the WBDC the kinematics pass the stance IK
  // read: the solution is that of the WBDC's own pass to the bit.
  Wbdc own(model_, mercury_params(), 2), shared(model_, mercury_params(), 2);
  model::Data data(model_);
  for (const Scenario& s : {moving(model_, double_stance(), 6), moving(model_, right_stance(), 7)}) {
    model::forwardKinematics(model_, data, s.q, s.v);
    const WbdcInput input = input_of(s);
    const WbdcResult a = own.step(input);
    const WbdcResult b = shared.step(input, data);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(b.solution->tau(), a.solution->tau());
    EXPECT_EQ(b.solution->forces(), a.solution->forces());
    EXPECT_EQ(b.solution->qdd(), a.solution->qdd());
  }
  // The given pass is what is read: kinematics of another configuration move the torques.
  const Scenario s = moving(model_, right_stance(), 7);
  model::forwardKinematics(model_, data, standing_configuration(model_), s.v);
  const WbdcInput input = input_of(s);
  const VectorXd tau = own.step(input).solution->tau();
  const WbdcResult moved = shared.step(input, data);
  ASSERT_TRUE(moved.ok());
  EXPECT_GT((moved.solution->tau() - tau).norm(), 1e-3);
  // A Data of another model is refused before anything is read.
  model::Data foreign(model::loadUrdf(PAB_SOURCE_DIR "/robots/valkyrie/valkyrie.urdf"));
  EXPECT_EQ(shared.step(input, foreign).status, WbdcStatus::kBadInput);
  EXPECT_EQ(shared.last_path(), WbdcQpPath::kNone);
}

TEST_F(WbdcTest, StepDoesNotAllocate) {
  Wbdc wbdc(model_, mercury_params(), 2);
  const std::vector<Scenario> scenarios = {moving(model_, double_stance(), 3),
                                           moving(model_, right_stance(), 4),
                                           moving(model_, double_stance(90.0, 10.0), 5),
                                           at_rest(model_, double_stance())};
  std::vector<WbdcInput> inputs;
  for (const Scenario& s : scenarios) inputs.push_back(input_of(s));
  int ok = 0;
  long allocations = 0;
  {
    test::AllocationCounter counter;
    for (int repeat = 0; repeat < 3; ++repeat) {
      for (const WbdcInput& input : inputs) ok += wbdc.step(input).ok();
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(ok, 12);
}

}  // namespace
}  // namespace pab::control
