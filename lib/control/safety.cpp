#include "control/safety.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace pab::control {

namespace {
bool allFinite(const Eigen::Ref<const Eigen::VectorXd>& v) { return v.allFinite(); }
}  // namespace

const char* toString(SafetyMode mode) {
  switch (mode) {
    case SafetyMode::Normal: return "normal";
    case SafetyMode::QpFallback: return "qp_fallback";
    case SafetyMode::Damping: return "damping";
  }
  return "unknown";
}

const char* toString(LatchReason reason) {
  switch (reason) {
    case LatchReason::None: return "none";
    case LatchReason::NonFiniteCommand: return "non_finite_command";
    case LatchReason::NonFiniteTorque: return "non_finite_torque";
    case LatchReason::RepeatedQpFailure: return "repeated_qp_failure";
  }
  return "unknown";
}

JointLimits mercuryJointLimits() {
  JointLimits l;
  l.position_max.resize(6);
  l.position_min.resize(6);
  l.torque_max.resize(6);
  l.torque_min.resize(6);
  l.position_max << 0.27, 1.5, 2.0, 0.27, 1.5, 2.0;
  l.position_min << -0.27, -1.5, 0.0, -0.27, -1.5, 0.0;
  l.torque_max << 150.0, 100.0, 100.0, 150.0, 100.0, 100.0;
  l.torque_min << -150.0, -100.0, -200.0, -150.0, -100.0, -200.0;
  return l;
}

CheckedJointCommand::CheckedJointCommand(int joint_count)
    : q_(Eigen::VectorXd::Zero(joint_count)),
      qdot_(Eigen::VectorXd::Zero(joint_count)),
      tau_(Eigen::VectorXd::Zero(joint_count)) {}

SafetyLayer::SafetyLayer(JointLimits limits, const SafetyParams& params)
    : limits_(std::move(limits)),
      params_(params),
      command_(static_cast<int>(limits_.position_min.size())),
      last_good_tau_(Eigen::VectorXd::Zero(limits_.position_min.size())) {
  const Eigen::Index n = limits_.position_min.size();
  if (n < 1 || limits_.position_max.size() != n || limits_.torque_min.size() != n || limits_.torque_max.size() != n) {
    throw std::invalid_argument("SafetyLayer: every limit vector needs one entry per actuated joint");
  }
  if ((limits_.position_min.array() > limits_.position_max.array()).any() ||
      (limits_.torque_min.array() > limits_.torque_max.array()).any()) {
    throw std::invalid_argument("SafetyLayer: a lower limit is above its upper limit");
  }
  if (!(params_.damping >= 0.0) || params_.max_consecutive_qp_failures < 1) {
    throw std::invalid_argument("SafetyLayer: damping must be >= 0 and max_consecutive_qp_failures >= 1");
  }
}

void SafetyLayer::reset() {
  report_ = {};
  last_good_tau_.setZero();
  command_.q_.setZero();
  command_.qdot_.setZero();
  command_.tau_.setZero();
}

void SafetyLayer::latch(LatchReason reason) {
  if (report_.latch_reason == LatchReason::None) report_.latch_reason = reason;
}

void SafetyLayer::writeDamping(const Eigen::Ref<const Eigen::VectorXd>& q_measured,
                               const Eigen::Ref<const Eigen::VectorXd>& qdot_measured) {
  report_.mode = SafetyMode::Damping;
  for (int i = 0; i < jointCount(); ++i) {
    // Position target = where the joint is (no stiffness); keep the last
    // commanded target if the measurement itself is broken.
    if (std::isfinite(q_measured[i])) command_.q_[i] = q_measured[i];
    if (!std::isfinite(command_.q_[i])) command_.q_[i] = 0.5 * (limits_.position_min[i] + limits_.position_max[i]);
    command_.qdot_[i] = 0.0;
    const double tau = std::isfinite(qdot_measured[i]) ? -params_.damping * qdot_measured[i] : 0.0;
    command_.tau_[i] = std::clamp(tau, limits_.torque_min[i], limits_.torque_max[i]);
  }
}

const CheckedJointCommand& SafetyLayer::filter(const Eigen::Ref<const Eigen::VectorXd>& q_des,
                                               const Eigen::Ref<const Eigen::VectorXd>& qdot_des,
                                               const Eigen::Ref<const Eigen::VectorXd>& tau_ff, bool qp_solved,
                                               const Eigen::Ref<const Eigen::VectorXd>& q_measured,
                                               const Eigen::Ref<const Eigen::VectorXd>& qdot_measured) {
  if (!allFinite(q_des) || !allFinite(qdot_des)) latch(LatchReason::NonFiniteCommand);
  if (qp_solved && !allFinite(tau_ff)) latch(LatchReason::NonFiniteTorque);
  if (!qp_solved) {
    ++report_.qp_failures;
    if (++report_.consecutive_qp_failures >= params_.max_consecutive_qp_failures) {
      latch(LatchReason::RepeatedQpFailure);
    }
  }
  if (latched()) {
    writeDamping(q_measured, qdot_measured);
    return command_;
  }

  // Torque: this tick's solution, or the last good one.
  if (qp_solved) {
    report_.consecutive_qp_failures = 0;
    report_.has_good_torque = true;
    report_.mode = SafetyMode::Normal;
  } else {
    report_.mode = SafetyMode::QpFallback;
  }
  // The last good torque is kept unclipped (the clip is re-applied on use).
  if (qp_solved) last_good_tau_ = tau_ff;
  const Eigen::VectorXd& tau = last_good_tau_;
  for (int i = 0; i < jointCount(); ++i) {
    const double t = std::clamp(tau[i], limits_.torque_min[i], limits_.torque_max[i]);
    report_.torque_clips += t != tau[i] ? 1 : 0;
    command_.tau_[i] = t;

    double q = q_des[i], qd = qdot_des[i];
    if (q > limits_.position_max[i]) {
      q = limits_.position_max[i];
      qd = std::min(qd, 0.0);
      ++report_.position_clips;
    } else if (q < limits_.position_min[i]) {
      q = limits_.position_min[i];
      qd = std::max(qd, 0.0);
      ++report_.position_clips;
    }
    command_.q_[i] = q;
    command_.qdot_[i] = qd;
  }
  return command_;
}

}  // namespace pab::control
