#include "control/walking_state_machine.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pab::control {

const char* toString(WalkPhase phase) {
  switch (phase) {
    case WalkPhase::JointInit: return "joint_init";
    case WalkPhase::LiftUp: return "lift_up";
    case WalkPhase::StandHold: return "stand_hold";
    case WalkPhase::DoubleSupport: return "double_support";
    case WalkPhase::LiftOffTransition: return "lift_off_transition";
    case WalkPhase::Swing: return "swing";
    case WalkPhase::TouchDownTransition: return "touch_down_transition";
  }
  return "unknown";
}

WalkingStateMachine::WalkingStateMachine(const StateMachineParams& params) : params_(params) {
  const StartupParams& s = params_.startup;
  const WalkParams& w = params_.walk;
  if (!(s.joint_init_duration >= 0.0 && s.lift_up_duration > 0.0 &&
        s.release_time >= s.joint_init_duration + s.lift_up_duration)) {
    throw std::invalid_argument("WalkingStateMachine: need joint_init >= 0, lift_up > 0, release >= joint_init + lift_up");
  }
  if (!(w.double_support_duration >= 0.0 && w.liftoff_transition_duration >= 0.0 && w.swing_duration > 0.0 &&
        w.touchdown_transition_duration >= 0.0)) {
    throw std::invalid_argument("WalkingStateMachine: walking durations must be >= 0 and the swing > 0");
  }
  if (!(w.min_swing_fraction_for_contact >= 0.0 && w.min_swing_fraction_for_contact <= 1.0)) {
    throw std::invalid_argument("WalkingStateMachine: min_swing_fraction_for_contact must be in [0, 1]");
  }
  reset();
}

void WalkingStateMachine::reset() {
  swing_side_ = params_.walk.first_swing;
  steps_ = 0;
  planned_ = false;
  out_ = {};
  enter(WalkPhase::JointInit, 0.0);
  fillContacts(0.0);
}

double WalkingStateMachine::nominalDuration(WalkPhase phase) const {
  const StartupParams& s = params_.startup;
  const WalkParams& w = params_.walk;
  switch (phase) {
    case WalkPhase::JointInit: return s.joint_init_duration;
    case WalkPhase::LiftUp: return s.lift_up_duration;
    case WalkPhase::StandHold: return s.release_time - s.joint_init_duration - s.lift_up_duration;
    case WalkPhase::DoubleSupport: return w.double_support_duration;
    case WalkPhase::LiftOffTransition: return w.liftoff_transition_duration;
    case WalkPhase::Swing: return w.swing_duration;
    case WalkPhase::TouchDownTransition: return w.touchdown_transition_duration;
  }
  return 0.0;
}

void WalkingStateMachine::enter(WalkPhase phase, double start_time) {
  phase_ = phase;
  phase_start_ = start_time;
  if (phase == WalkPhase::Swing) {
    planned_ = false;
    out_.swing_started = true;
  }
}

