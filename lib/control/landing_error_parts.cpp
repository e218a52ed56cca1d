#include "control/landing_error_parts.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "model/configuration.hpp"
#include "model/kinematics.hpp"

namespace pab::control {

LandingErrorDecomposition::LandingErrorDecomposition(const model::Model& model)
    : model_(model), data_(model), q_(Eigen::VectorXd::Zero(model.nq)), leg_(Eigen::VectorXd::Zero(model.nj)) {}

Eigen::Vector2d LandingErrorDecomposition::footWith(const ResolvedLeg& leg,
                                                    const Eigen::Ref<const Eigen::VectorXd>& joints, bool upright) {
  for (std::size_t k = 0; k < leg.joints.size(); ++k) q_[7 + leg.joints[k]] = joints[static_cast<Eigen::Index>(k)];
  if (upright) {
    // q = [p, quat w x y z, joints]: keep the heading, drop roll and pitch.
    const Eigen::Matrix3d R = model::baseOrientation(q_).toRotationMatrix();
    const Eigen::Quaterniond heading(Eigen::AngleAxisd(std::atan2(R(1, 0), R(0, 0)), Eigen::Vector3d::UnitZ()));
    q_.segment<4>(3) << heading.w(), heading.x(), heading.y(), heading.z();
  }
  model::forwardKinematics(model_, data_, q_);
  return footPosition(data_, leg).head<2>();
}

LandingErrorParts LandingErrorDecomposition::compute(const ResolvedLeg& leg, const Eigen::VectorXd& q_estimate,
                                                     const Eigen::Vector2d& planned,
                                                     const Eigen::Vector2d& estimated_foot,
                                                     const Eigen::Ref<const Eigen::VectorXd>& final_joints,
                                                     const Eigen::Ref<const Eigen::VectorXd>& tilt_correction,
                                                     const Eigen::Ref<const Eigen::VectorXd>& commanded) {
  const auto n = static_cast<Eigen::Index>(leg.joints.size());
  q_ = q_estimate;
  const Eigen::Vector2d last_command = footWith(leg, commanded, false);
  leg_.head(n) = final_joints + tilt_correction;
  const Eigen::Vector2d final_corrected = footWith(leg, leg_.head(n), false);
  const Eigen::Vector2d final_upright = footWith(leg, final_joints, true);
  LandingErrorParts parts;
  parts.base_prediction = planned - final_upright;
  parts.tilt = final_upright - final_corrected;
  parts.unfinished_swing = final_corrected - last_command;
  parts.tracking = last_command - estimated_foot;
  return parts;
}

}  // namespace pab::control
