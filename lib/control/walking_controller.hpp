#pragma once
// The control tick (paper Fig. 3, shared design "The tick, as data"):
//   SensorData -> estimator -> RobotState
//   -> walking state machine (start-up, then DS -> transition -> swing -> ...)
//   -> LIP planner at mid swing (the base state as the CoM state, Sec. V-A)
//   -> kinematics controller (q_d, qdot_d, qddot_d; Eq. 1-4) with the swing
//      joint trajectory, the swing-leg IK and the Eq. 31 adjustment
//   -> WBDC (tau_ff; Eq. 9-10) -> safety layer -> JointCommand.
// Robot-agnostic: everything robot-specific is in WalkingControllerParams.
// update() allocates nothing (tests/integration/closed_loop/allocation_test).
//
// Start-up (facts "Timing"): joint-position initialisation from the measured
// joints to the start posture (cosine, PD only, no feed-forward), lift-up of
// the base from its height at the end of the initialisation to body_height on
// the state machine's cosine profile with the force bound ramping 10 -> 200 N
// (so the WBDC's gravity compensation ramps in), then standing until the
// release. The virtual x-y spring on the base is the backend's business (a
// force the simulator applies, like the experimenter's hands):
// StateMachineOutput::base_held says when.

#include <array>
#include <limits>
#include <memory>
#include <span>

#include <Eigen/Core>

#include "common/signals.hpp"
#include "control/ground_map.hpp"
#include "control/kinematics_controller.hpp"
#include "control/landing_error_parts.hpp"
#include "control/leg_ik.hpp"
#include "control/safety.hpp"
#include "control/swing_trajectory.hpp"
#include "control/walking_controller_params.hpp"
#include "control/walking_state_machine.hpp"
#include "control/wbdc.hpp"
#include "estimation/estimator.hpp"
#include "model/data.hpp"
#include "model/model.hpp"

namespace pab::control {

// One completed swing, written on the tick the swing ends.
struct StepRecord {
  long step = 0;                  // 1, 2, ... (state machine count)
  double time = 0.0;              // s, touch-down
  Side swing = Side::Right;
  bool planned = false;           // the planner ran in this swing
  bool ended_early = false;       // contact switch closed before the nominal end
  Eigen::Vector2d planned_landing = Eigen::Vector2d::Zero();  // m, world, planner output (after limits)
  double planned_landing_height = 0.0;  // m, world, the foot frame's height the swing IK aimed at (landingHeight)
  std::array<bool, 2> clipped{false, false};                   // step limits active (x, y)
  std::array<bool, 2> beyond_reach{false, false};              // past the outer limits (planner::LandingPlan)
  Eigen::Vector2d predicted_com_position = Eigen::Vector2d::Zero();  // m, planner's switch prediction
  Eigen::Vector2d predicted_com_velocity = Eigen::Vector2d::Zero();  // m/s
  Eigen::Vector2d com_position = Eigen::Vector2d::Zero();  // m, estimated base at the switch
  Eigen::Vector2d com_velocity = Eigen::Vector2d::Zero();  // m/s
  Eigen::Vector3d foot_position = Eigen::Vector3d::Zero();  // m, estimated swing foot at the switch
  // planned_landing - foot_position split by cause (when planned; zero otherwise).
  LandingErrorParts landing_error_parts;
};

// QP outcomes since construction (WbdcStatus, and qp::Status of failures).
struct QpCounts {
  long solved = 0;
  long condensed = 0;  // of the solved, by the QP in F alone (WbdcQpPath::kCondensed)
  long bad_input = 0;
  long singular_contact = 0;
  long qp_failed = 0;
  long skipped = 0;  // ticks without a WBDC (joint-position initialisation)
  long total() const { return solved + bad_input + singular_contact + qp_failed + skipped; }
};

class WalkingController {
 public:
  // `model` (with rotor inertia) and `estimator` must outlive the controller.
  WalkingController(const model::Model& model, const WalkingControllerParams& params,
                    estimation::Estimator& estimator);

  // The start posture (nq, base at the origin's x-y, upright, feet at
  // foot_frame_height above z = 0): where a simulator places the robot.
  const Eigen::VectorXd& startConfiguration() const { return q_start_posture_; }

  // The ground the landings are planned on (must outlive the controller);
  // null (the default): blind, see control/ground_map.hpp.
  void setGroundMap(const GroundMap* map) { ground_map_ = map; }

  // One control tick. The first call resets the estimator.
  const JointCommand& update(const SensorData& sensors);