const StateMachineOutput& WalkingStateMachine::update(const StateMachineInput& in) {
  const double t = in.time;
  const WalkParams& w = params_.walk;
  out_.swing_started = out_.plan_now = out_.touched_down = out_.swing_ended_early = false;

  // Several phases may end within one tick (zero-length phases, coarse ticks),
  // but a swing entered in this tick is not also ended in it: the controller
  // builds its trajectory on the swing's first tick, and each touch-down it
  // sees is of the swing that was under way (at most one per tick).
  for (int guard = 0; guard < 16 && !(out_.swing_started && phase_ == WalkPhase::Swing); ++guard) {
    const double end = phase_start_ + nominalDuration(phase_);
    if (phase_ == WalkPhase::Swing) {
      const double swing_time = t - phase_start_;
      const bool contact = in.contact_switch[static_cast<std::size_t>(index(swing_side_))];
      if (contact && swing_time >= w.min_swing_fraction_for_contact * w.swing_duration && t < end) {
        ++steps_;
        out_.touched_down = out_.swing_ended_early = true;
        enter(WalkPhase::TouchDownTransition, t);  // the schedule restarts at the contact
        continue;
      }
    }
    if (t < end) break;
    switch (phase_) {
      case WalkPhase::JointInit: enter(WalkPhase::LiftUp, end); break;
      case WalkPhase::LiftUp: enter(WalkPhase::StandHold, end); break;
      case WalkPhase::StandHold: enter(WalkPhase::DoubleSupport, end); break;
      case WalkPhase::DoubleSupport: enter(WalkPhase::LiftOffTransition, end); break;
      case WalkPhase::LiftOffTransition: enter(WalkPhase::Swing, end); break;
      case WalkPhase::Swing:
        ++steps_;
        out_.touched_down = true;
        enter(WalkPhase::TouchDownTransition, end);
        break;
      case WalkPhase::TouchDownTransition:
        swing_side_ = opposite(swing_side_);
        enter(WalkPhase::DoubleSupport, end);
        break;
    }
  }

  out_.phase = phase_;
  out_.phase_time = t - phase_start_;
  out_.phase_duration = nominalDuration(phase_);
  out_.swing = swing_side_;
  out_.stance = opposite(swing_side_);
  out_.swing_duration = w.swing_duration;
  out_.swing_time = phase_ == WalkPhase::Swing ? out_.phase_time : 0.0;
  if (phase_ == WalkPhase::Swing && !planned_ && out_.swing_time >= 0.5 * w.swing_duration) {
    planned_ = true;
    out_.plan_now = true;
  }
  out_.steps = steps_;
  out_.base_held = t < params_.startup.release_time;
  fillContacts(t);
  return out_;
}

void WalkingStateMachine::fillContacts(double t) {
  const StartupParams& s = params_.startup;
  const WalkParams& w = params_.walk;
  const double duration = nominalDuration(phase_);
  // Progress through the phase, 0 -> 1 (1 for a zero-length phase).
  const double tau = duration > 0.0 ? std::clamp((t - phase_start_) / duration, 0.0, 1.0) : 1.0;
  const auto lerp = [tau](double a, double b) { return a + (b - a) * tau; };

  FootContact& moving = out_.feet[static_cast<std::size_t>(index(swing_side_))];
  FootContact& support = out_.feet[static_cast<std::size_t>(index(opposite(swing_side_)))];
  moving.active = support.active = true;
  out_.lift_fraction = 1.0;
  switch (phase_) {
    case WalkPhase::JointInit:
      out_.lift_fraction = 0.0;
      moving.normal_force_max = support.normal_force_max = s.lift_up_force_bound_start;
      break;
    case WalkPhase::LiftUp:
      out_.lift_fraction = 0.5 * (1.0 - std::cos(std::numbers::pi * tau));
      moving.normal_force_max = support.normal_force_max = lerp(s.lift_up_force_bound_start, s.lift_up_force_bound_end);
      break;
    case WalkPhase::StandHold:
      moving.normal_force_max = support.normal_force_max = s.lift_up_force_bound_end;
      break;
    case WalkPhase::DoubleSupport:
      moving.normal_force_max = support.normal_force_max = w.support_force_bound;
      break;
    case WalkPhase::LiftOffTransition:
      support.normal_force_max = w.support_force_bound;
      moving.normal_force_max = lerp(w.transition_force_high, w.transition_force_low);
      break;
    case WalkPhase::Swing:
      support.normal_force_max = w.support_force_bound;
      moving.active = false;
      moving.normal_force_max = 0.0;
      break;
    case WalkPhase::TouchDownTransition:
      support.normal_force_max = w.support_force_bound;
      moving.normal_force_max = lerp(w.transition_force_low, w.transition_force_high);
      break;
  }
  out_.contact_count = (moving.active ? 1 : 0) + (support.active ? 1 : 0);
}

}  // namespace pab::control
