#pragma once
// The joints as the robot measures them, shared by every estimator: each
// SensorData joint entry (motor encoder through the transmission, already
// joint-side; the SEA spring deflection not in it) is one model joint.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "common/signals.hpp"
#include "model/model.hpp"

namespace pab::estimation {

// Where the model joint behind one SensorData joint entry sits in q and v.
struct EncoderJoint {
  int q_index;
  int v_index;
};

// The model joint behind each SensorData joint entry: `actuated_joints` by
// name (robot.yaml), or, empty, the model's joints in model order. Throws
// std::invalid_argument for a name the model lacks.
std::vector<EncoderJoint> encoderJoints(const model::Model& model, const std::vector<std::string>& actuated_joints);

// Throws std::invalid_argument unless `sensors` has one position and one
// velocity per joint (what reset() checks once, before update() asserts it).
void requireEncoderJoints(const SensorData& sensors, const std::vector<EncoderJoint>& joints);

// Writes the encoder angles into a full configuration; the joints without
// an encoder keep what q holds.
void writeEncoderAngles(const SensorData& sensors, const std::vector<EncoderJoint>& joints, Eigen::VectorXd& q);

}  // namespace pab::estimation
