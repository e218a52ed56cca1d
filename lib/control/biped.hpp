#pragma once
// What the controller needs to know about a biped's legs, as data: the joints
// of each leg (by URDF name) and its foot contact. A robot is described by a
// BipedDefinition filled from its robot YAML; mercuryBiped() is the default.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "control/side.hpp"
#include "control/wbdc_params.hpp"
#include "model/data.hpp"
#include "model/model.hpp"

namespace pab::control {

// ContactType (kPoint: 3-D force at a point, 3 Jacobian rows, Mercury's feet;
// kSurface: 6-D wrench on a foot frame, 6 rows, Valkyrie and Atlas) is the
// WBDC's, control/wbdc_params.hpp: one enum for both, so a TU can use both.

struct FootDefinition {
  std::string frame;                                       // URDF link
  ContactType type = ContactType::kPoint;
  Eigen::Vector3d point_in_frame = Eigen::Vector3d::Zero();  // m, contact point (Point)
};

struct LegDefinition {
  std::vector<std::string> joints;  // hip to foot
  FootDefinition foot;
  std::string abduction_joint;      // Eq. 31 roll correction
  std::string hip_joint;            // Eq. 31 pitch correction
};

struct BipedDefinition {
  std::string base_frame = "body";
  std::array<LegDefinition, 2> legs;  // indexed by Side
};

// Mercury: abduction (x), hip (y), knee (y) per leg, point feet at the ankle
// frames (robots/mercury/mercury.urdf).
BipedDefinition mercuryBiped();

// The same, resolved against a Model: indices instead of names.
struct ResolvedLeg {
  std::vector<int> joints;  // actuated joint indices (v index - 6)
  int foot_frame = -1;
  ContactType type = ContactType::kPoint;
  Eigen::Vector3d point_in_frame = Eigen::Vector3d::Zero();
  int abduction = -1;       // actuated joint index
  int hip = -1;
  int contactRows() const { return type == ContactType::kPoint ? 3 : 6; }
};

struct ResolvedBiped {
  int base_frame = -1;
  std::array<ResolvedLeg, 2> legs;
  const ResolvedLeg& leg(Side s) const { return legs[static_cast<std::size_t>(index(s))]; }
};

// Throws std::out_of_range naming a joint or frame the model does not have.
ResolvedBiped resolve(const model::Model& model, const BipedDefinition& biped);

// Contact Jacobian rows of one foot (3 or 6 x nv), after forwardKinematics.
void footContactJacobian(const model::Model& model, const model::Data& data, const ResolvedLeg& leg,
                         Eigen::Ref<Eigen::MatrixXd> J);
// World position of the foot's contact point (frame origin for surfaces).
Eigen::Vector3d footPosition(const model::Data& data, const ResolvedLeg& leg);

}  // namespace pab::control
