// Walking state machine: start-up schedule, phase durations, early swing
// termination, force-bound ramps, the plan signal and the cadence, all by
// stepping it at the controller rate and comparing with the schedule computed
// by hand from the facts' durations.
#include "control/walking_state_machine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "support/allocation_counter.hpp"

namespace pab::control {
namespace {

constexpr double kDt = 1.0 / 1500.0;  // Mercury controller rate [facts]

struct Transition {
  double time;
  WalkPhase phase;
};

// Runs the machine at kDt from 0 to t_end; contact(t, out) gives the switches.
template <class ContactFn>
std::vector<Transition> run(WalkingStateMachine& sm, double t_end, ContactFn contact) {
  std::vector<Transition> log;
  WalkPhase last = sm.output().phase;
  StateMachineInput in;
  for (long k = 0; k * kDt <= t_end; ++k) {
    in.time = k * kDt;
    in.contact_switch = contact(in.time, sm.output());
    const StateMachineOutput& out = sm.update(in);
    if (out.phase != last || k == 0) log.push_back({in.time, out.phase});
    last = out.phase;
  }
  return log;
}

std::array<bool, 2> noContact(double, const StateMachineOutput&) { return {false, false}; }

TEST(WalkingStateMachine, StartupSchedule) {
  WalkingStateMachine sm;
  const auto log = run(sm, 4.6, noContact);
  ASSERT_GE(log.size(), 5u);
  EXPECT_EQ(log[0].phase, WalkPhase::JointInit);
  EXPECT_EQ(log[1].phase, WalkPhase::LiftUp);
  EXPECT_NEAR(log[1].time, 1.3, kDt);
  EXPECT_EQ(log[2].phase, WalkPhase::StandHold);
  EXPECT_NEAR(log[2].time, 3.3, kDt);
  EXPECT_EQ(log[3].phase, WalkPhase::DoubleSupport);
  EXPECT_NEAR(log[3].time, 4.5, kDt);
  EXPECT_EQ(log[4].phase, WalkPhase::LiftOffTransition);
  EXPECT_NEAR(log[4].time, 4.51, kDt);
}

TEST(WalkingStateMachine, LiftUpProfileAndForceRampAtEndpointsAndMidpoint) {
  WalkingStateMachine sm;
  auto at = [&](double t) { return sm.update({t, {true, true}}); };
  StateMachineOutput o = at(1.0);
  EXPECT_EQ(o.lift_fraction, 0.0);
  EXPECT_EQ(o.feet[0].normal_force_max, 10.0);
  o = at(1.3);  // lift-up starts
  EXPECT_EQ(o.phase, WalkPhase::LiftUp);
  EXPECT_NEAR(o.lift_fraction, 0.0, 1e-12);
  EXPECT_NEAR(o.feet[0].normal_force_max, 10.0, 1e-9);
  o = at(2.3);  // midpoint: cosine profile 0.5, bound (10 + 200) / 2
  EXPECT_NEAR(o.lift_fraction, 0.5, 1e-12);
  EXPECT_NEAR(o.feet[0].normal_force_max, 105.0, 1e-9);
  EXPECT_NEAR(o.feet[1].normal_force_max, 105.0, 1e-9);
  WalkingStateMachine sm2;  // time only goes forward: a fresh machine for the quarter point
  o = sm2.update({1.8, {true, true}});
  EXPECT_NEAR(o.lift_fraction, 0.5 * (1 - std::cos(std::numbers::pi * 0.25)), 1e-12);
  EXPECT_NEAR(o.feet[0].normal_force_max, 10.0 + 190.0 * 0.25, 1e-9);
  o = sm2.update({3.3 - 1e-9, {true, true}});
  EXPECT_NEAR(o.lift_fraction, 1.0, 1e-12);
  EXPECT_NEAR(o.feet[0].normal_force_max, 200.0, 1e-6);
  o = sm2.update({4.0, {true, true}});
  EXPECT_EQ(o.phase, WalkPhase::StandHold);
  EXPECT_TRUE(o.base_held);
  o = sm2.update({4.5, {true, true}});
  EXPECT_FALSE(o.base_held);
  EXPECT_EQ(o.contact_count, 2);
}

TEST(WalkingStateMachine, WalkingPhaseDurationsAndAlternation) {
  WalkingStateMachine sm;
  const auto log = run(sm, 4.5 + 3 * 0.4 + 0.001, noContact);
  // From the release: DS 0.01, lift-off 0.03, swing 0.33, touch-down 0.03.
  ASSERT_GE(log.size(), 3u + 12u) << "three start-up phases, then four per step";
  std::vector<Transition> walk(log.begin() + 3, log.end());
  const double durations[4] = {0.01, 0.03, 0.33, 0.03};
  const WalkPhase phases[4] = {WalkPhase::DoubleSupport, WalkPhase::LiftOffTransition, WalkPhase::Swing,
                               WalkPhase::TouchDownTransition};
  double t = 4.5;
  for (std::size_t i = 0; i + 1 < walk.size(); ++i) {
    EXPECT_EQ(walk[i].phase, phases[i % 4]) << i;
    EXPECT_NEAR(walk[i].time, t, kDt) << i;
    EXPECT_NEAR(walk[i + 1].time - walk[i].time, durations[i % 4], kDt + 1e-12) << i;
    t += durations[i % 4];
  }
  EXPECT_EQ(sm.output().steps, 3);
}

TEST(WalkingStateMachine, StanceAndSwingAlternateAndContactListFollows) {
  WalkingStateMachine sm;
  StateMachineOutput o = sm.update({4.5 + 0.01 + 0.03 + 0.1, {false, true}});  // first swing
  EXPECT_EQ(o.phase, WalkPhase::Swing);
  EXPECT_EQ(o.swing, Side::Right);  // first_swing default
  EXPECT_EQ(o.stance, Side::Left);
  EXPECT_FALSE(o.feet[index(Side::Right)].active);
  EXPECT_TRUE(o.feet[index(Side::Left)].active);
  EXPECT_EQ(o.contact_count, 1);
  EXPECT_EQ(o.feet[index(Side::Left)].normal_force_max, 200.0);
  o = sm.update({4.5 + 0.4 + 0.01 + 0.03 + 0.1, {true, false}});  // second swing
  EXPECT_EQ(o.phase, WalkPhase::Swing);
  EXPECT_EQ(o.swing, Side::Left);
  EXPECT_FALSE(o.feet[index(Side::Left)].active);
  EXPECT_TRUE(o.feet[index(Side::Right)].active);
}

TEST(WalkingStateMachine, TransitionRampsOnlyTheMovingFoot) {
  const double t_lo = 4.51, t_sw = 4.54, t_td = 4.87;  // lift-off, swing, touch-down starts
  struct Probe {
    double t, moving, support;
  };
  const Probe lift_off[] = {
      {t_lo, 90.0, 200.0}, {t_lo + 0.015, 50.0, 200.0}, {t_lo + 0.0225, 30.0, 200.0}, {t_sw - 1e-9, 10.0, 200.0}};
  const Probe touch_down[] = {{t_td, 10.0, 200.0}, {t_td + 0.015, 50.0, 200.0}, {t_td + 0.03 - 1e-9, 90.0, 200.0}};
  WalkingStateMachine sm;
  const auto check = [&sm](const Probe& p) {
    const StateMachineOutput& o = sm.update({p.t, {true, true}});
    ASSERT_NE(o.phase, WalkPhase::Swing) << p.t;
    EXPECT_NEAR(o.feet[index(o.swing)].normal_force_max, p.moving, 1e-5) << p.t;
    EXPECT_NEAR(o.feet[index(o.stance)].normal_force_max, p.support, 1e-12) << p.t;
    EXPECT_EQ(o.contact_count, 2);
  };
  for (const Probe& p : lift_off) check(p);
  // A tick in the swing (every swing has one): only the support foot is listed.
  const StateMachineOutput& o = sm.update({t_sw + 0.1, {false, false}});
  ASSERT_EQ(o.phase, WalkPhase::Swing);
  EXPECT_EQ(o.contact_count, 1);
  for (const Probe& p : touch_down) check(p);
}

TEST(WalkingStateMachine, PlanSignalOnceAtHalfSwing) {
  WalkingStateMachine sm;
  std::vector<double> plan_times, start_times;
  StateMachineInput in;
  for (long k = 0; k * kDt < 4.5 + 2 * 0.4; ++k) {
    in.time = k * kDt;
    const StateMachineOutput& o = sm.update(in);
    if (o.plan_now) {
      plan_times.push_back(in.time);
      EXPECT_GE(o.swing_time, 0.165 - 1e-12);
      EXPECT_LT(o.swing_time, 0.165 + kDt);
    }
    if (o.swing_started) start_times.push_back(in.time);
  }
  ASSERT_EQ(plan_times.size(), 2u);
  ASSERT_EQ(start_times.size(), 2u);
  EXPECT_NEAR(plan_times[0], 4.54 + 0.165, kDt);
  EXPECT_NEAR(plan_times[1], 4.94 + 0.165, kDt);
}

TEST(WalkingStateMachine, SwingEndsEarlyOnContactOnlyAfterTheMinimumFraction) {
  WalkingStateMachine sm;
  const double t_sw = 4.54;
  // Switch closed in the first half (lift-off chatter): ignored.
  StateMachineOutput o = sm.update({t_sw + 0.05, {true, true}});
  EXPECT_EQ(o.phase, WalkPhase::Swing);
  EXPECT_FALSE(o.touched_down);
  o = sm.update({t_sw + 0.2, {false, true}});
  EXPECT_EQ(o.phase, WalkPhase::Swing);
  // Closed at 0.25 s of 0.33: the swing ends now, the touch-down ramp starts here.
  o = sm.update({t_sw + 0.25, {true, true}});
  EXPECT_EQ(o.phase, WalkPhase::TouchDownTransition);
  EXPECT_TRUE(o.touched_down);
  EXPECT_TRUE(o.swing_ended_early);
  EXPECT_EQ(o.steps, 1);
  EXPECT_NEAR(o.feet[index(o.swing)].normal_force_max, 10.0, 1e-12);
  o = sm.update({t_sw + 0.25 + 0.015, {true, true}});
  EXPECT_NEAR(o.feet[index(o.swing)].normal_force_max, 50.0, 1e-9);
  o = sm.update({t_sw + 0.25 + 0.03, {true, true}});
  EXPECT_EQ(o.phase, WalkPhase::DoubleSupport);
  EXPECT_EQ(o.swing, Side::Left);  // next step swings the other leg
}

// Ticks longer than a whole step (every phase but the swing of zero length,
// a swing shorter than a tick): each swing still has a tick of its own, so
// the controller builds every trajectory it records a touch-down of, and the
// touch-downs alternate legs and count one step each.
TEST(WalkingStateMachine, EverySwingHasATickOfItsOwnWhenTicksAreLongerThanSwings) {
  StateMachineParams p;
  p.walk.double_support_duration = 0.0;
  p.walk.liftoff_transition_duration = 0.0;
  p.walk.touchdown_transition_duration = 0.0;
  p.walk.swing_duration = 0.002;  // [s] a third of the 0.006 s tick below
  WalkingStateMachine sm(p);
  StateMachineInput in;
  Side swinging = Side::Left;
  bool under_way = false;
  long touch_downs = 0, starts = 0;
  for (long k = 0; k * 0.006 < 4.5 + 0.6; ++k) {
    in.time = k * 0.006;
    const StateMachineOutput& o = sm.update(in);
    if (o.touched_down) {
      EXPECT_TRUE(under_way) << "a touch-down of a swing that never had a tick, at " << in.time;
      ++touch_downs;
      under_way = false;
    }
    if (o.swing_started) {
      EXPECT_EQ(o.phase, WalkPhase::Swing) << "a swing that started and ended within the tick at " << in.time;
      if (starts > 0) {
        EXPECT_NE(o.swing, swinging);  // legs alternate
      }
      swinging = o.swing;
      under_way = true;
      ++starts;
    }
    EXPECT_EQ(o.steps, touch_downs);
  }
  EXPECT_GE(touch_downs, 90);  // 0.6 s of one swing per 6 ms tick, less the release's tick
}

double cadence(const StateMachineParams& params, double contact_after) {
  WalkingStateMachine sm(params);
  std::vector<double> touchdowns;
  StateMachineInput in;
  for (long k = 0; k * kDt < 4.5 + 12.0; ++k) {
    in.time = k * kDt;
    const StateMachineOutput& prev = sm.output();
    const bool closed = prev.phase == WalkPhase::Swing && prev.swing_time >= contact_after;
    in.contact_switch = {closed, closed};
    if (sm.update(in).touched_down) touchdowns.push_back(in.time);
  }
  // Steady state: average over the last 20 steps.
  const std::size_t n = touchdowns.size();
  EXPECT_GE(n, 21u) << "12 s of walking hold more than 20 steps";
  if (n < 21) return 0.0;
  return 20.0 / (touchdowns[n - 1] - touchdowns[n - 21]);
}

TEST(WalkingStateMachine, Cadence) {
  StateMachineParams facts;
  // The facts' script: 1 / (0.01 + 0.03 + 0.33 + 0.03) = 2.5 steps/s.
  EXPECT_NEAR(cadence(facts, 1.0), 2.5, 0.01);
  // The paper's phase list (one transition per step): 1 / 0.37 = 2.70 steps/s.
  StateMachineParams paper = facts;
  paper.walk.touchdown_transition_duration = 0.0;
  EXPECT_NEAR(cadence(paper, 1.0), 1.0 / 0.37, 0.01);
  EXPECT_NEAR(cadence(paper, 1.0), 2.7, 0.01);
  // The facts' script with contact 0.03 s before the nominal swing end: also 2.70.
  EXPECT_NEAR(cadence(facts, 0.30), 1.0 / 0.37, 0.01);
}

TEST(WalkingStateMachine, UpdateDoesNotAllocate) {
  WalkingStateMachine sm;
  StateMachineInput in;
  test::AllocationCounter counter;
  for (long k = 0; k * kDt < 6.0; ++k) {
    in.time = k * kDt;
    in.contact_switch = {k % 7 == 0, k % 5 == 0};
    sm.update(in);
  }
  EXPECT_EQ(counter.count(), 0);
}

TEST(WalkingStateMachine, RejectsInconsistentTiming) {
  StateMachineParams p;
  p.startup.release_time = 3.0;  // before lift-up ends (1.3 + 2.0)
  EXPECT_THROW(WalkingStateMachine{p}, std::invalid_argument);
  p = {};
  p.walk.swing_duration = 0.0;
  EXPECT_THROW(WalkingStateMachine{p}, std::invalid_argument);
}

}  // namespace
}  // namespace pab::control
