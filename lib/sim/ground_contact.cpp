#include "sim/ground_contact.hpp"

#include <algorithm>
#include <cmath>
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
  // The patch: the four corners' springs and dampers in parallel (k and c
  // times 4: the same ERP, a quarter of the CFM), the pyramid on both
  // tangents, rolling and spin bounds set per box in makePatch.
  patch_surface_ = surface_;
  patch_surface_.mode |= dContactRolling | dContactAxisDep | dContactFDir1;
  patch_surface_.mu2 = params.friction;
  patch_surface_.soft_cfm = 0.25 * surface_.soft_cfm;
}

namespace {

double dot3(const dReal* a, const dReal* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Box axis i (ODE's rotation is row-major: axis i is column i).
void boxAxis(const dReal* R, int i, dReal* axis) {
  axis[0] = R[i];
  axis[1] = R[4 + i];
  axis[2] = R[8 + i];
}

// The box axis through the face the contacts lie on, or -1 when they are not
// a face resting on one surface: four contacts with one normal, on the four
// corners of the face across the axis nearest the normal (the plane's
// contacts always are; the terrain's four deepest corners need not be), over
// one surface plane (the terrain's column tops at one height).
int faceAxis(dGeomID box, const dContact* contacts, int count) {
  constexpr double kSameNormal = 1e-9;   // [-] 1 - cos of the angle between normals
  constexpr double kSameSurface = 1e-6;  // [m] spread of the surface heights under the corners
  if (count != 4) return -1;
  const dReal* n = contacts[0].geom.normal;
  for (int i = 1; i < count; ++i)
    if (dot3(n, contacts[i].geom.normal) < 1.0 - kSameNormal) return -1;
  const dReal* R = dGeomGetRotation(box);
  const dReal* centre = dGeomGetPosition(box);
  int thickness = 0;
  double largest = -1.0;
  for (int i = 0; i < 3; ++i) {
    dVector3 axis;
    boxAxis(R, i, axis);
    const double along = std::abs(dot3(axis, n));
    if (along > largest) {
      largest = along;
      thickness = i;
    }
  }
  dVector3 axis;
  boxAxis(R, thickness, axis);
  double side = 0.0, surface_low = 0.0, surface_high = 0.0;
  for (int i = 0; i < count; ++i) {
    const dContactGeom& g = contacts[i].geom;
    const dVector3 offset{g.pos[0] - centre[0], g.pos[1] - centre[1], g.pos[2] - centre[2], 0.0};
    const double across = dot3(offset, axis);
    if (i == 0) side = across;
    if (across * side <= 0.0) return -1;  // corners of both faces
    const double surface = dot3(g.pos, n) + g.depth;
    surface_low = i == 0 ? surface : std::min(surface_low, surface);
    surface_high = i == 0 ? surface : std::max(surface_high, surface);
  }
  return surface_high - surface_low <= kSameSurface ? thickness : -1;
}

}  // namespace

void GroundContact::makePatch(dGeomID box, int thickness, dContact* corners) const {
  dContact patch = corners[0];
  for (int k = 0; k < 3; ++k)
    patch.geom.pos[k] = 0.25 * (corners[0].geom.pos[k] + corners[1].geom.pos[k] + corners[2].geom.pos[k] +
                                corners[3].geom.pos[k]);
  patch.geom.depth = 0.25 * (corners[0].geom.depth + corners[1].geom.depth + corners[2].geom.depth + corners[3].geom.depth);
  // The face's axes: the two box axes across `thickness`.
  const dReal* R = dGeomGetRotation(box);
  dVector3 lengths;
  dGeomBoxGetLengths(box, lengths);
  const dReal* n = patch.geom.normal;
  const int a1 = (thickness + 1) % 3, a2 = (thickness + 2) % 3;
  // First friction direction: box axis a1 in the contact plane (so the
  // patch's friction pyramid is along the sole's axes; the corners' is along
  // dPlaneSpace's, the world's x and y on flat ground).
  dVector3 t1;
  boxAxis(R, a1, t1);
  const dReal along = dot3(t1, n);
  for (int k = 0; k < 3; ++k) t1[k] -= along * n[k];
  const dReal norm = std::sqrt(dot3(t1, t1));
  for (int k = 0; k < 3; ++k) patch.fdir1[k] = t1[k] / norm;
  patch.surface = patch_surface_;
  // ODE rolls about t1 (the centre of pressure moves along t2 = n x t1, i.e.
  // along axis a2), about t2 (along a1) and spins about n; each moment is
  // bounded by its coefficient times the patch's normal force (dContactApprox1_N).
  const dReal half1 = 0.5 * lengths[a1], half2 = 0.5 * lengths[a2];
  patch.surface.rho = half2;
  patch.surface.rho2 = half1;
  // Four corners with friction cones: mu N times the half diagonal (their
  // pyramids allow up to mu N (half1 + half2)).
  patch.surface.rhoN = params_.friction * std::hypot(half1, half2);
  corners[0] = patch;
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
    int used = found;
    const int face = params_.sole == ContactParams::Sole::Patch ? faceAxis(boxes_[b], first, found) : -1;
    if (face >= 0) {
      makePatch(boxes_[b], face, first);
      used = 1;
    } else {
      for (int i = 0; i < found; ++i) first[i].surface = surface_;
    }
    for (int i = 0; i < used; ++i) {
      dContact& contact = first[i];
      dJointID joint = dJointCreateContact(world_, group_, &contact);
      dJointAttach(joint, dGeomGetBody(contact.geom.g1), nullptr);
      dJointSetFeedback(joint, &feedback_[static_cast<std::size_t>(active_ + i)]);
      contact_foot_[static_cast<std::size_t>(active_ + i)] = box_foot_[b];
    }
    active_ += used;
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
