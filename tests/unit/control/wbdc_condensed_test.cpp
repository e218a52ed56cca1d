// The WBDC's condensed QP (rho eliminated, a QP in F alone; wbdc.cpp) against
// the full QP in [F; rho], the reference path (Wbdc::force_full_qp): the same
// forces, rho, qdd and tau to 1e-9 relative on the wbdc_test scenarios, on
// random states with random normal-force bounds (many with cone rows
// active), and on Valkyrie with surface contacts; the contact sets that must
// condense stay a margin above the rank tolerance (last_condense_pivot()).
// When S_f A N_c lacks full row rank (Mercury with 6-D sole contacts,
// Valkyrie's passive ankles next to a sole) the full QP is taken; with torque
// limits it always is. A full-QP step runs the reference code itself, so
// there the checks that can fail are the path, the refused pivot and an
// independent physical check (RNEA, contact Jacobians, bounds) that every
// solution gets. Neither path allocates.

#include <cmath>
#include <cstdio>
#include <limits>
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
#include "support/allocation_counter.hpp"
#include "support/random_joint_task.hpp"

namespace pab::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Relative agreement of the two paths: |a - b|_inf <= kTol (1 + |b|_inf).
constexpr double kTol = 1e-9;

model::Model load_mercury() {
  model::ModelOptions options;
  options.jointOrder = {"r_abduction", "r_hip", "r_knee", "l_abduction", "l_hip", "l_knee"};
  const char* names[] = {"r_abduction", "r_hip", "r_knee", "l_abduction", "l_hip", "l_knee"};
  for (int j = 0; j < 6; ++j) options.rotorInertia[names[j]] = 0.05 + 0.02 * j;
  return model::loadUrdf(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf", options);
}

WbdcParams mercury_params() {
  WbdcParams params;
  params.kp = VectorXd::Constant(6, 300.0);
  params.kd = VectorXd::Constant(6, 10.0);
  return params;
}

struct State {
  VectorXd q, v, q_d, v_d, a_d;
  std::vector<WbdcContact> contacts;
  WbdcInput input() const { return WbdcInput{q, v, q_d, v_d, a_d, contacts}; }
};

// wbdc_test's moving state: knees bent, a little roll, a random heading, random velocity,
// tracking errors and feed-forward; `spread` scales the joint angles' draw.
State mercury_state(const model::Model& model, std::vector<WbdcContact> contacts, unsigned seed,
                    double spread = 0.0, double speed = 0.5) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  s.q = model::neutralConfiguration(model);
  s.q[2] = 0.85;
  const double joints[6] = {-0.03, -0.35, 0.7, 0.03, -0.35, 0.7};
  for (int j = 0; j < 6; ++j) s.q[7 + j] = joints[j] + spread * u(rng);
  const Eigen::Quaterniond orientation =
      Eigen::AngleAxisd(0.05 + spread * u(rng), Eigen::Vector3d::UnitX()) *
      Eigen::AngleAxisd(spread * u(rng), Eigen::Vector3d::UnitY()) *
      Eigen::AngleAxisd(3.0 * u(rng), Eigen::Vector3d::UnitZ());
  s.q.segment<4>(3) << orientation.w(), orientation.x(), orientation.y(), orientation.z();  // w first (model/configuration.hpp)
  s.v = VectorXd::NullaryExpr(model.nv, [&] { return speed * u(rng); });
  test::JointTask task = test::randomJointTask(model, s.q, rng);
  s.q_d = std::move(task.q_d), s.v_d = std::move(task.v_d), s.a_d = std::move(task.a_d);
  s.contacts = std::move(contacts);
  return s;
}

double relative_gap(const VectorXd& a, const VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / (1.0 + b.lpNorm<Eigen::Infinity>());
}

