#include "sim/ground_contact.hpp"

#include <algorithm>
#include <stdexcept>

#include "sim/terrain_contact.hpp"

namespace pab::sim {

double GroundContact::contactErp(const ContactParams& params, double time_step) {
  const double hk = time_step * params.stiffness;
  return hk / (hk + params.damping);
}

double GroundContact::contactCfm(const ContactParams& params, double time_step) {
  return 1.0 / (time_step * params.stiffness + params.damping);
}

GroundContact::GroundContact(const OdeRobot& robot, const ContactParams& params, double time_step,
                             const std::vector<std::string>& foot_order, const terrain::HeightGrid* terrain)
    : world_(robot.world()), params_(params), terrain_(terrain) {
  const RobotDescription& description = robot.description();
  for (const std::string& foot : foot_order) {
    const bool has_box = std::any_of(description.boxes.begin(), description.boxes.end(),
                                     [&](const CollisionBoxSpec& b) { return b.is_foot && b.link == foot; });
    if (!has_box)
      throw std::invalid_argument("sim.foot_order names '" + foot + "', which has no <collision> box in the URDF");
    foot_links_.push_back(foot);
  }
  plane_ = dCreatePlane(nullptr, 0.0, 0.0, 1.0, 0.0);
  for (const CollisionBoxSpec& spec : description.boxes) {
    dGeomID box = dCreateBox(nullptr, spec.size.x(), spec.size.y(), spec.size.z());
    dGeomSetBody(box, robot.body(spec.body));
    // The geom offset is relative to the ODE body origin, i.e. the CoM.
    const Eigen::Vector3d offset = spec.body_to_box.translation() - description.bodies[spec.body].com;
    dGeomSetOffsetPosition(box, offset.x(), offset.y(), offset.z());
    const Eigen::Quaterniond rotation(spec.body_to_box.linear());
    const dQuaternion quat{rotation.w(), rotation.x(), rotation.y(), rotation.z()};
    dGeomSetOffsetQuaternion(box, quat);
    boxes_.push_back(box);
    if (!spec.is_foot) {
      box_foot_.push_back(-1);
      continue;
    }
    auto found = std::find(foot_links_.begin(), foot_links_.end(), spec.link);
    box_foot_.push_back(static_cast<int>(found - foot_links_.begin()));
    if (found == foot_links_.end()) foot_links_.push_back(spec.link);
  }
  group_ = dJointGroupCreate(0);
  const std::size_t capacity = boxes_.size() * static_cast<std::size_t>(params.max_points_per_geom);
  contacts_.resize(capacity);
  feedback_.resize(capacity);
  contact_foot_.resize(capacity);
  foot_force_ = Eigen::Matrix3Xd::Zero(3, footCount());
  switch_closed_.assign(foot_links_.size(), 0);

  // Grow the joint group's arena to its largest size now (it keeps its memory
  // when emptied), so the first touch-down does not allocate.
  for (std::size_t i = 0; i < capacity; ++i) {
    dContact dummy{};
    dJointCreateContact(world_, group_, &dummy);
  }
  dJointGroupEmpty(group_);

  surface_.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  if (params.restitution > 0.0) surface_.mode |= dContactBounce;
  surface_.mu = params.friction;
  surface_.bounce = params.restitution;
  surface_.bounce_vel = 0.01;  // m/s below which nothing bounces
  surface_.soft_erp = contactErp(params, time_step);
  surface_.soft_cfm = contactCfm(params, time_step);
}

GroundContact::~GroundContact() {
  dJointGroupDestroy(group_);
  for (dGeomID box : boxes_) dGeomDestroy(box);
  dGeomDestroy(plane_);
}

void GroundContact::collide() {
  active_ = 0;
  const int per_box = params_.max_points_per_geom;
  for (std::size_t b = 0; b < boxes_.size(); ++b) {
    dContact* first = &contacts_[static_cast<std::size_t>(active_)];
    const int found = terrain_ ? collideBoxWithTerrain(boxes_[b], *terrain_, per_box, &first->geom, sizeof(dContact))
                               : dCollide(boxes_[b], plane_, per_box, &first->geom, sizeof(dContact));
    for (int i = 0; i < found; ++i) {
      dContact& contact = first[i];
      contact.surface = surface_;
      dJointID joint = dJointCreateContact(world_, group_, &contact);
      dJointAttach(joint, dGeomGetBody(contact.geom.g1), nullptr);
      dJointSetFeedback(joint, &feedback_[static_cast<std::size_t>(active_ + i)]);
      contact_foot_[static_cast<std::size_t>(active_ + i)] = box_foot_[b];
    }
    active_ += found;
  }
}

void GroundContact::collect() {
  foot_force_.setZero();
  other_force_.setZero();
  for (int i = 0; i < active_; ++i) {
    const dJointFeedback& fb = feedback_[static_cast<std::size_t>(i)];
    const Eigen::Vector3d force(fb.f1[0], fb.f1[1], fb.f1[2]);
    const int foot = contact_foot_[static_cast<std::size_t>(i)];
    if (foot >= 0)
      foot_force_.col(foot) += force;
    else
      other_force_ += force;
  }
  dJointGroupEmpty(group_);
  for (int foot = 0; foot < footCount(); ++foot) {
    const double normal = foot_force_(2, foot);  // floor and terrain tops alike: the normal is +z
    if (switch_closed_[foot] == 0 && normal > params_.switch_close_force) switch_closed_[foot] = 1;
    if (switch_closed_[foot] != 0 && normal < params_.switch_open_force) switch_closed_[foot] = 0;
  }
}

}  // namespace pab::sim
