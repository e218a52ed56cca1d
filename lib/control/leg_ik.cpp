#include "control/leg_ik.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>

#include "model/jacobians.hpp"
#include "model/kinematics.hpp"

namespace pab::control {

namespace {
int legSize(const ResolvedBiped& b, Side s) { return static_cast<int>(b.leg(s).joints.size()); }
}  // namespace

LegIk::LegIk(const model::Model& model, const BipedDefinition& biped, const LegIkParams& params)
    : model_(model),
      data_(model),
      biped_(resolve(model, biped)),
      params_(params),
      q_(Eigen::VectorXd::Zero(model.nq)),
      J_(3, model.nv),
      J_leg_(3, std::max(legSize(biped_, Side::Right), legSize(biped_, Side::Left))),
      pinv_right_(3, legSize(biped_, Side::Right)),
      pinv_left_(3, legSize(biped_, Side::Left)),
      step_(J_leg_.cols()) {
  for (Side s : kSides) {
    if (biped_.leg(s).type != ContactType::kPoint) {
      throw std::invalid_argument("LegIk: only point feet are supported (6-D foot pose IK not implemented)");
    }
  }
}

LegIkResult LegIk::solve(Side side, const Eigen::Vector3d& base_position, double base_yaw,
                         const Eigen::Vector3d& foot_target, const Eigen::Ref<const Eigen::VectorXd>& guess_joints,
                         Eigen::Ref<Eigen::VectorXd> leg_joints) {
  const ResolvedLeg& leg = biped_.leg(side);
  const auto n = static_cast<Eigen::Index>(leg.joints.size());
  PseudoInverse& pinv = side == Side::Right ? pinv_right_ : pinv_left_;
  auto J_leg = J_leg_.leftCols(n);
  auto step = step_.head(n);

  q_.head<3>() = base_position;
  const Eigen::Quaterniond upright(Eigen::AngleAxisd(base_yaw, Eigen::Vector3d::UnitZ()));
  q_.segment<4>(3) << upright.w(), upright.x(), upright.y(), upright.z();
  q_.tail(model_.nj) = guess_joints;

  LegIkResult result;
  for (result.iterations = 0;; ++result.iterations) {
    model::forwardKinematics(model_, data_, q_);
    const Eigen::Vector3d error = foot_target - footPosition(data_, leg);
    result.error = error.norm();
    if (result.error <= params_.tolerance) {
      result.converged = true;
      break;
    }
    if (result.iterations == params_.max_iterations) break;
    model::pointJacobian(model_, data_, leg.foot_frame, leg.point_in_frame, J_);
    for (Eigen::Index k = 0; k < n; ++k) J_leg.col(k) = J_.col(6 + leg.joints[static_cast<std::size_t>(k)]);
    pinv.compute(J_leg, params_.threshold);
    step.noalias() = pinv.result() * error;
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > params_.max_step) step *= params_.max_step / largest;
    for (Eigen::Index k = 0; k < n; ++k) q_[7 + leg.joints[static_cast<std::size_t>(k)]] += step[k];
  }

  result.within_limits = true;
  for (Eigen::Index k = 0; k < n; ++k) {
    const int j = leg.joints[static_cast<std::size_t>(k)];
    leg_joints[k] = q_[7 + j];
    const model::Joint& joint = model_.joints[static_cast<std::size_t>(j)];
    if (leg_joints[k] < joint.lowerLimit || leg_joints[k] > joint.upperLimit) result.within_limits = false;
  }
  return result;
}

}  // namespace pab::control
