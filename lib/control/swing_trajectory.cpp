#include "control/swing_trajectory.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pab::control {

SwingJointTrajectory::SwingJointTrajectory(int joint_count)
    : p0_(Eigen::MatrixXd::Zero(joint_count, kMaxPieces)),
      p1_(Eigen::MatrixXd::Zero(joint_count, kMaxPieces)),
      v0_(Eigen::MatrixXd::Zero(joint_count, kMaxPieces)) {
  if (joint_count < 1) throw std::invalid_argument("SwingJointTrajectory: joint_count must be >= 1");
}

void SwingJointTrajectory::setPiece(int k, double t0, double t1) {
  t0_[k] = t0;
  t1_[k] = t1;
  until_[k] = t1;
}

void SwingJointTrajectory::plan(const Eigen::Ref<const Eigen::VectorXd>& q_ini,
                                const Eigen::Ref<const Eigen::VectorXd>& q_mid,
                                const Eigen::Ref<const Eigen::VectorXd>& q_end, double duration) {
  if (!(duration > 0.0)) throw std::invalid_argument("SwingJointTrajectory::plan: duration must be > 0");
  duration_ = duration;
  replans_ = 0;
  piece_count_ = 2;
  setPiece(0, 0.0, 0.5 * duration);
  setPiece(1, 0.5 * duration, duration);
  p0_.col(0) = q_ini;
  p1_.col(0) = q_mid;
  p0_.col(1) = q_mid;
  p1_.col(1) = q_end;
  v0_.leftCols(2).setZero();
}

bool SwingJointTrajectory::replan(double t, const Eigen::Ref<const Eigen::VectorXd>& q_end) {
  if (piece_count_ == 0 || t >= duration_) return false;
  if (t <= midTime() && piece_count_ == 2) {
    p1_.col(1) = q_end;  // the second half has not started: keep the mid point
    ++replans_;
    return true;
  }
  const int k = pieceAt(t);
  // Start state of the new piece, from the piece active at t.
  const double D = t1_[k] - t0_[k];
  const double s = (t - t0_[k]) / D;
  const double pi = std::numbers::pi;
  const double g = s * (1.0 - s) * (1.0 - s), dg = 1.0 - 4.0 * s + 3.0 * s * s;
  const auto a = p0_.col(k), b = p1_.col(k), v = v0_.col(k);
  // The new piece goes into the slot after k. When every slot is used, it
  // overwrites slot k itself: the past is lost, the future stays right (each
  // joint's start state is computed before its slot is written).
  const int n = k + 1 < kMaxPieces ? k + 1 : k;
  for (int i = 0; i < jointCount(); ++i) {
    const double q = b[i] + (a[i] - b[i]) * 0.5 * (1.0 + std::cos(pi * s)) + v[i] * D * g;
    const double qd = (-(a[i] - b[i]) * 0.5 * pi * std::sin(pi * s) + v[i] * D * dg) / D;
    p0_(i, n) = q;
    v0_(i, n) = qd;
  }
  p1_.col(n) = q_end;
  until_[k] = t;
  setPiece(n, t, duration_);
  piece_count_ = n + 1;
  ++replans_;
  return true;
}

int SwingJointTrajectory::pieceAt(double t) const {
  for (int k = 0; k < piece_count_ - 1; ++k) {
    if (t < until_[k]) return k;
  }
  return piece_count_ - 1;
}

void SwingJointTrajectory::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot,
                                    Eigen::Ref<Eigen::VectorXd> qddot) const {
  if (piece_count_ == 0) throw std::logic_error("SwingJointTrajectory::evaluate before plan");
  if (t <= 0.0) {
    q = p0_.col(0);
    qdot.setZero();
    qddot.setZero();
    return;
  }
  if (t >= duration_) {
    q = p1_.col(piece_count_ - 1);
    qdot.setZero();
    qddot.setZero();
    return;
  }
  const int k = pieceAt(t);
  const double D = t1_[k] - t0_[k];
  const double s = (t - t0_[k]) / D;
  const double pi = std::numbers::pi;
  const double c = std::cos(pi * s), sn = std::sin(pi * s);
  const double g = s * (1.0 - s) * (1.0 - s), dg = 1.0 - 4.0 * s + 3.0 * s * s, ddg = -4.0 + 6.0 * s;
  for (int i = 0; i < jointCount(); ++i) {
    const double delta = p0_(i, k) - p1_(i, k), vD = v0_(i, k) * D;
    q[i] = p1_(i, k) + delta * 0.5 * (1.0 + c) + vD * g;
    qdot[i] = (-delta * 0.5 * pi * sn + vD * dg) / D;
    qddot[i] = (-delta * 0.5 * pi * pi * c + vD * ddg) / (D * D);
  }
}

}  // namespace pab::control
