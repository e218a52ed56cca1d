#include "planner/step_map.hpp"

#include <cmath>

namespace pab::planner {

StepMap makeStepMap(const StepMapParams& params) {
  const double w = params.omega;
  const double ch = std::cosh(w * params.step_period);
  const double sh = std::sinh(w * params.step_period);
  StepMap map;
  map.A << ch, sh / w, w * sh, ch;
  map.B << 1.0 - ch, -w * sh;
  map.K << 1.0 + params.kappa, 1.0 / (std::tanh(w * params.t_prime) * w);
  map.A_c = map.A + map.B * map.K;
  map.A_cc = map.A_c * map.A_c;
  return map;
}

Eigen::Vector2d stepWithErrors(const StepMap& map, const Eigen::Vector2d& x,
                               const Eigen::Vector2d& delta, double eta) {
  const double p = map.K.dot(x + delta);
  return map.A * x + map.B * (p + eta);
}

}  // namespace pab::planner