  const JointCommand& command() const { return command_; }
  const StateMachineOutput& phase() const { return sm_.output(); }
  const estimation::RobotState& state() const { return estimator_.state(); }
  bool baseHeld() const { return sm_.output().base_held; }
  const QpCounts& qpCounts() const { return qp_counts_; }
  const SafetyReport& safety() const { return safety_.report(); }
  // True on the tick a swing ended; lastStep() describes it.
  bool stepCompleted() const { return step_completed_; }
  const StepRecord& lastStep() const { return last_step_; }
  // Diagnostics of this tick.
  const Eigen::VectorXd& taskError() const { return kinematics_.taskError(); }
  double heightTarget() const { return height_target_; }
  const WbdcSolution* wbdcSolution() const { return wbdc_solution_; }
  // The contacts this tick gave the WBDC (none on ticks without one).
  std::span<const WbdcContact> wbdcContacts() const {
    return {contacts_.data(), static_cast<std::size_t>(contact_count_)};
  }
  const planner::LipPlannerParams& plannerParams() const { return planner_; }
  double expectedSwingDuration() const { return expected_swing_duration_; }

 private:
  // The held joints' desired state in q_des_full_ etc.: their start angle, at rest.
  void holdJoints();
  void startSwing(const estimation::RobotState& state, const StateMachineOutput& out);
  void planLanding(const estimation::RobotState& state, const StateMachineOutput& out);
  // The step record of the swing that just ended (lastStep()).
  void recordTouchDown(const SensorData& sensors, const estimation::RobotState& state, const StateMachineOutput& out);
  // The planner's CoM position and velocity (world x-y) per params.planner_state.
  void planningState(const estimation::RobotState& state, Eigen::Vector2d& position, Eigen::Vector2d& velocity);
  void fillGains(const StateMachineOutput& out);
  // Foot-frame height of the ground under the stance foot, per
  // SwingTargetParams::landing_height: the base of the swing's apex and landing.
  double groundHeight(Side stance);
  // Foot-frame height of a landing at `xy` (world): groundHeight, plus the
  // ground map's step from under the stance foot to `xy` when there is a map.
  double landingHeight(Side stance, const Eigen::Vector2d& xy);
  Eigen::Vector3d footWorld(Side side) const;

  const model::Model& model_;
  WalkingControllerParams params_;
  estimation::Estimator& estimator_;
  model::Data data_;  // this tick's kinematics pass at the estimate (update), shared
  WalkingStateMachine sm_;
  KinematicsController kinematics_;
  LegIk leg_ik_;
  Wbdc wbdc_;
  SafetyLayer safety_;
  ResolvedBiped biped_;
  planner::LipPlannerParams planner_;  // target set at the release
  std::array<SwingJointTrajectory, 2> swing_traj_;
  std::array<int, 2> abduction_in_leg_{};  // index of the abduction joint in the leg's joint list
  std::array<int, 2> hip_in_leg_{};

  const GroundMap* ground_map_ = nullptr;
  bool started_ = false;
  bool target_set_ = false;
  bool estimator_restarted_ = false;
  double swing_start_time_ = 0.0;        // s
  // m, each foot's estimated height at its last touch-down by contact (NaN
  // before its first): SwingTargetParams::landing_height's ablation.
  std::array<double, 2> touchdown_height_{std::numeric_limits<double>::quiet_NaN(),
                                          std::numeric_limits<double>::quiet_NaN()};
  double expected_swing_duration_ = 0.0;  // s, see WalkingControllerParams::swing_duration_adaptation
  double lift_start_height_ = 0.0;
  double height_target_ = 0.0;
  Eigen::VectorXd q_start_posture_;  // nq
  Eigen::VectorXd init_from_;        // nj, measured joints at the first tick
  Eigen::VectorXd target_, target_rate_;  // task rows: m or rad, m/s or rad/s
  Eigen::VectorXd leg_q_, leg_qd_, leg_qdd_, leg_scratch_;
  Eigen::VectorXd leg_tilt_correction_;  // what the tilt correction added to leg_q_ this swing tick
  LandingErrorDecomposition landing_error_split_;
  Eigen::VectorXd q_des_full_, v_des_full_, a_des_full_;  // nq, nv, nv
  Eigen::VectorXd kp_, kd_;          // nj
  std::vector<int> held_;            // actuated indices of params.held_joints
  Eigen::VectorXd zero_nj_;
  std::array<WbdcContact, 2> contacts_{};
  int contact_count_ = 0;  // of contacts_, this tick's
  const WbdcSolution* wbdc_solution_ = nullptr;
  QpCounts qp_counts_;
  JointCommand command_;
  bool step_completed_ = false;
  StepRecord current_step_, last_step_;
};

}  // namespace pab::control
