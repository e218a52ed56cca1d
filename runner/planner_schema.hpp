#pragma once
// Field lists (config/describe.hpp) for the planner's parameter structs, which
// live in lib/planner and stay free of YAML. Found by argument-dependent
// lookup, so the loader, `pab show` and the schema table treat them like any
// other section. Defaults are the planner's own (paper Table I, facts file).

#include "config/describe.hpp"
#include "planner/lip_planner.hpp"
#include "planner/uncertainty.hpp"

namespace pab::planner {

template <class V>
void describe(V& v, StepLimits& s) {
  v.field("x_min", s.x_min, {.unit = "m", .doc = "most backward landing relative to the stance foot (facts file)", .min = -2.0, .max = 2.0});
  v.field("x_max", s.x_max, {.unit = "m", .doc = "most forward landing relative to the stance foot (facts file)", .min = -2.0, .max = 2.0});
  v.field("y_min", s.y_min, {.unit = "m", .doc = "least lateral distance toward the swing side (facts file)", .min = 0.0, .max = 2.0});
  v.field("y_max", s.y_max, {.unit = "m", .doc = "most lateral distance toward the swing side (facts file)", .min = 0.0, .max = 2.0});
  v.field("max_com_velocity", s.max_com_velocity, {.unit = "m/s", .doc = "predicted switching velocity clamp (facts file)", .min = 0.0, .max = 20.0, .min_exclusive = true});
}

template <class V>
void describe(V& v, LipPlannerParams& p) {
  v.field("gravity", p.gravity, {.unit = "m/s^2", .doc = "gravitational acceleration", .min = 0.0, .max = 100.0, .min_exclusive = true});
  v.field("height", p.height, {.unit = "m", .doc = "constant CoM height h of the LIP (the robot's walking height; Mercury: 0.89 m, facts file)", .min = 0.0, .max = 5.0, .min_exclusive = true});
  v.field("t_prime", p.t_prime, {.unit = "s", .doc = "velocity-reversal time t' (x, y), paper Table I", .min = 0.0, .max = 5.0, .min_exclusive = true});
  v.field("kappa", p.kappa, {.unit = "", .doc = "bias toward the target (x, y), paper Table I (Eq. 16 sign)", .min = -10.0, .max = 10.0});
  v.field("target", p.target, {.unit = "m", .doc = "world point the robot balances around (x, y)", .min = -100.0, .max = 100.0});
  v.field("limits", p.limits, {.doc = "kinematic step limits relative to the stance foot"});
}

template <class V>
void describe(V& v, UncertaintyParams& p) {
  v.field("gravity", p.gravity, {.unit = "m/s^2", .doc = "gravitational acceleration", .min = 0.0, .max = 100.0, .min_exclusive = true});
  v.field("height", p.height, {.unit = "m", .doc = "CoM height (facts file, Mercury)", .min = 0.0, .max = 5.0, .min_exclusive = true});
  v.field("t_prime", p.t_prime, {.unit = "s", .doc = "velocity-reversal time t', paper Table I", .min = 0.0, .max = 5.0, .min_exclusive = true});
  v.field("kappa", p.kappa, {.unit = "", .doc = "bias toward the origin, paper Table I (lateral axis)", .min = -10.0, .max = 10.0});
  v.field("step_period", p.step_period, {.unit = "s", .doc = "time between foot switches T (swing duration, facts file)", .min = 0.0, .max = 5.0, .min_exclusive = true});
  v.field("step_limit", p.step_limit, {.unit = "m", .doc = "step size limit, paper Sec. IV-B assumption 1", .min = 0.0, .max = 5.0, .min_exclusive = true});
}

}  // namespace pab::planner
