#pragma once
// Field lists (config/describe.hpp) for lib/control's parameter structs: the
// `controller:` section of a robot file, so a robot is its URDF plus its
// robot file and the controller has no robot in code. Defaults are Mercury's
// (control::mercuryWalkingControllerParams, which documents each value's
// source). Not here because the robot file has them elsewhere: the planner
// (`planner:`), the walking timings (`timing:`); and the experiment's
// `sim.swing_adjustment` switches Eq. 31 on or off.

#include <array>
#include <span>
#include <string>
#include <vector>

#include "config/describe.hpp"
#include "control/walking_controller_params.hpp"

namespace pab::control {

constexpr std::array<config::EnumEntry<Side>, 2> kSideNames{{{Side::Right, "right"}, {Side::Left, "left"}}};
constexpr std::span<const config::EnumEntry<Side>> enumEntries(Side) { return kSideNames; }
constexpr std::array<config::EnumEntry<ContactType>, 2> kContactTypeNames{
    {{ContactType::kPoint, "point"}, {ContactType::kSurface, "surface"}}};
constexpr std::span<const config::EnumEntry<ContactType>> enumEntries(ContactType) { return kContactTypeNames; }
constexpr std::array<config::EnumEntry<LandingHeight>, 2> kLandingHeightNames{
    {{LandingHeight::StanceFoot, "stance_foot"}, {LandingHeight::StanceTouchDown, "stance_touchdown"}}};
constexpr std::span<const config::EnumEntry<LandingHeight>> enumEntries(LandingHeight) { return kLandingHeightNames; }
constexpr std::array<config::EnumEntry<PlannerState>, 2> kPlannerStateNames{
    {{PlannerState::Base, "base"}, {PlannerState::Alip, "alip"}}};
constexpr std::span<const config::EnumEntry<PlannerState>> enumEntries(PlannerState) { return kPlannerStateNames; }
constexpr std::array<config::EnumEntry<SwingAdjustmentMode>, 2> kSwingAdjustmentModeNames{
    {{SwingAdjustmentMode::Eq31, "eq31"}, {SwingAdjustmentMode::LegIk, "leg_ik"}}};
constexpr std::span<const config::EnumEntry<SwingAdjustmentMode>> enumEntries(SwingAdjustmentMode) {
  return kSwingAdjustmentModeNames;
}
constexpr std::array<config::EnumEntry<PostureAxis>, 3> kPostureAxisNames{
    {{PostureAxis::Height, "height"}, {PostureAxis::Roll, "roll"}, {PostureAxis::Pitch, "pitch"}}};
constexpr std::span<const config::EnumEntry<PostureAxis>> enumEntries(PostureAxis) { return kPostureAxisNames; }

template <class V>
void describe(V& v, LegDefinition& l) {
  v.field("joints", l.joints, {.unit = "-", .doc = "the leg's actuated joints, hip to foot"});
  v.field("foot", l.foot.frame, {.unit = "-", .doc = "URDF link of the foot contact"});
  v.field("contact", l.foot.type, {.unit = "-", .doc = "point: 3-D force (passive ankle); surface: 6-D wrench on a sole"});
  v.field("contact_point", l.foot.point_in_frame, {.unit = "m", .doc = "point contact in the foot frame", .min = -10.0, .max = 10.0});
  v.field("abduction", l.abduction_joint, {.unit = "-", .doc = "joint Eq. 31 corrects for body roll"});
  v.field("hip", l.hip_joint, {.unit = "-", .doc = "joint Eq. 31 corrects for body pitch"});
}

template <class V>
void describe(V& v, PostureTaskRow& r) {
  v.field("frame", r.frame, {.unit = "-", .doc = "URDF frame the row controls"});
  v.field("axis", r.axis, {.unit = "-", .doc = "height (world z), roll or pitch"});
}

template <class V>
void describe(V& v, JointLimits& l) {
  v.field("position_min", l.position_min, {.unit = "rad", .doc = "per actuated joint (facts)", .min = -10.0, .max = 10.0});
  v.field("position_max", l.position_max, {.unit = "rad", .doc = "per actuated joint (facts)", .min = -10.0, .max = 10.0});
  v.field("torque_min", l.torque_min, {.unit = "N m", .doc = "per actuated joint (facts)", .min = -1e5, .max = 1e5});
  v.field("torque_max", l.torque_max, {.unit = "N m", .doc = "per actuated joint (facts)", .min = -1e5, .max = 1e5});
}

template <class V>
void describe(V& v, TaskGains& g) {
  v.field("kp", g.kp, {.unit = "1/s^2", .doc = "joint task stiffness (Eq. 9)", .min = 0.0, .max = 1e6});
  v.field("kd", g.kd, {.unit = "1/s", .doc = "joint task damping (Eq. 9)", .min = 0.0, .max = 1e4});
}

template <class V>
void describe(V& v, WalkingGains& g) {
  v.field("stance", g.stance, {.doc = "stance joints (facts: Kp 300)"});
  v.field("swing", g.swing, {.doc = "swing leg (facts: Kp 250-400, Kd 10-15)"});
  v.field("transition", g.transition, {.doc = "moving leg in a transition (facts: Kp 200-300, Kd 5-10)"});
}

template <class V>
void describe(V& v, WbdcParams& w) {
  v.field("relaxation_weight", w.relaxation_weight, {.unit = "1/(m/s^2 or rad/s^2)^2", .doc = "cost R on the task relaxation (facts: 100)", .min = 0.0, .max = 1e12, .min_exclusive = true});
  v.field("tangential_force_weight", w.tangential_force_weight, {.unit = "1/N^2", .doc = "cost on Fx, Fy (facts: 1)", .min = 0.0, .max = 1e12});
  v.field("normal_force_weight", w.normal_force_weight, {.unit = "1/N^2", .doc = "cost on Fz (facts: 0.001)", .min = 0.0, .max = 1e12});
  v.field("moment_weight", w.moment_weight, {.unit = "1/(N m)^2", .doc = "cost on surface-contact moments (facts: 1)", .min = 0.0, .max = 1e12});
  v.field("friction_coefficient", w.friction_coefficient, {.unit = "-", .doc = "friction pyramid (facts: 0.3)", .min = 0.0, .max = 10.0, .min_exclusive = true});
  v.field("transition_friction_coefficient", w.transition_friction_coefficient, {.unit = "-", .doc = "the pyramid's in the lift-off and touch-down transitions, both feet (facts: Mercury 0.5; the humanoids' mu 0.3)", .min = 0.0, .max = 10.0, .min_exclusive = true});
  v.field("sole_half_length", w.sole_half_length, {.unit = "m", .doc = "surface contacts (facts: 0.08)", .min = 0.0, .max = 1.0, .min_exclusive = true});
  v.field("sole_half_width", w.sole_half_width, {.unit = "m", .doc = "surface contacts (facts: 0.05)", .min = 0.0, .max = 1.0, .min_exclusive = true});
  v.field("torque_limits", w.torque_limits, {.unit = "-", .doc = "ablation: controller.joint_limits' torques as QP rows (the paper's Eq. 9-10 has none; false: clipped after the QP)"});
}

template <class V>
void describe(V& v, LegIkParams& p) {
  v.field("tolerance", p.tolerance, {.unit = "m", .doc = "foot position error (facts: 1e-6)", .min = 0.0, .max = 1.0, .min_exclusive = true});
  v.field("max_iterations", p.max_iterations, {.unit = "", .doc = "Newton iterations (chosen)", .min = 1.0, .max = 10000.0});
  v.field("max_step", p.max_step, {.unit = "rad", .doc = "largest joint change per iteration (chosen)", .min = 0.0, .max = 10.0, .min_exclusive = true});
  v.field("threshold", p.threshold, {.unit = "", .doc = "singular value cut-off of the leg Jacobian", .min = 0.0, .max = 1.0});
  v.field("orientation_tolerance", p.orientation_tolerance, {.unit = "rad", .doc = "surface feet: sole orientation error (chosen: 1e-6)", .min = 0.0, .max = 1.0, .min_exclusive = true});
}

template <class V>
void describe(V& v, SwingTargetParams& p) {
  v.field("landing_offset_x", p.landing_offset_x, {.unit = "m", .doc = "default landing point from the base, forward (facts: -0.07)", .min = -2.0, .max = 2.0});
  v.field("landing_offset_y", p.landing_offset_y, {.unit = "m", .doc = "and outward (facts: 0.13)", .min = 0.0, .max = 2.0});
  v.field("swing_height", p.swing_height, {.unit = "m", .doc = "above the ground at mid swing (facts: 0.1)", .min = 0.0, .max = 2.0, .min_exclusive = true});
  v.field("landing_height", p.landing_height, {.unit = "-", .doc = "the ground height the swing's landing aims at and its apex rises from: stance_foot (the paper: the stance foot frame as estimated now, on its loaded leg) or stance_touchdown (an ablation: the stance foot's estimated height when its contact switch closed, its leg unloaded; the current estimate before that)"});
}

template <class V>
void describe(V& v, SwingAdjustmentParams& p) {
  v.field("mode", p.mode, {.unit = "-", .doc = "eq31: the paper's gains on abduction and hip; leg_ik: the swing leg re-solved each tick so the foot stays where the upright-base trajectory puts it, height included (an ablation)"});
  v.field("k_roll", p.k_roll, {.unit = "", .doc = "Eq. 31 K_phi, rad of abduction per rad of roll", .min = -100.0, .max = 100.0});
  v.field("k_pitch", p.k_pitch, {.unit = "", .doc = "Eq. 31 K_psi, rad of hip per rad of pitch", .min = -100.0, .max = 100.0});
}

template <class V>
void describe(V& v, JointPosition& p) {
  v.field("joint", p.joint, {.unit = "-", .doc = "actuated joint outside the legs"});
  v.field("position", p.position, {.unit = "rad", .doc = "its start angle", .min = -10.0, .max = 10.0});
}

template <class V>
void describe(V& v, StartPosture& p) {
  v.field("leg_height", p.leg_height, {.unit = "m", .doc = "base origin above the foot frames before the lift-up (chosen)", .min = 0.0, .max = 5.0, .min_exclusive = true});
  v.field("foot_x", p.foot_x, {.unit = "m", .doc = "foot forward offset from the base (chosen)", .min = -2.0, .max = 2.0});
  v.field("foot_y", p.foot_y, {.unit = "m", .doc = "foot lateral offset from the base (facts: 0.13)", .min = 0.0, .max = 2.0});
  v.field("joints", p.joints, {.doc = "start angles of joints outside the legs (default: the middle of each range)"});
}

template <class V>
void describe(V& v, FallParams& p) {
  v.field("min_base_height", p.min_base_height, {.unit = "m", .doc = "base origin height below which the run counts a fall (chosen: well below any crouch)", .min = 0.0, .max = 5.0});
  v.field("max_tilt", p.max_tilt, {.unit = "rad", .doc = "|roll| or |pitch| of the base beyond which the run counts a fall (issue: 0.5)", .min = 0.0, .max = 3.2, .min_exclusive = true});
}

template <class V>
void describe(V& v, SafetyParams& p) {
  v.field("damping", p.damping, {.unit = "N m s/rad", .doc = "damping-mode torque per joint (chosen)", .min = 0.0, .max = 1e5});
  v.field("max_consecutive_qp_failures", p.max_consecutive_qp_failures, {.unit = "", .doc = "QP failures in a row before damping mode (chosen)", .min = 1.0, .max = 1e6});
}

}  // namespace pab::control

