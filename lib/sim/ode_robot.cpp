#include "sim/ode_robot.hpp"

#include <cmath>
#include <numbers>
#include <mutex>
#include <stdexcept>

namespace pab::sim {

void ensureOdeInitialised() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  dAllocateODEDataForThread(dAllocateMaskAll);  // idempotent per thread
}

namespace {

void setQuaternion(dBodyID body, const Eigen::Matrix3d& rotation) {
  const Eigen::Quaterniond quat(rotation);
  const dQuaternion q{quat.w(), quat.x(), quat.y(), quat.z()};
  dBodySetQuaternion(body, q);
}

}  // namespace

OdeRobot::OdeRobot(const RobotDescription& description, const WorldParams& world, std::vector<int> actuated)
    : description_(description), params_(world), actuated_(std::move(actuated)) {
  ensureOdeInitialised();
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0.0, 0.0, -world.gravity);
  dWorldSetERP(world_, world.joint_erp);
  dWorldSetCFM(world_, world.joint_cfm);
  dWorldSetQuickStepNumIterations(world_, world.quick_iterations);
  dWorldSetQuickStepW(world_, world.quick_sor);
  // Reserve the step's working memory once, with room to spare, so contacts
  // coming and going do not make ODE reallocate it during a run.
  dWorldStepReserveInfo reserve{};
  reserve.struct_size = sizeof(reserve);
  reserve.reserve_factor = 2.0f;
  reserve.reserve_minimum = 1u << 20;
  dWorldSetStepMemoryReservationPolicy(world_, &reserve);

  const std::size_t body_count = description.bodies.size();
  bodies_.resize(body_count);
  for (std::size_t i = 0; i < body_count; ++i) {
    const BodySpec& spec = description.bodies[i];
    bodies_[i] = dBodyCreate(world_);
    dMass mass;
    const Eigen::Matrix3d& inertia = spec.inertia;
    dMassSetParameters(&mass, spec.mass, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2),
                       inertia(0, 1), inertia(0, 2), inertia(1, 2));
    dBodySetMass(bodies_[i], &mass);
    placeBody(static_cast<int>(i), spec.pose_at_zero, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }

  joint_to_actuated_.assign(description.joints.size(), -1);
  joint_to_ankle_.assign(description.joints.size(), -1);
  hinges_.assign(actuated_.size(), nullptr);
  damping_.assign(actuated_.size(), 0.0);
  turns_.assign(actuated_.size(), 0.0);
  raw_angle_.assign(actuated_.size(), 0.0);
  for (std::size_t k = 0; k < actuated_.size(); ++k) {
    const int j = actuated_[k];
    if (j < 0 || j >= static_cast<int>(description.joints.size()) ||
        description.joints[j].kind != JointKind::Revolute)
      throw std::invalid_argument("OdeRobot: actuated joint index is not a revolute joint");
    joint_to_actuated_[j] = static_cast<int>(k);
  }
  for (std::size_t j = 0; j < description.joints.size(); ++j) {
    const JointSpec& spec = description.joints[j];
    const Eigen::Isometry3d frame = description.bodies[spec.parent_body].pose_at_zero * spec.parent_to_joint;
    const Eigen::Vector3d anchor = frame.translation();
    dBodyID child = bodies_[spec.child_body];
    dBodyID parent = bodies_[spec.parent_body];
    if (spec.kind == JointKind::Revolute) {
      if (joint_to_actuated_[j] < 0)
        throw std::invalid_argument("OdeRobot: revolute joint '" + spec.name + "' has no command slot");
      dJointID hinge = dJointCreateHinge(world_, nullptr);
      dJointAttach(hinge, child, parent);
      dJointSetHingeAnchor(hinge, anchor.x(), anchor.y(), anchor.z());
      const Eigen::Vector3d axis = frame.linear() * spec.axis;
      dJointSetHingeAxis(hinge, axis.x(), axis.y(), axis.z());
      if (std::isfinite(spec.lower) && spec.lower > -1e8) dJointSetHingeParam(hinge, dParamLoStop, spec.lower);
      if (std::isfinite(spec.upper) && spec.upper < 1e8) dJointSetHingeParam(hinge, dParamHiStop, spec.upper);
      dJointSetHingeParam(hinge, dParamBounce, 0.0);
      hinges_[joint_to_actuated_[j]] = hinge;
      raw_angle_[joint_to_actuated_[j]] = dJointGetHingeAngle(hinge);
      damping_[joint_to_actuated_[j]] = spec.damping;
    } else {
      dJointID ankle = dJointCreateUniversal(world_, nullptr);
      dJointAttach(ankle, child, parent);
      dJointSetUniversalAnchor(ankle, anchor.x(), anchor.y(), anchor.z());
      const Eigen::Vector3d roll = frame.linear() * Eigen::Vector3d::UnitX();
      const Eigen::Vector3d pitch = frame.linear() * Eigen::Vector3d::UnitY();
      dJointSetUniversalAxis1(ankle, roll.x(), roll.y(), roll.z());
      dJointSetUniversalAxis2(ankle, pitch.x(), pitch.y(), pitch.z());
      joint_to_ankle_[j] = static_cast<int>(ankles_.size());
      ankles_.push_back(ankle);
    }
  }
  if (world.fixed_base) {
    base_weld_ = dJointCreateFixed(world_, nullptr);
    dJointAttach(base_weld_, bodies_[0], nullptr);
    dJointSetFixed(base_weld_);
  }
  pose_scratch_.resize(body_count);
  velocity_scratch_.resize(body_count);
  omega_scratch_.resize(body_count);
  ankle_angles_.assign(2 * ankles_.size(), 0.0);
  readAnkleAngles();
}

