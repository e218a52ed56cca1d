#include "control/kinematics_controller.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "model/jacobians.hpp"
#include "model/kinematics.hpp"

namespace pab::control {

namespace {

// Rotation vector of R_d R^T with R_d = Rz(yaw of R) Ry(pitch_d) Rx(roll_d).
Eigen::Vector3d orientationError(const Eigen::Matrix3d& R, double roll_d, double pitch_d) {
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Matrix3d R_d = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch_d, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll_d, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  const Eigen::AngleAxisd error(R_d * R.transpose());
  return error.angle() * error.axis();
}

}  // namespace

KinematicsController::KinematicsController(const model::Model& model, const BipedDefinition& biped,
                                           const KinematicsControllerParams& params)
    : model_(model),
      data_(model),
      biped_(resolve(model, biped)),
      params_(params),
      frame_jacobian_(6, model.nv),
      null_space_(Eigen::MatrixXd::Identity(model.nv, model.nv)),
      task_jacobian_(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(params.rows.size()), model.nv)),
      projected_task_(static_cast<Eigen::Index>(params.rows.size()), model.nv),
      task_pinv_(static_cast<int>(params.rows.size()), model.nv),
      task_error_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(params.rows.size()))),
      delta_q_(Eigen::VectorXd::Zero(model.nv)),
      stance_velocity_(Eigen::VectorXd::Zero(model.nv)),
      q_des_(Eigen::VectorXd::Zero(model.nj)),
      qdot_des_(Eigen::VectorXd::Zero(model.nj)),
      qddot_des_(Eigen::VectorXd::Zero(model.nj)) {
  if (params.rows.empty()) throw std::invalid_argument("KinematicsController: no posture task rows");
  for (const PostureTaskRow& r : params.rows) rows_.push_back({model.frameIndex(r.frame), r.axis});
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    for (std::size_t k = 0; k < rows_.size(); ++k) {
      if (rows_[k].frame != rows_[i].frame) continue;
      if (rows_[k].axis == PostureAxis::Roll) rows_[i].roll_row = static_cast<int>(k);
      if (rows_[k].axis == PostureAxis::Pitch) rows_[i].pitch_row = static_cast<int>(k);
    }
  }
  const int right = biped_.leg(Side::Right).contactRows(), left = biped_.leg(Side::Left).contactRows();
  const int sizes[3] = {right, left, right + left};
  for (int s = 0; s < 3; ++s) {
    contact_jacobian_[static_cast<std::size_t>(s)].setZero(sizes[s], model.nv);
    contact_pinv_[static_cast<std::size_t>(s)] = std::make_unique<PseudoInverse>(sizes[s], model.nv);
  }
}

Eigen::Ref<const Eigen::MatrixXd> KinematicsController::contactJacobian() const {
  if (active_set_ < 0) return frame_jacobian_.topRows(0);
  return contact_jacobian_[static_cast<std::size_t>(active_set_)];
}

void KinematicsController::fillTaskError(const model::Data& kinematics, const Eigen::Ref<const Eigen::VectorXd>& target,
                                         Eigen::Ref<Eigen::VectorXd> error) const {
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const Row& r = rows_[i];
    if (r.axis == PostureAxis::Height) {
      error[static_cast<Eigen::Index>(i)] = target[static_cast<Eigen::Index>(i)] - model::framePosition(kinematics, r.frame).z();
      continue;
    }
    const double roll_d = r.roll_row >= 0 ? target[r.roll_row] : 0.0;
    const double pitch_d = r.pitch_row >= 0 ? target[r.pitch_row] : 0.0;
    const Eigen::Vector3d w = orientationError(model::frameRotation(kinematics, r.frame), roll_d, pitch_d);
    error[static_cast<Eigen::Index>(i)] = r.axis == PostureAxis::Roll ? w.x() : w.y();
  }
}

void KinematicsController::taskErrorAt(const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& target,
                                       Eigen::Ref<Eigen::VectorXd> error) {
  model::forwardKinematics(model_, data_, q);
  fillTaskError(data_, target, error);
}

