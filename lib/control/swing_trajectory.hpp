#pragma once
// Swing-leg joint trajectory (paper Sec. III-A; facts "Kinematics controller
// and swing leg"): a sinusoidal spline through the initial, mid (retract) and
// final (landing) joint configurations, each half
//   q(t) = ini + (end - ini) * 0.5 * (1 - cos(pi t / T_half)),
// which starts and ends at rest.
//
// Re-planning. When the planner sends a new landing configuration at time t_r
// after the mid point, the joints are moving (qdot(t_r) = v0 != 0 in general),
// and a plain half-cosine would jump in velocity. The remainder [t_r, T] is
// replaced, per joint, by the "cosine blend"
//   q(s) = p1 + (p0 - p1) * 0.5 * (1 + cos(pi s)) + v0 D g(s),
//   g(s) = s (1 - s)^2,   s = (t - t_r) / D,   D = T - t_r,
// with p0 = q(t_r), p1 the new end: q(0) = p0, qdot(0) = v0 (g'(0) = 1),
// q(1) = p1 and qdot(1) = 0 (g(1) = g'(1) = 0). With v0 = 0 it is exactly the
// paper's half-cosine, so one formula covers the nominal halves and every
// re-plan. It is C1 at the re-plan instant (the nominal spline is also only C1
// at its mid point); matching the acceleration as well (a quintic) would carry
// the first half's braking acceleration into the second half and make the
// joint back up before moving on, so it is deliberately not matched.
// A re-plan before the mid point keeps the mid configuration and only replaces
// the end of the second half.

#include <Eigen/Core>

namespace pab::control {

class SwingJointTrajectory {
 public:
  static constexpr int kMaxPieces = 8;  // 2 nominal halves + re-plans

  explicit SwingJointTrajectory(int joint_count);

  int jointCount() const { return static_cast<int>(p0_.rows()); }
  double duration() const { return duration_; }
  double midTime() const { return 0.5 * duration_; }
  bool planned() const { return piece_count_ > 0; }
  int replanCount() const { return replans_; }

  // Nominal plan at swing start: ini -> mid over [0, T/2], mid -> end over
  // [T/2, T], at rest at 0, T/2 and T. Time is swing time (0 at lift-off).
  void plan(const Eigen::Ref<const Eigen::VectorXd>& q_ini,
            const Eigen::Ref<const Eigen::VectorXd>& q_mid,
            const Eigen::Ref<const Eigen::VectorXd>& q_end, double duration);

  // New final configuration, effective from swing time t. Returns false (and
  // changes nothing) when there is no plan or no time left (t >= T).
  bool replan(double t, const Eigen::Ref<const Eigen::VectorXd>& q_end);

  // Desired joint position, velocity and acceleration at swing time t; before 0
  // it holds the start, after T it holds the end at rest. No allocation.
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot,
                Eigen::Ref<Eigen::VectorXd> qddot) const;

  // The current final configuration.
  Eigen::Ref<const Eigen::VectorXd> finalConfiguration() const { return p1_.col(piece_count_ - 1); }

 private:
  int pieceAt(double t) const;
  void setPiece(int k, double t0, double t1);

  double duration_ = 0.0;
  int piece_count_ = 0;
  int replans_ = 0;
  double t0_[kMaxPieces] = {};
  double t1_[kMaxPieces] = {};     // piece k's shape spans [t0, t1] ...
  double until_[kMaxPieces] = {};  // ... and it is in force until here (a re-plan cuts it)
  Eigen::MatrixXd p0_, p1_, v0_;  // joint_count x kMaxPieces: start, end, start velocity
};

}  // namespace pab::control