// Cone rows active at the full QP's solution (|CI x - ci| within 1e-9 of the
// row's scale).
int active_rows(const Wbdc& full, const WbdcSolution& s) {
  const WbdcQpView qp = full.last_qp();
  VectorXd x(qp.G.rows());
  x << s.forces(), s.rho();
  const VectorXd slack = qp.CI * x - qp.ci;
  int active = 0;
  for (Eigen::Index i = 0; i < slack.size(); ++i)
    active += std::abs(slack[i]) <= 1e-9 * (1.0 + std::abs(qp.ci[i]) + qp.CI.row(i).norm() * x.norm());
  return active;
}

// Independent of both QP paths: the solution against the model's RNEA (not
// the CRBA and bias terms the WBDC builds its QP from) and contact
// Jacobians. The unactuated rows of RNEA(q, v, qdd) - Jc' F vanish (the six
// base rows and the passive joints'), the actuated ones are tau, Jc qdd +
// Jcdot v = 0, and a point contact's normal force lies in [0, bound].
// Feasibility only: optimality is what the comparison with the full QP adds.
void expect_physical(const model::Model& model, const Wbdc& wbdc, const State& s, const WbdcSolution& x,
                     const std::string& what) {
  model::Data data(model);
  const VectorXd inverse_dynamics = model::rnea(model, data, s.q, s.v, x.qdd());
  model::forwardKinematics(model, data, s.q, s.v);
  const Eigen::Index nf = x.forces().size();
  MatrixXd Jc(nf, model.nv);
  VectorXd Jcdot_v(nf);
  Eigen::Index row = 0;
  for (const WbdcContact& c : s.contacts) {
    const Eigen::Index rows = c.type == ContactType::kPoint ? 3 : 6;
    if (c.type == ContactType::kPoint) {
      model::pointJacobian(model, data, c.frame, Eigen::Vector3d::Zero(), Jc.middleRows(row, 3));
      Jcdot_v.segment<3>(row) = model::pointJdotV(model, data, c.frame, Eigen::Vector3d::Zero());
      const double normal = x.forces()[row + 2];
      EXPECT_GE(normal, -1e-9 * (1.0 + c.max_normal_force)) << what << ": normal force";
      EXPECT_LE(normal, c.max_normal_force + 1e-9 * (1.0 + c.max_normal_force)) << what << ": normal force";
    } else {
      model::frameJacobian(model, data, c.frame, Jc.middleRows(row, 6));
      Jcdot_v.segment<6>(row) = model::frameJdotV(model, data, c.frame);
    }
    row += rows;
  }
  ASSERT_EQ(row, nf) << what;
  VectorXd generalized = inverse_dynamics - Jc.transpose() * x.forces();
  const double scale = 1.0 + inverse_dynamics.lpNorm<Eigen::Infinity>() +
                       (Jc.transpose() * x.forces()).lpNorm<Eigen::Infinity>();
  VectorXd expected(model.nv);
  expected << VectorXd::Zero(6), x.tau();
  for (const int j : wbdc.params().passive_joints) {
    EXPECT_LE(std::abs(x.tau()[j]), 1e-9 * scale) << what << ": passive joint " << j;
    expected[6 + j] = 0.0;
  }
  EXPECT_LE((generalized - expected).lpNorm<Eigen::Infinity>(), 1e-9 * scale) << what << ": equations of motion";
  const VectorXd contact_acceleration = Jc * x.qdd() + Jcdot_v;
  EXPECT_LE(contact_acceleration.lpNorm<Eigen::Infinity>(),
            1e-9 * (1.0 + (Jc * x.qdd()).lpNorm<Eigen::Infinity>() + Jcdot_v.lpNorm<Eigen::Infinity>()))
      << what << ": contact acceleration";
}

// What a step of the condensed controller is expected to take.
enum class Expect { kCondensed, kFull, kEither };

struct Outcome {
  bool ok = false;
  WbdcQpPath path = WbdcQpPath::kNone;
  int active = 0;  // cone rows active at the reference's solution
  double pivot = std::numeric_limits<double>::quiet_NaN();  // condensed.last_condense_pivot()
};

