#include "estimation/encoder_joints.hpp"

#include <cassert>
#include <optional>
#include <stdexcept>
#include <string>

namespace pab::estimation {

std::vector<EncoderJoint> encoderJoints(const model::Model& model, const std::vector<std::string>& actuated_joints) {
  std::vector<EncoderJoint> joints;
  const auto add = [&](int j) {
    const model::Joint& joint = model.joints[static_cast<std::size_t>(j)];
    joints.push_back({joint.qIndex, joint.vIndex});
  };
  if (actuated_joints.empty()) {
    for (int j = 0; j < model.nj; ++j) add(j);
    return joints;
  }
  for (const std::string& name : actuated_joints) {
    const std::optional<int> joint = model.findJoint(name);
    if (!joint) throw std::invalid_argument("estimator: no joint '" + name + "' in model '" + model.name + "'");
    add(*joint);
  }
  return joints;
}

void requireEncoderJoints(const SensorData& sensors, const std::vector<EncoderJoint>& joints) {
  if (sensors.motor_position.size() != static_cast<Eigen::Index>(joints.size()) ||
      sensors.motor_velocity.size() != sensors.motor_position.size())
    throw std::invalid_argument("estimator: SensorData has " + std::to_string(sensors.motor_position.size()) +
                                " joints, the estimator expects " + std::to_string(joints.size()));
}

void writeEncoderAngles(const SensorData& sensors, const std::vector<EncoderJoint>& joints, Eigen::VectorXd& q) {
  assert(sensors.motor_position.size() == static_cast<Eigen::Index>(joints.size()));
  for (std::size_t i = 0; i < joints.size(); ++i) q[joints[i].q_index] = sensors.motor_position[static_cast<Eigen::Index>(i)];
}

}  // namespace pab::estimation