namespace pab::runner {

// Contact-force bounds of the walking state machine (facts: transitions ramp
// the moving foot's normal-force bound 90 <-> 10 N, the lift-up 10 -> 200 N).
struct ContactForceBounds {
  control::StateMachineParams& sm;
  template <class V>
  void describe(V& v) {
    v.field("lift_up_start", sm.startup.lift_up_force_bound_start, {.unit = "N", .doc = "both feet at the start of the lift-up (facts: 10)", .min = 0.0, .max = 1e6});
    v.field("lift_up_end", sm.startup.lift_up_force_bound_end, {.unit = "N", .doc = "and at its end (facts: 200)", .min = 0.0, .max = 1e6});
    v.field("transition_high", sm.walk.transition_force_high, {.unit = "N", .doc = "moving foot, loaded end of a transition (facts: 90)", .min = 0.0, .max = 1e6});
    v.field("transition_low", sm.walk.transition_force_low, {.unit = "N", .doc = "moving foot, unloaded end (facts: 10)", .min = 0.0, .max = 1e6});
    v.field("support", sm.walk.support_force_bound, {.unit = "N", .doc = "a foot in full contact while walking (chosen: twice the weight)", .min = 0.0, .max = 1e6, .min_exclusive = true});
  }
};

// A robot file's `controller:` section.
struct RobotController {
  control::WalkingControllerParams params = control::mercuryWalkingControllerParams();
  // Actuated joints outside the legs that the stance IK moves through the
  // posture tasks (a humanoid's waist under its torso roll/pitch rows). Only
  // checked: with the legs and held_joints, every actuated joint has a role.
  std::vector<std::string> torso_joints;