// Steps both controllers on the state and checks the path `condensed` took.
// A condensed solution must match the reference's (the full QP, forced in
// `full`); a full-QP one is the reference code itself, so comparing the two
// could not fail: it gets the path check, the check that its condensing was
// refused below the tolerance, and the physical check (which every solution
// gets).
Outcome expect_same(const model::Model& model, Wbdc& condensed, Wbdc& full, const State& s, Expect expect,
                    const std::string& what, double* worst_gap = nullptr, double tol = kTol) {
  Outcome out;
  const WbdcResult a = condensed.step(s.input());
  const WbdcResult b = full.step(s.input());
  EXPECT_TRUE(a.ok()) << what << ": " << to_string(a.status) << " / " << qp::to_string(a.qp_status);
  EXPECT_TRUE(b.ok()) << what << ": " << to_string(b.status) << " / " << qp::to_string(b.qp_status);
  if (!a.ok() || !b.ok()) return out;
  out.ok = true;
  out.path = condensed.last_path();
  out.pivot = condensed.last_condense_pivot();
  if (expect != Expect::kEither) {
    EXPECT_EQ(out.path, expect == Expect::kCondensed ? WbdcQpPath::kCondensed : WbdcQpPath::kFull) << what;
  }
  EXPECT_EQ(full.last_path(), WbdcQpPath::kFull) << what;
  const WbdcSolution& x = *a.solution;
  const WbdcSolution& y = *b.solution;
  expect_physical(model, condensed, s, x, what);
  if (out.path == WbdcQpPath::kCondensed) {
    EXPECT_GT(out.pivot, Wbdc::kCondenseRankTolerance) << what;
    const double gaps[4] = {relative_gap(x.forces(), y.forces()), relative_gap(x.rho(), y.rho()),
                            relative_gap(x.qdd(), y.qdd()), relative_gap(x.tau(), y.tau())};
    const char* names[4] = {"forces", "rho", "qdd", "tau"};
    for (int k = 0; k < 4; ++k) {
      EXPECT_LE(gaps[k], tol) << what << ": " << names[k];
      if (worst_gap) *worst_gap = std::max(*worst_gap, gaps[k]);
    }
  } else {
    EXPECT_EQ(out.path, WbdcQpPath::kFull) << what;
    // Refused (a pivot at or below the tolerance), or never condensed (NaN).
    EXPECT_FALSE(out.pivot > Wbdc::kCondenseRankTolerance) << what << ": pivot " << out.pivot;
    // A determinism check only: both controllers ran the same full-QP code
    // on the same input, so this holds whether or not the solution is right.
    EXPECT_EQ(x.forces(), y.forces()) << what;
    EXPECT_EQ(x.tau(), y.tau()) << what;
  }
  out.active = active_rows(full, y);
  return out;
}

// How far above Wbdc::kCondenseRankTolerance the contact sets that must
// condense stay (their smallest relative pivot of B B').
constexpr double kPivotMargin = 1e3;

class WbdcCondensedTest : public ::testing::Test {
 protected:
  WbdcCondensedTest() : model_(load_mercury()), right_(model_.frameIndex("r_foot")), left_(model_.frameIndex("l_foot")) {}
  std::vector<WbdcContact> both(double right_bound = 500.0, double left_bound = 500.0) const {
    return {{right_, ContactType::kPoint, right_bound}, {left_, ContactType::kPoint, left_bound}};
  }
  std::vector<WbdcContact> right(double bound = 500.0) const { return {{right_, ContactType::kPoint, bound}}; }
  std::vector<WbdcContact> left(double bound = 500.0) const { return {{left_, ContactType::kPoint, bound}}; }

  model::Model model_;
  int right_, left_;
};

