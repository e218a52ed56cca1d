#include "control/biped.hpp"

#include "model/jacobians.hpp"
#include "model/kinematics.hpp"

namespace pab::control {

BipedDefinition mercuryBiped() {
  BipedDefinition b;
  b.base_frame = "body";
  b.legs[index(Side::Right)] = {{"r_abduction", "r_hip", "r_knee"}, {"r_foot"}, "r_abduction", "r_hip"};
  b.legs[index(Side::Left)] = {{"l_abduction", "l_hip", "l_knee"}, {"l_foot"}, "l_abduction", "l_hip"};
  return b;
}

ResolvedBiped resolve(const model::Model& model, const BipedDefinition& biped) {
  ResolvedBiped out;
  out.base_frame = model.frameIndex(biped.base_frame);
  for (Side s : kSides) {
    const LegDefinition& def = biped.legs[static_cast<std::size_t>(index(s))];
    ResolvedLeg& leg = out.legs[static_cast<std::size_t>(index(s))];
    for (const std::string& j : def.joints) leg.joints.push_back(model.jointIndex(j));
    leg.foot_frame = model.frameIndex(def.foot.frame);
    leg.type = def.foot.type;
    leg.point_in_frame = def.foot.point_in_frame;
    leg.abduction = model.jointIndex(def.abduction_joint);
    leg.hip = model.jointIndex(def.hip_joint);
  }
  return out;
}

void footContactJacobian(const model::Model& model, const model::Data& data, const ResolvedLeg& leg,
                         Eigen::Ref<Eigen::MatrixXd> J) {
  if (leg.type == ContactType::kPoint) {
    model::pointJacobian(model, data, leg.foot_frame, leg.point_in_frame, J);
  } else {
    model::frameJacobian(model, data, leg.foot_frame, J);
  }
}

Eigen::Vector3d footPosition(const model::Data& data, const ResolvedLeg& leg) {
  return leg.type == ContactType::kPoint ? model::pointPosition(data, leg.foot_frame, leg.point_in_frame)
                                        : model::framePosition(data, leg.foot_frame);
}

}  // namespace pab::control
