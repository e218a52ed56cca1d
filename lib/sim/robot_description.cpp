#include "sim/robot_description.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <urdf_parser/urdf_parser.h>

#include "common/input_error.hpp"
#include "model/urdf_parse.hpp"

namespace pab::sim {
namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                    pose.rotation.z).normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return out;
}

// Mass properties of one link, in its own link frame.
struct LinkInertia {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about com, link axes
};

LinkInertia linkInertia(const urdf::Link& link) {
  LinkInertia out;
  if (!link.inertial) return out;
  const urdf::Inertial& in = *link.inertial;
  const Eigen::Isometry3d frame = toIsometry(in.origin);
  Eigen::Matrix3d local;
  local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  out.mass = in.mass;
  out.com = frame.translation();
  out.inertia = frame.linear() * local * frame.linear().transpose();
  return out;
}

// Adds a point-mass-plus-tensor `part` (expressed in the body frame) to `body`.
void accumulate(BodySpec& body, const LinkInertia& part) {
  if (part.mass <= 0.0) return;
  const double total = body.mass + part.mass;
  const Eigen::Vector3d com = (body.mass * body.com + part.mass * part.com) / total;
  auto shifted = [](const Eigen::Matrix3d& inertia, double mass, const Eigen::Vector3d& d) {
    // Parallel axis theorem: I + m (|d|^2 E - d d^T).
    return Eigen::Matrix3d(inertia + mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() -
                                             d * d.transpose()));
  };
  body.inertia = shifted(body.inertia, body.mass, body.com - com) +
                 shifted(part.inertia, part.mass, part.com - com);
  body.mass = total;
  body.com = com;
}

class Builder {
 public:
  Builder(const urdf::ModelInterface& model, const std::string& source, const AnkleParams& ankles,
          const ModelMismatch& mismatch)
      : model_(model), source_(source), ankles_(ankles), mismatch_(mismatch) {}

  RobotDescription build() {
    for (const LinkMismatch& entry : mismatch_.links) {
      if (!model_.getLink(entry.link)) fail("sim.model_mismatch names link '" + entry.link +
                                            "', which the URDF does not have");
    }
    if (ankles_.mode == AnkleParams::Mode::Passive) {
      for (const std::string& name : ankles_.joints) {
        const urdf::JointConstSharedPtr joint = model_.getJoint(name);
        if (!joint) fail("sim.ankles.joints names joint '" + name + "', which the URDF does not have");
        if (joint->type != urdf::Joint::FIXED)
          fail("sim.ankles.joints: joint '" + name + "' must be fixed in the URDF to become a passive ankle");
      }
    }
    if (ankles_.mode == AnkleParams::Mode::Damped) {  // they stay hinges; the simulator drops their drive
      for (const std::string& name : ankles_.joints) {
        const urdf::JointConstSharedPtr joint = model_.getJoint(name);
        if (!joint) fail("sim.ankles.joints names joint '" + name + "', which the URDF does not have");
        if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS)
          fail("sim.ankles.joints: joint '" + name +
               "' must be revolute in the URDF to be a damped ankle (sim.ankles.mode damped; "
               "passive ankles are fixed joints)");
      }
    }
    out_.robot_name = model_.getName();
    const urdf::LinkConstSharedPtr root = model_.getRoot();
    BodySpec base;
    base.name = root->name;
    out_.bodies.push_back(base);
    visit(*root, 0, Eigen::Isometry3d::Identity());
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(SourceLocation{source_, 0, 0}, reason);
  }

  bool isPassiveAnkle(const std::string& joint) const {
    return ankles_.mode == AnkleParams::Mode::Passive &&
           std::find(ankles_.joints.begin(), ankles_.joints.end(), joint) != ankles_.joints.end();
  }

  LinkInertia mismatched(const urdf::Link& link) const {
    LinkInertia in = linkInertia(link);
    for (const LinkMismatch& entry : mismatch_.links) {
      if (entry.link != link.name) continue;
      in.com += entry.com_offset;
      in.mass *= entry.mass_scale;
      in.inertia *= entry.mass_scale;
    }
    return in;
  }

  // Adds `link`, rigidly at `body_to_link` in body `body`, then its subtree.
  void visit(const urdf::Link& link, int body, const Eigen::Isometry3d& body_to_link) {
    LinkInertia in = mismatched(link);
    in.com = body_to_link * in.com;
    in.inertia = body_to_link.linear() * in.inertia * body_to_link.linear().transpose();
    accumulate(out_.bodies[body], in);
    out_.frames.push_back(FrameSpec{link.name, body, body_to_link});
    for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      if (collision->geometry->type != urdf::Geometry::BOX)
        fail("link '" + link.name + "': only <box> collision geometry is simulated");
      const auto& box = static_cast<const urdf::Box&>(*collision->geometry);
      out_.boxes.push_back(CollisionBoxSpec{link.name, body, body_to_link * toIsometry(collision->origin),
                                            Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z), true});
    }

    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = model_.getLink(joint->child_link_name);
      const Eigen::Isometry3d origin = toIsometry(joint->parent_to_joint_origin_transform);
      const bool hinge = joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS;
      if (joint->type == urdf::Joint::FIXED && !isPassiveAnkle(joint->name)) {
        visit(*child, body, body_to_link * origin);
        continue;
      }
      if (!hinge && joint->type != urdf::Joint::FIXED)
        fail("joint '" + joint->name + "': only revolute, continuous and fixed joints are simulated");

      JointSpec spec;
      spec.name = joint->name;
      spec.kind = hinge ? JointKind::Revolute : JointKind::PassiveAnkle;
      spec.parent_body = body;
      spec.parent_to_joint = body_to_link * origin;
      if (hinge) {
        const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
        if (axis.norm() < 1e-9) fail("joint '" + joint->name + "' has a zero axis");
        spec.axis = axis.normalized();
        if (joint->type == urdf::Joint::REVOLUTE && joint->limits) {
          spec.lower = joint->limits->lower;
          spec.upper = joint->limits->upper;
        }
        if (joint->limits) spec.effort = joint->limits->effort;
        if (joint->dynamics) spec.damping = joint->dynamics->damping;
      }
      BodySpec child_body;
      child_body.name = child->name;
      child_body.parent_joint = static_cast<int>(out_.joints.size());
      child_body.pose_at_zero = out_.bodies[body].pose_at_zero * spec.parent_to_joint;
      spec.child_body = static_cast<int>(out_.bodies.size());
      out_.joints.push_back(spec);
      out_.bodies.push_back(child_body);
      visit(*child, spec.child_body, Eigen::Isometry3d::Identity());
    }
  }

  const urdf::ModelInterface& model_;
  const std::string& source_;
  const AnkleParams& ankles_;
  const ModelMismatch& mismatch_;
  RobotDescription out_;
};

}  // namespace

