#include "control/leg_ik.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>

#include "model/jacobians.hpp"
#include "model/kinematics.hpp"

namespace pab::control {

namespace {
int legSize(const ResolvedBiped& b, Side s) { return static_cast<int>(b.leg(s).joints.size()); }
int maxRows(const ResolvedBiped& b) {
  return std::max(b.leg(Side::Right).contactRows(), b.leg(Side::Left).contactRows());
}
}  // namespace

LegIk::LegIk(const model::Model& model, const BipedDefinition& biped, const LegIkParams& params)
    : model_(model),
      data_(model),
      biped_(resolve(model, biped)),
      params_(params),
      q_(Eigen::VectorXd::Zero(model.nq)),
      J_(maxRows(biped_), model.nv),
      J_leg_(maxRows(biped_), std::max(legSize(biped_, Side::Right), legSize(biped_, Side::Left))),
      pinv_right_(biped_.leg(Side::Right).contactRows(), legSize(biped_, Side::Right)),
      pinv_left_(biped_.leg(Side::Left).contactRows(), legSize(biped_, Side::Left)),
      step_(J_leg_.cols()) {}

LegIkResult LegIk::solve(Side side, const Eigen::Vector3d& base_position, double base_yaw,
                         const Eigen::Vector3d& foot_target, const Eigen::Ref<const Eigen::VectorXd>& guess_joints,
                         Eigen::Ref<Eigen::VectorXd> leg_joints) {
  const ResolvedLeg& leg = biped_.leg(side);
  PseudoInverse& pinv = side == Side::Right ? pinv_right_ : pinv_left_;
  placeBase(base_position, base_yaw, guess_joints);
  LegIkResult result;
  if (leg.type == ContactType::kPoint) {
    solvePoint(leg, pinv, foot_target, result);
  } else {
    const Eigen::Matrix3d level = Eigen::AngleAxisd(base_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    solveSurface(leg, pinv, foot_target, level, result);
  }
  readLeg(leg, leg_joints, result);
  return result;
}

LegIkResult LegIk::solve(Side side, const Eigen::Vector3d& base_position, double base_yaw,
                         const Eigen::Vector3d& foot_target, const Eigen::Matrix3d& foot_rotation,
                         const Eigen::Ref<const Eigen::VectorXd>& guess_joints, Eigen::Ref<Eigen::VectorXd> leg_joints) {
  const ResolvedLeg& leg = biped_.leg(side);
  if (leg.type != ContactType::kSurface) {
    throw std::invalid_argument("LegIk: a foot rotation target needs a surface foot");
  }
  PseudoInverse& pinv = side == Side::Right ? pinv_right_ : pinv_left_;
  placeBase(base_position, base_yaw, guess_joints);
  LegIkResult result;
  solveSurface(leg, pinv, foot_target, foot_rotation, result);
  readLeg(leg, leg_joints, result);
  return result;
}

LegIkResult LegIk::holdFootUnderTilt(Side side, const Eigen::Matrix3d& tilt,
                                     const Eigen::Ref<const Eigen::VectorXd>& guess_joints,
                                     Eigen::Ref<Eigen::VectorXd> leg_joints) {
  const ResolvedLeg& leg = biped_.leg(side);
  PseudoInverse& pinv = side == Side::Right ? pinv_right_ : pinv_left_;
  placeBase(Eigen::Vector3d::Zero(), 0.0, guess_joints);
  for (std::size_t k = 0; k < leg.joints.size(); ++k) q_[7 + leg.joints[k]] = leg_joints[static_cast<Eigen::Index>(k)];
  model::forwardKinematics(model_, data_, q_);
  const Eigen::Vector3d target = leg.type == ContactType::kPoint ? footPosition(data_, leg)
                                                                 : model::framePosition(data_, leg.foot_frame);
  const Eigen::Matrix3d target_rotation = model::frameRotation(data_, leg.foot_frame);
  const Eigen::Quaterniond tilted(tilt);
  q_.segment<4>(3) << tilted.w(), tilted.x(), tilted.y(), tilted.z();
  LegIkResult result;
  if (leg.type == ContactType::kPoint)
    solvePoint(leg, pinv, target, result);
  else
    solveSurface(leg, pinv, target, target_rotation, result);
  readLeg(leg, leg_joints, result);
  return result;
}

void LegIk::placeBase(const Eigen::Vector3d& base_position, double base_yaw,
                      const Eigen::Ref<const Eigen::VectorXd>& guess_joints) {
  q_.head<3>() = base_position;
  const Eigen::Quaterniond upright(Eigen::AngleAxisd(base_yaw, Eigen::Vector3d::UnitZ()));
  q_.segment<4>(3) << upright.w(), upright.x(), upright.y(), upright.z();
  q_.tail(model_.nj) = guess_joints;
}

void LegIk::solvePoint(const ResolvedLeg& leg, PseudoInverse& pinv, const Eigen::Vector3d& foot_target,
                       LegIkResult& result) {
  const auto n = static_cast<Eigen::Index>(leg.joints.size());
  auto J = J_.topRows(3);
  auto J_leg = J_leg_.topLeftCorner(3, n);
  auto step = step_.head(n);
  for (result.iterations = 0;; ++result.iterations) {
    model::forwardKinematics(model_, data_, q_);
    const Eigen::Vector3d error = foot_target - footPosition(data_, leg);
    result.error = error.norm();
    if (result.error <= params_.tolerance) {
      result.converged = true;
      break;
    }
    if (result.iterations == params_.max_iterations) break;
    model::pointJacobian(model_, data_, leg.foot_frame, leg.point_in_frame, J);
    for (Eigen::Index k = 0; k < n; ++k) J_leg.col(k) = J.col(6 + leg.joints[static_cast<std::size_t>(k)]);
    pinv.compute(J_leg, params_.threshold);
    step.noalias() = pinv.result() * error;
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > params_.max_step) step *= params_.max_step / largest;
    for (Eigen::Index k = 0; k < n; ++k) q_[7 + leg.joints[static_cast<std::size_t>(k)]] += step[k];
  }
}

void LegIk::solveSurface(const ResolvedLeg& leg, PseudoInverse& pinv, const Eigen::Vector3d& foot_target,
                         const Eigen::Matrix3d& foot_rotation, LegIkResult& result) {
  const auto n = static_cast<Eigen::Index>(leg.joints.size());
  auto J_leg = J_leg_.topLeftCorner(6, n);
  auto step = step_.head(n);
  Eigen::Matrix<double, 6, 1> error;  // [position (m); rotation vector (rad)], world
  for (result.iterations = 0;; ++result.iterations) {
    model::forwardKinematics(model_, data_, q_);
    error.head<3>() = foot_target - model::framePosition(data_, leg.foot_frame);
    const Eigen::AngleAxisd rotation(foot_rotation * model::frameRotation(data_, leg.foot_frame).transpose());
    error.tail<3>() = rotation.angle() * rotation.axis();
    result.error = error.head<3>().norm();
    result.orientation_error = std::abs(rotation.angle());
    if (result.error <= params_.tolerance && result.orientation_error <= params_.orientation_tolerance) {
      result.converged = true;
      break;
    }
    if (result.iterations == params_.max_iterations) break;
    model::frameJacobian(model_, data_, leg.foot_frame, J_);
    for (Eigen::Index k = 0; k < n; ++k) J_leg.col(k) = J_.col(6 + leg.joints[static_cast<std::size_t>(k)]);
    pinv.compute(J_leg, params_.threshold);
    step.noalias() = pinv.result() * error;
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > params_.max_step) step *= params_.max_step / largest;
    for (Eigen::Index k = 0; k < n; ++k) q_[7 + leg.joints[static_cast<std::size_t>(k)]] += step[k];
  }
}

void LegIk::readLeg(const ResolvedLeg& leg, Eigen::Ref<Eigen::VectorXd> leg_joints, LegIkResult& result) const {
  const auto n = static_cast<Eigen::Index>(leg.joints.size());
  result.within_limits = true;
  for (Eigen::Index k = 0; k < n; ++k) {
    const int j = leg.joints[static_cast<std::size_t>(k)];
    leg_joints[k] = q_[7 + j];
    const model::Joint& joint = model_.joints[static_cast<std::size_t>(j)];
    if (leg_joints[k] < joint.lowerLimit || leg_joints[k] > joint.upperLimit) result.within_limits = false;
  }
}

}  // namespace pab::control