void KinematicsController::solveStance(const Eigen::Ref<const Eigen::VectorXd>& q, const std::array<bool, 2>& in_contact,
                                       const Eigen::Ref<const Eigen::VectorXd>& target) {
  model::forwardKinematics(model_, data_, q);
  solveStance(data_, q, in_contact, target);
}

void KinematicsController::solveStance(const Eigen::Ref<const Eigen::VectorXd>& q, const std::array<bool, 2>& in_contact,
                                       const Eigen::Ref<const Eigen::VectorXd>& target,
                                       const Eigen::Ref<const Eigen::VectorXd>& target_rate) {
  solveStance(q, in_contact, target);
  followTargetRate(target_rate);
}

void KinematicsController::solveStance(const model::Data& kinematics, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const std::array<bool, 2>& in_contact,
                                       const Eigen::Ref<const Eigen::VectorXd>& target,
                                       const Eigen::Ref<const Eigen::VectorXd>& target_rate) {
  solveStance(kinematics, q, in_contact, target);
  followTargetRate(target_rate);
}

void KinematicsController::solveStance(const model::Data& kinematics, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const std::array<bool, 2>& in_contact,
                                       const Eigen::Ref<const Eigen::VectorXd>& target) {

  // N_c from the active feet.
  const bool right = in_contact[0], left = in_contact[1];
  active_set_ = right && left ? kBoth : right ? kRightOnly : left ? kLeftOnly : -1;
  const double threshold = active_set_ == kBoth ? params_.threshold_double_support : params_.threshold_single_support;
  if (active_set_ < 0) {
    null_space_.setIdentity();
  } else {
    Eigen::MatrixXd& Jc = contact_jacobian_[static_cast<std::size_t>(active_set_)];
    int row = 0;
    for (Side s : kSides) {
      if (!in_contact[static_cast<std::size_t>(index(s))]) continue;
      const ResolvedLeg& leg = biped_.leg(s);
      footContactJacobian(model_, kinematics, leg, Jc.middleRows(row, leg.contactRows()));
      row += leg.contactRows();
    }
    PseudoInverse& pinv = *contact_pinv_[static_cast<std::size_t>(active_set_)];
    pinv.compute(Jc, threshold);
    null_space_.setIdentity();
    null_space_.noalias() -= pinv.result().lazyProduct(Jc);  // small: no GEMM packing
  }

  // J_b, one row per posture task row (rows of one frame share its Jacobian).
  int jacobian_frame = -1;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const Row& r = rows_[i];
    if (r.frame != jacobian_frame) model::frameJacobian(model_, kinematics, r.frame, frame_jacobian_);
    jacobian_frame = r.frame;
    const int source = r.axis == PostureAxis::Height ? 2 : r.axis == PostureAxis::Roll ? 3 : 4;
    task_jacobian_.row(static_cast<Eigen::Index>(i)) = frame_jacobian_.row(source);
  }
  fillTaskError(kinematics, target, task_error_);

  // Eq. 1.
  projected_task_.noalias() = task_jacobian_.lazyProduct(null_space_);  // small: no GEMM packing
  task_rank_ = task_pinv_.compute(projected_task_, threshold);
  delta_q_.noalias() = task_pinv_.result() * task_error_;

  // Eq. 3 (and Eq. 4 in double support): every joint from q_st.
  q_des_ = q.segment(7, model_.nj) + delta_q_.tail(model_.nj);
  qdot_des_.setZero();
  qddot_des_.setZero();
}

void KinematicsController::followTargetRate(const Eigen::Ref<const Eigen::VectorXd>& target_rate) {
  stance_velocity_.noalias() = task_pinv_.result() * target_rate;
  qdot_des_ = stance_velocity_.tail(model_.nj);
}

void KinematicsController::setSwingLeg(Side side, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdot,
                                       const Eigen::Ref<const Eigen::VectorXd>& qddot) {
  const ResolvedLeg& leg = biped_.leg(side);
  for (std::size_t k = 0; k < leg.joints.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    q_des_[leg.joints[k]] = q[i];
    qdot_des_[leg.joints[k]] = qdot[i];
    qddot_des_[leg.joints[k]] = qddot[i];
  }
}

}  // namespace pab::control
