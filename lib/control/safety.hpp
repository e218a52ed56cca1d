#pragma once
// Safety layer: the only producer of the command that reaches the actuators.
// Every tick it takes the controller's unchecked joint command (q_des, qdot_des
// and the WBDC torque with the QP's status) and returns a CheckedJointCommand,
// a type only this layer can construct, so no code path can hand an unchecked
// QP result to a low-level servo.
//   - QP failure: the last good torque is reused, and counted; after
//     max_consecutive_qp_failures in a row the layer latches damping mode.
//   - NaN / inf anywhere in the command (or in a torque the QP called solved):
//     latches damping mode until reset(): q_des = measured q (no stiffness),
//     qdot_des = 0, tau = -damping * qdot_measured.
//   - Joint position and torque limits: q_des and tau are clipped; a velocity
//     that pushes a clipped position further out is zeroed.

#include <Eigen/Core>

namespace pab::control {

// Per actuated joint, in the actuated order.
struct JointLimits {
  Eigen::VectorXd position_min, position_max;  // rad
  Eigen::VectorXd torque_min, torque_max;      // N m
};

// Mercury (right abduction, hip, knee, left abduction, hip, knee) [facts]:
// position max (0.27, 1.5, 2.0), min (-0.27, -1.5, 0) rad; torque max
// (150, 100, 100), min (-150, -100, -200) N m, the same for both legs.
JointLimits mercuryJointLimits();

struct SafetyParams {
  // N m s/rad of damping-mode torque per joint. Chosen: stops a 1 kg m^2 leg
  // moving at 5 rad/s within about 0.2 s while staying far below the limits.
  double damping = 5.0;
  // Consecutive QP failures before damping mode. Chosen: 15 ticks = 10 ms at
  // 1500 Hz, shorter than a contact transition (30 ms); a longer run of stale
  // torques while the state moves is not a fallback any more.
  int max_consecutive_qp_failures = 15;
};

enum class SafetyMode { Normal, QpFallback, Damping };
enum class LatchReason { None, NonFiniteCommand, NonFiniteTorque, RepeatedQpFailure };
const char* toString(SafetyMode mode);
const char* toString(LatchReason reason);

struct SafetyReport {
  SafetyMode mode = SafetyMode::Normal;  // this tick
  LatchReason latch_reason = LatchReason::None;
  long qp_failures = 0;                  // total since reset
  int consecutive_qp_failures = 0;
  long position_clips = 0;               // joint-ticks with q_des clipped
  long torque_clips = 0;                 // joint-ticks with tau clipped
  bool has_good_torque = false;          // a solved, finite torque has been seen
};

class SafetyLayer;

// Joint command that passed the safety layer: what the low-level servos run.
class CheckedJointCommand {
 public:
  const Eigen::VectorXd& q() const { return q_; }        // rad
  const Eigen::VectorXd& qdot() const { return qdot_; }  // rad/s
  const Eigen::VectorXd& tau() const { return tau_; }    // N m, feed-forward
  int jointCount() const { return static_cast<int>(q_.size()); }

 private:
  friend class SafetyLayer;
  explicit CheckedJointCommand(int joint_count);
  Eigen::VectorXd q_, qdot_, tau_;
};

class SafetyLayer {
 public:
  SafetyLayer(JointLimits limits, const SafetyParams& params = {});

  int jointCount() const { return static_cast<int>(limits_.position_min.size()); }

  // One tick. q_measured / qdot_measured are the estimated joint state (used in
  // damping mode). qp_solved is the QP's status for tau_ff. No allocation.
  const CheckedJointCommand& filter(const Eigen::Ref<const Eigen::VectorXd>& q_des,
                                    const Eigen::Ref<const Eigen::VectorXd>& qdot_des,
                                    const Eigen::Ref<const Eigen::VectorXd>& tau_ff, bool qp_solved,
                                    const Eigen::Ref<const Eigen::VectorXd>& q_measured,
                                    const Eigen::Ref<const Eigen::VectorXd>& qdot_measured);

  const CheckedJointCommand& command() const { return command_; }
  const SafetyReport& report() const { return report_; }
  bool latched() const { return report_.latch_reason != LatchReason::None; }

  // Leaves damping mode and forgets the counters and the last good torque.
  void reset();

 private:
  void latch(LatchReason reason);
  void writeDamping(const Eigen::Ref<const Eigen::VectorXd>& q_measured,
                    const Eigen::Ref<const Eigen::VectorXd>& qdot_measured);

  JointLimits limits_;
  SafetyParams params_;
  CheckedJointCommand command_;
  Eigen::VectorXd last_good_tau_;
  SafetyReport report_;
};

}  // namespace pab::control