// wbdc_test's scenarios: double and single stance, mid-transition, at rest
// with a zero and a 10 N bound (both active), and the stiff R = 1e8.
TEST_F(WbdcCondensedTest, MatchesTheFullQpOnTheWbdcTestScenarios) {
  WbdcParams stiff = mercury_params();
  stiff.relaxation_weight = 1e8;
  for (const WbdcParams& params : {mercury_params(), stiff}) {
    Wbdc condensed(model_, params, 2), full(model_, params, 2);
    full.force_full_qp(true);
    // With R = 1e8 the full QP's weights span 2e-3 (normal forces) to 2e8: a
    // condition number of 1e11, whose rounding alone reaches ~1e-8 relative
    // in its solution (measured: 4e-8 upright), so the paths agree to 1e-6
    // there; a wrong elimination differs at order one.
    const double tol = params.relaxation_weight > 1e6 ? 1e-6 : kTol;
    double worst = 0.0, pivot = std::numeric_limits<double>::infinity();
    int active = 0;
    auto run = [&](const State& s, const std::string& what) {
      const Outcome out = expect_same(model_, condensed, full, s, Expect::kCondensed, what, &worst, tol);
      active += out.active;
      pivot = std::min(pivot, out.pivot);
    };
    for (unsigned seed = 1; seed <= 12; ++seed) {
      const std::string tag = "R " + std::to_string(params.relaxation_weight) + " seed " + std::to_string(seed);
      run(mercury_state(model_, both(), seed), tag + " both");
      run(mercury_state(model_, right(), seed), tag + " right");
      run(mercury_state(model_, left(), seed), tag + " left");
      run(mercury_state(model_, both(90.0, 10.0), seed), tag + " 90/10");
    }
    for (const auto& contacts : {both(500.0, 0.0), both(500.0, 10.0), both(), right()}) {
      State rest = mercury_state(model_, contacts, 1, 0.0, 0.0);
      rest.v.setZero(), rest.v_d.setZero(), rest.a_d.setZero(), rest.q_d = rest.q;
      run(rest, "at rest");
    }
    EXPECT_GE(active, 10) << "the 10 N and zero bounds must bind";
    EXPECT_GT(pivot, kPivotMargin * Wbdc::kCondenseRankTolerance)
        << "smallest relative pivot of B B' over single, double and transition stance: " << pivot;
    std::printf("R %g: worst relative gap %.3g, %d active cone rows\n", params.relaxation_weight, worst, active);
  }
}

// Random states (joint angles, base orientation, velocities) and random
// normal-force bounds from 0 to 400 N: the pyramid faces and bounds bind in
// many of them.
TEST_F(WbdcCondensedTest, MatchesTheFullQpOnRandomStatesWithActiveCones) {
  Wbdc condensed(model_, mercury_params(), 2), full(model_, mercury_params(), 2);
  full.force_full_qp(true);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> bound(0.0, 400.0);
  std::uniform_int_distribution<int> stance(0, 2);
  int with_active = 0, compared = 0;
  double worst = 0.0, pivot = std::numeric_limits<double>::infinity();
  for (unsigned seed = 100; seed < 300; ++seed) {
    const int which = stance(rng);
    const double b0 = bound(rng), b1 = bound(rng);
    const auto contacts = which == 0 ? both(b0, b1) : which == 1 ? right(b0) : left(b1);
    const State s = mercury_state(model_, contacts, seed, 0.3, 1.0);
    const Outcome out = expect_same(model_, condensed, full, s, Expect::kCondensed, "seed " + std::to_string(seed), &worst);
    with_active += out.active > 0;
    pivot = std::min(pivot, out.pivot);
    ++compared;
  }
  EXPECT_GE(with_active, compared / 4) << "too few instances with active cone rows";
  EXPECT_GT(pivot, kPivotMargin * Wbdc::kCondenseRankTolerance) << "smallest relative pivot of B B': " << pivot;
  std::printf("%d random instances, %d with active cone rows, worst relative gap %.3g\n", compared, with_active, worst);
}

model::Model load_valkyrie() { return model::loadUrdf(PAB_SOURCE_DIR "/robots/valkyrie/valkyrie.urdf", {}); }

