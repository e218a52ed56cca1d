#include "control/walking_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "control/swing_adjustment.hpp"
#include "control/swing_targets.hpp"
#include "model/center_of_mass.hpp"
#include "model/kinematics.hpp"
#include "planner/alip_state.hpp"

namespace pab::control {
namespace {

std::size_t at(Side s) { return static_cast<std::size_t>(index(s)); }

estimation::StanceSide toStance(Side s) {
  return s == Side::Right ? estimation::StanceSide::Right : estimation::StanceSide::Left;
}

Eigen::Matrix3d baseRotation(const Eigen::VectorXd& q) {
  return Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
}

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

int positionIn(const std::vector<int>& joints, int joint) {
  const auto it = std::find(joints.begin(), joints.end(), joint);
  if (it == joints.end()) throw std::invalid_argument("WalkingController: Eq. 31 joint is not in its leg");
  return static_cast<int>(it - joints.begin());
}

// The WBDC's parameters: the stance gains to start with, and the passive joints by index.
WbdcParams wbdcParams(const WalkingControllerParams& params, const model::Model& model) {
  WbdcParams wbdc = params.wbdc;
  wbdc.kp = Eigen::VectorXd::Constant(model.nj, params.gains.stance.kp);
  wbdc.kd = Eigen::VectorXd::Constant(model.nj, params.gains.stance.kd);
  for (const std::string& name : params.passive_joints) wbdc.passive_joints.push_back(model.jointIndex(name));
  if (wbdc.torque_limits) {  // the safety layer's limits, actuated_joints order
    wbdc.torque_min = params.limits.torque_min;
    wbdc.torque_max = params.limits.torque_max;
  }
  return wbdc;
}

int largestLeg(const ResolvedBiped& biped) {
  return static_cast<int>(std::max(biped.legs[0].joints.size(), biped.legs[1].joints.size()));
}

}  // namespace

WalkingController::WalkingController(const model::Model& model, const WalkingControllerParams& params,
                                     estimation::Estimator& estimator)
    : model_(model),
      params_(params),
      estimator_(estimator),
      data_(model),
      sm_(params.state_machine),
      kinematics_(model, params.biped, params.kinematics),
      leg_ik_(model, params.biped, params.leg_ik),
      wbdc_(model, wbdcParams(params, model), 2),
      safety_(params.limits, params.safety),
      biped_(resolve(model, params.biped)),
      planner_(params.planner),
      swing_traj_{SwingJointTrajectory(static_cast<int>(biped_.legs[0].joints.size())),
                  SwingJointTrajectory(static_cast<int>(biped_.legs[1].joints.size()))},
      landing_error_split_(model) {
  const int nj = model.nj;
  if (params.limits.position_min.size() != nj) throw std::invalid_argument("WalkingController: limits need nj entries");
  for (Side s : kSides) {
    const ResolvedLeg& leg = biped_.leg(s);
    abduction_in_leg_[at(s)] = positionIn(leg.joints, leg.abduction);
    hip_in_leg_[at(s)] = positionIn(leg.joints, leg.hip);
  }
  const int n = largestLeg(biped_);
  leg_q_.setZero(n);
  leg_qd_.setZero(n);
  leg_qdd_.setZero(n);
  leg_scratch_.setZero(n);
  leg_tilt_correction_.setZero(n);
  q_des_full_.setZero(model.nq);
  v_des_full_.setZero(model.nv);
  a_des_full_.setZero(model.nv);
  kp_.setConstant(nj, params.gains.stance.kp);
  kd_.setConstant(nj, params.gains.stance.kd);
  zero_nj_.setZero(nj);
  init_from_.setZero(nj);
  target_.setZero(kinematics_.taskRows());
  target_rate_.setZero(kinematics_.taskRows());
  expected_swing_duration_ = params.state_machine.walk.swing_duration;
  command_.resize(nj);

  // Start posture: both feet by the leg IK, the base upright above them; the
  // guess is the middle of every joint's range (a bent knee, not the
  // singular straight leg).
  Eigen::VectorXd guess(nj);
  for (int j = 0; j < nj; ++j) {
    const model::Joint& joint = model.joints[static_cast<std::size_t>(j)];
    guess[j] = std::isfinite(joint.lowerLimit) && std::isfinite(joint.upperLimit)
                   ? 0.5 * (joint.lowerLimit + joint.upperLimit)
                   : 0.0;
  }
  q_start_posture_.setZero(model.nq);
  q_start_posture_[3] = 1.0;
  q_start_posture_[2] = params.start.leg_height + params.foot_frame_height;
  for (const JointPosition& j : params.start.joints) guess[model.jointIndex(j.joint)] = j.position;
  q_start_posture_.tail(nj) = guess;
  for (Side s : kSides) {
    const double sign = s == Side::Right ? -1.0 : 1.0;
    const Eigen::Vector3d foot(params.start.foot_x, sign * params.start.foot_y, params.foot_frame_height);
    const auto legn = static_cast<Eigen::Index>(biped_.leg(s).joints.size());
    const LegIkResult r = leg_ik_.solve(s, q_start_posture_.head<3>(), 0.0, foot, guess, leg_scratch_.head(legn));
    if (!r.converged) throw std::invalid_argument("WalkingController: the start posture is out of the legs' reach");
    for (Eigen::Index k = 0; k < legn; ++k)
      q_start_posture_[7 + biped_.leg(s).joints[static_cast<std::size_t>(k)]] = leg_scratch_[k];
  }
  leg_scratch_.setZero();  // scratch again: the start posture is stored in q_start_posture_
  for (const std::string& name : params.held_joints) held_.push_back(model.jointIndex(name));
}

void WalkingController::holdJoints() {
  for (int j : held_) {
    q_des_full_[7 + j] = q_start_posture_[7 + j];
    v_des_full_[6 + j] = 0.0;
    a_des_full_[6 + j] = 0.0;
  }
}

Eigen::Vector3d WalkingController::footWorld(Side side) const {
  return footPosition(data_, biped_.leg(side));  // this tick's kinematics pass
}

double WalkingController::groundHeight(Side stance) {
  const double at_touch_down = touchdown_height_[at(stance)];
  if (params_.swing_targets.landing_height == LandingHeight::StanceTouchDown && !std::isnan(at_touch_down))
    return at_touch_down;
  return footWorld(stance).z();
}

double WalkingController::landingHeight(Side stance, const Eigen::Vector2d& xy) {
  const Eigen::Vector3d foot = footWorld(stance);
  const double ground = groundHeight(stance);
  if (!ground_map_) return ground;
  return ground + ground_map_->heightAt(xy.x(), xy.y()) - ground_map_->heightAt(foot.x(), foot.y());
}

void WalkingController::startSwing(const estimation::RobotState& state, const StateMachineOutput& out) {
  const Side sw = out.swing, st = out.stance;
  const ResolvedLeg& leg = biped_.leg(sw);
  const auto n = static_cast<Eigen::Index>(leg.joints.size());
  const double ground = groundHeight(st);
  const double yaw = yawOf(baseRotation(state.q));
  const Eigen::Vector3d base(state.q[0], state.q[1], height_target_);
  const Eigen::Vector3d foot_start = footWorld(sw);
  const Eigen::Vector3d retract = retractLocation(params_.swing_targets, sw, foot_start, base, yaw, ground);
  Eigen::Vector3d landing = defaultLandingLocation(params_.swing_targets, sw, base, yaw, ground);
  landing.z() = landingHeight(st, landing.head<2>());
  const auto joints = state.q.tail(model_.nj);

  for (Eigen::Index k = 0; k < n; ++k) leg_scratch_[k] = state.q[7 + leg.joints[static_cast<std::size_t>(k)]];
  leg_ik_.solve(sw, base, yaw, retract, joints, leg_q_.head(n));
  leg_ik_.solve(sw, base, yaw, landing, joints, leg_qd_.head(n));
  swing_traj_[at(sw)].plan(leg_scratch_.head(n), leg_q_.head(n), leg_qd_.head(n), out.swing_duration);

  swing_start_time_ = state.time;
  current_step_ = StepRecord{};
  current_step_.swing = sw;
  current_step_.planned_landing = landing.head<2>();
  current_step_.planned_landing_height = landing.z();
}

void WalkingController::planLanding(const estimation::RobotState& state, const StateMachineOutput& out) {
  const Side sw = out.swing, st = out.stance;
  const ResolvedLeg& leg = biped_.leg(sw);
  const auto n = static_cast<Eigen::Index>(leg.joints.size());
  const double time_left = std::max(0.0, expected_swing_duration_ - out.swing_time);
  Eigen::Vector2d position, velocity;
  planningState(state, position, velocity);
  const planner::LandingPlan plan = planner::planLanding(
      planner_, position, velocity, footWorld(st).head<2>(), time_left,
      sw == Side::Right ? planner::SwingSide::Right : planner::SwingSide::Left);

  const double yaw = yawOf(baseRotation(state.q));
  Eigen::Vector3d base(state.q[0], state.q[1], height_target_);
  // The predicted base: the prediction, less what the planner's point is ahead of the base now.
  if (params_.landing_ik_at_predicted_base) base.head<2>() = plan.predicted_switch_pos - (position - base.head<2>());
  const Eigen::Vector3d landing(plan.position.x(), plan.position.y(), landingHeight(st, plan.position));
  // A landing outside the leg's reach leaves the IK's closest iterate, which
  // the safety layer clips to the joint limits; the log flags such steps
  // (beyond_reach). Measured 2026-12-21 over case 2, case 1,
  // kinematics-adjust and the oracle: every swing's IK converged within the
  // limits but case 1's last two, as it fell.
  leg_ik_.solve(sw, base, yaw, landing, state.q.tail(model_.nj), leg_scratch_.head(n));
  swing_traj_[at(sw)].replan(out.swing_time, leg_scratch_.head(n));

  current_step_.planned = true;
  current_step_.planned_landing = plan.position;
  current_step_.planned_landing_height = landing.z();
  current_step_.clipped = plan.clipped;
  current_step_.beyond_reach = plan.beyond_reach;
  current_step_.predicted_com_position = plan.predicted_switch_pos;
  current_step_.predicted_com_velocity = plan.predicted_switch_vel;
}

void WalkingController::recordTouchDown(const SensorData& sensors, const estimation::RobotState& state,
                                        const StateMachineOutput& out) {
  // The leg that swung: a zero-length touch-down transition hands the swing
  // to the other leg within this tick, so out.swing may be the next.
  const Side landed = current_step_.swing;
  const ResolvedLeg& leg = biped_.leg(landed);
  current_step_.step = out.steps;
  current_step_.time = sensors.time;
  current_step_.ended_early = out.swing_ended_early;
  current_step_.com_position = state.com_position.head<2>();
  current_step_.com_velocity = state.com_velocity.head<2>();
  current_step_.foot_position = footWorld(landed);
  // Only a contact's height is the floor's: a swing that ran its time out
  // may end with the foot in the air.
  if (out.swing_ended_early) touchdown_height_[at(landed)] = current_step_.foot_position.z();
  if (current_step_.planned) {
    // The last command as sent (after the safety layer): the previous tick's.
    const auto n = static_cast<Eigen::Index>(leg.joints.size());
    for (Eigen::Index k = 0; k < n; ++k) leg_scratch_[k] = command_.q_desired[leg.joints[static_cast<std::size_t>(k)]];
    current_step_.landing_error_parts =
        landing_error_split_.compute(leg, state.q, current_step_.planned_landing,
                                     current_step_.foot_position.head<2>(),
                                     swing_traj_[at(landed)].finalConfiguration(), leg_tilt_correction_.head(n),
                                     leg_scratch_.head(n));
  }
  const double measured = std::min(sensors.time - swing_start_time_, out.swing_duration);
  expected_swing_duration_ += params_.swing_duration_adaptation * (measured - expected_swing_duration_);
  last_step_ = current_step_;
  step_completed_ = true;
}

void WalkingController::planningState(const estimation::RobotState& state, Eigen::Vector2d& position,
                                      Eigen::Vector2d& velocity) {
  if (params_.planner_state == PlannerState::Base) {
    position = state.com_position.head<2>();
    velocity = state.com_velocity.head<2>();
    return;
  }
  const Eigen::Vector3d& L = model::centroidalAngularMomentumFromKinematics(model_, data_);
  position = data_.com.head<2>();
  velocity = planner::alipVelocity(data_.comVelocity, L, model_.mass, planner_.height);
}

void WalkingController::fillGains(const StateMachineOutput& out) {
  kp_.setConstant(params_.gains.stance.kp);
  kd_.setConstant(params_.gains.stance.kd);
  const TaskGains* moving = nullptr;
  if (out.phase == WalkPhase::Swing) moving = &params_.gains.swing;
  if (out.phase == WalkPhase::LiftOffTransition || out.phase == WalkPhase::TouchDownTransition)
    moving = &params_.gains.transition;
  if (!moving) return;
  for (int j : biped_.leg(out.swing).joints) {
    kp_[j] = moving->kp;
    kd_[j] = moving->kd;
  }
}

const JointCommand& WalkingController::update(const SensorData& sensors) {
  const int nj = model_.nj;
  const StateMachineOutput& out = sm_.update({sensors.time, sensors.foot_contact});
  const bool restart = out.phase == WalkPhase::JointInit && !estimator_restarted_ &&
                       out.phase_time >= out.phase_duration - params_.estimator_restart_lead;
  if (!started_ || restart) estimator_.reset(sensors, toStance(out.stance));
  if (restart) estimator_restarted_ = true;
  const estimation::RobotState& state = estimator_.update(sensors, toStance(out.stance));
  const auto q_joints = state.q.tail(nj);
  const auto v_joints = state.v.tail(nj);
  step_completed_ = false;
  wbdc_solution_ = nullptr;
  contact_count_ = 0;

  if (!started_) {
    init_from_ = q_joints;
    started_ = true;
  }

  if (out.phase == WalkPhase::JointInit) {
    // Cosine from the measured joints to the start posture; PD only.
    const double T = out.phase_duration;
    const double s = T > 0.0 ? std::clamp(out.phase_time / T, 0.0, 1.0) : 1.0;
    const double w = 0.5 * (1.0 - std::cos(std::numbers::pi * s));
    const double wd = T > 0.0 && s < 1.0 ? 0.5 * std::numbers::pi / T * std::sin(std::numbers::pi * s) : 0.0;
    const auto q_goal = q_start_posture_.tail(nj);
    q_des_full_.tail(nj) = init_from_ + (q_goal - init_from_) * w;
    v_des_full_.tail(nj) = (q_goal - init_from_) * wd;
    lift_start_height_ = height_target_ = state.q[2];
    ++qp_counts_.skipped;
    const CheckedJointCommand& c =
        safety_.filter(q_des_full_.tail(nj), v_des_full_.tail(nj), zero_nj_, true, q_joints, v_joints);
    command_.q_desired = c.q();
    command_.qdot_desired = c.qdot();
    command_.tau_feedforward = c.tau();
    return command_;
  }

  // Height target: the cosine lift-up, then the walking height.
  height_target_ = out.phase == WalkPhase::LiftUp
                       ? lift_start_height_ + (params_.body_height - lift_start_height_) * out.lift_fraction
                       : params_.body_height;
  // Its rate (the derivative of the cosine profile), so the stance joints get
  // the velocity that follows it instead of a lagging PD.
  double height_rate = 0.0;
  if (out.phase == WalkPhase::LiftUp && out.phase_duration > 0.0) {
    const double tau = std::clamp(out.phase_time / out.phase_duration, 0.0, 1.0);
    height_rate = (params_.body_height - lift_start_height_) * 0.5 * std::numbers::pi / out.phase_duration *
                  std::sin(std::numbers::pi * tau);
  }
  for (int r = 0; r < kinematics_.taskRows(); ++r) {
    const bool height = params_.kinematics.rows[static_cast<std::size_t>(r)].axis == PostureAxis::Height;
    target_[r] = height ? height_target_ : 0.0;
    target_rate_[r] = height ? height_rate : 0.0;
  }
  // One kinematics pass at the estimate, velocities included, serves the
  // planner's state, the stance IK, the feet and the WBDC.
  model::forwardKinematics(model_, data_, state.q, state.v);
  if (!out.base_held && !target_set_) {
    Eigen::Vector2d velocity;
    planningState(state, planner_.target, velocity);  // balance around where the robot was released
    target_set_ = true;
  }

  const std::array<bool, 2> in_contact{out.feet[0].active, out.feet[1].active};
  kinematics_.solveStance(data_, state.q, in_contact, target_, target_rate_);

  // Before the swing branch: with every phase between two swings of zero
  // length, the next swing starts in this tick, and its start resets the
  // record and the swing leg's buffers.
  if (out.touched_down) recordTouchDown(sensors, state, out);

  if (out.phase == WalkPhase::Swing) {
    const Side sw = out.swing;
    const auto n = static_cast<Eigen::Index>(biped_.leg(sw).joints.size());
    if (out.swing_started) startSwing(state, out);
    if (out.plan_now) planLanding(state, out);
    swing_traj_[at(sw)].evaluate(out.swing_time, leg_q_.head(n), leg_qd_.head(n), leg_qdd_.head(n));
    leg_tilt_correction_.head(n) = leg_q_.head(n);  // the trajectory's, until corrected below
    if (current_step_.planned) {
      const Eigen::Matrix3d R = baseRotation(state.q);
      const Eigen::Matrix3d R_d(Eigen::AngleAxisd(yawOf(R), Eigen::Vector3d::UnitZ()));
      // The ablation re-solves the leg; where its Newton iteration does not
      // converge (far outside the workspace), Eq. 31 stands in.
      bool held = false;
      if (params_.swing_adjustment.enabled && params_.swing_adjustment.mode == SwingAdjustmentMode::LegIk) {
        leg_scratch_.head(n) = leg_q_.head(n);
        held = leg_ik_.holdFootUnderTilt(sw, R_d.transpose() * R, state.q.tail(model_.nj), leg_scratch_.head(n))
                   .converged;
        if (held) leg_q_.head(n) = leg_scratch_.head(n);
      }
      if (!held)
        applySwingAdjustment(params_.swing_adjustment, bodyTiltError(R, R_d), abduction_in_leg_[at(sw)],
                             hip_in_leg_[at(sw)], leg_q_.head(n));
    }
    leg_tilt_correction_.head(n) = leg_q_.head(n) - leg_tilt_correction_.head(n);
    kinematics_.setSwingLeg(sw, leg_q_.head(n), leg_qd_.head(n), leg_qdd_.head(n));
  }
  // WBDC: joint tasks on every joint, the base rows only make the QP solvable.
  q_des_full_.head<7>() = state.q.head<7>();
  q_des_full_.tail(nj) = kinematics_.qDesired();
  v_des_full_.head<6>().setZero();
  v_des_full_.tail(nj) = kinematics_.qdotDesired();
  a_des_full_.head<6>().setZero();
  a_des_full_.tail(nj) = kinematics_.qddotDesired();
  holdJoints();
  fillGains(out);
  const bool in_transition =
      out.phase == WalkPhase::LiftOffTransition || out.phase == WalkPhase::TouchDownTransition;
  for (Side s : kSides) {
    const FootContact& foot = out.feet[at(s)];
    if (!foot.active) continue;
    const ResolvedLeg& leg = biped_.leg(s);
    contacts_[static_cast<std::size_t>(contact_count_++)] = {leg.foot_frame, leg.type, foot.normal_force_max,
                                                             in_transition, leg.point_in_frame};
  }
  const WbdcResult result =
      wbdc_.step({state.q, state.v, q_des_full_, v_des_full_, a_des_full_,
                  wbdcContacts(), &kp_, &kd_},
                  data_);
  switch (result.status) {
    case WbdcStatus::kOk:
      ++qp_counts_.solved;
      qp_counts_.condensed += wbdc_.last_path() == WbdcQpPath::kCondensed ? 1 : 0;
      break;
    case WbdcStatus::kBadInput: ++qp_counts_.bad_input; break;
    case WbdcStatus::kSingularContact: ++qp_counts_.singular_contact; break;
    case WbdcStatus::kQpFailed: ++qp_counts_.qp_failed; break;
  }
  wbdc_solution_ = result.solution;
  const CheckedJointCommand& c =
      result.ok() ? safety_.filter(q_des_full_.tail(nj), v_des_full_.tail(nj), result.solution->tau(), true, q_joints,
                                   v_joints)
                  : safety_.filter(q_des_full_.tail(nj), v_des_full_.tail(nj), zero_nj_, false, q_joints, v_joints);
  command_.q_desired = c.q();
  command_.qdot_desired = c.qdot();
  command_.tau_feedforward = c.tau();
  return command_;
}

}  // namespace pab::control
