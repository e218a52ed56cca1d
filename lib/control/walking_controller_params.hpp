#pragma once
// Parameters of the whole control tick (WalkingController): every robot-specific
// number is here, as data. mercuryWalkingControllerParams() fills them for
// Mercury from the paper and the facts file (shared/reference/
// original-implementation-facts.md); another robot fills the same struct from
// its robot YAML.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "control/biped.hpp"
#include "control/kinematics_controller.hpp"
#include "control/leg_ik.hpp"
#include "control/fall_detector.hpp"
#include "control/safety.hpp"
#include "control/swing_adjustment.hpp"
#include "control/swing_targets.hpp"
#include "control/walking_state_machine.hpp"
#include "control/wbdc_params.hpp"
#include "planner/lip_planner.hpp"

namespace pab::control {

// Joint-space task gains of the WBDC (Eq. 9: qdd_cmd = qdd_d + Kd (qdot_d -
// qdot) + Kp (q_d - q)), per actuated joint group, 1/s^2 and 1/s.
struct TaskGains {
  double kp = 300.0;  // 1/s^2
  double kd = 10.0;   // 1/s
};

struct WalkingGains {
  TaskGains stance{300.0, 10.0};     // facts: stance-config Kp 300; Kd 10 (swing/transition range overlap)
  TaskGains swing{300.0, 12.0};      // Kp within the facts' range 250-400, Kd within 10-15
  TaskGains transition{250.0, 8.0};  // facts: transition Kp 200-300 (250: its middle), Kd 5-10 (8: chosen within)
};

// One joint's angle, by URDF name.
struct JointPosition {
  std::string joint;
  double position = 0.0;  // rad
};

// The posture the joint-position initialisation drives to and the lift-up
// starts from: each foot at (foot_x, +-foot_y) from the base in its heading
// frame, leg_height below the base, solved by the swing-leg IK; every other
// joint at the middle of its range unless `joints` gives its angle.
struct StartPosture {
  // m, base origin above the foot frames. Chosen: 0.08 m below the walking
  // height minus the foot frame height (0.89 - 0.023 - 0.08), knees clearly
  // bent so the lift-up has a real push to do (paper Sec. VI).
  double leg_height = 0.787;
  // m, forward foot offset. Chosen: under the controller model's CoM, which is
  // 0.0 m +- 0.01 in x from the base origin for Mercury's standing posture.
  double foot_x = 0.0;
  // m, lateral foot offset: the default landing offset (facts, 0.13 m).
  double foot_y = 0.13;
  // Angles of joints outside the legs (a humanoid's waist, arms, neck); none
  // on Mercury, whose six joints are all leg joints.
  std::vector<JointPosition> joints;
};

// The state the footstep planner predicts and plans with.
enum class PlannerState : std::uint8_t {
  // The paper's (Sec. V-A): the base position and velocity stand for the CoM.
  Base,
  // An ablation, not the paper's: the whole-body CoM, with the velocity
  // ALIP-style (planner/alip_state.hpp): the angular momentum about the
  // stance foot over m h. Its rate is the gravity moment whatever the limbs
  // do, which the base velocity's is not while a heavy swing leg moves
  // (docs/case1-case2.md, "What bounds case 2's lateral velocity").
  Alip,
};

struct WalkingControllerParams {
  BipedDefinition biped;
  KinematicsControllerParams kinematics;
  LegIkParams leg_ik;
  SwingTargetParams swing_targets;
  SwingAdjustmentParams swing_adjustment;
  StateMachineParams state_machine;
  planner::LipPlannerParams planner;
  WbdcParams wbdc;  // kp / kd are filled per phase from `gains`
  WalkingGains gains;
  JointLimits limits;
  SafetyParams safety;
  // When a run counts the robot fallen (the runner's closed loop reads it;
  // per robot, as a small biped stands lower than 0.6 m).
  FallParams fall;
  StartPosture start;
  // Actuated joints that hold their start posture throughout (q_d from
  // `start`, zero velocity and acceleration): facts, Valkyrie and Atlas,
  // "arms and neck hold their initial joint positions". The stance IK does
  // not move them (no posture task depends on them), and without a hold
  // their q_d would follow the measured angle. None on Mercury.
  std::vector<std::string> held_joints;
  // Actuated joints of the model that have no actuator on the robot (a
  // humanoid's passive ankles, paper Sec. III-D): the WBDC gives them zero
  // torque (WbdcParams::passive_joints). None on Mercury, whose ankles are
  // not in its model.
  std::vector<std::string> passive_joints;
  double body_height = 0.89;  // m, base height target after lift-up [facts]
  // m, how far the foot frame sits above the ground with the sole flat (the
  // ground height the controller's targets use is the stance foot's frame
  // height, so this only matters for the start-up posture). Mercury: the
  // URDF's contact box, 0.018 m below the frame, 0.01 m thick.
  double foot_frame_height = 0.023;
  // The swing-leg IK at the landing point places the base at the planner's
  // predicted switching position (true) or at the current base (false).
  // Chosen true: the base moves 1-3 cm during the second half swing, which is
  // the size of the landing error budget (paper: 0.015 m).
  bool landing_ik_at_predicted_base = true;
  PlannerState planner_state = PlannerState::Base;  // the paper's
  // s before the end of the joint initialisation at which the estimator is
  // restarted. A robot just put down still sags and pitches (PD only, no
  // gravity compensation yet), which corrupts the kinematics estimator's
  // gravity alignment (0.3 rad seen in simulation); by the last part of the
  // 1.3 s initialisation it stands still. Chosen: 0.2 s, above the 0.1 s
  // alignment window (estimation::KinematicsEstimatorParams).
  double estimator_restart_lead = 0.2;
  // The planner predicts the switching state over the time left until the
  // expected touch-down: the nominal swing time, filtered toward each
  // measured swing by this factor (0: always nominal, as the release).
  // Swings end early on the contact switch (simulated Mercury: a median
  // 0.038 s; the commanded foot reaches the ground early: the joint-space
  // line dips below it, the base sags under its height target on large
  // steps, the kinematic ground height ignores the SEA deflection;
  // docs/case1-case2.md), but adapting made the run worse (0.3: fell after 25 steps,
  // max |ydot| 0.95 m/s; 0: 200 steps): the early contact is part of the
  // closed loop the Table I gains were tuned with. Chosen: 0.
  double swing_duration_adaptation = 0.0;
};

// Mercury (robots/mercury/mercury.urdf) with the paper's and the facts' values.
WalkingControllerParams mercuryWalkingControllerParams();

}  // namespace pab::control
