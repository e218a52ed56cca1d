#pragma once
// Kinematics controller, paper Eq. 1-4 (Sec. III-A).
//   Eq. 1: dq_st = (J_b N_c)^+ dx_st,   N_c = I - J_c^+ J_c,
//   Eq. 2: dx_st = [h_d - h, S_ori w_e],
//   Eq. 3: q_st = q + [0_6; S_act dq_st],
//   Eq. 4: double support q_d = q_st; single support the swing leg's joints
//          come from the swing trajectory (setSwingLeg), the rest from q_st.
// J_b is built from a list of posture task rows (frame + axis), so Mercury's
// body height/roll/pitch and Valkyrie's extra torso roll/pitch rows are data,
// not code. J_c stacks the active feet's contact Jacobians (3 rows per point
// foot, 6 per surface foot). w_e is the rotation vector of R_d R^T (world
// frame), with R_d = Rz(current yaw) Ry(pitch_d) Rx(roll_d): yaw is left free
// (uncontrollable on a passive-ankled robot, paper Sec. III-A).
// Stance velocities come from the targets' rates when given (zero otherwise);
// qddot_d = 0 on stance joints.
// All buffers are sized at construction; solveStance and setSwingLeg do not
// allocate.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "control/biped.hpp"
#include "control/pseudo_inverse.hpp"
#include "model/data.hpp"
#include "model/model.hpp"

namespace pab::control {

enum class PostureAxis {
  Height,  // world z of the frame origin, m
  Roll,    // rotation about world x, rad
  Pitch,   // rotation about world y, rad
};

struct PostureTaskRow {
  std::string frame;
  PostureAxis axis = PostureAxis::Height;
};

struct KinematicsControllerParams {
  // Mercury: the body's height, roll and pitch [paper Sec. III-A].
  std::vector<PostureTaskRow> rows = {
      {"body", PostureAxis::Height}, {"body", PostureAxis::Roll}, {"body", PostureAxis::Pitch}};
  double threshold_double_support = 1e-5;  // singular value cut-off [facts]
  double threshold_single_support = 1e-7;  // [facts]; also with no contact
};

class KinematicsController {
 public:
  KinematicsController(const model::Model& model, const BipedDefinition& biped,
                       const KinematicsControllerParams& params = {});

  int taskRows() const { return static_cast<int>(rows_.size()); }
  const ResolvedBiped& biped() const { return biped_; }

  // Eq. 1-3 at configuration q (nq) with the given feet in contact. target has
  // one value per task row (m for Height, rad for Roll and Pitch). Writes
  // q_des (= q_st on every joint), and zero qdot_des, qddot_des.
  void solveStance(const Eigen::Ref<const Eigen::VectorXd>& q, const std::array<bool, 2>& in_contact,
                   const Eigen::Ref<const Eigen::VectorXd>& target);
  // As above, with the targets' rates (per row, m/s or rad/s; e.g. the lift-up
  // height profile): the stance joints also get qdot_des = S_act (J_b N_c)^+
  // xdot_d, the velocity that follows the moving target with the feet still.
  void solveStance(const Eigen::Ref<const Eigen::VectorXd>& q, const std::array<bool, 2>& in_contact,
                   const Eigen::Ref<const Eigen::VectorXd>& target,
                   const Eigen::Ref<const Eigen::VectorXd>& target_rate);

  // Both, from a kinematics pass the caller shares: `kinematics` must hold
  // forwardKinematics of exactly this q on this controller's model
  // (velocities, if run, are not read), e.g. the pass the WBDC reads too.
  // The results are those of the overloads above to the bit.
  void solveStance(const model::Data& kinematics, const Eigen::Ref<const Eigen::VectorXd>& q,
                   const std::array<bool, 2>& in_contact, const Eigen::Ref<const Eigen::VectorXd>& target);
  void solveStance(const model::Data& kinematics, const Eigen::Ref<const Eigen::VectorXd>& q,
                   const std::array<bool, 2>& in_contact, const Eigen::Ref<const Eigen::VectorXd>& target,
                   const Eigen::Ref<const Eigen::VectorXd>& target_rate);

  // Eq. 4: the swing leg's joints (in the leg's joint order) replace q_st's.
  void setSwingLeg(Side side, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot,
                   const Eigen::Ref<const Eigen::VectorXd>& qddot);

  // Results of the last solveStance.
  const Eigen::VectorXd& deltaQ() const { return delta_q_; }        // nv, Eq. 1
  const Eigen::VectorXd& taskError() const { return task_error_; }  // rows, Eq. 2
  const Eigen::MatrixXd& taskJacobian() const { return task_jacobian_; }  // J_b, rows x nv
  const Eigen::MatrixXd& contactNullSpace() const { return null_space_; }  // N_c, nv x nv
  // The stacked contact Jacobian of the last solve (0 rows without contact).
  Eigen::Ref<const Eigen::MatrixXd> contactJacobian() const;
  int taskRank() const { return task_rank_; }

  // Eq. 4 output, actuated joints (nj).
  const Eigen::VectorXd& qDesired() const { return q_des_; }
  const Eigen::VectorXd& qdotDesired() const { return qdot_des_; }
  const Eigen::VectorXd& qddotDesired() const { return qddot_des_; }

  // Task error of configuration q for the given targets, Eq. 2 (runs
  // forwardKinematics in this controller's Data). No allocation.
  void taskErrorAt(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& target,
                   Eigen::Ref<Eigen::VectorXd> error);

 private:
  struct Row {
    int frame = -1;
    PostureAxis axis = PostureAxis::Height;
    int roll_row = -1;   // row holding this frame's roll target, -1 if none (target 0)
    int pitch_row = -1;
  };
  // Which pseudo-inverse and Jacobian storage a contact set uses.
  enum ContactSet { kRightOnly = 0, kLeftOnly = 1, kBoth = 2 };

  // qdot_des of the stance joints from the targets' rates (after a solve).
  void followTargetRate(const Eigen::Ref<const Eigen::VectorXd>& target_rate);
  void fillTaskError(const model::Data& kinematics, const Eigen::Ref<const Eigen::VectorXd>& target,
                     Eigen::Ref<Eigen::VectorXd> error) const;

  const model::Model& model_;
  model::Data data_;  // the kinematics of solveStance(q, ...) and taskErrorAt
  ResolvedBiped biped_;
  KinematicsControllerParams params_;
  std::vector<Row> rows_;

  Eigen::MatrixXd frame_jacobian_;              // 6 x nv scratch
  std::array<Eigen::MatrixXd, 3> contact_jacobian_;  // per ContactSet
  std::array<std::unique_ptr<PseudoInverse>, 3> contact_pinv_;
  int active_set_ = -1;                          // -1: no contact
  Eigen::MatrixXd null_space_;                   // nv x nv
  Eigen::MatrixXd task_jacobian_;                // rows x nv
  Eigen::MatrixXd projected_task_;               // J_b N_c
  PseudoInverse task_pinv_;
  Eigen::VectorXd task_error_, delta_q_, stance_velocity_;
  Eigen::VectorXd q_des_, qdot_des_, qddot_des_;
  int task_rank_ = 0;
};

}  // namespace pab::control