// Valkyrie's gains, with its four ankle joints passive or not.
WbdcParams valkyrie_params(const model::Model& model, bool passive_ankles) {
  WbdcParams params;
  params.kp = VectorXd::Constant(model.nj, 700.0);
  params.kd = VectorXd::Constant(model.nj, 40.0);
  params.relaxation_weight = 1000.0;
  if (passive_ankles)
    for (const char* ankle : {"leftAnklePitch", "leftAnkleRoll", "rightAnklePitch", "rightAnkleRoll"})
      params.passive_joints.push_back(model.jointIndex(ankle));
  return params;
}

// Knees bent in a crouch, `spread` random joint angles and base tilt on top;
// random velocity, tracking errors and feed-forward, scaled by `scale`.
State valkyrie_state(const model::Model& model, unsigned seed, double scale, double spread,
                     std::vector<WbdcContact> contacts) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  s.q = model::neutralConfiguration(model);
  s.q[2] = 1.0;
  for (const char* side : {"left", "right"}) {
    s.q[model.configurationIndex(std::string(side) + "HipPitch")] = -0.4;
    s.q[model.configurationIndex(std::string(side) + "KneePitch")] = 0.8;
    s.q[model.configurationIndex(std::string(side) + "AnklePitch")] = -0.4;
  }
  if (spread > 0.0) {
    for (int j = 0; j < model.nj; ++j) s.q[7 + j] += spread * u(rng);
    const Eigen::Quaterniond tilt = Eigen::AngleAxisd(spread * u(rng), Eigen::Vector3d::UnitX()) *
                                    Eigen::AngleAxisd(spread * u(rng), Eigen::Vector3d::UnitY());
    s.q.segment<4>(3) << tilt.w(), tilt.x(), tilt.y(), tilt.z();
  }
  s.v = VectorXd::NullaryExpr(model.nv, [&] { return 0.3 * scale * u(rng); });
  s.q_d = s.q;
  for (int j = 0; j < model.nj; ++j) s.q_d[7 + j] += 0.05 * scale * u(rng);
  s.v_d = VectorXd::NullaryExpr(model.nv, [&] { return 0.3 * scale * u(rng); });
  s.a_d = VectorXd::NullaryExpr(model.nv, [&] { return 1.0 * scale * u(rng); });
  s.contacts = std::move(contacts);
  return s;
}

// Valkyrie: 6-D sole contacts, with and without four passive ankles. With
// them B = S_f A N_c has zero rows (only the contacted foot is beyond an
// ankle, so its column of A lies in the span of Jc' and N_c annihilates it):
// the full QP is taken. Without them the condensed path is.
TEST(WbdcCondensedValkyrie, MatchesTheFullQpWithPassiveAnklesAndSurfaceContacts) {
  const model::Model model = load_valkyrie();
  double worst = 0.0, pivot = std::numeric_limits<double>::infinity();
  int active = 0;
  for (const bool passive : {true, false}) {
    const WbdcParams p = valkyrie_params(model, passive);
    Wbdc condensed(model, p, 2), full(model, p, 2);
    full.force_full_qp(true);
    for (unsigned seed = 1; seed <= 8; ++seed) {
      const double scale = seed % 2 ? 1.0 : 0.1;  // the calm states leave the cones inactive
      const double left_bound = seed % 3 == 0 ? 50.0 : 3000.0;  // a binding bound on some
      const State s = valkyrie_state(model, seed, scale, 0.0,
                                     {{model.frameIndex("rightFoot"), ContactType::kSurface, 3000.0},
                                      {model.frameIndex("leftFoot"), ContactType::kSurface, left_bound}});
      const Outcome out = expect_same(model, condensed, full, s, passive ? Expect::kFull : Expect::kCondensed,
                                      "seed " + std::to_string(seed), &worst);
      active += out.active;
      if (!passive) pivot = std::min(pivot, out.pivot);
    }
  }
  EXPECT_GT(pivot, kPivotMargin * Wbdc::kCondenseRankTolerance)
      << "smallest relative pivot of B B' with two soles and no passive ankles: " << pivot;
  EXPECT_GT(active, 0);
  std::printf("Valkyrie: worst relative gap %.3g, %d active cone rows\n", worst, active);
}

