#pragma once
// Whole-body dynamic controller (paper Sec. III-B): joint-position tasks for
// every degree of freedom, reaction forces and a task relaxation from the QP
// of Eq. 9, torques from Eq. 10.
//
//   min_{F, rho}  F' W F + rho' R rho
//   s.t.  S_f (A qdd + b + g - Jc' F) = 0        (six floating-base rows)
//         U F >= 0, F_normal <= bound            (per contact)
//         qdd_cmd = qdd_d + Kd (qdot_d - qdot) + Kp (q_d - q)
//         qdd = -Jc_bar Jcdot qdot + N_c (qdd_cmd + rho + Jc_bar Jcdot qdot)
//   [0; tau] = A qdd + b + g - Jc' F
//
// A includes the rotor inertia on the actuated diagonal (it is part of the
// model's mass matrix). Every buffer is sized in the constructor; step()
// does not allocate.
//
// Without torque limits, rho appears only in the cost and the equalities, so
// step() eliminates it exactly and solves a QP in F alone (the condensed
// path, see wbdc.cpp); the full QP in [F; rho] is the reference path, taken
// with torque limits, when S_f A N_c lacks full row rank, or when forced.

#include <limits>
#include <span>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "control/wbdc_params.hpp"
#include "model/data.hpp"
#include "model/model.hpp"
#include "qp/goldfarb_idnani.hpp"

namespace pab::control {

struct WbdcInput {
  Eigen::Ref<const Eigen::VectorXd> q;           // nq, current configuration
  Eigen::Ref<const Eigen::VectorXd> v;           // nv, current velocity
  Eigen::Ref<const Eigen::VectorXd> q_desired;   // nq (base part unused: Kp = 0 there)
  Eigen::Ref<const Eigen::VectorXd> v_desired;   // nv
  Eigen::Ref<const Eigen::VectorXd> a_desired;   // nv, feed-forward qddot_d
  std::span<const WbdcContact> contacts;         // at most the constructor's max_contacts
  // Per-call joint gains (nj), 1/s^2 and 1/s; null: WbdcParams::kp / kd.
  const Eigen::VectorXd* kp = nullptr;
  const Eigen::VectorXd* kd = nullptr;
};

enum class WbdcStatus {
  kOk,
  kBadInput,            // sizes, non-finite values, unknown frames, too many contacts, bad bounds
  kSingularContact,     // Jc A^-1 Jc' not invertible (redundant contact rows)
  kQpFailed,            // see WbdcResult::qp_status
};
const char* to_string(WbdcStatus status);

// The solution of the last successful step; valid until the next step().
class WbdcSolution {
 public:
  // Feed-forward torque of the actuated joints (nj), N m.
  Eigen::VectorBlock<const Eigen::VectorXd> tau() const { return tau_.head(nj_); }
  // Contact-consistent acceleration (nv).
  Eigen::VectorBlock<const Eigen::VectorXd> qdd() const { return qdd_.head(nv_); }
  // World-aligned reactions, contacts in input order: 3 per point contact,
  // 6 (force, moment about the frame origin) per surface contact; N, N m.
  Eigen::VectorBlock<const Eigen::VectorXd> forces() const { return forces_.head(nf_); }
  // Task relaxation rho (nv).
  Eigen::VectorBlock<const Eigen::VectorXd> rho() const { return rho_.head(nv_); }

 private:
  friend class Wbdc;
  int nv_ = 0, nj_ = 0, nf_ = 0;
  Eigen::VectorXd tau_, qdd_, forces_, rho_;
};

// Which QP the last step solved.
enum class WbdcQpPath {
  kNone,       // the last step returned before its QP (or no step yet)
  kCondensed,  // rho eliminated: a QP in F with the cone rows only
  kFull,       // the QP in x = [F; rho] of last_qp()
};

struct WbdcResult {
  WbdcStatus status = WbdcStatus::kBadInput;
  qp::Status qp_status = qp::Status::kSizeMismatch;
  int qp_iterations = 0;
  const WbdcSolution* solution = nullptr;  // non-null exactly when status == kOk
  bool ok() const { return solution != nullptr; }
};

// The QP of the last step (after step() returned kOk or kQpFailed), for
// recording benchmark problems and for tests. Variables x = [F; rho].
struct WbdcQpView {
  Eigen::Block<const Eigen::MatrixXd> G;
  Eigen::VectorBlock<const Eigen::VectorXd> g;
  Eigen::Block<const Eigen::MatrixXd> CE;
  Eigen::VectorBlock<const Eigen::VectorXd> ce;
  Eigen::Block<const Eigen::MatrixXd> CI;
  Eigen::VectorBlock<const Eigen::VectorXd> ci;
};

class Wbdc {
 public:
  // max_contacts: most contacts of any step (each sized for a surface contact).
  // Throws std::invalid_argument if the gains do not have nj entries.
  Wbdc(const model::Model& model, WbdcParams params, int max_contacts);

