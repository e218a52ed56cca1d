#pragma once
// LIP velocity-reversal footstep planner (paper Sec. IV-A, Eq. 11-18).
//
// The CoM is a linear inverted pendulum on a constant-height plane,
//   xddot = omega^2 (x - p),  omega = sqrt(g / h)                  (Eq. 11)
// independently in x and y. At mid swing the planner predicts the CoM state at
// the coming foot switch with the closed-form solution and places the new foot
// so that the CoM velocity reverses t' after the switch, biased toward the
// target by kappa (Eq. 16). The result is clipped to the kinematic step limits
// relative to the stance foot.
//
// Everything here is fixed-size Eigen and allocation free: planLanding() is
// called from the control tick.

#include <array>

#include <Eigen/Core>

#include "common/input_error.hpp"

namespace pab::planner {

// Which leg swings (lands next). Lateral limits are sign-aware per side so the
// legs never cross: a left swing foot lands to the left (+y) of the stance foot.
enum class SwingSide { Left, Right };

// Kinematic limits of the landing location relative to the stance foot, in the
// world-aligned frame. Source: facts file ("Planner"), the authors' release.
struct StepLimits {
  double x_min = -0.35;  // [m] most backward landing relative to the stance foot
  double x_max = 0.35;   // [m] most forward landing relative to the stance foot
  double y_min = 0.08;   // [m] least lateral distance, measured toward the swing side
  double y_max = 0.45;   // [m] most lateral distance, measured toward the swing side
  // [m/s] the predicted switching velocity is clamped to +-this per axis before
  // the landing formula, so a wild estimate cannot ask for an absurd step.
  double max_com_velocity = 1.3;
};

struct LipPlannerParams {
  double gravity = 9.81;  // [m/s^2] standard gravity
  double height = 0.89;   // [m] constant CoM height h (facts: Mercury body height)
  // [s] time after the switch at which the CoM velocity reaches zero, (x, y).
  // Source: paper Table I.
  Eigen::Vector2d t_prime{0.18, 0.18};
  // [-] bias toward `target`, (x, y). Source: paper Table I. Sign convention of
  // Eq. 16: p = x + coth(omega t')/omega * xdot + kappa (x - target), so a
  // positive kappa puts the foot further out and the CoM swings back toward the
  // target. The release wrote the same term as kappa_r (target - x), i.e.
  // kappa_r = -kappa; its value -0.2 corresponds to kappa = +0.2 here (Table I
  // gives 0.12 / 0.09, which we use).
  Eigen::Vector2d kappa{0.12, 0.09};
  // [m] world point the robot balances around (the paper's origin of x).
  Eigen::Vector2d target{0.0, 0.0};
  StepLimits limits;

  double omega() const;  // [1/s] sqrt(gravity / height)
};

// Throws pab::InputError (at `where`) unless gravity, height, t' > 0, the step
// limits are ordered (x_min < x_max, 0 <= y_min < y_max) and the velocity limit
// is positive. Values may come from a robot YAML, hence the location.
void validate(const LipPlannerParams& params, const SourceLocation& where);

// CoM state on the LIP plane, both axes at once (x, y).
struct LipState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // [m] world
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s] world
};

// Closed-form solution of Eq. 11 over dt around a fixed foot (x and y alike):
//   x(t) - p = (x0 - p) cosh(w t) + xdot0 / w sinh(w t).
LipState propagateLip(const LipState& state, const Eigen::Vector2d& foot, double omega,
                      double dt);

// Eq. 16 for one axis, without limits: the landing location that reverses the
// CoM velocity t' after the switch from (position, velocity), plus the kappa
// bias toward `target`.
double velocityReversalLanding(double position, double velocity, double omega,
                               double t_prime, double kappa, double target);

struct LandingPlan {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // [m] world landing location (x, y)
  std::array<bool, 2> clipped{false, false};  // step limit active, per axis (x, y)
  // The unclipped step went past the outer limits (x below x_min or above
  // x_max, y beyond y_max): the leg cannot reach what the velocity reversal
  // asks for. The inner lateral limit y_min (feet apart) does not count.
  std::array<bool, 2> beyond_reach{false, false};
  std::array<bool, 2> velocity_clipped{false, false};  // velocity limit active, per axis
  Eigen::Vector2d predicted_switch_pos = Eigen::Vector2d::Zero();  // [m] CoM at the switch
  Eigen::Vector2d predicted_switch_vel = Eigen::Vector2d::Zero();  // [m/s] CoM at the switch
};

// Plans the landing location of the swing foot (`swing_side`) from the CoM state
// now, the stance foot, and the time left until the foot switch [s, >= 0].
LandingPlan planLanding(const LipPlannerParams& params, const Eigen::Vector2d& com_pos,
                        const Eigen::Vector2d& com_vel, const Eigen::Vector2d& stance_foot,
                        double time_to_switch, SwingSide swing_side);

}  // namespace pab::planner