// Valkyrie with passive ankles and point feet (at the soles' centres of
// pressure, off the ankle axes): the passive joints add rows to the
// equalities (me = 10 > 6), with nonzero columns of Jc' in them, and unlike a
// sole a point force leaves the ankle rows of B nonzero, so the condensed
// path can be taken (it is, on every one of these states: the pivots stay
// above 1e-2). Each step is compared with whichever path it took; every
// condensed one must match the full QP.
TEST(WbdcCondensedValkyrie, MatchesTheFullQpWithPassiveAnklesAndPointFeet) {
  const model::Model model = load_valkyrie();
  const WbdcParams p = valkyrie_params(model, true);
  Wbdc condensed(model, p, 2), full(model, p, 2);
  full.force_full_qp(true);
  const int right = model.frameIndex("rightCOP_Frame"), left = model.frameIndex("leftCOP_Frame");
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> bound(0.0, 3000.0);
  int compared = 0, taken = 0, active = 0;
  double worst = 0.0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    const double b0 = bound(rng), b1 = bound(rng);
    const std::vector<WbdcContact> contacts =
        seed % 3 == 0   ? std::vector<WbdcContact>{{right, ContactType::kPoint, b0}}
        : seed % 3 == 1 ? std::vector<WbdcContact>{{right, ContactType::kPoint, b0}, {left, ContactType::kPoint, b1}}
                        : std::vector<WbdcContact>{{left, ContactType::kPoint, b1}};
    const State s = valkyrie_state(model, seed, 1.0, 0.2, contacts);
    const Outcome out = expect_same(model, condensed, full, s, Expect::kEither, "seed " + std::to_string(seed), &worst);
    if (!out.ok) continue;
    ++compared;
    active += out.active;
    taken += out.path == WbdcQpPath::kCondensed;
  }
  EXPECT_GE(compared, 50);
  EXPECT_GE(taken, compared / 4) << "too few states take the condensed path with passive-joint rows";
  EXPECT_GT(active, 0);
  std::printf("Valkyrie, passive ankles, point feet: %d of %d condensed, worst relative gap %.3g, %d active cone rows\n",
              taken, compared, worst, active);
}

// Mercury with 6-D sole contacts: two soles make Jc square (N_c = 0, B = 0
// up to rounding); a sole and a point foot leave B of rank at most 3 < 6.
// The condensed path must detect it and solve the full QP.
TEST_F(WbdcCondensedTest, FallsBackToTheFullQpWhenBLacksFullRowRank) {
  Wbdc condensed(model_, mercury_params(), 2), full(model_, mercury_params(), 2);
  full.force_full_qp(true);
  const std::vector<std::vector<WbdcContact>> sets = {
      {{right_, ContactType::kSurface, 500.0}, {left_, ContactType::kSurface, 500.0}},
      {{right_, ContactType::kSurface, 500.0}, {left_, ContactType::kPoint, 500.0}},
      {{right_, ContactType::kPoint, 500.0}, {left_, ContactType::kSurface, 500.0}}};
  int solved = 0;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      // Joints spread by 0.2 rad: in the symmetric stance two soles on
      // 3-joint legs are nearly singular (Jc square), and the full path's own
      // contact acceleration is off by 0.06 m/s^2 there (a contact set no
      // robot file uses).
      const State s = mercury_state(model_, sets[k], seed, 0.2, 0.1);
      const WbdcResult r = full.step(s.input());
      if (!r.ok()) continue;  // a singular contact Jacobian is no QP to compare
      ++solved;
      expect_same(model_, condensed, full, s, Expect::kFull, "set " + std::to_string(k) + " seed " + std::to_string(seed));
    }
  }
  EXPECT_GE(solved, 6);
  // The fallback does not allocate either.
  const State s = mercury_state(model_, sets[1], 1, 0.0, 0.1);
  (void)condensed.step(s.input());
  test::AllocationCounter counter;
  (void)condensed.step(s.input());
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(condensed.last_path(), WbdcQpPath::kFull);
}