int RobotDescription::findFrame(const std::string& name) const {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == name) return static_cast<int>(i);
  return -1;
}

int RobotDescription::findJoint(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

void RobotDescription::addExtraBoxes(const std::vector<ContactParams::ExtraBox>& extra) {
  for (const ContactParams::ExtraBox& box : extra) {
    const int frame = findFrame(box.link);
    if (frame < 0)
      throw std::invalid_argument("sim.contact.extra_boxes names link '" + box.link + "', which the URDF does not have");
    Eigen::Isometry3d in_link = Eigen::Isometry3d::Identity();
    in_link.translation() = box.center;
    boxes.push_back(CollisionBoxSpec{box.link, frames[frame].body, frames[frame].body_to_frame * in_link, box.size, false});
  }
}

double RobotDescription::totalMass() const {
  double mass = 0.0;
  for (const BodySpec& body : bodies) mass += body.mass;
  return mass;
}

RobotDescription parseRobotDescription(const std::string& urdf_xml, const std::string& source_name,
                                       const AnkleParams& ankles, const ModelMismatch& mismatch) {
  const urdf::ModelInterfaceSharedPtr model = pab::model::parseUrdfStrictly(urdf_xml, source_name);
  if (!model->getRoot()) throw InputError(SourceLocation{source_name, 0, 0}, "not a valid URDF: it has no root link");
  RobotDescription out = Builder(*model, source_name, ankles, mismatch).build();
  for (const BodySpec& body : out.bodies) {
    if (!(body.mass > 0.0))
      throw InputError(SourceLocation{source_name, 0, 0},
                       "body '" + body.name + "' has no mass: a moving body needs an <inertial>");
  }
  return out;
}

RobotDescription loadRobotDescription(const std::string& urdf_path, const AnkleParams& ankles,
                                      const ModelMismatch& mismatch) {
  std::ifstream file(urdf_path);
  if (!file) throw InputError(SourceLocation{urdf_path, 0, 0}, "cannot open the URDF file");
  std::ostringstream text;
  text << file.rdbuf();
  return parseRobotDescription(text.str(), urdf_path, ankles, mismatch);
}

}  // namespace pab::sim
