#pragma once
// Time-scripted walking state machine (paper Sec. VI; facts "Timing and
// walking state machine"):
//   start-up: joint-position initialisation (1.3 s) -> lift-up to the body
//   height on a cosine profile while both feet's normal-force bound ramps
//   10 -> 200 N (2.0 s) -> stand, base held in x-y until the release (4.5 s);
//   walking: double support (0.01 s) -> lift-off transition (0.03 s) ->
//   swing (0.33 s) -> touch-down transition (0.03 s) -> double support, legs
//   alternating.
// The swing ends early when the swing foot's contact switch closes, but only
// after min_swing_fraction_for_contact of the swing: before that a closed
// switch is the lift-off itself (the spring-loaded ankle is still unloading)
// and the planner has not yet chosen the landing point (half swing).
// In the transitions only the moving foot's normal-force upper bound changes,
// linearly 90 -> 10 N before lift-off and 10 -> 90 N after touch-down.
// Between them a foot's bound is support_force_bound, so it steps to 90 N at
// a lift-off transition's start and back at a touch-down transition's end.
// A foot carries about 100 N in double support, so the QP's force on it steps
// too (Mercury: about 13 N, 6.5 N m of feed-forward torque; a swing's start
// steps it by 17-19 N m): the paper ramps the bounds "to avoid QP solution
// discontinuities", and the facts' 90 N end sits just below that load.
// Measured mild (a review's probe, 2026-12-21): with a continuous 400 -> 10 N
// ramp instead, 100 steps barely change (median landing error 0.0068 against
// 0.0074 m with the oracle, 0.0121 against 0.0113 with MoCap).
//
// Cadence. With the facts' script a step takes 0.01 + 0.03 + 0.33 + 0.03 =
// 0.40 s, 2.5 steps/s, not the paper's 2.7. The paper's own phase list
// (Sec. VI: double support -> contact transition -> swing -> double support)
// has one transition per step: 0.01 + 0.03 + 0.33 = 0.37 s = 2.70 steps/s,
// which is touchdown_transition = 0 here. Swings that end 0.03 s early on
// contact give the same 0.37 s with both transitions.
//
// Plain struct in, plain struct out; update() does not allocate.

#include <array>
#include <cstdint>

#include "control/side.hpp"

namespace pab::control {

enum class WalkPhase : std::uint8_t {
  JointInit,            // joint-position initialisation, not standing yet
  LiftUp,               // pushing up to the body height
  StandHold,            // standing at height, base held in x-y until release
  DoubleSupport,
  LiftOffTransition,    // moving foot unloads (bound 90 -> 10 N)
  Swing,                // single support, the moving foot in the air
  TouchDownTransition,  // moving foot loads (bound 10 -> 90 N)
};
const char* toString(WalkPhase phase);

struct StartupParams {
  double joint_init_duration = 1.3;        // s [facts]
  double lift_up_duration = 2.0;           // s [facts]
  double release_time = 4.5;               // s since start: virtual spring off, walking starts [facts]
  double lift_up_force_bound_start = 10.0;  // N, both feet [facts]
  double lift_up_force_bound_end = 200.0;   // N, both feet [facts]
};

struct WalkParams {
  double double_support_duration = 0.01;     // s [paper Table I, facts]
  double liftoff_transition_duration = 0.03;  // s [paper Table I, facts]
  double swing_duration = 0.33;              // s [paper Table I, facts]
  double touchdown_transition_duration = 0.03;  // s [facts]; 0 = the paper's phase list (2.7 steps/s)
  double transition_force_high = 90.0;       // N, moving foot's bound at the loaded end [facts]
  double transition_force_low = 10.0;        // N, moving foot's bound at the unloaded end [facts]
  // N, bound of a foot in full contact while walking. Not in the facts (they
  // give the ramps only). This default is the value the lift-up ramp ends at;
  // Mercury's robot file sets 400 N, twice its weight (walking_controller_params.cpp).
  // The moving foot's bound steps from it to 90 N when a lift-off transition
  // starts and from 90 N back to it when a touch-down transition ends.
  double support_force_bound = 200.0;
  // Fraction of the swing before which a closed contact switch is ignored.
  // Chosen 0.5: the landing target is planned at half swing; before it a
  // closed switch is lift-off chatter.
  double min_swing_fraction_for_contact = 0.5;
  Side first_swing = Side::Right;  // chosen; either works
};

struct StateMachineParams {
  StartupParams startup;
  WalkParams walk;
};

struct StateMachineInput {
  double time = 0.0;                            // s since the controller started
  std::array<bool, 2> contact_switch{};         // indexed by Side: right, left
};

struct FootContact {
  bool active = false;          // in the controller's contact list
  double normal_force_max = 0.0;  // N, upper bound on the normal reaction force
};

struct StateMachineOutput {
  WalkPhase phase = WalkPhase::JointInit;
  double phase_time = 0.0;      // s since the phase started
  double phase_duration = 0.0;  // s, nominal
  Side stance = Side::Left;     // supporting leg of the current (or next) step
  Side swing = Side::Right;     // moving leg of the current (or next) step
  std::array<FootContact, 2> feet{};  // indexed by Side
  int contact_count = 0;
  double swing_time = 0.0;      // s since lift-off (Swing only, else 0)
  double swing_duration = 0.0;  // s, nominal
  bool swing_started = false;   // first tick of a swing: build the trajectory
  bool plan_now = false;        // first tick at or past half swing: run the planner
  bool touched_down = false;    // the swing under way at the tick's start ended (every swing lasts at least one tick)
  bool swing_ended_early = false;  // ... because of the contact switch
  double lift_fraction = 0.0;   // cosine lift-up profile, 0 -> 1 (1 after lift-up)
  bool base_held = true;        // virtual x-y spring on the base (before release)
  long steps = 0;               // completed swings
};

class WalkingStateMachine {
 public:
  explicit WalkingStateMachine(const StateMachineParams& params = {});

  const StateMachineParams& params() const { return params_; }
  void reset();

  // Advances to in.time (non-decreasing) and returns the state at that time.
  const StateMachineOutput& update(const StateMachineInput& in);
  const StateMachineOutput& output() const { return out_; }

 private:
  double nominalDuration(WalkPhase phase) const;
  void enter(WalkPhase phase, double start_time);
  void fillContacts(double t);

  StateMachineParams params_;
  StateMachineOutput out_;
  WalkPhase phase_ = WalkPhase::JointInit;
  double phase_start_ = 0.0;
  Side swing_side_ = Side::Right;
  bool planned_ = false;
  long steps_ = 0;
};

}  // namespace pab::control
