#include "planner/lip_planner.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace pab::planner {

double LipPlannerParams::omega() const { return std::sqrt(gravity / height); }

void validate(const LipPlannerParams& params, const SourceLocation& where) {
  auto require = [&](bool ok, const std::string& what) {
    if (!ok) throw InputError(where, what);
  };
  require(params.gravity > 0.0, "planner gravity must be > 0 m/s^2");
  require(params.height > 0.0, "planner CoM height must be > 0 m");
  require(params.t_prime.minCoeff() > 0.0, "planner t' must be > 0 s on both axes");
  require(params.kappa.allFinite(), "planner kappa must be finite");
  const StepLimits& l = params.limits;
  require(l.x_min < l.x_max, "step limits need x_min < x_max");
  require(l.y_min >= 0.0 && l.y_min < l.y_max,
          "lateral step limits are magnitudes toward the swing side: need 0 <= y_min < y_max");
  require(l.max_com_velocity > 0.0, "planner CoM velocity limit must be > 0 m/s");
}

LipState propagateLip(const LipState& state, const Eigen::Vector2d& foot, double omega,
                      double dt) {
  const double ch = std::cosh(omega * dt);
  const double sh = std::sinh(omega * dt);
  const Eigen::Vector2d offset = state.position - foot;
  LipState next;
  next.position = foot + ch * offset + (sh / omega) * state.velocity;
  next.velocity = (omega * sh) * offset + ch * state.velocity;
  return next;
}

double velocityReversalLanding(double position, double velocity, double omega,
                               double t_prime, double kappa, double target) {
  // Eq. 15 solved for p: the velocity row of the closed-form solution is zero at t'.
  const double coth = 1.0 / std::tanh(omega * t_prime);
  return position + coth / omega * velocity + kappa * (position - target);
}

LandingPlan planLanding(const LipPlannerParams& params, const Eigen::Vector2d& com_pos,
                        const Eigen::Vector2d& com_vel, const Eigen::Vector2d& stance_foot,
                        double time_to_switch, SwingSide swing_side) {
  const double omega = params.omega();
  const LipState at_switch =
      propagateLip({com_pos, com_vel}, stance_foot, omega, std::max(time_to_switch, 0.0));

  LandingPlan plan;
  plan.predicted_switch_pos = at_switch.position;
  plan.predicted_switch_vel = at_switch.velocity;

  const StepLimits& lim = params.limits;
  // Lateral limits are magnitudes toward the swing side: side = +1 maps them to
  // [y_min, y_max], side = -1 to [-y_max, -y_min]. Along the world axes, as
  // the paper plans x and y apart: they are the leg's range while the heading
  // stays near world x (case 2's yaw stays within 4 mrad over 50 steps).
  // A robot that turns would need them in its heading frame.
  const double side = swing_side == SwingSide::Left ? 1.0 : -1.0;
  const std::array<double, 2> lo{lim.x_min, lim.y_min};
  const std::array<double, 2> hi{lim.x_max, lim.y_max};
  const std::array<double, 2> sign{1.0, side};

  for (int axis = 0; axis < 2; ++axis) {
    const double v = at_switch.velocity[axis];
    const double v_used = std::clamp(v, -lim.max_com_velocity, lim.max_com_velocity);
    plan.velocity_clipped[axis] = v_used != v;
    const double p =
        velocityReversalLanding(at_switch.position[axis], v_used, omega, params.t_prime[axis],
                                params.kappa[axis], params.target[axis]);
    const double step = sign[axis] * (p - stance_foot[axis]);
    const double step_clipped = std::clamp(step, lo[axis], hi[axis]);
    plan.clipped[axis] = step_clipped != step;
    plan.beyond_reach[axis] = step > hi[axis] || (axis == 0 && step < lo[axis]);
    plan.position[axis] = stance_foot[axis] + sign[axis] * step_clipped;
  }
  return plan;
}

}  // namespace pab::planner
