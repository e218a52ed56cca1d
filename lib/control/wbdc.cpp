#include "control/wbdc.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/cholesky.hpp"
#include "control/wbdc_contact_cone.hpp"
#include "model/crba.hpp"
#include "model/jacobians.hpp"
#include "model/kinematics.hpp"
#include "model/rnea.hpp"

namespace pab::control {

const char* to_string(WbdcStatus status) {
  switch (status) {
    case WbdcStatus::kOk: return "ok";
    case WbdcStatus::kBadInput: return "bad input";
    case WbdcStatus::kSingularContact: return "singular contact Jacobian";
    case WbdcStatus::kQpFailed: return "QP failed";
  }
  return "unknown";
}

namespace {
constexpr int kBaseDofs = 6;  // S_f selects these rows of the dynamics, and the passive joints'
const Eigen::Matrix3d kWorldAxes = Eigen::Matrix3d::Identity();
int equalityRows(const WbdcParams& params) { return kBaseDofs + static_cast<int>(params.passive_joints.size()); }
int torqueLimitRows(const WbdcParams& params, int nj) {
  return params.torque_limits ? 2 * (nj - static_cast<int>(params.passive_joints.size())) : 0;
}
// The condensed path needs B = S_f A N_c of full row rank. Row j of B is row
// j of S_f A projected by N_c; the Cholesky pivot of B B' at j is the squared
// distance of that row from the span of the rows before it. A pivot below
// kRankTol times max((B B')_jj, |row j of S_f A|^2) means row j of B is
// (nearly) dependent, or N_c has (nearly) annihilated it: rounding in B is
// ~1e-16 of that scale, so (B B')^-1 would amplify it by up to eps/kRankTol
// ~ 1e-10 relative (an estimate), beyond what "the same solution to rounding"
// allows, and the full QP (whose equalities stay well posed through
// -S_f Jc') is solved instead. Mercury's point-foot contact sets stay far
// above it and Valkyrie's two soles without passive ankles too
// (wbdc_condensed_test asserts a margin on last_condense_pivot()).
// Structural cases fall back: Mercury with a 6-D sole (N_c kills rank), and
// a passive ankle next to a sole contact (only the foot is beyond it, so its
// column of A lies in the span of Jc' and its row of B is zero).
constexpr double kRankTol = Wbdc::kCondenseRankTolerance;
}

Wbdc::Wbdc(const model::Model& model, WbdcParams params, int max_contacts)
    : model_(model),
      data_(model),
      params_(std::move(params)),
      max_contacts_(max_contacts),
      nv_(model.nv),
      nj_(model.nj),
      me_(equalityRows(params_)),
      solver_({6 * max_contacts + model.nv, equalityRows(params_),
               kSurfaceContactRows * max_contacts + torqueLimitRows(params_, model.nj)}),
      condensed_solver_({6 * max_contacts, 0, kSurfaceContactRows * max_contacts}) {
  if (params_.kp.size() != nj_ || params_.kd.size() != nj_) {
    throw std::invalid_argument("WbdcParams: kp and kd need " + std::to_string(nj_) +
                                " entries (one per actuated joint)");
  }
  const int max_rows = 6 * max_contacts;
  const int n = max_rows + nv_;
  const int mi = kSurfaceContactRows * max_contacts + torqueLimitRows(params_, nj_);
  if (params_.torque_limits) {
    if (params_.torque_min.size() != nj_ || params_.torque_max.size() != nj_ ||
        !(params_.torque_min.array() <= params_.torque_max.array()).all())
      throw std::invalid_argument("WbdcParams: torque limits need " + std::to_string(nj_) + " entries, min <= max");
    for (int j = 0; j < nj_; ++j)
      if (std::find(params_.passive_joints.begin(), params_.passive_joints.end(), j) == params_.passive_joints.end())
        limited_.push_back(j);
  }
  tau_rho_.setZero(nj_, nv_);
  tau0_.setZero(nj_);
  A_.setZero(nv_, nv_);
  h_.setZero(nv_);
  A_llt_ = Eigen::LLT<Eigen::MatrixXd>(nv_);
  Jc_.setZero(max_rows, nv_);
  Jcdot_v_.setZero(max_rows);
  Ainv_JcT_.setZero(nv_, max_rows);
  Lambda_inv_.setZero(max_rows, max_rows);
  Jc_bar_.setZero(nv_, max_rows);
  Nc_.setZero(nv_, nv_);
  for (int j : params_.passive_joints)
    if (j < 0 || j >= nj_) throw std::invalid_argument("WbdcParams: passive joint index out of range");
  ANc_.setZero(me_, nv_);
  qdd_cmd_.setZero(nv_);
  qdd0_.setZero(nv_);
  tmp_nv_.setZero(nv_);
  tmp_c_.setZero(max_rows);
  G_.setZero(n, n);
  g_.setZero(n);
  CE_.setZero(me_, n);
  ce_.setZero(me_);
  CI_.setZero(mi, n);
  ci_.setZero(mi);
  BBt_.setZero(me_, me_);
  Y_.setZero(me_, max_rows);
  y_.setZero(me_);
  H_.setZero(max_rows, max_rows);
  h_F_.setZero(max_rows);
  U_.setZero(kSurfaceContactRows, 6);
  u_.setZero(kSurfaceContactRows);
  solution_.nv_ = nv_;
  solution_.nj_ = nj_;
  solution_.tau_.setZero(nj_);
  solution_.qdd_.setZero(nv_);
  solution_.forces_.setZero(max_rows);
  solution_.rho_.setZero(nv_);
}

WbdcStatus Wbdc::check(const WbdcInput& input) const {
  const Eigen::Index nq = model_.nq, nv = nv_;
  if (input.q.size() != nq || input.v.size() != nv || input.q_desired.size() != nq ||
      input.v_desired.size() != nv || input.a_desired.size() != nv) {
    return WbdcStatus::kBadInput;
  }
  if (!input.q.allFinite() || !input.v.allFinite() || !input.q_desired.allFinite() ||
      !input.v_desired.allFinite() || !input.a_desired.allFinite()) {
    return WbdcStatus::kBadInput;
  }
  const Eigen::VectorXd& kp = input.kp ? *input.kp : params_.kp;
  const Eigen::VectorXd& kd = input.kd ? *input.kd : params_.kd;
  if (kp.size() != nj_ || kd.size() != nj_ || !kp.allFinite() || !kd.allFinite()) {
    return WbdcStatus::kBadInput;
  }
  if (input.contacts.size() > static_cast<std::size_t>(max_contacts_)) return WbdcStatus::kBadInput;
  for (const WbdcContact& c : input.contacts) {
    if (c.frame < 0 || c.frame >= static_cast<int>(model_.frames.size())) return WbdcStatus::kBadInput;
    if (!(c.max_normal_force >= 0.0) || !std::isfinite(c.max_normal_force)) return WbdcStatus::kBadInput;
  }
  return WbdcStatus::kOk;
}

void Wbdc::build_contacts(const WbdcInput& input, const model::Data& kinematics) {
  nf_ = 0;
  ni_ = 0;
  for (const WbdcContact& c : input.contacts) {
    const int rows = contact_variables(c.type);
    auto J = Jc_.middleRows(nf_, rows);
    if (c.type == ContactType::kPoint) {
      model::pointJacobian(model_, kinematics, c.frame, c.point, J);
      Jcdot_v_.segment<3>(nf_) = model::pointJdotV(model_, kinematics, c.frame, c.point);
    } else {
      model::frameJacobian(model_, kinematics, c.frame, J);
      Jcdot_v_.segment<6>(nf_) = model::frameJdotV(model_, kinematics, c.frame);
    }
    const int cone_rows = contact_rows(c.type);
    // Point feet touch flat ground: the cone's normal is the world z axis, not
    // the (leg-fixed) foot frame's. A sole's frame is the contact frame.
    const Eigen::Matrix3d& R = c.type == ContactType::kPoint ? kWorldAxes : model::frameRotation(kinematics, c.frame);
    const double mu = c.in_transition ? params_.transition_friction_coefficient : params_.friction_coefficient;
    contact_cone(c.type, R, params_, mu, c.max_normal_force,
                 U_.topLeftCorner(cone_rows, rows), u_.head(cone_rows));
    CI_.block(ni_, nf_, cone_rows, rows) = U_.topLeftCorner(cone_rows, rows);
    ci_.segment(ni_, cone_rows) = u_.head(cone_rows);
    // Cost W: tangential and normal components in world axes (the contact
    // normals of this project's feet are the world z axis), moments.
    for (int k = 0; k < 3; ++k) {
      G_(nf_ + k, nf_ + k) =
          2.0 * (k == 2 ? params_.normal_force_weight : params_.tangential_force_weight);
    }
    for (int k = 3; k < rows; ++k) G_(nf_ + k, nf_ + k) = 2.0 * params_.moment_weight;
    nf_ += rows;
    ni_ += cone_rows;
  }
}

WbdcResult Wbdc::step(const WbdcInput& input) { return run(input, nullptr); }

WbdcResult Wbdc::step(const WbdcInput& input, model::Data& kinematics) { return run(input, &kinematics); }

WbdcResult Wbdc::run(const WbdcInput& input, model::Data* shared) {
  last_path_ = WbdcQpPath::kNone;
  last_condense_pivot_ = std::numeric_limits<double>::quiet_NaN();
  WbdcStatus status = check(input);
  if (shared && (shared->bodyPlacements.size() != model_.bodies.size() ||
                 shared->framePlacements.size() != model_.frames.size() || shared->massMatrix.rows() != nv_))
    status = WbdcStatus::kBadInput;
  if (status != WbdcStatus::kOk) return {status, qp::Status::kSizeMismatch, 0, nullptr};
  // One kinematics pass with velocities (the contact Jacobians and Jdot v
  // need them), shared by A (rotor inertia included) and b + g.
  if (!shared) model::forwardKinematics(model_, data_, input.q, input.v);
  return solve(input, shared ? *shared : data_);
}

WbdcResult Wbdc::solve(const WbdcInput& input, model::Data& data) {
  WbdcResult result;
  result.status = WbdcStatus::kOk;
  const int nv = nv_;
  A_ = model::crbaFromKinematics(model_, data);
  h_ = model::nonlinearEffectsFromKinematics(model_, data, input.v);

  // Zero the contact block of the QP before refilling it (sizes change with
  // the contact set); of CI only the previous step's ni x n corner can be
  // nonzero (every write is inside it).
  const int n_max = static_cast<int>(G_.rows());
  G_.topLeftCorner(n_max - nv, n_max - nv).setZero();
  CI_.topLeftCorner(ni_, nf_ + nv).setZero();
  build_contacts(input, data);
  const int nf = nf_, n = nf + nv;

  // Dynamically consistent inverse Jc_bar = A^-1 Jc' (Jc A^-1 Jc')^-1 and
  // N_c = I - Jc_bar Jc.
  A_llt_.compute(A_);
  if (A_llt_.info() != Eigen::Success) return {WbdcStatus::kBadInput, result.qp_status, 0, nullptr};
  auto Jc = Jc_.topRows(nf);
  auto Ainv_JcT = Ainv_JcT_.leftCols(nf);
  auto Jc_bar = Jc_bar_.leftCols(nf);
  Nc_.setIdentity();
  if (nf > 0) {
    Ainv_JcT = Jc.transpose();
    A_llt_.matrixL().solveInPlace(Ainv_JcT);
    A_llt_.matrixU().solveInPlace(Ainv_JcT);
    auto Lambda_inv = Lambda_inv_.topLeftCorner(nf, nf);
    Lambda_inv.noalias() = Jc.lazyProduct(Ainv_JcT);  // coefficient-wise: no GEMM packing at this size
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> Lambda_inv_llt(Lambda_inv);  // in place
    if (Lambda_inv_llt.info() != Eigen::Success) {
      return {WbdcStatus::kSingularContact, result.qp_status, 0, nullptr};
    }
    // Jc_bar' = Lambda Jc A^-1 = (Jc A^-1 Jc')^-1 (A^-1 Jc')'.
    auto Jc_bar_T = Jc_bar.transpose();
    Jc_bar_T = Ainv_JcT.transpose();
    Lambda_inv_llt.matrixL().solveInPlace(Jc_bar_T);
    Lambda_inv_llt.matrixU().solveInPlace(Jc_bar_T);
    Nc_.noalias() -= Jc_bar.lazyProduct(Jc);  // coefficient-wise: no GEMM packing for 12 x 6 x 12
  }

  // qdd_cmd: PD on the joints; floating-base rows use Kp = Kd = 0 (facts),
  // since the base is in the task only to make the QP well posed (Sec. III-B).
  const Eigen::VectorXd& kp = input.kp ? *input.kp : params_.kp;
  const Eigen::VectorXd& kd = input.kd ? *input.kd : params_.kd;
  qdd_cmd_ = input.a_desired;
  qdd_cmd_.tail(nj_).array() +=
      kd.array() * (input.v_desired.tail(nj_) - input.v.tail(nj_)).array() +
      kp.array() * (input.q_desired.tail(nj_) - input.q.tail(nj_)).array();

  // Eq. 9: qdd = -Jc_bar Jcdot v + N_c (qdd_cmd + rho + Jc_bar Jcdot v).
  // Written as qdd = qdd0 + N_c rho with
  //   qdd0 = -Jc_bar Jcdot v + N_c (qdd_cmd + Jc_bar Jcdot v).
  // Since Jc Jc_bar = I, N_c Jc_bar = 0: the last term vanishes and Eq. 9 is
  // the contact-consistent acceleration Jc qdd = -Jcdot v whatever rho is;
  // it is kept as the paper writes it (it costs one product) so the code and
  // the equation read the same. N_c is the dynamically consistent projector,
  // so the task's null-space motion does not disturb the contacts.
  auto Jcdot_v = Jcdot_v_.head(nf);
  tmp_nv_.noalias() = Jc_bar * Jcdot_v;
  qdd0_ = -tmp_nv_;
  tmp_nv_ += qdd_cmd_;
  qdd0_.noalias() += Nc_ * tmp_nv_;

  // QP in x = [F; rho], cost F' W F + rho' R rho = 1/2 x' G x.
  G_.block(nf, nf, nv, nv).setZero();
  G_.block(nf, nf, nv, nv).diagonal().setConstant(2.0 * params_.relaxation_weight);
  g_.head(n).setZero();
  // S_f (A (qdd0 + N_c rho) + b + g - Jc' F) = 0:
  //   [-S_f Jc' | S_f A N_c] x = -S_f (A qdd0 + b + g).
  // A passive joint's row of Eq. 10 equals zero the same way (its torque is 0).
  ANc_.topRows(kBaseDofs).noalias() = A_.topRows(kBaseDofs).lazyProduct(Nc_);  // 6 x 12 x 12
  CE_.topLeftCorner(kBaseDofs, nf) = -Jc.leftCols(kBaseDofs).transpose();
  ce_.head(kBaseDofs) = -h_.head(kBaseDofs);
  ce_.head(kBaseDofs).noalias() -= A_.topRows(kBaseDofs) * qdd0_;
  for (int i = kBaseDofs; i < me_; ++i) {
    const int row = kBaseDofs + params_.passive_joints[static_cast<std::size_t>(i - kBaseDofs)];
    ANc_.row(i).noalias() = A_.row(row) * Nc_;
    CE_.row(i).head(nf) = -Jc.col(row).transpose();
    ce_(i) = -h_(row) - A_.row(row).dot(qdd0_);
  }
  CE_.block(0, nf, me_, nv) = ANc_;

  // Torque limits (an ablation): tau = tau0 - Jc' F + (A N_c) rho on the
  // actuated rows; rows max - tau >= 0 and tau - min >= 0 (CI x >= ci).
  if (params_.torque_limits) {
    tau_rho_.noalias() = A_.bottomRows(nj_) * Nc_;
    tau0_ = h_.tail(nj_);
    tau0_.noalias() += A_.bottomRows(nj_) * qdd0_;
    for (const int j : limited_) {
      const int row = kBaseDofs + j;
      CI_.row(ni_).head(nf) = Jc.col(row).transpose();
      CI_.row(ni_).segment(nf, nv) = -tau_rho_.row(j);
      ci_(ni_) = tau0_(j) - params_.torque_max(j);
      CI_.row(ni_ + 1).head(nf) = -Jc.col(row).transpose();
      CI_.row(ni_ + 1).segment(nf, nv) = tau_rho_.row(j);
      ci_(ni_ + 1) = params_.torque_min(j) - tau0_(j);
      ni_ += 2;
    }
  }

  // The condensed QP where it applies; the full one, the reference, where it
  // does not or (never seen) where the condensed one fails.
  const bool condensed = !params_.torque_limits && !force_full_qp_ && condense() && solveCondensed(result);
  if (!condensed && !solveFull(result)) {
    result.status = WbdcStatus::kQpFailed;
    return result;
  }
  WbdcSolution& s = solution_;
  s.nf_ = nf;
  s.qdd_ = qdd0_;
  s.qdd_.noalias() += Nc_ * s.rho_;
  // Eq. 10: [0; tau] = A qdd + b + g - Jc' F.
  tmp_nv_ = h_;
  tmp_nv_.noalias() += A_ * s.qdd_;
  tmp_nv_.noalias() -= Jc.transpose() * s.forces_.head(nf);
  s.tau_ = tmp_nv_.tail(nj_);  // 0 on the passive joints, by the equality
  result.solution = &solution_;
  return result;
}

// Condensing (torque limits off): with B = S_f A N_c, C = -S_f Jc', c = ce
// the QP is min F'WF + r rho'rho s.t. C F + B rho = c, cone rows on F. For a
// given F, the rho part is a least-norm problem with the unique solution
//   rho(F) = B' (B B')^-1 (c - C F),  value r (c - C F)' (B B')^-1 (c - C F)
// (B of full row rank). Proof of the same optimum: every feasible (F, rho)
// costs at least F'WF + r |rho(F)|^2, with equality at rho(F), and the
// inequalities involve F only; so minimising that over the cone gives the
// full QP's F*, and rho(F*) its rho* (both unique: the cost is strictly convex).
// With B B' = L L', Y = L^-1 C, y = L^-1 c the QP in F is
//   min 1/2 F' (2W + 2r Y'Y) F - 2r (Y'y)' F   s.t. the cone rows.
bool Wbdc::solveCondensed(WbdcResult& result) {
  const int nf = nf_;
  WbdcSolution& s = solution_;
  last_path_ = WbdcQpPath::kCondensed;
  if (nf > 0) {
    const qp::Result qp = condensed_solver_.solve(H_.topLeftCorner(nf, nf), h_F_.head(nf), CE_.topLeftCorner(0, nf),
                                                  ce_.head(0), CI_.topLeftCorner(ni_, nf), ci_.head(ni_));
    result.qp_status = qp.status;
    result.qp_iterations = qp.iterations;
    if (!qp.optimal()) return false;
    s.forces_.head(nf) = qp.solution->x();
    y_.noalias() -= Y_.leftCols(nf) * s.forces_.head(nf);
  } else {
    result.qp_status = qp::Status::kOptimal;
    result.qp_iterations = 0;
  }
  // rho = B' L^-T (y - Y F): back substitution with L in BBt_'s lower triangle.
  for (int i = me_ - 1; i >= 0; --i) {
    double sum = y_[i];
    for (int k = i + 1; k < me_; ++k) sum -= BBt_(k, i) * y_[k];
    y_[i] = sum / BBt_(i, i);
  }
  s.rho_.noalias() = ANc_.transpose() * y_;
  return true;
}

bool Wbdc::solveFull(WbdcResult& result) {
  const int nf = nf_, n = nf_ + nv_;
  last_path_ = WbdcQpPath::kFull;
  const qp::Result qp = solver_.solve(G_.topLeftCorner(n, n), g_.head(n), CE_.leftCols(n), ce_,
                                      CI_.topLeftCorner(ni_, n), ci_.head(ni_));
  result.qp_status = qp.status;
  result.qp_iterations = qp.iterations;
  if (!qp.optimal()) return false;
  const auto x = qp.solution->x();
  solution_.forces_.head(nf) = x.head(nf);
  solution_.rho_ = x.segment(nf, nv_);
  return true;
}

bool Wbdc::condense() {
  const int me = me_, nf = nf_;
  const double r = params_.relaxation_weight;
  BBt_.noalias() = ANc_.lazyProduct(ANc_.transpose());
  last_condense_pivot_ = std::numeric_limits<double>::infinity();
  // B B' = L L' in place; each pivot against its row's scale (above).
  const auto pivot_ok = [&](Eigen::Index j, double pivot) {
    const auto k = static_cast<std::size_t>(j);
    const Eigen::Index row = j < kBaseDofs ? j : kBaseDofs + params_.passive_joints[k - kBaseDofs];
    const double relative = pivot / std::max(BBt_(j, j), A_.row(row).squaredNorm());
    last_condense_pivot_ = std::min(last_condense_pivot_, relative);
    if (relative > kRankTol) return true;
    last_condense_pivot_ = relative;  // the refused one (also NaN)
    return false;
  };
  if (!choleskyLower(BBt_, BBt_, me, pivot_ok)) return false;
  // Y = L^-1 C and y = L^-1 c by forward substitution.
  for (int col = 0; col < nf; ++col) {
    for (int i = 0; i < me; ++i) {
      double sum = CE_(i, col);
      for (int k = 0; k < i; ++k) sum -= BBt_(i, k) * Y_(k, col);
      Y_(i, col) = sum / BBt_(i, i);
    }
  }
  for (int i = 0; i < me; ++i) {
    double sum = ce_[i];
    for (int k = 0; k < i; ++k) sum -= BBt_(i, k) * y_[k];
    y_[i] = sum / BBt_(i, i);
  }
  // H = 2W + 2r Y'Y (2W: the force block of G), exactly symmetric; h = -2r Y'y.
  for (int j = 0; j < nf; ++j) {
    const auto Yj = Y_.col(j).head(me);
    H_(j, j) = G_(j, j) + 2.0 * r * Yj.squaredNorm();
    for (int i = j + 1; i < nf; ++i) H_(i, j) = H_(j, i) = G_(i, j) + 2.0 * r * Y_.col(i).head(me).dot(Yj);
    h_F_[j] = -2.0 * r * Yj.dot(y_);
  }
  return true;
}

WbdcQpView Wbdc::last_qp() const {
  const int n = nf_ + nv_;
  return {G_.topLeftCorner(n, n), g_.head(n), CE_.topLeftCorner(me_, n), ce_.head(me_),
          CI_.topLeftCorner(ni_, n), ci_.head(ni_)};
}

}  // namespace pab::control