OdeRobot::~OdeRobot() {
  if (world_) dWorldDestroy(world_);  // destroys its bodies and joints
}

void OdeRobot::setAnkleLimits(int ankle, double pitch_limit, double roll_limit) {
  dJointSetUniversalParam(ankles_[ankle], dParamLoStop, -roll_limit);
  dJointSetUniversalParam(ankles_[ankle], dParamHiStop, roll_limit);
  dJointSetUniversalParam(ankles_[ankle], dParamLoStop2, -pitch_limit);
  dJointSetUniversalParam(ankles_[ankle], dParamHiStop2, pitch_limit);
}

void OdeRobot::placeBody(int body, const Eigen::Isometry3d& link_pose, const Eigen::Vector3d& link_velocity,
                         const Eigen::Vector3d& angular_velocity) {
  const Eigen::Vector3d offset = link_pose.linear() * description_.bodies[body].com;
  const Eigen::Vector3d com = link_pose.translation() + offset;
  const Eigen::Vector3d com_velocity = link_velocity + angular_velocity.cross(offset);
  dBodySetPosition(bodies_[body], com.x(), com.y(), com.z());
  setQuaternion(bodies_[body], link_pose.linear());
  dBodySetLinearVel(bodies_[body], com_velocity.x(), com_velocity.y(), com_velocity.z());
  dBodySetAngularVel(bodies_[body], angular_velocity.x(), angular_velocity.y(), angular_velocity.z());
  dBodySetForce(bodies_[body], 0, 0, 0);
  dBodySetTorque(bodies_[body], 0, 0, 0);
}