  template <class V>
  void describe(V& v) {
    control::WalkingControllerParams& p = params;
    v.field("base_frame", p.biped.base_frame, {.unit = "-", .doc = "URDF frame of the floating base"});
    v.field("right_leg", p.biped.legs[0], {.doc = "the right leg"});
    v.field("left_leg", p.biped.legs[1], {.doc = "the left leg"});
    v.field("joint_limits", p.limits, {.doc = "safety-layer limits, in actuated_joints order"});
    v.field("posture_tasks", p.kinematics.rows, {.doc = "stance IK task rows J_b (Eq. 1-2; Mercury: body height, roll, pitch)"});
    v.field("ik_threshold_double_support", p.kinematics.threshold_double_support, {.unit = "", .doc = "stance IK singular value cut-off (facts: 1e-5)", .min = 0.0, .max = 1.0});
    v.field("ik_threshold_single_support", p.kinematics.threshold_single_support, {.unit = "", .doc = "and in single support (facts: 1e-7)", .min = 0.0, .max = 1.0});
    v.field("leg_ik", p.leg_ik, {.doc = "swing-leg IK (Newton)"});
    v.field("swing_targets", p.swing_targets, {.doc = "default landing and retract points"});
    v.field("swing_adjustment", p.swing_adjustment, {.doc = "Eq. 31: how the swing leg follows the body's tilt"});
    v.field("gains", p.gains, {.doc = "WBDC joint task gains per phase"});
    v.field("wbdc", p.wbdc, {.doc = "whole-body dynamic controller QP (Eq. 9-10)"});
    ContactForceBounds forces{p.state_machine};
    v.field("force_bounds", forces, {.doc = "normal-force bounds of the contact transitions"});
    v.field("min_swing_fraction_for_contact", p.state_machine.walk.min_swing_fraction_for_contact, {.unit = "", .doc = "a contact switch ends the swing only after this fraction (chosen)", .min = 0.0, .max = 1.0});
    v.field("first_swing", p.state_machine.walk.first_swing, {.unit = "-", .doc = "leg of the first step"});
    v.field("start_posture", p.start, {.doc = "posture of the joint initialisation"});
    v.field("torso_joints", torso_joints, {.unit = "-", .doc = "joints outside the legs the stance IK moves by the posture tasks (a waist)"});
    v.field("passive_joints", p.passive_joints, {.unit = "-", .doc = "joints without an actuator (passive ankles): the WBDC gives them zero torque"});
    v.field("held_joints", p.held_joints, {.unit = "-", .doc = "joints held at their start angle throughout (facts: humanoids' arms and neck)"});
    v.field("body_height", p.body_height, {.unit = "m", .doc = "base height target after the lift-up (facts: 0.89)", .min = 0.0, .max = 5.0, .min_exclusive = true});
    v.field("foot_frame_height", p.foot_frame_height, {.unit = "m", .doc = "foot frame above the ground, sole flat", .min = 0.0, .max = 1.0});
    v.field("landing_ik_at_predicted_base", p.landing_ik_at_predicted_base, {.unit = "-", .doc = "landing IK at the planner's predicted base (true) or the current one"});
    v.field("planner_state", p.planner_state, {.unit = "-", .doc = "what the planner plans with: base (the paper, Sec. V-A) or alip (whole-body CoM, velocity from the angular momentum about the stance foot; an ablation)"});
    v.field("estimator_restart_lead", p.estimator_restart_lead, {.unit = "s", .doc = "estimator restart before the joint initialisation ends (chosen)", .min = 0.0, .max = 60.0});
    v.field("swing_duration_adaptation", p.swing_duration_adaptation, {.unit = "", .doc = "filter of the expected swing time toward measured ones (0: nominal)", .min = 0.0, .max = 1.0});
    v.field("safety", p.safety, {.doc = "safety layer"});
    v.field("fall", p.fall, {.doc = "when a run counts the robot fallen (base pose, ground truth in sim, the estimate on hardware)"});
  }
};

}  // namespace pab::runner