  [[nodiscard]] WbdcResult step(const WbdcInput& input);
  // The same from a kinematics pass the caller shares (in/out): it must hold
  // forwardKinematics(input.q, input.v) of this model; the WBDC writes its
  // mass-matrix and bias workspace there too (the kinematics stay valid).
  // The results are step(input)'s to the bit. kBadInput if `kinematics` was
  // not sized for this model.
  [[nodiscard]] WbdcResult step(const WbdcInput& input, model::Data& kinematics);

  const WbdcParams& params() const { return params_; }
  // The full QP in x = [F; rho] of the last step, whichever path solved it.
  WbdcQpView last_qp() const;
  int force_variables() const { return nf_; }
  WbdcQpPath last_path() const { return last_path_; }
  // Below this smallest Cholesky pivot of S_f A N_c (S_f A N_c)', relative to
  // its row's scale, the condensing is refused (wbdc.cpp says why).
  static constexpr double kCondenseRankTolerance = 1e-6;
  // That smallest relative pivot in the last step's condensing (the first
  // refused one if it was refused; NaN if the step did not condense): how far
  // a contact set is from the fallback (tests, diagnostics).
  double last_condense_pivot() const { return last_condense_pivot_; }
  // The reference path for tests and benchmarks, not a tuning option: always
  // solve the full QP (same optimum as the condensed one, to rounding).
  void force_full_qp(bool on) { force_full_qp_ = on; }

 private:
  WbdcStatus check(const WbdcInput& input) const;
  // Stacks Jc, Jcdot v and the cone rows of the active contacts.
  void build_contacts(const WbdcInput& input, const model::Data& kinematics);
  // Both steps: checks, then the kinematics pass unless `shared` has it.
  WbdcResult run(const WbdcInput& input, model::Data* shared);
  // Everything after the kinematics pass.
  WbdcResult solve(const WbdcInput& input, model::Data& kinematics);
  // The QP in F alone with rho eliminated; false when S_f A N_c lacks full
  // row rank (BBt_ then holds a partial factor; nothing else is written), so
  // the full QP must be solved instead.
  bool condense();
  // The condensed QP and rho from it; the full QP. Each fills the solution's
  // forces and rho and returns false if its QP failed (status in `result`).
  bool solveCondensed(WbdcResult& result);
  bool solveFull(WbdcResult& result);

  const model::Model& model_;
  model::Data data_;
  WbdcParams params_;
  int max_contacts_;
  int nv_, nj_;
  int nf_ = 0;  // contact rows = force variables
  int ni_ = 0;  // inequality rows

  Eigen::MatrixXd A_;
  Eigen::VectorXd h_;          // b + g
  Eigen::LLT<Eigen::MatrixXd> A_llt_;
  Eigen::MatrixXd Jc_;         // max rows x nv
  Eigen::VectorXd Jcdot_v_;
  Eigen::MatrixXd Ainv_JcT_;   // nv x max rows
  Eigen::MatrixXd Lambda_inv_; // Jc A^-1 Jc'
  Eigen::MatrixXd Jc_bar_;     // nv x max rows
  Eigen::MatrixXd Nc_;         // nv x nv
  int me_ = 6;                 // equality rows: the floating base, then the passive joints
  Eigen::MatrixXd ANc_;        // me x nv: S_f A N_c
  Eigen::MatrixXd tau_rho_;    // nj x nv: the actuated rows of A N_c (torque per rho)
  Eigen::VectorXd tau0_;       // nj: the actuated rows of A qdd0 + b + g
  std::vector<int> limited_;   // actuated joints with torque-limit rows (not passive)
  Eigen::VectorXd qdd_cmd_, qdd0_, tmp_nv_, tmp_c_;
  Eigen::MatrixXd G_, CE_, CI_, U_;
  Eigen::VectorXd g_, ce_, ci_, u_;
  qp::GoldfarbIdnaniSolver solver_;
  // Condensed path: B = S_f A N_c (ANc_), C = -S_f Jc', c = ce_; B B' = L L'.
  Eigen::MatrixXd BBt_;        // me x me, L in its lower triangle
  Eigen::MatrixXd Y_;          // me x max rows: L^-1 C
  Eigen::VectorXd y_;          // me: L^-1 c, then L^-T (y - Y F)
  Eigen::MatrixXd H_;          // max rows x max rows: Hessian in F
  Eigen::VectorXd h_F_;        // max rows: gradient in F
  qp::GoldfarbIdnaniSolver condensed_solver_;
  bool force_full_qp_ = false;
  WbdcQpPath last_path_ = WbdcQpPath::kNone;
  double last_condense_pivot_ = std::numeric_limits<double>::quiet_NaN();
  WbdcSolution solution_;
};

}  // namespace pab::control