// The torque-limit ablation has rows on rho: always the full QP.
TEST_F(WbdcCondensedTest, TorqueLimitsTakeTheFullQp) {
  WbdcParams limited = mercury_params();
  limited.torque_limits = true;
  limited.torque_min = VectorXd::Constant(6, -8.0);
  limited.torque_max = VectorXd::Constant(6, 8.0);
  Wbdc condensed(model_, limited, 2), full(model_, limited, 2);
  full.force_full_qp(true);
  int binding = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const State s = mercury_state(model_, both(), seed);
    expect_same(model_, condensed, full, s, Expect::kFull, "seed " + std::to_string(seed));
    // What the full QP is there for: the limits hold (an independent check).
    const WbdcResult r = condensed.step(s.input());
    ASSERT_TRUE(r.ok());
    EXPECT_LE(r.solution->tau().lpNorm<Eigen::Infinity>(), 8.0 + 1e-9) << "seed " << seed;
    binding += r.solution->tau().lpNorm<Eigen::Infinity>() > 8.0 - 1e-6;
  }
  EXPECT_GT(binding, 0) << "no state reaches the limits";
}

// A step that returns before its QP reports no path, whatever the step
// before it took: the same foot twice makes Jc A^-1 Jc' singular, and three
// contacts exceed max_contacts.
TEST_F(WbdcCondensedTest, AStepWithoutAQpReportsNoPath) {
  Wbdc wbdc(model_, mercury_params(), 2);
  const State good = mercury_state(model_, both(), 3);
  State twice = good;
  twice.contacts = {{right_, ContactType::kPoint, 500.0}, {right_, ContactType::kPoint, 500.0}};
  State too_many = good;
  too_many.contacts = {{right_, ContactType::kPoint, 500.0}, {left_, ContactType::kPoint, 500.0},
                       {right_, ContactType::kPoint, 500.0}};
  for (const auto& [bad, status] : {std::pair{&twice, WbdcStatus::kSingularContact},
                                    std::pair{&too_many, WbdcStatus::kBadInput}}) {
    ASSERT_TRUE(wbdc.step(good.input()).ok());
    ASSERT_EQ(wbdc.last_path(), WbdcQpPath::kCondensed);
    ASSERT_FALSE(std::isnan(wbdc.last_condense_pivot()));
    const WbdcResult r = wbdc.step(bad->input());
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.status, status) << to_string(r.status);
    EXPECT_EQ(wbdc.last_path(), WbdcQpPath::kNone) << to_string(status);
    EXPECT_TRUE(std::isnan(wbdc.last_condense_pivot())) << to_string(status);
    // The same through the shared-kinematics overload.
    ASSERT_TRUE(wbdc.step(good.input()).ok());
    model::Data kinematics(model_);
    model::forwardKinematics(model_, kinematics, bad->q, bad->v);
    EXPECT_EQ(wbdc.step(bad->input(), kinematics).status, status);
    EXPECT_EQ(wbdc.last_path(), WbdcQpPath::kNone) << to_string(status);
  }
}

TEST_F(WbdcCondensedTest, CondensedStepDoesNotAllocate) {
  Wbdc wbdc(model_, mercury_params(), 2);
  const std::vector<State> states = {mercury_state(model_, both(), 3), mercury_state(model_, right(), 4),
                                     mercury_state(model_, both(90.0, 10.0), 5)};
  for (const State& s : states) (void)wbdc.step(s.input());
  long allocations = 0;
  int condensed = 0;
  {
    test::AllocationCounter counter;
    for (const State& s : states) {
      condensed += wbdc.step(s.input()).ok() && wbdc.last_path() == WbdcQpPath::kCondensed;
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(condensed, 3);
}

}  // namespace
}  // namespace pab::control