void OdeRobot::setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& ankle_angles,
                        const Eigen::VectorXd& ankle_rates) {
  const int nj = jointCount();
  if (q.size() != 7 + nj || v.size() != 6 + nj)
    throw std::invalid_argument("OdeRobot::setState: q needs 7 + joints entries and v 6 + joints");
  const bool has_ankles = ankle_angles.size() > 0;
  if (has_ankles && (ankle_angles.size() != 2 * ankleCount() || ankle_rates.size() != 2 * ankleCount()))
    throw std::invalid_argument("OdeRobot::setState: ankle angles and rates need 2 entries per ankle");

  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = q.head<3>();
  base.linear() = Eigen::Quaterniond(q(3), q(4), q(5), q(6)).normalized().toRotationMatrix();
  pose_scratch_[0] = base;
  velocity_scratch_[0] = v.head<3>();
  omega_scratch_[0] = v.segment<3>(3);

  // Bodies are ordered parents first: forward kinematics in one pass.
  for (std::size_t b = 1; b < bodies_.size(); ++b) {
    const JointSpec& joint = description_.joints[description_.bodies[b].parent_joint];
    const int parent = joint.parent_body;
    const Eigen::Isometry3d frame = pose_scratch_[parent] * joint.parent_to_joint;
    Eigen::Matrix3d relative = Eigen::Matrix3d::Identity();
    Eigen::Vector3d relative_omega = Eigen::Vector3d::Zero();  // world frame
    const int k = joint_to_actuated_[description_.bodies[b].parent_joint];
    const int a = joint_to_ankle_[description_.bodies[b].parent_joint];
    if (k >= 0) {
      relative = Eigen::AngleAxisd(q(7 + k), joint.axis).toRotationMatrix();
      relative_omega = frame.linear() * joint.axis * v(6 + k);
    } else if (a >= 0 && has_ankles) {
      const double pitch = ankle_angles(2 * a), roll = ankle_angles(2 * a + 1);
      const Eigen::Matrix3d pitch_rotation = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
      relative = pitch_rotation * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
      relative_omega = frame.linear() * (Eigen::Vector3d::UnitY() * ankle_rates(2 * a) +
                                         pitch_rotation * Eigen::Vector3d::UnitX() * ankle_rates(2 * a + 1));
    }
    Eigen::Isometry3d pose = frame;
    pose.linear() = frame.linear() * relative;
    pose_scratch_[b] = pose;
    omega_scratch_[b] = omega_scratch_[parent] + relative_omega;
    // The joint sits at the child's origin: it moves with the parent there.
    velocity_scratch_[b] = velocity_scratch_[parent] +
                           omega_scratch_[parent].cross(pose.translation() - pose_scratch_[parent].translation());
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    placeBody(static_cast<int>(b), pose_scratch_[b], velocity_scratch_[b], omega_scratch_[b]);
  if (base_weld_) dJointSetFixed(base_weld_);  // welded where it was placed
  for (int k = 0; k < nj; ++k) {
    raw_angle_[k] = dJointGetHingeAngle(hinges_[k]);
    turns_[k] = 2.0 * std::numbers::pi * std::round((q(7 + k) - raw_angle_[k]) / (2.0 * std::numbers::pi));
  }
  readAnkleAngles();
}

void OdeRobot::unwrapAngles() {
  for (std::size_t k = 0; k < hinges_.size(); ++k) {
    const double raw = dJointGetHingeAngle(hinges_[k]);
    if (raw - raw_angle_[k] > std::numbers::pi) turns_[k] -= 2.0 * std::numbers::pi;
    if (raw - raw_angle_[k] < -std::numbers::pi) turns_[k] += 2.0 * std::numbers::pi;
    raw_angle_[k] = raw;
  }
}

void OdeRobot::readAnkleAngles() {
  for (std::size_t a = 0; a < ankles_.size(); ++a) {
    ankle_angles_[2 * a] = dJointGetUniversalAngle2(ankles_[a]);
    ankle_angles_[2 * a + 1] = dJointGetUniversalAngle1(ankles_[a]);
  }
}

void OdeRobot::readState(Eigen::VectorXd& q, Eigen::VectorXd& v) const {
  const Eigen::Isometry3d base = framePose(0);  // frames[0] is the root link itself
  const Eigen::Quaterniond quat(base.linear());
  q.head<3>() = base.translation();
  q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
  v.head<3>() = frameVelocity(0);
  v.segment<3>(3) = bodyAngularVelocity(0);
  for (int k = 0; k < jointCount(); ++k) {
    q(7 + k) = jointAngle(k);
    v(6 + k) = jointRate(k);
  }
}

void OdeRobot::readAnkles(Eigen::VectorXd& angles, Eigen::VectorXd& rates) const {
  for (int a = 0; a < ankleCount(); ++a) {
    angles(2 * a) = anklePitch(a);
    angles(2 * a + 1) = ankleRoll(a);
    rates(2 * a) = anklePitchRate(a);
    rates(2 * a + 1) = ankleRollRate(a);
  }
}

Eigen::Isometry3d OdeRobot::framePose(int frame) const {
  const FrameSpec& spec = description_.frames[frame];
  dBodyID body = bodies_[spec.body];
  Eigen::Isometry3d link = Eigen::Isometry3d::Identity();
  link.linear() = toEigen(dBodyGetRotation(body));
  link.translation() = toEigenVector(dBodyGetPosition(body)) - link.linear() * description_.bodies[spec.body].com;
  return link * spec.body_to_frame;
}

Eigen::Vector3d OdeRobot::frameVelocity(int frame) const {
  const FrameSpec& spec = description_.frames[frame];
  dBodyID body = bodies_[spec.body];
  const Eigen::Matrix3d rotation = toEigen(dBodyGetRotation(body));
  const Eigen::Vector3d from_com = rotation * (spec.body_to_frame.translation() - description_.bodies[spec.body].com);
  return toEigenVector(dBodyGetLinearVel(body)) + toEigenVector(dBodyGetAngularVel(body)).cross(from_com);
}

Eigen::Vector3d OdeRobot::bodyAngularVelocity(int body) const {
  return toEigenVector(dBodyGetAngularVel(bodies_[body]));
}

Eigen::Vector3d OdeRobot::centerOfMass() const {
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    weighted += description_.bodies[b].mass * toEigenVector(dBodyGetPosition(bodies_[b]));
    mass += description_.bodies[b].mass;
  }
  return weighted / mass;
}

void OdeRobot::centroidalState(Eigen::Vector3d& com, Eigen::Vector3d& com_velocity,
                               Eigen::Vector3d& angular_momentum) const {
  com = centerOfMass();
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero(), about_com = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const BodySpec& spec = description_.bodies[b];
    const Eigen::Matrix3d rotation = toEigen(dBodyGetRotation(bodies_[b]));
    const Eigen::Vector3d position = toEigenVector(dBodyGetPosition(bodies_[b]));  // ODE bodies sit at their CoM
    const Eigen::Vector3d p = spec.mass * toEigenVector(dBodyGetLinearVel(bodies_[b]));
    momentum += p;
    about_com += rotation * spec.inertia * rotation.transpose() * toEigenVector(dBodyGetAngularVel(bodies_[b])) +
                    (position - com).cross(p);
    mass += spec.mass;
  }
  com_velocity = momentum / mass;
  angular_momentum = about_com;
}

void OdeRobot::step(double time_step) {
  // QuickStep shuffles its constraints with ODE's one global generator:
  // reseeding it per step makes a run independent of other worlds and runs.
  dRandSetSeed(++steps_);
  if (params_.solver == WorldParams::Solver::Direct)
    dWorldStep(world_, time_step);
  else
    dWorldQuickStep(world_, time_step);
  unwrapAngles();
  readAnkleAngles();
}

}  // namespace pab::sim
